// Cost of one forward-looking sonar scan (30 beams x 8 rays, docs/simulator.md) over a shipped
// chart: the scan alone, every other sensor silenced, from positions a few metres above the seabed
// in random headings as a survey would fly. Prints microseconds per scan, median of several runs;
// then the Obstacle_Detector's cost of reading those same scans (its navigation, the scan, its report),
// and the detector and the Chart_Checker together along a survey line past unknown cylinders.
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>

#include "bench_support.hpp"
#include "sim/sensors.hpp"
#include "vehicle/chart_checker/chart_checker.hpp"
#include "vehicle/obstacle_detector/obstacle_detector.hpp"

using namespace starfish;
using namespace starfish::sim;

namespace {

// A level hull `altitude` above the seabed at (x, y), heading `heading` (radians from north).
SensedWorld hullAt(const Environment& sea, double x, double y, double altitude, double heading) {
  SensedWorld w;
  w.hull.position = {x, y, altitude - sea.seabedDepth(x, y)};
  w.hull.euler = {0, 0, heading};
  w.hull.velocity.setZero();
  w.hull.body_rates.setZero();
  w.hull.body_acceleration = {0, 0, -9.8};
  w.hull.body_to_world << std::cos(heading), -std::sin(heading), 0, std::sin(heading), std::cos(heading), 0, 0, 0, 1;
  w.current.setZero();
  w.battery_capacity_wh = 1350;
  return w;
}

// The scans and, for each, the navigation the detector would have had: the true pose.
struct ScanInput {
  std::vector<nav_state_t> navs;
  std::vector<sonar_scan_t> scans;
};

// Each pose's scan, with the navigation the detector would have had there: the true pose.
ScanInput record(const Environment& sea, const std::vector<SensedWorld>& poses) {
  LocalFrame frame(sea.chart().datumLatitude(), sea.chart().datumLongitude());
  SensorSuite suite(1, frame);
  for (const std::string& name : SensorSuite::names())
    if (name != "fls") suite.setDropout(name, std::numeric_limits<TimeUs>::max());
  ScanInput input;
  const Emit store = [&input](std::string_view, std::shared_ptr<const AnyMessage> message) {
    sonar_scan_t scan;
    if (message->extract(scan)) input.scans.push_back(std::move(scan));
  };
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const SensedWorld& w = poses[k];
    suite.sample(periodicTime(5, static_cast<std::int64_t>(k)), w, sea, store);
    nav_state_t nav{};
    nav.utime = periodicTime(5, static_cast<std::int64_t>(k));
    for (int i = 0; i < 3; ++i) nav.position_m[i] = w.hull.position[i];
    nav.heading_rad = w.hull.euler.z();
    nav.depth_m = -w.hull.position.z();
    nav.altitude_m = sea.seabedDepth(w.hull.position.x(), w.hull.position.y()) + w.hull.position.z();
    input.navs.push_back(nav);
  }
  return input;
}

std::vector<SensedWorld> randomPoses(const Environment& sea, int scans) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Chart& chart = sea.chart();
  std::vector<SensedWorld> poses;
  for (int k = 0; k < scans; ++k)
    poses.push_back(hullAt(sea, chart.originX() + unit(rng) * (chart.maxX() - chart.originX()),
                           chart.originY() + unit(rng) * (chart.maxY() - chart.originY()), 3 + 12 * unit(rng),
                           unit(rng) * 2 * std::numbers::pi));
  return poses;
}

// A survey line: north at 1 m/s, 8 m above the seabed, one scan every 0.2 s.
std::vector<SensedWorld> transitPoses(const Environment& sea, int scans, double y) {
  std::vector<SensedWorld> poses;
  for (int k = 0; k < scans; ++k) poses.push_back(hullAt(sea, sea.chart().originX() + 50 + 0.2 * k, y, 8, 0));
  return poses;
}

double secondsForScans(const Environment& sea, const std::vector<SensedWorld>& poses) {
  LocalFrame frame(sea.chart().datumLatitude(), sea.chart().datumLongitude());
  SensorSuite suite(1, frame);
  for (const std::string& name : SensorSuite::names())
    if (name != "fls") suite.setDropout(name, std::numeric_limits<TimeUs>::max());
  std::size_t published = 0;
  const Emit count = [&published](std::string_view, std::shared_ptr<const AnyMessage>) { ++published; };
  const double seconds = bench::wallSeconds([&] {
    for (std::size_t k = 0; k < poses.size(); ++k)
      suite.sample(periodicTime(5, static_cast<std::int64_t>(k)), poses[k], sea, count);
  });
  if (published != poses.size()) {
    std::fprintf(stderr, "expected %zu scans, got %zu messages\n", poses.size(), published);
    std::exit(1);
  }
  return seconds;
}

