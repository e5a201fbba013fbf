#pragma once
#include <cstdint>

#include "planning_grid.hpp"

namespace starfish {

// The particle path planner of thesis 3.4.1 (eqs 3.4.1-3.4.3 and its four principles), in the
// horizontal plane; depth between mission points is interpolated by the Task_Planner.
struct ParticlePlannerSettings {
  int particles = 64;            // per planning step
  double step_m = 0;             // |v| T of eq. 3.4.2; 0 = three grid cells
  double turn_limit_rad = 1.0;   // principle 3: sampling limited to +-this about the last bearing
  int memory = 5;                // M of eq. 3.4.3
  int max_steps = 4000;
  std::uint64_t seed = 1;
  bool shortcut = true;          // remove detours afterwards by line-of-sight string pulling
};

PlanResult planParticles(const PlanningGrid& grid, Point2 from, Point2 to, const ParticlePlannerSettings& settings);

}  // namespace starfish
