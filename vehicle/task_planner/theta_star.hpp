#pragma once
#include "planning_grid.hpp"

namespace starfish {

// Lazy Theta* (Nash, Koenig and Tovey 2010): any-angle A* on the grid's cell centres, with one
// line-of-sight check per expansion. Deterministic; the quality baseline for the planners.
PlanResult planThetaStar(const PlanningGrid& grid, Point2 from, Point2 to);

}  // namespace starfish
