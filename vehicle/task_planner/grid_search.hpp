#pragma once
#include <limits>
#include <optional>
#include <queue>
#include <vector>

#include "planning_grid.hpp"

namespace starfish {

// The checks every grid planner makes before searching: both ends on the chart, the target
// free; when the ends see each other the plan is the straight line. Returns the finished
// result in those cases, nothing when a search is needed.
std::optional<PlanResult> planWithoutSearch(const PlanningGrid& grid, Point2 from, Point2 to);

// A cell of the grid, with its index row * cols + col.
struct GridCell {
  int index, row, col;
};

// Best-first search over the free cells of a grid, 8-connected, where a diagonal step may not
// cut the corner of a blocked cell: the loop A* and Lazy Theta* share. Costs are in cells. The
// planner's policy supplies what differs:
//   double heuristic(GridCell)                     estimate of the cost from the cell to the goal
//   void beforeClosing(GridSearch&, GridCell)      may correct the cell's parent and cost
//   relaxFrom(const GridSearch&, GridCell s)       a function giving, for a neighbour GridCell,
//                                                  the Candidate parent and cost it would get from s
class GridSearch {
 public:
  struct Candidate {
    int parent;
    double cost;
  };

  explicit GridSearch(const PlanningGrid& grid);

  template <class Policy>
  bool run(GridCell start, GridCell goal, Policy& policy);

  template <class Visit>
  void forEachNeighbour(GridCell cell, Visit&& visit) const;

  GridCell cellAt(Point2 p) const;
  GridCell cell(int index) const { return {index, index / cols_, index % cols_}; }
  double cost(int cell) const { return seen(cell) ? state_.cells[cell].cost : std::numeric_limits<double>::infinity(); }
  int parent(int cell) const { return seen(cell) ? state_.cells[cell].parent : -1; }
  bool closed(int cell) const { return state_.cells[cell].stamp == state_.search + 1; }
  void setParent(int cell, int parent, double cost) { state_.cells[cell] = {cost, parent, state_.search}; }
  // The cells of the found path, start to goal, following the parents back from the goal.
  std::vector<int> cells(int start, int goal) const;
  // The path through the cells' centres, except that the first and last give way to the exact ends.
  std::vector<Point2> points(const std::vector<int>& cells, Point2 from, Point2 to) const;

 private:
  struct Open {
    double f;
    int cell;
    bool operator>(const Open& o) const { return f > o.f; }
  };
  // What the search knows of a cell, in one place so a visit touches one cache line. The stamp
  // says which search wrote it: `search` while open, `search + 1` once closed; anything older
  // means unseen, so a new search clears nothing.
  struct Record {
    double cost;
    int parent;
    std::uint32_t stamp;
  };
  struct State {
    std::vector<Record> cells;
    std::uint32_t search = 0;
  };
  // Reused between calls on one thread: a fresh megabyte-sized search state costs more in page
  // faults than the search itself on open charts.
  static State& nextThreadState(std::size_t cells);
  bool seen(int cell) const { return state_.cells[cell].stamp >= state_.search; }

  const PlanningGrid& grid_;
  int cols_;
  State& state_;
};

template <class Visit>
void GridSearch::forEachNeighbour(GridCell cell, Visit&& visit) const {
  const auto [index, r, c] = cell;
  // Away from blocked cells and the edge, which is most of the search, no step needs checking.
  const bool all_free = grid_.clearance(r, c) >= 2;
  for (int dr = -1; dr <= 1; ++dr)
    for (int dc = -1; dc <= 1; ++dc) {
      if (!dr && !dc) continue;
      if (!all_free) {
        if (grid_.blockedCell(r + dr, c + dc)) continue;
        if (dr && dc && (grid_.blockedCell(r + dr, c) || grid_.blockedCell(r, c + dc))) continue;
      }
      visit(GridCell{index + dr * cols_ + dc, r + dr, c + dc});
    }
}

template <class Policy>
bool GridSearch::run(GridCell start, GridCell goal, Policy& policy) {
  std::priority_queue<Open, std::vector<Open>, std::greater<>> open;
  setParent(start.index, start.index, 0);
  open.push({policy.heuristic(start), start.index});
  while (!open.empty()) {
    const GridCell s = cell(open.top().cell);
    open.pop();
    if (closed(s.index)) continue;
    policy.beforeClosing(*this, s);
    state_.cells[s.index].stamp = state_.search + 1;
    if (s.index == goal.index) return true;
    const auto candidate = policy.relaxFrom(*this, s);
    forEachNeighbour(s, [&](GridCell nb) {
      if (closed(nb.index)) return;
      const Candidate c = candidate(nb);
      if (c.cost < cost(nb.index)) {
        setParent(nb.index, c.parent, c.cost);
        open.push({c.cost + policy.heuristic(nb), nb.index});
      }
    });
  }
  return false;
}

// Plans from `from` to `to`: the checks of planWithoutSearch, then a search with the policy that
// make_policy(goal_cell) returns; corners(cells) keeps the cells, start to goal, that become the
// path's points.
template <class MakePolicy, class Corners>
PlanResult planBySearch(const PlanningGrid& grid, Point2 from, Point2 to, MakePolicy&& make_policy, Corners&& corners) {
  if (auto done = planWithoutSearch(grid, from, to)) return *done;
  GridSearch search(grid);
  const GridCell start = search.cellAt(from), goal = search.cellAt(to);
  auto policy = make_policy(goal);
  PlanResult result;
  if (!search.run(start, goal, policy)) {
    result.reason = "no path: the target is cut off by land, shoals, unknown water or forbidden zones";
    return result;
  }
  result.ok = true;
  result.points = search.points(corners(search.cells(start.index, goal.index)), from, to);
  return result;
}

}  // namespace starfish
