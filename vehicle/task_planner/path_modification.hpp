#pragma once
#include <string>
#include <variant>
#include <vector>

#include "common/mission_script.hpp"

namespace starfish {

// The operator's MODIFY_PATH (CCL command 35, ../shared/ccl/CCL.md): the mission's points from leg
// `first_leg` on are replaced by up to four new ones. Each new point keeps the type and parameters
// of the leg it replaces (the last leg's beyond the old end), and is held at its own depth.
struct PathModification {
  struct Point {
    double x, y, depth;  // local north, east, metres; depth below the surface
  };
  int first_leg = 0;
  std::vector<Point> points;
};
inline constexpr std::size_t kMaxModifiedPoints = 4;  // what one MDAT_COMMAND carries

// The mission with the modification made, or why it is refused (a point out of range, past
// MaximumDepth or the vehicle's depth, a leg the mission does not have). Knows nothing of the bus.
std::variant<Mission, std::string> modifyMission(const Mission& mission, const PathModification& modification,
                                                 double vehicle_maximum_depth_m);

}  // namespace starfish
