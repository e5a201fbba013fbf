#include "planning_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace starfish {

namespace {

// Felzenszwalb and Huttenlocher's 1-D squared distance transform (Theory of Computing 8, 2012):
// d[q] = min over p of (q - p)^2 + f[p], by the lower envelope of the parabolas rooted at each p.
// Exact in doubles for the integer squares of any grid that fits in memory.
void squaredDistance1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& roots,
                       std::vector<double>& bounds) {
  const int n = static_cast<int>(f.size());
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  roots.assign(n, 0);
  bounds.assign(n + 1, 0);
  d.assign(n, kInfinity);
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (!std::isfinite(f[q])) continue;  // no blocked cell in this line here: no parabola
    double s = -kInfinity;
    while (k >= 0) {
      const int p = roots[k];
      s = ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (q - p));
      if (s > bounds[k]) break;
      --k;
    }
    ++k;
    roots[k] = q;
    bounds[k] = k == 0 ? -kInfinity : s;
    bounds[k + 1] = kInfinity;
  }
  if (k < 0) return;
  for (int q = 0, j = 0; q < n; ++q) {
    while (bounds[j + 1] < q) ++j;
    d[q] = double(q - roots[j]) * (q - roots[j]) + f[roots[j]];
  }
}

// Cells are points at their centres; a free centre within the radius of a blocked one is blocked.
// An exact Euclidean distance transform: time and memory in proportion to the grid whatever the
// radius, so a huge SafetyDistance costs no more than a small one.
void inflate(std::vector<std::uint8_t>& blocked, int rows, int cols, double cell, double radius_m) {
  if (radius_m < cell) return;  // no neighbouring centre is that close
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  std::vector<double> squared(blocked.size(), kInfinity), f, d, bounds;
  std::vector<int> roots;
  for (int r = 0; r < rows; ++r) {  // along each row: distance to the nearest blocked cell in it
    f.assign(cols, kInfinity);
    for (int c = 0; c < cols; ++c)
      if (blocked[static_cast<std::size_t>(r) * cols + c]) f[c] = 0;
    squaredDistance1d(f, d, roots, bounds);
    for (int c = 0; c < cols; ++c) squared[static_cast<std::size_t>(r) * cols + c] = d[c];
  }
  for (int c = 0; c < cols; ++c) {  // then down each column over the rows' results
    f.resize(rows);
    for (int r = 0; r < rows; ++r) f[r] = squared[static_cast<std::size_t>(r) * cols + c];
    squaredDistance1d(f, d, roots, bounds);
    for (int r = 0; r < rows; ++r)
      if (d[r] * cell * cell <= radius_m * radius_m) blocked[static_cast<std::size_t>(r) * cols + c] = 1;
  }
}

// The index of the cell a coordinate in cells falls in, clamped to one beyond the grid (which
// blockedCell() refuses) so that no position, however far, overflows an int.
int cellIndex(double cells, int size) {
  return static_cast<int>(std::clamp(cells, -1.0, static_cast<double>(size)));
}

}  // namespace

PlanningGrid::PlanningGrid(const Chart& chart, Constraints k)
    : rows_(chart.rows()), cols_(chart.cols()), cell_(chart.cell()), origin_x_(chart.originX()), origin_y_(chart.originY()) {
  std::vector<std::uint8_t> blocked(static_cast<std::size_t>(rows_) * cols_, 0);
  const double needed = k.depth_m + k.minimum_altitude_m;
  for (int r = 0; r < rows_; ++r) {
    for (int c = 0; c < cols_; ++c) {
      const double depth = chart.cellDepth(r, c);
      const Point2 p = centre(r, c);
      const bool bad = !std::isfinite(depth) || depth < needed || chart.inForbiddenZone(p.x, p.y);
      blocked[static_cast<std::size_t>(r) * cols_ + c] = bad ? 1 : 0;
    }
  }
  inflate(blocked, rows_, cols_, cell_, k.safety_distance_m);
  measureClearance(blocked);
}

PlanningGrid::PlanningGrid(int rows, int cols, double cell, double origin_x, double origin_y, std::vector<std::uint8_t> cells)
    : rows_(rows), cols_(cols), cell_(cell), origin_x_(origin_x), origin_y_(origin_y) {
  measureClearance(cells);
}

// Beyond the edge counts as blocked.
void PlanningGrid::measureClearance(const std::vector<std::uint8_t>& blocked) {
  auto free = [&](int r, int c) { return r >= 0 && c >= 0 && r < rows_ && c < cols_ && !blocked[static_cast<std::size_t>(r) * cols_ + c]; };
  clearance_.assign(blocked.size(), 0);
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < cols_; ++c) {
      if (!free(r, c)) continue;
      bool open = true;
      for (int dr = -1; dr <= 1 && open; ++dr)
        for (int dc = -1; dc <= 1 && open; ++dc) open = free(r + dr, c + dc);
      clearance_[static_cast<std::size_t>(r) * cols_ + c] = open ? 2 : 1;
    }
}

