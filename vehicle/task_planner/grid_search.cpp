#include "grid_search.hpp"

namespace starfish {

std::optional<PlanResult> planWithoutSearch(const PlanningGrid& grid, Point2 from, Point2 to) {
  PlanResult result;
  int row = 0, col = 0;
  if (!grid.toCell(from, row, col) || !grid.toCell(to, row, col)) {
    result.reason = "start or target is outside the chart";
    return result;
  }
  if (grid.blockedCell(row, col)) {
    result.reason = "target is not navigable (too shallow, unknown, forbidden or within the safety distance)";
    return result;
  }
  if (grid.lineClear(from, to)) {
    result.ok = true;
    result.points = {from, to};
    return result;
  }
  return std::nullopt;
}

GridSearch::State& GridSearch::nextThreadState(std::size_t cells) {
  thread_local State state;
  state.search += 2;
  // A new size, or stamps about to wrap, start afresh.
  if (state.cells.size() != cells || state.search > std::numeric_limits<std::uint32_t>::max() - 2) {
    state.cells.assign(cells, Record{0, -1, 0});
    state.search = 2;
  }
  return state;
}

GridSearch::GridSearch(const PlanningGrid& grid)
    : grid_(grid), cols_(grid.cols()), state_(nextThreadState(static_cast<std::size_t>(grid.rows()) * grid.cols())) {}

GridCell GridSearch::cellAt(Point2 p) const {
  int row = 0, col = 0;
  grid_.toCell(p, row, col);
  return {row * cols_ + col, row, col};
}

std::vector<int> GridSearch::cells(int start, int goal) const {
  std::vector<int> reversed{goal};
  for (int s = goal; s != start; s = state_.cells[s].parent) reversed.push_back(state_.cells[s].parent);
  return {reversed.rbegin(), reversed.rend()};
}

std::vector<Point2> GridSearch::points(const std::vector<int>& cells, Point2 from, Point2 to) const {
  std::vector<Point2> points{from};
  for (std::size_t i = 1; i + 1 < cells.size(); ++i) points.push_back(grid_.centre(cells[i] / cols_, cells[i] % cols_));
  points.push_back(to);
  return points;
}

}  // namespace starfish
