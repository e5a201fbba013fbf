#include "path_modification.hpp"

#include <algorithm>
#include <cmath>

#include "common/numbers.hpp"

namespace starfish {

std::variant<Mission, std::string> modifyMission(const Mission& mission, const PathModification& modification,
                                                 double vehicle_maximum_depth_m) {
  const int legs = static_cast<int>(mission.legs.size());
  if (modification.points.empty() || modification.points.size() > kMaxModifiedPoints)
    return "MODIFY_PATH carries " + std::to_string(modification.points.size()) + " points; 1 to 4 are allowed";
  if (legs == 0 || modification.first_leg < 0 || modification.first_leg >= legs)
    return "MODIFY_PATH from leg " + std::to_string(modification.first_leg) + ": mission " +
           std::to_string(mission.number) + " has legs 0 to " + std::to_string(legs - 1);
  Mission modified = mission;
  modified.legs.resize(static_cast<std::size_t>(modification.first_leg));
  for (std::size_t k = 0; k < modification.points.size(); ++k) {
    const PathModification::Point& p = modification.points[k];
    const std::string which = "MODIFY_PATH point " + std::to_string(k + 1);
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.depth) || std::abs(p.x) > 1e6 || std::abs(p.y) > 1e6)
      return which + ": x, y and depth must be finite, x and y within 1000 km";
    const int replaced = std::min(modification.first_leg + static_cast<int>(k), legs - 1);
    Leg leg = mission.legs[static_cast<std::size_t>(replaced)];
    const double deepest = std::min(leg.parameters.maximum_depth_m, vehicle_maximum_depth_m) - kDepthKeepingMarginM;
    if (p.depth < 0 || p.depth > deepest)
      return which + ": depth " + formatNumber(p.depth) + " m is outside 0 to " + formatNumber(deepest) +
             " m (MaximumDepth less the " + formatNumber(kDepthKeepingMarginM) + " m depth-keeping margin)";
    leg.x = p.x;
    leg.y = p.y;
    leg.z = -p.depth;
    leg.altitude_m.reset();  // the operator gave a depth
    modified.legs.push_back(std::move(leg));
  }
  return modified;
}

}  // namespace starfish