// The Obstacle_Detector reading every scan as its component does: the navigation, the scan, the report.
double detectorSeconds(const ScanInput& input) {
  ObstacleDetector detector;
  int confirmed = 0;
  const double seconds = bench::wallSeconds([&] {
    for (std::size_t k = 0; k < input.scans.size(); ++k) {
      detector.onNavState(input.navs[k]);
      detector.onScan(input.scans[k]);
      confirmed += detector.report(input.scans[k].utime).count;
    }
  });
  if (confirmed < 0) std::exit(1);  // keeps the reports from being optimised away
  return seconds;
}

// The obstacles container as it runs: the detector, and the Chart_Checker reading the same scans
// and reports, marking what the chart does not explain and checking a 400 m path against it.
double detectorAndCheckerSeconds(const ScanInput& input, const Chart& known, int& marked) {
  ObstacleDetector detector;
  ChartChecker checker(known, {});
  mission_path_t path{};
  path.count = 1;
  path.x_m = {known.maxX()};
  path.y_m = {input.navs.front().position_m[1]};
  path.z_m = {input.navs.front().position_m[2]};
  path.leg = {0};
  path.leg_end = {true};
  mission_tasks_t tasks{};
  tasks.tasks = {mission_task_t{}};
  tasks.tasks[0].safety_distance_m = 5;
  int threats = 0;
  const double seconds = bench::wallSeconds([&] {
    for (std::size_t k = 0; k < input.scans.size(); ++k) {
      const nav_state_t& nav = input.navs[k];
      detector.onNavState(nav);
      detector.onScan(input.scans[k]);
      checker.onScan(input.scans[k]);
      checker.onReport(detector.report(input.scans[k].utime));
      const PathPoints ahead{{nav.position_m[0], nav.position_m[1], nav.position_m[2]}, {path.x_m[0], path.y_m[0], path.z_m[0]}};
      threats += checker.threats(ahead, 0, path, tasks).count;
    }
  });
  if (threats < 0) std::exit(1);
  marked = static_cast<int>(checker.room().obstacles().size());
  return seconds;
}

}  // namespace

int main(int argc, char** argv) {
  bench::pinToOneCore();
  const std::string path = argc > 1 ? argv[1] : STARFISH_SOURCE_DIR "/missions/charts/terrain-15m.grid";
  const int runs = argc > 2 ? std::atoi(argv[2]) : 7;
  const int scans = 2000;
  Diagnostics d;
  auto chart = Chart::load(path, d);
  if (!chart) {
    for (const auto& item : d.all()) std::fprintf(stderr, "%s\n", item.str().c_str());
    return 1;
  }
  const Chart known = *chart;  // the chart the vehicle knows: all but the transit's cylinders
  const Environment sea(std::move(*chart), {});
  const std::vector<SensedWorld> random = randomPoses(sea, scans);
  std::vector<double> us_per_scan;
  for (int i = 0; i < runs; ++i) us_per_scan.push_back(1e6 * secondsForScans(sea, random) / scans);
  const ScanInput input = record(sea, random);
  std::vector<double> detector_us;
  for (int i = 0; i < runs; ++i) detector_us.push_back(1e6 * detectorSeconds(input) / scans);
  // A 400 m survey line past five unknown cylinders (5 m radius, 6 m tall) 60-80 m apart.
  const double line_y = 0.5 * (known.originY() + known.maxY());
  std::vector<Obstacle> cylinders;
  for (int c = 0; c < 5; ++c) cylinders.push_back({known.originX() + 100 + 70 * c, line_y + (c % 2 ? 4 : -4), 5, 6});
  const Environment surveyed(Chart(known), cylinders);
  const ScanInput transit = record(surveyed, transitPoses(surveyed, scans, line_y));
  std::vector<double> transit_detector_us, transit_both_us;
  int marked = 0;
  for (int i = 0; i < runs; ++i) {  // alternated, so the ratio is taken within one run
    transit_detector_us.push_back(1e6 * detectorSeconds(transit) / scans);
    transit_both_us.push_back(1e6 * detectorAndCheckerSeconds(transit, known, marked) / scans);
  }
  const auto line = [runs](const char* what, const std::vector<double>& us) {
    std::printf("  %s: median %.2f us over %d runs (min %.2f, max %.2f)\n", what, bench::median(us), runs,
                *std::min_element(us.begin(), us.end()), *std::max_element(us.begin(), us.end()));
  };
  std::printf("forward-looking sonar, 30 beams x 8 rays, %d scans 3-15 m above the seabed, 1 core\n", scans);
  std::printf("  chart: %s\n", path.c_str());
  line("per scan", us_per_scan);
  std::printf("Obstacle_Detector reading those %d scans (onNavState, onScan, report), 1 core\n", scans);
  line("per scan", detector_us);
  std::printf("a 400 m survey line 8 m above the seabed past 5 unknown cylinders, %d scans at 5 Hz, 1 core\n", scans);
  line("Obstacle_Detector per scan", transit_detector_us);
  line("Obstacle_Detector + Chart_Checker per scan", transit_both_us);
  std::printf("  Chart Room afterwards: %d marks\n", marked);
  return 0;
}
