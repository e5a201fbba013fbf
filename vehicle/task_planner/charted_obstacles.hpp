#pragma once
#include <vector>

#include "common/chart.hpp"

namespace starfish {

// An obstacle of the Chart Room as the planner charts it: a shoal as shallow as its top bound.
struct ChartedObstacle {
  double x_m, y_m, radius_m;
  double top_depth_m;  // positive down
};

// `chart` with every cell that the obstacles' discs touch made no deeper than their tops, so that
// the planning grid blocks them (and their SafetyDistance) on every leg they rise into.
Chart withObstacles(const Chart& chart, const std::vector<ChartedObstacle>& obstacles);

// `chart` with every cell outside the mission's OperatingArea made unknown water, which no path
// crosses.
Chart withinArea(const Chart& chart, const std::vector<Point2>& area);

}  // namespace starfish
