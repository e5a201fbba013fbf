#pragma once
#include <cstdint>
#include <vector>

#include "common/chart.hpp"

namespace starfish {

// What a path at one depth may cross: free cells of the chart grid. A cell is blocked when it
// is unknown water, in a forbidden zone, outside the chart, or too shallow for the depth plus
// MinimumAltitude; blocked cells are then grown by SafetyDistance.
class PlanningGrid {
 public:
  struct Constraints {
    double depth_m = 0;             // deepest point of the leg, positive down
    double minimum_altitude_m = 0;
    double safety_distance_m = 0;
  };
  PlanningGrid(const Chart& chart, Constraints constraints);
  // A plain occupancy grid (benchmarks, tests): cells[r * cols + c] != 0 is blocked.
  PlanningGrid(int rows, int cols, double cell, double origin_x, double origin_y, std::vector<std::uint8_t> cells);

  bool blockedCell(int row, int col) const;
  // For a cell on the grid: 0 blocked, 1 free, 2 free with all eight neighbours free.
  int clearance(int row, int col) const { return clearance_[static_cast<std::size_t>(row) * cols_ + col]; }
  bool blocked(Point2 p) const;
  // True when the straight segment stays on free cells.
  bool lineClear(Point2 a, Point2 b) const;
  // The same test between two cell centres, in integers (the planners' inner loop).
  bool lineClearCells(int row0, int col0, int row1, int col1) const;
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  double cell() const { return cell_; }
  Point2 centre(int row, int col) const { return {origin_x_ + row * cell_, origin_y_ + col * cell_}; }
  bool toCell(Point2 p, int& row, int& col) const;

 private:
  void measureClearance(const std::vector<std::uint8_t>& blocked);

  int rows_ = 0, cols_ = 0;
  double cell_ = 1, origin_x_ = 0, origin_y_ = 0;
  // Per cell, clearance(): a search stepping from a cell of clearance 2 need check no neighbour.
  std::vector<std::uint8_t> clearance_;
};

// A planner finds a collision-free polyline from `from` to `to` on the grid, or says why not.
struct PlanResult {
  bool ok = false;
  std::vector<Point2> points;  // from ... to, inclusive
  std::string reason;
};

double pathLength(const std::vector<Point2>& points);

}  // namespace starfish
