#pragma once
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "frame.hpp"

namespace starfish::ccl {

// A mission point as MDAT_CURRENT_PATH and MDAT_COMMAND carry it: x, y int16 metres in the local
// frame (x north, y east), the depth in CCL's DEPTH encoding; a slot with depth 0xFFFF is empty.
struct Waypoint {
  double x = 0, y = 0, depth = 0;
  bool operator==(const Waypoint&) const = default;
};
inline constexpr std::uint16_t kEmptySlot = 0xFFFF;

// MDAT_COMMAND, mode 11, as Starfish uses it: operator -> vehicle.
struct Command {
  enum class Code : std::uint16_t {
    AbortImmediate = 2, Start = 3, AbortToStart = 17, AbortToDestination = 18, Emergency = 20,
    AbortNextPoint = 32, Stop = 33, Continue = 34, ModifyPath = 35,
  };
  int message_id = 1;  // 1..255
  Code code = Code::Start;
  int mission = 0;      // START, else 0
  int first_index = 0;  // MODIFY_PATH's first mission leg, else 0
  std::vector<Waypoint> waypoints;  // MODIFY_PATH's, at most 4
  bool operator==(const Command&) const = default;
};
inline constexpr std::uint8_t kModeCommand = 0x0B;
const char* nameOf(Command::Code code);  // "ABORT_TO_START", ...
std::optional<Command::Code> parseCommandCode(const std::string& name);

// Whether a path slot can carry the point: x and y within int16 metres, a non-negative depth.
bool fitsSlot(const Waypoint& waypoint);
inline constexpr const char* kSlotProblem = "waypoints: x and y must be -32768..32767 m, depth 0..6000 m";
// Six bytes of a path slot at `offset`; nullopt for an empty one.
void putWaypoint(Frame& frame, int offset, const std::optional<Waypoint>& waypoint);
std::optional<Waypoint> getWaypoint(const Frame& frame, int offset);

// Encoding refuses what the frame cannot carry, naming the field.
std::variant<Frame, std::string> encode(const Command& command);
std::variant<Command, DecodeError> decodeCommand(const Frame& frame);

}  // namespace starfish::ccl
