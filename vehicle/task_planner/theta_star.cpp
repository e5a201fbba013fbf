#include "theta_star.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "grid_search.hpp"

namespace starfish {
namespace {

double cellsApart(int rows, int cols) { return std::sqrt(static_cast<double>(rows * rows + cols * cols)); }

// Lazy Theta*: a cell takes its predecessor's parent, assumed visible; the sight line is checked
// only when the cell is expanded, and if it is blocked the best closed neighbour becomes the parent.
struct LazyThetaStar {
  const PlanningGrid& grid;
  GridCell goal;

  double heuristic(GridCell cell) const { return cellsApart(cell.row - goal.row, cell.col - goal.col); }

  void beforeClosing(GridSearch& search, GridCell s) const {
    if (search.parent(s.index) == s.index) return;
    const GridCell p = search.cell(search.parent(s.index));
    // From the cell's end: where the parent's line is blocked, it is mostly blocked near the cell,
    // which the predecessor's line, checked already, passed only a cell away.
    if (grid.lineClearCells(s.row, s.col, p.row, p.col)) return;
    GridSearch::Candidate best{-1, std::numeric_limits<double>::infinity()};
    search.forEachNeighbour(s, [&](GridCell nb) {
      if (!search.closed(nb.index)) return;
      const double cost = search.cost(nb.index) + (nb.row != s.row && nb.col != s.col ? std::numbers::sqrt2 : 1.0);
      if (cost < best.cost) best = {nb.index, cost};
    });
    search.setParent(s.index, best.parent, best.cost);
  }

  auto relaxFrom(const GridSearch& search, GridCell s) const {
    const GridCell p = search.cell(search.parent(s.index));
    const double parent_cost = search.cost(p.index);
    return [&search, p, parent_cost](GridCell nb) {
      // A neighbour seen from the same parent already has the cost it would get.
      if (search.parent(nb.index) == p.index) return GridSearch::Candidate{p.index, std::numeric_limits<double>::infinity()};
      return GridSearch::Candidate{p.index, parent_cost + cellsApart(nb.row - p.row, nb.col - p.col)};
    };
  }
};

}  // namespace

PlanResult planThetaStar(const PlanningGrid& grid, Point2 from, Point2 to) {
  return planBySearch(
      grid, from, to, [&](GridCell goal) { return LazyThetaStar{grid, goal}; }, [](std::vector<int> cells) { return cells; });
}

}  // namespace starfish
