#include "theta_star.hpp"

#include <cmath>
#include <limits>
#include <queue>

namespace starfish {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Node {
  double f;
  int index;
  bool operator>(const Node& o) const { return f > o.f; }
};

}  // namespace

PlanResult planThetaStar(const PlanningGrid& grid, Point2 from, Point2 to) {
  PlanResult result;
  int sr = 0, sc = 0, gr = 0, gc = 0;
  if (!grid.toCell(from, sr, sc) || !grid.toCell(to, gr, gc)) {
    result.reason = "start or target is outside the chart";
    return result;
  }
  if (grid.blockedCell(gr, gc)) {
    result.reason = "target is not navigable (too shallow, unknown, forbidden or within the safety distance)";
    return result;
  }
  if (grid.lineClear(from, to)) {
    result.ok = true;
    result.points = {from, to};
    return result;
  }
  const int cols = grid.cols();
  const std::size_t n = static_cast<std::size_t>(grid.rows()) * cols;
  // Reused between calls: a fresh megabyte-sized search state costs more in page faults than
  // the search itself on open charts.
  thread_local std::vector<double> g;
  thread_local std::vector<int> parent;
  thread_local std::vector<std::uint8_t> closed;
  g.assign(n, kInfinity);
  parent.assign(n, -1);
  closed.assign(n, 0);
  auto point = [&](int index) { return grid.centre(index / cols, index % cols); };
  // The eight grid steps onto free cells; a diagonal one may not cut the corner of a blocked cell.
  auto forEachNeighbour = [&](int s, auto&& visit) {
    const int r = s / cols, c = s % cols;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        if ((!dr && !dc) || grid.blockedCell(r + dr, c + dc)) continue;
        if (dr && dc && (grid.blockedCell(r + dr, c) || grid.blockedCell(r, c + dc))) continue;
        visit((r + dr) * cols + c + dc);
      }
  };
  auto distance = [](Point2 a, Point2 b) { return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y)); };
  const int start = sr * cols + sc, goal = gr * cols + gc;
  const Point2 goal_point = point(goal);
  std::priority_queue<Node, std::vector<Node>, std::greater<>> open;
  g[start] = 0;
  parent[start] = start;
  open.push({distance(point(start), goal_point), start});
  while (!open.empty()) {
    const Node top = open.top();
    open.pop();
    const int s = top.index;
    if (closed[s]) continue;
    const Point2 ps = point(s);
    // Lazy step: the parent assumed visible; if it is not, take the best closed neighbour instead.
    if (parent[s] != s && !grid.lineClearCells(parent[s] / cols, parent[s] % cols, s / cols, s % cols)) {
      g[s] = kInfinity;
      forEachNeighbour(s, [&](int nb) {
        if (!closed[nb]) return;
        const double candidate = g[nb] + distance(point(nb), ps);
        if (candidate < g[s]) {
          g[s] = candidate;
          parent[s] = nb;
        }
      });
    }
    closed[s] = 1;
    if (s == goal) break;
    forEachNeighbour(s, [&](int nb) {
      if (closed[nb]) return;
      const Point2 pn = point(nb);
      const int p = parent[s];
      const double via_parent = g[p] + distance(point(p), pn);
      if (via_parent < g[nb]) {
        g[nb] = via_parent;
        parent[nb] = p;
        open.push({via_parent + distance(pn, goal_point), nb});
      }
    });
  }
  if (!closed[goal]) {
    result.reason = "no path: the target is cut off by land, shoals, unknown water or forbidden zones";
    return result;
  }
  std::vector<Point2> reversed{to};
  for (int s = parent[goal]; s != start; s = parent[s]) reversed.push_back(point(s));
  reversed.push_back(from);
  result.points.assign(reversed.rbegin(), reversed.rend());
  result.ok = true;
  return result;
}

}  // namespace starfish
