// Path planners on three kinds of chart, 30 seeds each: success rate, median planning time, and
// median path length against the Lazy Theta* any-angle baseline.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <string>

#include "bench_support.hpp"
#include "common/chart.hpp"
#include "vehicle/task_planner/particle_planner.hpp"
#include "vehicle/task_planner/theta_star.hpp"

using namespace starfish;

namespace {

struct Problem {
  PlanningGrid grid;
  Point2 from, to;
};

Point2 freePointNear(const PlanningGrid& grid, Point2 around, double spread, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> offset(-spread, spread);
  for (int i = 0; i < 10000; ++i) {
    const Point2 p{around.x + offset(rng), around.y + offset(rng)};
    if (!grid.blocked(p)) return p;
  }
  return around;
}

// 1000 x 1000 cells of 2 m, about 25 % covered by random discs.
Problem randomDiscs(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const int n = 1000;
  std::vector<std::uint8_t> cells(static_cast<std::size_t>(n) * n, 0);
  std::uniform_real_distribution<double> where(0, n), size(3, 15);
  std::size_t blocked = 0;
  while (blocked < cells.size() / 4) {
    const double cx = where(rng), cy = where(rng), r = size(rng);
    for (int row = std::max(0, static_cast<int>(cx - r)); row < std::min(n, static_cast<int>(cx + r) + 1); ++row)
      for (int col = std::max(0, static_cast<int>(cy - r)); col < std::min(n, static_cast<int>(cy + r) + 1); ++col) {
        auto& cell = cells[static_cast<std::size_t>(row) * n + col];
        if (!cell && (row - cx) * (row - cx) + (col - cy) * (col - cy) <= r * r) {
          cell = 1;
          ++blocked;
        }
      }
  }
  PlanningGrid grid(n, n, 2.0, 0, 0, std::move(cells));
  const Point2 from = freePointNear(grid, {100, 100}, 80, rng), to = freePointNear(grid, {1900, 1900}, 80, rng);
  return {std::move(grid), from, to};
}

// A coast across the middle of a 2 km square whose only ways through are two 16 m gaps.
Problem twoGaps(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const int n = 500;  // 4 m cells
  std::vector<float> depths(static_cast<std::size_t>(n) * n, 30.0f);
  std::uniform_int_distribution<int> gap_a(40, 200), gap_b(300, 460);
  const int a = gap_a(rng), b = gap_b(rng);
  for (int row = 240; row < 260; ++row)
    for (int col = 0; col < n; ++col)
      if (std::abs(col - a) > 2 && std::abs(col - b) > 2) depths[static_cast<std::size_t>(row) * n + col] = -2.0f;
  Chart chart(n, n, 4.0, 0, 0, std::move(depths));
  PlanningGrid grid(chart, {5, 3, 2.5});
  const Point2 from = freePointNear(grid, {300, 1000}, 250, rng), to = freePointNear(grid, {1700, 1000}, 250, rng);
  return {std::move(grid), from, to};
}

// The shipped synthetic coastal chart, between random free points at least 1 km apart.
Problem shippedCoastal(const Chart& chart, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  PlanningGrid grid(chart, {5, 3, 2.5});
  std::uniform_real_distribution<double> x(chart.originX(), chart.maxX()), y(chart.originY(), chart.maxY());
  Point2 from{}, to{};
  do {
    from = freePointNear(grid, {x(rng), y(rng)}, 1, rng);
    to = freePointNear(grid, {x(rng), y(rng)}, 1, rng);
  } while (grid.blocked(from) || grid.blocked(to) || std::hypot(from.x - to.x, from.y - to.y) < 1000);
  return {std::move(grid), from, to};
}

void report(const char* name, const std::function<Problem(std::uint64_t)>& make, int seeds) {
  std::vector<double> theta_ms, particle_ms, particle_ratio;
  int solvable = 0, particle_ok = 0;
  for (int s = 1; s <= seeds; ++s) {
    const Problem p = make(static_cast<std::uint64_t>(s));
    PlanResult theta;
    theta_ms.push_back(1000 * bench::wallSeconds([&] { theta = planThetaStar(p.grid, p.from, p.to); }));
    if (!theta.ok) continue;
    ++solvable;
    PlanResult particle;
    ParticlePlannerSettings settings;
    settings.seed = static_cast<std::uint64_t>(s);
    particle_ms.push_back(1000 * bench::wallSeconds([&] { particle = planParticles(p.grid, p.from, p.to, settings); }));
    if (!particle.ok) {
      if (std::getenv("PLANNER_BENCH_REASONS")) std::fprintf(stderr, "  %s seed %d: %s\n", name, s, particle.reason.c_str());
      continue;
    }
    ++particle_ok;
    particle_ratio.push_back(pathLength(particle.points) / pathLength(theta.points));
  }
  std::printf("  %-34s Theta*: %2d/%d solvable, median %6.1f ms | particle: %3.0f%% success, median %6.1f ms, %s x Theta* length\n",
              name, solvable, seeds, bench::median(theta_ms), solvable ? 100.0 * particle_ok / solvable : 0.0,
              particle_ms.empty() ? 0.0 : bench::median(particle_ms),
              particle_ratio.empty() ? "n/a" : std::to_string(bench::median(particle_ratio)).substr(0, 5).c_str());
}

}  // namespace

int main() {
  bench::pinToOneCore();
  Diagnostics d;
  auto coastal = Chart::load(STARFISH_SOURCE_DIR "/missions/charts/coastal-2km.grid", d);
  if (!coastal) {
    for (const auto& item : d.all()) std::fprintf(stderr, "%s\n", item.str().c_str());
    return 1;
  }
  std::printf("path planners, 30 seeds per chart, 1 core (Theta* is the any-angle baseline)\n");
  report("shipped coastal-2km chart", [&](std::uint64_t s) { return shippedCoastal(*coastal, s); }, 30);
  report("1000x1000 cells, 25% random discs", randomDiscs, 30);
  report("coast with two narrow gaps", twoGaps, 30);
  std::printf("  peak memory: %.1f MiB\n", bench::peakMemoryMiB());
  return 0;
}
