// The Obstacle_Detector's law (thesis 3.5.1): the surface and seabed lengths of eqs. 3.5.1-3.5.5,
// the location of eq. 3.5.6, persistence over scans and blindness.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "vehicle/navigator/navigator.hpp"
#include "vehicle/obstacle_detector/obstacle_detector.hpp"

using namespace starfish;

namespace {
constexpr double kDeg = std::numbers::pi / 180;
constexpr double kBeamHeight = 35 * kDeg;
constexpr TimeUs kScanPeriod = 200'000;  // 5 Hz

SonarPose pose(double pitch_deg, double depth, double altitude) {
  SonarPose p;
  p.z_m = -depth;
  p.pitch_rad = pitch_deg * kDeg;
  p.depth_m = depth;
  p.altitude_m = altitude;
  return p;
}

nav_state_t nav(TimeUs t, double depth, double altitude, double pitch_deg = 0, double heading_deg = 0) {
  nav_state_t n{};
  n.utime = t;
  n.position_m[2] = -depth;
  n.depth_m = depth;
  n.altitude_m = altitude;
  n.pitch_rad = pitch_deg * kDeg;
  n.heading_rad = heading_deg * kDeg;
  return n;
}

// A scan of the given beams (angle in degrees, range in metres); 60 m means no echo.
sonar_scan_t scan(TimeUs t, const std::vector<std::pair<double, double>>& beams) {
  sonar_scan_t s{};
  s.utime = t;
  s.valid = true;
  s.max_range_m = 60;
  s.beam_width_rad = static_cast<float>(3 * kDeg);
  s.beam_height_rad = static_cast<float>(kBeamHeight);
  for (const auto& [angle, range] : beams) {
    s.beam_angle_rad.push_back(static_cast<float>(angle * kDeg));
    s.range_m.push_back(static_cast<float>(range));
  }
  s.beam_count = static_cast<std::int16_t>(s.range_m.size());
  return s;
}

// A detector at the vehicle's centre (no sonar offset), so the hand computations stay simple.
ObstacleDetector detector(int persistence_scans = 3) {
  DetectorSettings settings;
  settings.persistence_scans = persistence_scans;
  settings.sonar_forward_m = 0;
  return ObstacleDetector(settings);
}
}  // namespace

