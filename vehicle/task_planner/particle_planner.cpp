#include "particle_planner.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace starfish {
namespace {

double distance(Point2 a, Point2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Greedy line-of-sight string pulling: from each kept point jump to the farthest visible one.
std::vector<Point2> shortcut(const PlanningGrid& grid, const std::vector<Point2>& path) {
  std::vector<Point2> out{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = path.size() - 1;
    while (j > i + 1 && !grid.lineClear(path[i], path[j])) --j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

}  // namespace

PlanResult planParticles(const PlanningGrid& grid, Point2 from, Point2 to, const ParticlePlannerSettings& settings) {
  PlanResult result;
  if (grid.blocked(to)) {
    result.reason = "target is not navigable (too shallow, unknown, forbidden or within the safety distance)";
    return result;
  }
  const double step = settings.step_m > 0 ? settings.step_m : 3 * grid.cell();
  std::mt19937_64 rng(settings.seed);
  std::vector<Point2> path{from};
  double bearing = std::atan2(to.y - from.y, to.x - from.x);  // alpha_{k-1}
  double escape = 1.0;  // grows while the vehicle makes no headway (principle 4's weight)
  double best_distance = distance(from, to);
  int stalled = 0;
  for (int k = 0; k < settings.max_steps; ++k) {
    const Point2 l = path.back();
    if (distance(l, to) <= step * 1.5 && grid.lineClear(l, to)) {
      path.push_back(to);
      result.ok = true;
      result.points = settings.shortcut ? shortcut(grid, path) : path;
      return result;
    }
    double limit = settings.turn_limit_rad;
    // Principle 4: while stalled, the memory reaches further back, so the walk is pushed away
    // from the whole recent trail instead of only the last few waypoints.
    const std::size_t memory = std::min<std::size_t>(path.size(), static_cast<std::size_t>(settings.memory + 4 * stalled));
    Point2 chosen{};
    double chosen_weight = -std::numeric_limits<double>::infinity();
    bool found = false;
    for (int widen = 0; widen < 3 && !found; ++widen, limit = std::min(std::numbers::pi, limit * 2)) {
      std::uniform_real_distribution<double> gamma(-limit, limit);
      for (int i = 0; i < settings.particles; ++i) {
        const double alpha = bearing + gamma(rng);
        const Point2 s{l.x + step * std::cos(alpha), l.y + step * std::sin(alpha)};  // eqs 3.4.1-3.4.2
        if (grid.blocked(s) || !grid.lineClear(l, s)) continue;                      // principle 2
        double log_rho = 0;                                                            // eq. 3.4.3, in logs
        for (std::size_t j = path.size() - memory; j < path.size(); ++j) log_rho += std::log(distance(s, path[j]) / step + 1e-9);
        const double difference = log_rho / static_cast<double>(memory);
        const double weight = escape * difference - std::log(1.0 + distance(s, to) / step);  // principles 1 and 4
        if (weight > chosen_weight) {
          chosen_weight = weight;
          chosen = s;
          found = true;
        }
      }
    }
    if (!found) {
      result.reason = "particle planner boxed in at x=" + std::to_string(static_cast<int>(l.x)) +
                      " y=" + std::to_string(static_cast<int>(l.y));
      return result;
    }
    bearing = std::atan2(chosen.y - l.y, chosen.x - l.x);
    path.push_back(chosen);
    const double d = distance(chosen, to);
    if (d < best_distance - 0.5 * step) {
      best_distance = d;
      stalled = 0;
      escape = 1.0;
    } else if (++stalled > settings.memory) {
      escape = std::min(escape * 1.5, 64.0);
    }
  }
  result.reason = "particle planner found no way within " + std::to_string(settings.max_steps) + " steps";
  return result;
}

}  // namespace starfish
