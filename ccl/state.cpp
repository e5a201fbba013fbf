#include "state.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace starfish::ccl {
namespace {
// The 1e-9 keeps a decoded value (raw x 100/31) on its own step when it is encoded again.
std::uint32_t percent5(double p) { return static_cast<std::uint32_t>(std::trunc(std::clamp(p, 0.0, 100.0) * 31 / 100 + 1e-9)); }
// Pitch in 6 signed bits: deg x 63/180, rounded half away from zero, clamped to +-90 degrees.
// +90 degrees rounds to 32, one past the field: the raw value is kept to the field's -32..31.
std::uint32_t pitch6(double deg) {
  const auto raw = static_cast<std::int32_t>(std::round(std::clamp(deg, -90.0, 90.0) * 63 / 180));
  return static_cast<std::uint32_t>(std::clamp(raw, -32, 31)) & 0x3F;
}
double pitchOf(std::uint32_t raw6) {
  const int v = static_cast<int>(raw6 & 0x3F);
  return std::clamp((v & 0x20 ? v - 64 : v) * 180.0 / 63, -90.0, 90.0);
}
bool byte(int v) { return v >= 0 && v <= 255; }
}  // namespace

std::variant<Frame, std::string> encode(const State& s) {
  for (const double v : {s.latitude, s.lat_goal})
    if (!std::isfinite(v) || std::abs(v) > 90) return std::string("latitude and lat_goal must be -90..90 degrees");
  for (const double v : {s.longitude, s.lon_goal})
    if (!std::isfinite(v) || std::abs(v) > 180) return std::string("longitude and lon_goal must be -180..180 degrees");
  for (const double v : {s.fix_age, s.heading, s.depth, s.est_velocity, s.watts, s.gfi, s.oil, s.pitch})
    if (!std::isfinite(v)) return std::string("every number must be finite");
  if (s.mission_mode < 0 || s.mission_mode > 7) return std::string("mission_mode must be 0..7");
  if (!byte(s.faults_2) || !byte(s.mission_leg) || !byte(s.objective_index))
    return std::string("faults_2, mission_leg and objective_index must be 0..255");
  if (s.battery_percent < 0 || s.battery_percent > 100) return std::string("battery_percent must be 0..100");
  Frame f{};
  f[0] = kModeState;
  putSigned(f, 1, 3, encodeLatLon(s.latitude));
  putSigned(f, 4, 3, encodeLatLon(s.longitude));
  f[7] = static_cast<std::uint8_t>(std::trunc(std::clamp(s.fix_age / 4, 0.0, 255.0)));
  putUnsigned(f, 8, 3, encodeTimeDate(s.time));
  f[11] = encodeHeading(s.heading);
  putUnsigned(f, 12, 2, encodeDepth(s.depth) | static_cast<std::uint32_t>(s.mission_mode) << 13);
  putUnsigned(f, 14, 4, s.faults);
  f[18] = static_cast<std::uint8_t>(s.faults_2);
  f[19] = static_cast<std::uint8_t>(s.mission_leg);
  f[20] = encodeVelocity(s.est_velocity);
  f[21] = static_cast<std::uint8_t>(s.objective_index);
  f[22] = encodeWatts(s.watts);
  putSigned(f, 23, 3, encodeLatLon(s.lat_goal));
  putSigned(f, 26, 3, encodeLatLon(s.lon_goal));
  f[29] = static_cast<std::uint8_t>(s.battery_percent);
  putUnsigned(f, 30, 2, percent5(s.gfi) | percent5(s.oil) << 5 | pitch6(s.pitch) << 10);
  return f;
}

std::variant<State, DecodeError> decodeState(const Frame& f) {
  if (f[0] != kModeState) return DecodeError{0, "mode", "not MDAT_STATE (14)"};
  State s;
  s.latitude = decodeLatLon(getUnsigned(f, 1, 3));
  if (std::abs(s.latitude) > 90) return DecodeError{1, "latitude", std::to_string(s.latitude) + " is past 90 degrees"};
  s.longitude = decodeLatLon(getUnsigned(f, 4, 3));
  if (std::abs(s.longitude) > 180) return DecodeError{4, "longitude", "past 180 degrees"};
  s.fix_age = f[7] * 4.0;
  s.time = decodeTimeDate(getUnsigned(f, 8, 3));
  if (!isValid(s.time)) return DecodeError{8, "time", "not a time of day and date"};
  s.heading = decodeHeading(f[11]);
  const auto depth_and_mode = static_cast<std::uint16_t>(getUnsigned(f, 12, 2));
  s.depth = decodeDepth(depth_and_mode);
  s.mission_mode = depth_and_mode >> 13;
  s.faults = getUnsigned(f, 14, 4);
  s.faults_2 = f[18];
  s.mission_leg = f[19];
  s.est_velocity = decodeVelocity(f[20]);
  s.objective_index = f[21];
  s.watts = decodeWatts(f[22]);
  s.lat_goal = decodeLatLon(getUnsigned(f, 23, 3));
  if (std::abs(s.lat_goal) > 90) return DecodeError{23, "lat_goal", std::to_string(s.lat_goal) + " is past 90 degrees"};
  s.lon_goal = decodeLatLon(getUnsigned(f, 26, 3));
  if (std::abs(s.lon_goal) > 180) return DecodeError{26, "lon_goal", "past 180 degrees"};
  s.battery_percent = f[29];
  if (s.battery_percent > 100) return DecodeError{29, "battery_percent", std::to_string(s.battery_percent) + " is past 100"};
  const std::uint32_t packed = getUnsigned(f, 30, 2);
  s.gfi = (packed & 0x1F) * 100.0 / 31;
  s.oil = (packed >> 5 & 0x1F) * 100.0 / 31;
  s.pitch = pitchOf(packed >> 10);
  return s;
}

std::vector<std::string> faultNames(std::uint32_t faults) {
  static constexpr const char* kNames[16] = {"voltage",      "current",      "ground fault", "compass",
                                             "attitude",     "pitch motor",  "rudder",       "thruster",
                                             "acoustic nav", "depth sensor", "leak",         "leak continuity",
                                             "energy",       "disk",         "hardware",     "ranger ping"};
  std::vector<std::string> names;
  for (int bit = 0; bit < 32; ++bit) {
    const std::uint32_t mask = std::uint32_t{1} << bit;
    if (!(faults & mask)) continue;
    if (bit < 16) {
      names.emplace_back(kNames[bit]);
    } else {
      char text[16];
      std::snprintf(text, sizeof text, "bit 0x%X", mask);
      names.emplace_back(text);
    }
  }
  return names;
}

}  // namespace starfish::ccl
