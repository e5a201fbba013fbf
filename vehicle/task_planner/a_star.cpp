#include "a_star.hpp"

#include <algorithm>
#include <cstdlib>
#include <numbers>

#include "grid_search.hpp"

namespace starfish {
namespace {

// Grid steps cost their length; the heuristic is the exact cost over an empty grid.
struct OctileAStar {
  GridCell goal;

  double heuristic(GridCell cell) const {
    const int rows = std::abs(cell.row - goal.row), cols = std::abs(cell.col - goal.col);
    return std::max(rows, cols) + (std::numbers::sqrt2 - 1) * std::min(rows, cols);
  }
  void beforeClosing(GridSearch&, GridCell) const {}
  auto relaxFrom(const GridSearch& search, GridCell s) const {
    const double cost = search.cost(s.index);
    return [s, cost](GridCell nb) {
      return GridSearch::Candidate{s.index, cost + (nb.row != s.row && nb.col != s.col ? std::numbers::sqrt2 : 1.0)};
    };
  }
};

// Keeps a cell only where the sight line from the last kept one to the next cell is blocked.
std::vector<int> pullString(const PlanningGrid& grid, const std::vector<int>& cells) {
  const int cols = grid.cols();
  std::vector<int> kept{cells.front()};
  for (std::size_t i = 2; i < cells.size(); ++i) {
    const int anchor = kept.back(), next = cells[i];
    if (!grid.lineClearCells(anchor / cols, anchor % cols, next / cols, next % cols)) kept.push_back(cells[i - 1]);
  }
  if (cells.size() > 1) kept.push_back(cells.back());
  return kept;
}

}  // namespace

PlanResult planAStarWithShortcut(const PlanningGrid& grid, Point2 from, Point2 to) {
  return planBySearch(
      grid, from, to, [](GridCell goal) { return OctileAStar{goal}; },
      [&](const std::vector<int>& cells) { return pullString(grid, cells); });
}

}  // namespace starfish
