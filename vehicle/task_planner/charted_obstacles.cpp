#include "charted_obstacles.hpp"

#include <algorithm>
#include <cmath>

namespace starfish {

namespace {
std::vector<float> depthsOf(const Chart& chart) {
  std::vector<float> depths(static_cast<std::size_t>(chart.rows()) * chart.cols());
  for (int r = 0; r < chart.rows(); ++r)
    for (int c = 0; c < chart.cols(); ++c) depths[static_cast<std::size_t>(r) * chart.cols() + c] = chart.cellDepth(r, c);
  return depths;
}

// The same chart (forbidden zones, datum) over other depths.
Chart withDepths(const Chart& chart, std::vector<float> depths) {
  Chart changed(chart.rows(), chart.cols(), chart.cell(), chart.originX(), chart.originY(), std::move(depths));
  for (const ForbiddenZone& zone : chart.forbiddenZones()) changed.addForbiddenZone(zone);
  changed.setDatum(chart.datumLatitude(), chart.datumLongitude());
  return changed;
}
}  // namespace

Chart withinArea(const Chart& chart, const std::vector<Point2>& area) {
  std::vector<float> depths = depthsOf(chart);
  for (int r = 0; r < chart.rows(); ++r)
    for (int c = 0; c < chart.cols(); ++c)
      if (!polygonContains(area, chart.originX() + r * chart.cell(), chart.originY() + c * chart.cell()))
        depths[static_cast<std::size_t>(r) * chart.cols() + c] = std::nanf("");
  return withDepths(chart, std::move(depths));
}

Chart withObstacles(const Chart& chart, const std::vector<ChartedObstacle>& obstacles) {
  std::vector<float> depths = depthsOf(chart);
  const double cell = chart.cell();
  for (const ChartedObstacle& o : obstacles) {
    // A cell is touched when the disc reaches within its square (half a diagonal of its centre).
    const double reach = o.radius_m + cell * std::sqrt(0.5);
    const int r0 = std::max(0, static_cast<int>(std::floor((o.x_m - reach - chart.originX()) / cell)));
    const int r1 = std::min(chart.rows() - 1, static_cast<int>(std::ceil((o.x_m + reach - chart.originX()) / cell)));
    const int c0 = std::max(0, static_cast<int>(std::floor((o.y_m - reach - chart.originY()) / cell)));
    const int c1 = std::min(chart.cols() - 1, static_cast<int>(std::ceil((o.y_m + reach - chart.originY()) / cell)));
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) {
        const double dx = chart.originX() + r * cell - o.x_m, dy = chart.originY() + c * cell - o.y_m;
        if (std::hypot(dx, dy) > reach) continue;
        float& depth = depths[static_cast<std::size_t>(r) * chart.cols() + c];
        if (!std::isnan(depth)) depth = std::min(depth, static_cast<float>(std::max(o.top_depth_m, 0.0)));
      }
  }
  return withDepths(chart, std::move(depths));
}

}  // namespace starfish
