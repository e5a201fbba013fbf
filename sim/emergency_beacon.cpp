#include "emergency_beacon.hpp"

#include "common/numbers.hpp"

namespace starfish::sim {

void EmergencyBeacon::arm(TimeUs now) {
  if (armed_at_ < 0) armed_at_ = now;
}

std::optional<std::string> EmergencyBeacon::report(TimeUs now, double x, double y, double depth, const LocalFrame& frame) {
  if (armed_at_ < 0 || now - armed_at_ > settings_.endurance) return std::nullopt;
  if (next_report_ < 0 && depth >= settings_.antenna_depth_m) return std::nullopt;  // no fix under water
  if (next_report_ >= 0 && now < next_report_) return std::nullopt;
  next_report_ = now + settings_.period;
  if (depth >= settings_.antenna_depth_m) return std::nullopt;  // awash in a swell: this report is lost
  std::normal_distribution<double> error(0, settings_.gps_sigma_m);
  const double fx = x + error(rng_), fy = y + error(rng_);
  double lat = 0, lon = 0;
  frame.toGeodetic(fx, fy, lat, lon);
  return "emergency beacon: GPS lat " + formatRounded(lat, 6) + " lon " + formatRounded(lon, 6) + " (x=" +
         formatRounded(fx, 0) + " y=" + formatRounded(fy, 0) + ")";
}

}  // namespace starfish::sim
