// Path planners on three kinds of chart, 30 seeds each: success, median planning time over
// several runs, median path length against the Lazy Theta* any-angle baseline, and Theta*'s time
// against A* with line-of-sight shortcuts measured side by side.
// Usage: planner_bench [--runs N]   (5 by default; PLANNER_BENCH_LENGTHS=1 prints every seed's
// path lengths, PLANNER_BENCH_REASONS=1 every failure's reason, on stderr)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <string>

#include "bench_support.hpp"
#include "common/chart.hpp"
#include "vehicle/task_planner/a_star.hpp"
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

struct Planner {
  const char* name;
  std::function<PlanResult(const Problem&, std::uint64_t seed)> plan;
};

// One planner's figures on one kind of chart: per run, the planning time of each seed; per
// seed, the path length (the planners are deterministic, so the first run's).
struct Figures {
  std::vector<std::vector<double>> ms_by_run;
  std::vector<double> length;  // NaN where it failed
  int solved = 0;
  std::vector<double> runMedians() const {
    std::vector<double> medians;
    for (const auto& ms : ms_by_run) medians.push_back(bench::median(ms));
    return medians;
  }
};

std::string medianWithRange(const std::vector<double>& values, const char* format) {
  char text[96];
  const auto [low, high] = std::minmax_element(values.begin(), values.end());
  std::snprintf(text, sizeof text, format, bench::median(values), *low, *high);
  return text;
}

// Median of the planner's length over Theta*'s, over the seeds both solved.
std::string lengthRatio(const Figures& planner, const Figures& theta) {
  std::vector<double> ratios;
  for (std::size_t s = 0; s < theta.length.size(); ++s)
    if (std::isfinite(planner.length[s]) && std::isfinite(theta.length[s])) ratios.push_back(planner.length[s] / theta.length[s]);
  if (ratios.empty()) return "n/a";
  char text[16];
  std::snprintf(text, sizeof text, "%.4f", bench::median(ratios));
  return text;
}

// Every seed is planned `runs` times by each planner. The first two planners, Theta* and its
// speed baseline, run back to back, in alternating order from seed to seed and run to run, so
// the ratio of their medians within one run compares them under the same machine load.
void report(const char* name, const std::function<Problem(std::uint64_t)>& make, const std::vector<Planner>& planners,
            int seeds, int runs) {
  std::vector<Figures> figures(planners.size());
  for (auto& f : figures) f.ms_by_run.assign(runs, {});
  const bool print_lengths = std::getenv("PLANNER_BENCH_LENGTHS") != nullptr;
  for (int s = 1; s <= seeds; ++s) {
    const Problem problem = make(static_cast<std::uint64_t>(s));
    for (int run = 0; run < runs; ++run) {
      for (std::size_t k = 0; k < planners.size(); ++k) {
        const std::size_t i = k < 2 && (s + run) % 2 ? 1 - k : k;
        PlanResult plan;
        figures[i].ms_by_run[run].push_back(1000 * bench::wallSeconds([&] { plan = planners[i].plan(problem, s); }));
        if (run > 0) continue;
        figures[i].length.push_back(plan.ok ? pathLength(plan.points) : std::nan(""));
        figures[i].solved += plan.ok;
        if (!plan.ok && std::getenv("PLANNER_BENCH_REASONS"))
          std::fprintf(stderr, "  %s seed %d, %s: %s\n", name, s, planners[i].name, plan.reason.c_str());
      }
    }
    if (print_lengths) {
      std::fprintf(stderr, "  %s seed %d lengths:", name, s);
      for (std::size_t i = 0; i < planners.size(); ++i) std::fprintf(stderr, " %s %.6f", planners[i].name, figures[i].length.back());
      std::fprintf(stderr, "\n");
    }
  }
  std::printf("  %s\n", name);
  for (std::size_t i = 0; i < planners.size(); ++i)
    std::printf("    %-10s %2d/%d solved, median %s ms, %s x Theta* length\n", planners[i].name, figures[i].solved, seeds,
                medianWithRange(figures[i].runMedians(), "%7.3f [%.3f-%.3f]").c_str(), lengthRatio(figures[i], figures[0]).c_str());
  std::vector<double> time_ratios;
  const std::vector<double> theta = figures[0].runMedians(), baseline = figures[1].runMedians();
  for (int run = 0; run < runs; ++run) time_ratios.push_back(theta[run] / baseline[run]);
  std::printf("    time %s / %s within each run: %s\n", planners[0].name, planners[1].name,
              medianWithRange(time_ratios, "%.3f [%.3f-%.3f]").c_str());
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 2 && std::string(argv[1]) == "--runs" ? std::max(1, std::atoi(argv[2])) : 5;
  bench::pinToOneCore();
  Diagnostics d;
  auto coastal = Chart::load(STARFISH_SOURCE_DIR "/missions/charts/coastal-2km.grid", d);
  if (!coastal) {
    for (const auto& item : d.all()) std::fprintf(stderr, "%s\n", item.str().c_str());
    return 1;
  }
  const std::vector<Planner> planners{
      {"Theta*", [](const Problem& p, std::uint64_t) { return planThetaStar(p.grid, p.from, p.to); }},
      {"A*+LOS", [](const Problem& p, std::uint64_t) { return planAStarWithShortcut(p.grid, p.from, p.to); }},
      {"particle", [](const Problem& p, std::uint64_t seed) {
         ParticlePlannerSettings settings;
         settings.seed = seed;
         return planParticles(p.grid, p.from, p.to, settings);
       }}};
  std::printf("path planners, 30 seeds per chart, %d runs, 1 core; times are the median over the seeds, then the median\n"
              "and [range] of the runs; Theta* (Lazy Theta*, the default) is the length baseline\n", runs);
  report("shipped coastal-2km chart", [&](std::uint64_t s) { return shippedCoastal(*coastal, s); }, planners, 30, runs);
  report("1000x1000 cells, 25% random discs", randomDiscs, planners, 30, runs);
  report("coast with two narrow gaps", twoGaps, planners, 30, runs);
  std::printf("  peak memory: %.1f MiB\n", bench::peakMemoryMiB());
  return 0;
}
