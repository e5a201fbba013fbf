#include "a_star.hpp"

#include <cstdlib>
#include <numbers>

#include "grid_search.hpp"

namespace starfish {
namespace {

// Grid steps cost their length; the heuristic is the exact cost over an empty grid.
struct OctileAStar {
  double cell_m;
  int goal_row, goal_col;

  double octile(int rows, int cols) const {
    const int straight = std::abs(rows), diagonal = std::abs(cols);
    return cell_m * (std::max(straight, diagonal) + (std::numbers::sqrt2 - 1) * std::min(straight, diagonal));
  }
  double heuristic(const GridSearch& search, int cell) const {
    return octile(search.row(cell) - goal_row, search.col(cell) - goal_col);
  }
  void beforeClosing(GridSearch&, int) const {}
  GridSearch::Candidate candidate(const GridSearch& search, int s, int nb) const {
    return {s, search.cost(s) + octile(search.row(nb) - search.row(s), search.col(nb) - search.col(s))};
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
      grid, from, to,
      [&](const GridSearch& search, int goal) { return OctileAStar{grid.cell(), search.row(goal), search.col(goal)}; },
      [&](const std::vector<int>& cells) { return pullString(grid, cells); });
}

}  // namespace starfish
