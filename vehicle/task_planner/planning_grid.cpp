#include "planning_grid.hpp"

#include <cmath>

namespace starfish {

PlanningGrid::PlanningGrid(const Chart& chart, Constraints k)
    : rows_(chart.rows()), cols_(chart.cols()), cell_(chart.cell()), origin_x_(chart.originX()), origin_y_(chart.originY()),
      blocked_(static_cast<std::size_t>(rows_) * cols_, 0) {
  const double needed = k.depth_m + k.minimum_altitude_m;
  for (int r = 0; r < rows_; ++r) {
    for (int c = 0; c < cols_; ++c) {
      const double depth = chart.cellDepth(r, c);
      const Point2 p = centre(r, c);
      const bool bad = !std::isfinite(depth) || depth < needed || chart.inForbiddenZone(p.x, p.y);
      blocked_[static_cast<std::size_t>(r) * cols_ + c] = bad ? 1 : 0;
    }
  }
  inflate(k.safety_distance_m);
}

PlanningGrid::PlanningGrid(int rows, int cols, double cell, double origin_x, double origin_y, std::vector<std::uint8_t> cells)
    : rows_(rows), cols_(cols), cell_(cell), origin_x_(origin_x), origin_y_(origin_y), blocked_(std::move(cells)) {}

void PlanningGrid::inflate(double radius_m) {
  // Cells are points at their centres; a free centre closer than the radius to a blocked one is blocked.
  const int reach = static_cast<int>(std::floor(radius_m / cell_));
  if (reach <= 0) return;
  std::vector<std::pair<int, int>> disc;
  for (int dr = -reach; dr <= reach; ++dr)
    for (int dc = -reach; dc <= reach; ++dc)
      if ((dr * dr + dc * dc) * cell_ * cell_ <= radius_m * radius_m && (dr || dc)) disc.emplace_back(dr, dc);
  std::vector<std::uint8_t> grown = blocked_;
  for (int r = 0; r < rows_; ++r) {
    for (int c = 0; c < cols_; ++c) {
      if (!blocked_[static_cast<std::size_t>(r) * cols_ + c]) continue;
      // Interior cells grow nothing new; only cells with a free neighbour need the disc.
      bool edge = false;
      for (int dr = -1; dr <= 1 && !edge; ++dr)
        for (int dc = -1; dc <= 1 && !edge; ++dc) edge = !blockedCell(r + dr, c + dc);
      if (!edge) continue;
      for (const auto& [dr, dc] : disc) {
        const int rr = r + dr, cc = c + dc;
        if (rr >= 0 && cc >= 0 && rr < rows_ && cc < cols_) grown[static_cast<std::size_t>(rr) * cols_ + cc] = 1;
      }
    }
  }
  blocked_.swap(grown);
}

bool PlanningGrid::blockedCell(int row, int col) const {
  if (row < 0 || col < 0 || row >= rows_ || col >= cols_) return true;
  return blocked_[static_cast<std::size_t>(row) * cols_ + col] != 0;
}

bool PlanningGrid::toCell(Point2 p, int& row, int& col) const {
  row = static_cast<int>(std::lround((p.x - origin_x_) / cell_));
  col = static_cast<int>(std::lround((p.y - origin_y_) / cell_));
  return row >= 0 && col >= 0 && row < rows_ && col < cols_;
}

bool PlanningGrid::blocked(Point2 p) const {
  int r = 0, c = 0;
  return !toCell(p, r, c) || blockedCell(r, c);
}

bool PlanningGrid::lineClear(Point2 a, Point2 b) const {
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  const int steps = std::max(1, static_cast<int>(std::ceil(length / (0.25 * cell_))));
  int last_r = -1, last_c = -1;
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    int r = 0, c = 0;
    if (!toCell({a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t}, r, c)) return false;
    if (r == last_r && c == last_c) continue;
    if (blockedCell(r, c)) return false;
    last_r = r;
    last_c = c;
  }
  return true;
}

double pathLength(const std::vector<Point2>& points) {
  double length = 0;
  for (std::size_t i = 1; i < points.size(); ++i) length += std::hypot(points[i].x - points[i - 1].x, points[i].y - points[i - 1].y);
  return length;
}

}  // namespace starfish
