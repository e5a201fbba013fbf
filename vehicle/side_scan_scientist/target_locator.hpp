#pragma once
#include <starfish/nav_state_t.hpp>
#include <starfish/seabed_target_t.hpp>
#include <starfish/side_scan_contact_t.hpp>

#include "common/time.hpp"

namespace starfish {

// Where a side-scan contact lies: the navigation estimate carried on to the ping's time, then
// the contact's ground range (slant range and the ping's altitude over a flat seabed) across
// the estimated heading, to the contact's side. Errors of the estimate carry into the target's
// position, as they would at sea. Fills position, depth, side and ground range.
seabed_target_t locateContact(const nav_state_t& nav, TimeUs ping_utime, double ping_altitude_m,
                              const side_scan_contact_t& contact);

}  // namespace starfish
