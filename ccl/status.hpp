#pragma once
#include <optional>
#include <string>
#include <variant>

#include "fields.hpp"
#include "frame.hpp"

namespace starfish::ccl {

// MDAT_STATUS_STARFISH, mode 48 (thesis Table 3.3): the vehicle's state for the operator, periodic.
struct Status {
  enum class Mode { Idle, Running, StationKeeping, Aborting, Surfaced, Completed, Emergency, Fault };
  enum class Abort { None, Immediate, NextPoint, Start, Destination };
  double latitude = 0, longitude = 0;  // degrees
  double depth = 0;                    // metres
  Mode mode = Mode::Idle;
  double bearing = 0;  // degrees: where the tail-nose axis points
  double heading = 0;  // degrees: the direction of motion over ground
  int pitch = 0, roll = 0;          // degrees, clamped to +-127
  std::optional<double> altitude;   // metres above the seabed, decimetres on the wire; none: no bottom lock
  int thruster = 0;                 // percent, -100..100
  double speed = 0;                 // over ground, m/s
  int battery = 0;                  // percent remaining, 0..100
  std::optional<int> leg;           // 0-based mission leg; none: no mission
  int temperature = 0;              // internal, degrees C, clamped to +-127
  TimeDate time;
  std::uint32_t faults = 0;         // MDAT_STATE's fault bits
  int mission = 0;                  // 0: none
  int last_command_id = 0;          // 0: none yet
  Abort abort_mode = Abort::None;
  int sequence = 0;                 // 0..65535, wrapping
};
inline constexpr std::uint8_t kModeStatus = 0x30;
const char* nameOf(Status::Mode mode);   // "idle", "running", "station_keeping", ...
const char* nameOf(Status::Abort mode);  // "none", "immediate", "next_point", "start", "destination"
std::optional<Status::Mode> parseVehicleMode(const std::string& name);
std::optional<Status::Abort> parseAbortMode(const std::string& name);

std::variant<Frame, std::string> encode(const Status& status);
std::variant<Status, DecodeError> decodeStatus(const Frame& frame);

}  // namespace starfish::ccl
