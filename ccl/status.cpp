#include "status.hpp"

#include <algorithm>
#include <cmath>

namespace starfish::ccl {
namespace {
constexpr const char* kModes[] = {"idle", "running", "station_keeping", "aborting", "surfaced", "completed", "emergency", "fault"};
constexpr const char* kAborts[] = {"none", "immediate", "next_point", "start", "destination"};
constexpr std::uint16_t kNoAltitude = 0xFFFF;
constexpr std::uint8_t kNoLeg = 0xFF;

int clampedInt8(double v) { return static_cast<int>(std::clamp(std::round(v), -127.0, 127.0)); }
}  // namespace

const char* nameOf(Status::Mode mode) { return kModes[static_cast<int>(mode)]; }
const char* nameOf(Status::Abort mode) { return kAborts[static_cast<int>(mode)]; }

std::optional<Status::Mode> parseVehicleMode(const std::string& name) {
  for (int i = 0; i < 8; ++i)
    if (name == kModes[i]) return static_cast<Status::Mode>(i);
  return std::nullopt;
}

std::optional<Status::Abort> parseAbortMode(const std::string& name) {
  for (int i = 0; i < 5; ++i)
    if (name == kAborts[i]) return static_cast<Status::Abort>(i);
  return std::nullopt;
}

std::variant<Frame, std::string> encode(const Status& s) {
  const auto finite = [](double v) { return std::isfinite(v); };
  if (!finite(s.latitude) || std::abs(s.latitude) > 90) return std::string("latitude must be -90..90 degrees");
  if (!finite(s.longitude) || std::abs(s.longitude) > 180) return std::string("longitude must be -180..180 degrees");
  for (const double v : {s.depth, s.bearing, s.heading, s.speed})
    if (!finite(v)) return std::string("depth, bearing, heading and speed must be numbers");
  if (s.altitude && (!finite(*s.altitude) || *s.altitude < 0)) return std::string("altitude must be a non-negative number");
  if (s.thruster < -100 || s.thruster > 100) return std::string("thruster must be -100..100 percent");
  if (s.battery < 0 || s.battery > 100) return std::string("battery must be 0..100 percent");
  if (s.leg && (*s.leg < 0 || *s.leg > 254)) return std::string("leg must be 0..254");
  if (s.mission < 0 || s.mission > 255 || s.last_command_id < 0 || s.last_command_id > 255)
    return std::string("mission and last_command_id must be 0..255");
  Frame f{};
  f[0] = kModeStatus;
  putSigned(f, 1, 3, encodeLatLon(s.latitude));
  putSigned(f, 4, 3, encodeLatLon(s.longitude));
  putUnsigned(f, 7, 2, encodeDepth(s.depth) | static_cast<std::uint32_t>(s.mode) << 13);
  f[9] = encodeHeading(s.bearing);
  f[10] = encodeHeading(s.heading);
  putSigned(f, 11, 1, clampedInt8(s.pitch));
  putSigned(f, 12, 1, clampedInt8(s.roll));
  // Altitude in decimetres, the largest a bottom lock can report just under "none".
  putUnsigned(f, 13, 2, s.altitude ? static_cast<std::uint32_t>(std::min(std::round(*s.altitude * 10), 65534.0)) : kNoAltitude);
  putSigned(f, 15, 1, s.thruster);
  f[16] = encodeVelocity(s.speed);
  f[17] = static_cast<std::uint8_t>(s.battery);
  f[18] = s.leg ? static_cast<std::uint8_t>(*s.leg) : kNoLeg;
  putSigned(f, 19, 1, clampedInt8(s.temperature));
  putUnsigned(f, 20, 3, encodeTimeDate(s.time));
  putUnsigned(f, 23, 4, s.faults);
  f[27] = static_cast<std::uint8_t>(s.mission);
  f[28] = static_cast<std::uint8_t>(s.last_command_id);
  f[29] = static_cast<std::uint8_t>(s.abort_mode);
  putUnsigned(f, 30, 2, static_cast<std::uint32_t>(s.sequence) & 0xFFFF);
  return f;
}

std::variant<Status, DecodeError> decodeStatus(const Frame& f) {
  if (f[0] != kModeStatus) return DecodeError{0, "mode", "not MDAT_STATUS_STARFISH (48)"};
  Status s;
  s.latitude = decodeLatLon(getUnsigned(f, 1, 3));
  if (std::abs(s.latitude) > 90) return DecodeError{1, "latitude", std::to_string(s.latitude) + " is past 90 degrees"};
  s.longitude = decodeLatLon(getUnsigned(f, 4, 3));
  if (std::abs(s.longitude) > 180) return DecodeError{4, "longitude", "past 180 degrees"};
  const auto depth_and_mode = static_cast<std::uint16_t>(getUnsigned(f, 7, 2));
  s.depth = decodeDepth(depth_and_mode);
  s.mode = static_cast<Status::Mode>(depth_and_mode >> 13);
  s.bearing = decodeHeading(f[9]);
  s.heading = decodeHeading(f[10]);
  s.pitch = getSigned(f, 11, 1);
  if (s.pitch == -128) return DecodeError{11, "pitch", "-128 is past 127 degrees"};
  s.roll = getSigned(f, 12, 1);
  if (s.roll == -128) return DecodeError{12, "roll", "-128 is past 127 degrees"};
  if (const auto altitude = getUnsigned(f, 13, 2); altitude != kNoAltitude) s.altitude = altitude / 10.0;
  s.thruster = getSigned(f, 15, 1);
  if (s.thruster < -100 || s.thruster > 100) return DecodeError{15, "thruster", std::to_string(s.thruster) + " is past 100 percent"};
  s.speed = decodeVelocity(f[16]);
  s.battery = f[17];
  if (s.battery > 100) return DecodeError{17, "battery", std::to_string(s.battery) + " is past 100 percent"};
  if (f[18] != kNoLeg) s.leg = f[18];
  s.temperature = getSigned(f, 19, 1);
  if (s.temperature == -128) return DecodeError{19, "temperature", "-128 is past 127 degrees C"};
  s.time = decodeTimeDate(getUnsigned(f, 20, 3));
  if (!isValid(s.time)) return DecodeError{20, "time", "not a time of day and date"};
  s.faults = getUnsigned(f, 23, 4);
  s.mission = f[27];
  s.last_command_id = f[28];
  if (f[29] > 4) return DecodeError{29, "abort_mode", std::to_string(f[29]) + " is not an abort mode (0..4)"};
  s.abort_mode = static_cast<Status::Abort>(f[29]);
  s.sequence = static_cast<int>(getUnsigned(f, 30, 2));
  return s;
}

}  // namespace starfish::ccl
