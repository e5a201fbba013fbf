#include "target_locator.hpp"

#include <algorithm>
#include <cmath>

#include "common/side_scan_geometry.hpp"

namespace starfish {

seabed_target_t locateContact(const nav_state_t& nav, TimeUs ping_utime, double ping_altitude_m,
                              const side_scan_contact_t& contact) {
  // NAV_STATE comes at the pilot's 10 Hz: carry it to the ping on its own velocity.
  const double dt = std::clamp(toSeconds(ping_utime - nav.utime), -1.0, 1.0);
  const double x = nav.position_m[0] + nav.velocity_m_s[0] * dt;
  const double y = nav.position_m[1] + nav.velocity_m_s[1] * dt;
  const double across = groundRange(contact.slant_range_m, ping_altitude_m);
  const double side = contact.side == side_scan_contact_t::STARBOARD ? 1.0 : -1.0;
  seabed_target_t t{};
  t.utime = ping_utime;
  // Starboard of a heading psi (clockwise from north) is (-sin psi, cos psi) in north-east.
  t.x_m = x - side * across * std::sin(nav.heading_rad);
  t.y_m = y + side * across * std::cos(nav.heading_rad);
  t.depth_m = nav.depth_m + ping_altitude_m;
  t.side = contact.side;
  t.ground_range_m = across;
  t.confidence = contact.strength;
  t.position_error_m = nav.position_error_m;
  return t;
}

}  // namespace starfish
