#include "theta_star.hpp"

#include "grid_search.hpp"

namespace starfish {
namespace {

double distance(Point2 a, Point2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Lazy Theta*: a cell takes its predecessor's parent, assumed visible; the sight line is checked
// only when the cell is expanded, and if it is blocked the best closed neighbour becomes the parent.
struct LazyThetaStar {
  const PlanningGrid& grid;
  Point2 goal_point;

  double heuristic(const GridSearch& search, int cell) const { return distance(search.centre(cell), goal_point); }

  void beforeClosing(GridSearch& search, int s) const {
    const int p = search.parent(s);
    if (p == s || grid.lineClearCells(search.row(p), search.col(p), search.row(s), search.col(s))) return;
    const Point2 ps = search.centre(s);
    GridSearch::Candidate best{-1, std::numeric_limits<double>::infinity()};
    search.forEachNeighbour(s, [&](int nb) {
      if (!search.closed(nb)) return;
      const double cost = search.cost(nb) + distance(search.centre(nb), ps);
      if (cost < best.cost) best = {nb, cost};
    });
    search.setParent(s, best.parent, best.cost);
  }

  GridSearch::Candidate candidate(const GridSearch& search, int s, int nb) const {
    const int p = search.parent(s);
    return {p, search.cost(p) + distance(search.centre(p), search.centre(nb))};
  }
};

}  // namespace

PlanResult planThetaStar(const PlanningGrid& grid, Point2 from, Point2 to) {
  return planBySearch(
      grid, from, to, [&](const GridSearch& search, int goal) { return LazyThetaStar{grid, search.centre(goal)}; },
      [](std::vector<int> cells) { return cells; });
}

}  // namespace starfish