bool PlanningGrid::blockedCell(int row, int col) const {
  if (row < 0 || col < 0 || row >= rows_ || col >= cols_) return true;
  return clearance_[static_cast<std::size_t>(row) * cols_ + col] == 0;
}

bool PlanningGrid::toCell(Point2 p, int& row, int& col) const {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  row = cellIndex(std::round((p.x - origin_x_) / cell_), rows_);
  col = cellIndex(std::round((p.y - origin_y_) / cell_), cols_);
  return row >= 0 && col >= 0 && row < rows_ && col < cols_;
}

bool PlanningGrid::blocked(Point2 p) const {
  int r = 0, c = 0;
  return !toCell(p, r, c) || blockedCell(r, c);
}

// Amanatides-Woo traversal of every cell the segment crosses; through an exact corner both side
// cells must be free, so no path squeezes diagonally between two blocked cells.
bool PlanningGrid::lineClear(Point2 a, Point2 b) const {
  const double u0 = (a.x - origin_x_) / cell_ + 0.5, v0 = (a.y - origin_y_) / cell_ + 0.5;
  const double u1 = (b.x - origin_x_) / cell_ + 0.5, v1 = (b.y - origin_y_) / cell_ + 0.5;
  if (!std::isfinite(u0) || !std::isfinite(v0) || !std::isfinite(u1) || !std::isfinite(v1)) return false;
  int i = cellIndex(std::floor(u0), rows_), j = cellIndex(std::floor(v0), cols_);
  const int i_end = cellIndex(std::floor(u1), rows_), j_end = cellIndex(std::floor(v1), cols_);
  if (blockedCell(i, j)) return false;
  const double du = u1 - u0, dv = v1 - v0;
  const int si = du > 0 ? 1 : (du < 0 ? -1 : 0), sj = dv > 0 ? 1 : (dv < 0 ? -1 : 0);
  constexpr double kNever = std::numeric_limits<double>::infinity();
  double t_u = si ? (si > 0 ? (i + 1 - u0) : (u0 - i)) / std::abs(du) : kNever;
  double t_v = sj ? (sj > 0 ? (j + 1 - v0) : (v0 - j)) / std::abs(dv) : kNever;
  const double dt_u = si ? 1 / std::abs(du) : kNever, dt_v = sj ? 1 / std::abs(dv) : kNever;
  if (blockedCell(i_end, j_end)) return false;
  // Both ends are inside the grid, so is every cell between them: index the cells directly.
  const std::uint8_t* clearance = clearance_.data();
  std::size_t index = static_cast<std::size_t>(i) * cols_ + j;
  const std::ptrdiff_t step_i = si * static_cast<std::ptrdiff_t>(cols_), step_j = sj;
  for (int steps = std::abs(i_end - i) + std::abs(j_end - j); steps > 0; --steps) {
    if (steps >= 2 && std::abs(t_u - t_v) < 1e-9) {
      if (!clearance[index + step_i] || !clearance[index + step_j]) return false;
      index += step_i + step_j;
      t_u += dt_u, t_v += dt_v;
      --steps;
    } else if (t_u < t_v) {
      index += step_i;
      t_u += dt_u;
    } else {
      index += step_j;
      t_v += dt_v;
    }
    if (!clearance[index]) return false;
  }
  return true;
}

// Between cell centres the boundary crossings fall at t = (2k+1)/(2|dr|) for rows and
// (2m+1)/(2|dc|) for columns: comparing (2k+1)|dc| with (2m+1)|dr| orders them exactly, and a
// tie is a corner. Past the last crossing of one axis its next value exceeds all the other's.
bool PlanningGrid::lineClearCells(int r0, int c0, int r1, int c1) const {
  if (blockedCell(r0, c0) || blockedCell(r1, c1)) return false;
  const long adr = std::abs(r1 - r0), adc = std::abs(c1 - c0);
  const std::ptrdiff_t step_r = (r1 > r0 ? 1 : -1) * static_cast<std::ptrdiff_t>(cols_), step_c = c1 > c0 ? 1 : -1;
  const std::uint8_t* clearance = clearance_.data();
  std::size_t index = static_cast<std::size_t>(r0) * cols_ + c0;
  long k = 0, m = 0;                            // row and column crossings made
  long row_crossing = adc, col_crossing = adr;  // (2k+1)|dc| and (2m+1)|dr|
  while (k < adr || m < adc) {
    if (row_crossing == col_crossing) {
      if (!clearance[index + step_r] || !clearance[index + step_c]) return false;
      index += step_r + step_c;
      ++k, ++m;
      row_crossing += 2 * adc, col_crossing += 2 * adr;
    } else if (row_crossing < col_crossing) {
      index += step_r;
      ++k;
      row_crossing += 2 * adc;
    } else {
      index += step_c;
      ++m;
      col_crossing += 2 * adr;
    }
    if (!clearance[index]) return false;
  }
  return true;
}

double pathLength(const std::vector<Point2>& points) {
  double length = 0;
  for (std::size_t i = 1; i < points.size(); ++i) length += std::hypot(points[i].x - points[i - 1].x, points[i].y - points[i - 1].y);
  return length;
}

}  // namespace starfish
