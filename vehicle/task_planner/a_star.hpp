#pragma once
#include "planning_grid.hpp"

namespace starfish {

// A* over the grid's cell centres (8-connected, octile heuristic), its path then shortened by
// line-of-sight string pulling. Deterministic; the benchmark's speed baseline for Theta*.
PlanResult planAStarWithShortcut(const PlanningGrid& grid, Point2 from, Point2 to);

}  // namespace starfish
