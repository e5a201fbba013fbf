// Cost of one forward-looking sonar scan (30 beams x 8 rays, docs/simulator.md) over a shipped
// chart: the scan alone, every other sensor silenced, from positions a few metres above the seabed
// in random headings as a survey would fly. Prints microseconds per scan, median of several runs;
// then the Obstacle_Detector's cost of reading those same scans (its navigation, the scan, its report).
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>

#include "bench_support.hpp"
#include "sim/sensors.hpp"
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

double secondsForScans(const Environment& sea, int scans, ScanInput* keep = nullptr) {
  LocalFrame frame(sea.chart().datumLatitude(), sea.chart().datumLongitude());
  SensorSuite suite(1, frame);
  for (const std::string& name : SensorSuite::names())
    if (name != "fls") suite.setDropout(name, std::numeric_limits<TimeUs>::max());
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Chart& chart = sea.chart();
  std::vector<SensedWorld> poses;
  for (int k = 0; k < scans; ++k)
    poses.push_back(hullAt(sea, chart.originX() + unit(rng) * (chart.maxX() - chart.originX()),
                           chart.originY() + unit(rng) * (chart.maxY() - chart.originY()), 3 + 12 * unit(rng),
                           unit(rng) * 2 * std::numbers::pi));
  int published = 0;
  const Emit count = [&published](std::string_view, std::shared_ptr<const AnyMessage>) { ++published; };
  const double seconds = bench::wallSeconds([&] {
    for (int k = 0; k < scans; ++k) suite.sample(periodicTime(5, k), poses[static_cast<std::size_t>(k)], sea, count);
  });
  if (published != scans) {
    std::fprintf(stderr, "expected %d scans, got %d messages\n", scans, published);
    std::exit(1);
  }
  if (keep != nullptr) {
    // Again, untimed, keeping each scan with its pose's navigation.
    SensorSuite again(1, frame);
    for (const std::string& name : SensorSuite::names())
      if (name != "fls") again.setDropout(name, std::numeric_limits<TimeUs>::max());
    const Emit store = [keep](std::string_view, std::shared_ptr<const AnyMessage> message) {
      sonar_scan_t scan;
      if (message->extract(scan)) keep->scans.push_back(std::move(scan));
    };
    for (int k = 0; k < scans; ++k) {
      const SensedWorld& w = poses[static_cast<std::size_t>(k)];
      again.sample(periodicTime(5, k), w, sea, store);
      nav_state_t nav{};
      nav.utime = periodicTime(5, k);
      for (int i = 0; i < 3; ++i) nav.position_m[i] = w.hull.position[i];
      nav.heading_rad = w.hull.euler.z();
      nav.depth_m = -w.hull.position.z();
      nav.altitude_m = sea.seabedDepth(w.hull.position.x(), w.hull.position.y()) + w.hull.position.z();
      keep->navs.push_back(nav);
    }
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
  const Environment sea(std::move(*chart), {});
  std::vector<double> us_per_scan;
  ScanInput input;
  for (int i = 0; i < runs; ++i) us_per_scan.push_back(1e6 * secondsForScans(sea, scans, i == 0 ? &input : nullptr) / scans);
  std::vector<double> detector_us;
  for (int i = 0; i < runs; ++i) detector_us.push_back(1e6 * detectorSeconds(input) / scans);
  std::printf("forward-looking sonar, 30 beams x 8 rays, %d scans 3-15 m above the seabed, 1 core\n", scans);
  std::printf("  chart: %s\n", path.c_str());
  std::printf("  per scan: median %.1f us over %d runs (min %.1f, max %.1f)\n", bench::median(us_per_scan), runs,
              *std::min_element(us_per_scan.begin(), us_per_scan.end()),
              *std::max_element(us_per_scan.begin(), us_per_scan.end()));
  std::printf("Obstacle_Detector reading those %d scans (onNavState, onScan, report), 1 core\n", scans);
  std::printf("  per scan: median %.2f us over %d runs (min %.2f, max %.2f)\n", bench::median(detector_us), runs,
              *std::min_element(detector_us.begin(), detector_us.end()),
              *std::max_element(detector_us.begin(), detector_us.end()));
  return 0;
}