TEST_SUITE("test_obstacle_detector") {
  TEST_CASE("eqs. 3.5.1-3.5.5, level flight: both edges 17.5 deg from the datum") {
    const EchoLimits l = echoLimits(pose(0, 10, 20), 0, kBeamHeight, 0, 0);
    CHECK(l.surface_length_m == doctest::Approx(10 / std::sin(17.5 * kDeg)));  // 33.3 m
    CHECK(l.seabed_length_m == doctest::Approx(20 / std::sin(17.5 * kDeg)));   // 66.5 m
  }

  TEST_CASE("eqs. 3.5.1-3.5.5, nose up: the upper edge steepens to 27.5 deg, the lower flattens to 7.5 deg") {
    // The thesis's pitch is nose down positive (its S_Length grows with pitch); NAV_STATE's is nose up.
    const EchoLimits l = echoLimits(pose(10, 10, 20), 0, kBeamHeight, 0, 0);
    CHECK(l.surface_length_m == doctest::Approx(10 / std::sin(27.5 * kDeg)));  // 21.7 m
    CHECK(l.seabed_length_m == doctest::Approx(20 / std::sin(7.5 * kDeg)));    // 153 m
  }

  TEST_CASE("eqs. 3.5.1-3.5.5, nose down: S_Length longer than B_Length; past 17.5 deg the surface is never met") {
    const EchoLimits l = echoLimits(pose(-10, 10, 20), 0, kBeamHeight, 0, 0);
    CHECK(l.surface_length_m == doctest::Approx(10 / std::sin(7.5 * kDeg)));  // 76.6 m
    CHECK(l.seabed_length_m == doctest::Approx(20 / std::sin(27.5 * kDeg)));  // 43.3 m
    CHECK(std::isinf(echoLimits(pose(-20, 10, 20), 0, kBeamHeight, 0, 0).surface_length_m));
  }

  TEST_CASE("eq. 3.5.3 is applied once: the Navigator's altitude is already AUV_Altitude") {
    Navigator navigator;
    navigator.onAttitude(0, 0, 10 * kDeg, 0);
    navigator.onDepth(10);
    navigator.onAltimeter(0, 20, true);
    const nav_state_t n = navigator.state(0);
    CHECK(n.altitude_m == doctest::Approx(20 * std::cos(10 * kDeg)));
    const EchoLimits l = echoLimits(sonarPose(n, 0), 0, kBeamHeight, 0, 0);
    CHECK(l.seabed_length_m == doctest::Approx(20 * std::cos(10 * kDeg) / std::sin(7.5 * kDeg)));  // eq. 3.5.5
  }

  TEST_CASE("no altimeter lock: blind, never 'no obstacle'") {
    ObstacleDetector d = detector();
    d.onNavState(nav(0, 10, std::nan("")));
    d.onScan(scan(0, {{0, 20}}));
    REQUIRE(d.blindness(0));
    CHECK(*d.blindness(0) == "no altimeter lock");
    const obstacle_report_t r = d.report(0);
    CHECK(r.blind);
    CHECK(r.blind_reason == "no altimeter lock");
    CHECK(r.count == 0);
  }

  TEST_CASE("an invalid sonar, a silent sonar or stale navigation is blindness; a good scan sees again") {
    ObstacleDetector d = detector();
    CHECK(d.report(0).blind);  // nothing scanned yet
    d.onNavState(nav(0, 10, 20));
    sonar_scan_t invalid = scan(0, {{0, 60}});
    invalid.valid = false;
    d.onScan(invalid);
    CHECK(*d.blindness(0) == "sonar invalid");
    d.onScan(scan(kScanPeriod, {{0, 60}}));
    CHECK_FALSE(d.blindness(kScanPeriod));
    CHECK_FALSE(d.report(kScanPeriod).blind);
    CHECK(*d.blindness(3 * kMicrosPerSecond) == "no sonar scan for over 1.0 s");
    CHECK(*d.blindness(4 * kMicrosPerSecond) == "no sonar scan for over 1.0 s");  // one reason, one event
    d.onScan(scan(3 * kMicrosPerSecond, {{0, 60}}));  // navigation last heard at 0
    CHECK(*d.blindness(3 * kMicrosPerSecond) == "no navigation");
  }

  TEST_CASE("a flat seabed at the beam's lower edge is dropped, level or pitched and on the sector's edge") {
    ObstacleDetector d = detector(1);
    // Level, 10 m up: the lower edge meets the seabed at 10 / sin 17.5 deg = 33.3 m, +-0.3 m of noise.
    d.onNavState(nav(0, 30, 10));
    d.onScan(scan(0, {{0, 33.0}, {0, 33.6}, {-43.5, 33.0}}));
    CHECK(d.report(0).count == 0);
    // Nose up 5 deg, on a beam 45 deg off the bow the lower edge dips 13.9 deg, not 12.5 deg
    // (-sin 5 cos 17.5 cos 45 + cos 5 sin 17.5 = 0.2408), and meets the seabed at 10 / 0.2408 = 41.5 m.
    d.onNavState(nav(kScanPeriod, 30, 10, 5));
    d.onScan(scan(kScanPeriod, {{45, 41.2}, {-45, 41.2}}));
    CHECK(d.report(kScanPeriod).count == 0);
    // The same return nearer than the seabed is an object.
    d.onScan(scan(2 * kScanPeriod, {{45, 30}}));
    CHECK(d.report(2 * kScanPeriod).count == 1);
  }

  TEST_CASE("a seabed rising ahead more gently than seabed_slope is seabed; a steeper rise is kept") {
    // Level, 10 m up, 0.5 m margin, 5 % slope: B_Length = 9.5 / (sin 17.5 deg + 0.05 cos 17.5 deg) = 27.3 m.
    const EchoLimits l = echoLimits(pose(0, 30, 10), 0, kBeamHeight, 0.5, 0.05);
    CHECK(l.seabed_length_m == doctest::Approx(9.5 / (std::sin(17.5 * kDeg) + 0.05 * std::cos(17.5 * kDeg))));
    ObstacleDetector d = detector(1);
    d.onNavState(nav(0, 30, 10));
    // A 4 % rise meets the lower edge at 10 / (sin 17.5 deg + 0.04 cos 17.5 deg) = 29.5 m.
    d.onScan(scan(0, {{0, 29.5}, {30, 29.5}}));
    CHECK(d.report(0).count == 0);
    d.onScan(scan(kScanPeriod, {{0, 25}}));  // 2.5 m above a flat seabed, 1.3 m above a 5 % rise: an object
    CHECK(d.report(kScanPeriod).count == 1);
  }

  TEST_CASE("the report's reach: the shortest S_Length or B_Length of the scan; none at the surface") {
    ObstacleDetector d = detector();
    d.onNavState(nav(0, 10, 20));
    d.onScan(scan(0, {{0, 60}, {30, 60}}));
    // 29.9 m: the surface, the fan's upper edge tilted up by the degree the pitch is known to
    CHECK(d.report(0).reach_m == doctest::Approx(9.5 / std::sin(18.5 * kDeg)));
    d.onNavState(nav(kScanPeriod, 0.3, 20));
    d.onScan(scan(kScanPeriod, {{0, 60}}));
    const obstacle_report_t r = d.report(kScanPeriod);
    CHECK_FALSE(r.blind);
    CHECK(r.reach_m == 0);  // "no obstacle" means nothing here: it can see nothing
  }

  TEST_CASE("persistence: a one-scan speckle is no obstacle; a return over 3 scans is, announced once") {
    ObstacleDetector d = detector(3);
    TimeUs t = 0;
    const auto step = [&](const std::vector<std::pair<double, double>>& beams) {
      d.onNavState(nav(t, 20, 20));
      d.onScan(scan(t, beams));
      t += kScanPeriod;
      return d.report(t - kScanPeriod).count;
    };
    CHECK(step({{0, 25}}) == 0);  // speckle
    CHECK(step({{0, 60}}) == 0);
    CHECK(step({{20, 12}}) == 0);  // another, elsewhere
    CHECK(step({{-20, 40}}) == 0);
    CHECK(d.takeNewObstacles().empty());
    // A pillar seen by two neighbouring beams, with range noise, for three scans.
    CHECK(step({{0, 30.0}, {3, 30.2}}) == 0);
    CHECK(step({{0, 30.2}, {3, 30.1}}) == 0);
    CHECK(step({{0, 29.9}, {3, 30.0}}) == 2);
    const std::vector<LocatedEcho> announced = d.takeNewObstacles();
    REQUIRE(announced.size() == 1);  // one obstacle, not one per beam
    CHECK(announced[0].range_m == doctest::Approx(29.9).epsilon(1e-6));
    CHECK(describeObstacle(announced[0]) == "obstacle at x=29.9 y=0.0 (range 29.9 m, bearing 0 deg off the bow)");
    CHECK(step({{0, 29.8}, {3, 29.9}}) == 2);
    CHECK(d.takeNewObstacles().empty());
    CHECK(step({{0, 60}}) == 0);  // gone from a scan: no longer reported
  }

  TEST_CASE("persistence: scans either side of a silence are not consecutive") {
    ObstacleDetector d = detector(3);
    for (const TimeUs t : {0L, kScanPeriod, 3 * kMicrosPerSecond}) {
      d.onNavState(nav(t, 20, 20));
      d.onScan(scan(t, {{0, 30}}));
    }
    CHECK(d.report(3 * kMicrosPerSecond).count == 0);
  }

  TEST_CASE("positionTolerance: three sigma of range noise plus the beam's width at that range") {
    const ObstacleDetector d = detector();
    CHECK(d.positionTolerance(40, 3 * kDeg) == doctest::Approx(0.3 + 40 * 3 * kDeg));  // 2.4 m
  }

  TEST_CASE("eq. 3.5.6 by hand: heading east, a beam 10 deg to starboard, 30 m, level") {
    SonarPose p = pose(0, 20, 20);
    p.x_m = 100;
    p.y_m = 50;
    p.heading_rad = 90 * kDeg;
    const LocatedEcho e = locateEcho(p, 10 * kDeg, kBeamHeight, 30);
    CHECK(e.x_m == doctest::Approx(100 + 30 * std::cos(100 * kDeg)));  // 94.79
    CHECK(e.y_m == doctest::Approx(50 + 30 * std::sin(100 * kDeg)));   // 79.54
    CHECK(e.z_m == doctest::Approx(-20));
    CHECK(e.z_beam_bottom_m == doctest::Approx(-20 - 30 * std::sin(17.5 * kDeg)));  // -29.02
    CHECK(e.z_beam_top_m == doctest::Approx(-20 + 30 * std::sin(17.5 * kDeg)));     // -10.98
  }

  TEST_CASE("eq. 3.5.6 by hand: nose down 10 deg puts the axis point Q = 10 deg below the datum") {
    const LocatedEcho e = locateEcho(pose(-10, 20, 20), 0, kBeamHeight, 20);
    CHECK(e.x_m == doctest::Approx(20 * std::cos(10 * kDeg)));    // 19.70
    CHECK(e.y_m == doctest::Approx(0).epsilon(1e-9));
    CHECK(e.z_m == doctest::Approx(-20 - 20 * std::sin(10 * kDeg)));  // -23.47
    CHECK(e.z_beam_bottom_m == doctest::Approx(-20 - 20 * std::sin(27.5 * kDeg)));
    CHECK(e.z_beam_top_m == doctest::Approx(-20 + 20 * std::sin(7.5 * kDeg)));
  }

  TEST_CASE("the sonar head is ahead of the centre: nose down, it is deeper and further forward") {
    const SonarPose p = sonarPose(nav(0, 10, 20, -30), 0.8);
    CHECK(p.x_m == doctest::Approx(0.8 * std::cos(30 * kDeg)));
    CHECK(p.depth_m == doctest::Approx(10 + 0.4));
    CHECK(p.altitude_m == doctest::Approx(20 - 0.4));
    CHECK(p.z_m == doctest::Approx(-10.4));
  }
}
