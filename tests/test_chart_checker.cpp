// The Chart_Checker's laws (thesis 3.5.2): the Chart Room, which tells charted terrain from new
// obstacles and keeps them, and Algorithm 2, the collision check of the mission path against a new
// obstacle, with each way the printed algorithm fails (docs/obstacles.md).
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "vehicle/chart_checker/chart_room.hpp"
#include "vehicle/chart_checker/collision_check.hpp"

using namespace starfish;

namespace {
// A face across a northbound path at x = 100, 10 m wide, from the seabed at 20 m up to 12 m deep.
const ObstacleFace kFace{{100, -5}, {100, 5}, -12, -20};
constexpr double kSafety = 2.5;

PathPoints northbound(double y, double z) { return {{0, y, z}, {200, y, z}}; }

// The printed lines 12-17: the angle sum round P1..P4 as listed, for i = 0 to 4 with (i + 1) % 4.
double printedAngleSum(const Eigen::Vector2d& p, const Eigen::Vector2d corners[4]) {
  double sum = 0;
  for (int i = 0; i <= 4; ++i) {
    const Eigen::Vector2d a = corners[i % 4] - p, b = corners[(i + 1) % 4] - p;
    sum += std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
  }
  return sum;
}
}  // namespace

TEST_SUITE("test_chart_checker") {
  TEST_CASE("a path through the obstacle collides where it enters the SafetyDistance") {
    const auto hit = firstCollision(northbound(0, -15), inflate(kFace, kSafety));
    REQUIRE(hit);
    CHECK(hit->segment == 0);
    CHECK(hit->entry.x() == doctest::Approx(100 - kSafety));
    CHECK(hit->entry.z() == doctest::Approx(-15));
  }

  TEST_CASE("a path clear of the inflated obstacle does not collide; one inside the SafetyDistance does") {
    const InflatedObstacle o = inflate(kFace, kSafety);
    CHECK_FALSE(firstCollision(northbound(5 + kSafety + 0.1, -15), o));  // beside it
    CHECK_FALSE(firstCollision(northbound(0, -12 + kSafety + 0.1), o));  // over its top
    CHECK(firstCollision(northbound(5 + kSafety - 0.1, -15), o));        // within the distance of its end
    CHECK(firstCollision(northbound(0, -12 + kSafety - 0.1), o));        // within the distance of its top
  }

  TEST_CASE("a path that touches an edge of the inflated obstacle counts as a collision") {
    const auto touch = firstCollision(northbound(5 + kSafety, -15), inflate(kFace, kSafety));
    REQUIRE(touch);
    CHECK(touch->entry.y() == doctest::Approx(5 + kSafety));
  }

  TEST_CASE("a path parallel to an edge: inside the inflated face it collides, outside it does not") {
    const InflatedObstacle o = inflate(kFace, kSafety);
    const PathPoints along_inside{{100, -30, -15}, {100, 30, -15}};  // along the face, through it
    const PathPoints along_outside{{100 + kSafety + 0.5, -30, -15}, {100 + kSafety + 0.5, 30, -15}};
    const auto hit = firstCollision(along_inside, o);
    REQUIRE(hit);
    CHECK(hit->entry.y() == doctest::Approx(-5 - kSafety));
    CHECK_FALSE(firstCollision(along_outside, o));
  }

  TEST_CASE("printed lines 1-9: the segments round the waypoint nearest P1-P2 miss a long segment through it") {
    // W3 ends 5.4 m from the face, nearer than any other waypoint, but it is segment 0 that
    // crosses the obstacle: the printed search looks at segments 2 and 3 only (and, as printed,
    // never finds a nearest waypoint: `Dist = Lowest` overwrites the distance, `Lowest` unset).
    const PathPoints path{{0, 0, -15}, {200, 0, -15}, {200, 10, -15}, {102, 10, -15}};
    const auto hit = firstCollision(path, inflate(kFace, kSafety));
    REQUIRE(hit);
    CHECK(hit->segment == 0);
  }

  TEST_CASE("printed lines 12-17: the corners go round, and a point inside is found without an angle sum") {
    const InflatedObstacle o = inflate(kFace, kSafety);
    for (int i = 0; i < 4; ++i) {  // each turn round the rectangle is the same way: not a bow-tie
      const Eigen::Vector2d e1 = o.corners[(i + 1) % 4] - o.corners[i], e2 = o.corners[(i + 2) % 4] - o.corners[(i + 1) % 4];
      CHECK(e1.x() * e2.y() - e1.y() * e2.x() > 0);
    }
    // The corners in the printed order P1, P2, P3, P4 (P3 under P1, P4 under P2), seen in the
    // face's own vertical plane (along, up), cross themselves: the angle sum from a point inside
    // is not 2 pi. Summed five times as printed it is not 2 pi either, even in the right order.
    const Eigen::Vector2d printed_order[4] = {{-5, -12}, {5, -12}, {-5, -20}, {5, -20}};
    const Eigen::Vector2d round_order[4] = {{-5, -12}, {5, -12}, {5, -20}, {-5, -20}};
    const Eigen::Vector2d inside(1, -15);
    CHECK(std::abs(printedAngleSum(inside, printed_order) - 2 * std::numbers::pi) > 0.1);
    CHECK(std::abs(printedAngleSum(inside, round_order) - 2 * std::numbers::pi) > 0.1);
    CHECK(firstCollision(northbound(1, -15), o));
  }

  TEST_CASE("with no SafetyDistance the bare face still stops a path through it") {
    CHECK(firstCollision(northbound(0, -15), inflate(kFace, 0)));
    CHECK_FALSE(firstCollision(northbound(6, -15), inflate(kFace, 0)));
  }
}


namespace {
// A beam from 5 m deep aimed 20 deg down, north, over a flat 20 m seabed: the axis meets it at
// 15 / sin(20 deg) = 43.9 m, the fan's lower edge (37.5 deg down) at 24.6 m.
BeamReturn downwardBeam(double range) {
  BeamReturn r;
  r.origin = {0, 0, -5};
  r.elevation = -20 * std::numbers::pi / 180;
  r.beam_height = 35 * std::numbers::pi / 180;
  r.range = range;
  return r;
}
}  // namespace

TEST_SUITE("test_chart_checker") {
  TEST_CASE("the Chart Room: the charted seabed explains its own return; a shorter one is an obstacle") {
    const ChartRoom room(Chart::flat(20, 500, 5));
    const auto charted = room.chartedRange(downwardBeam(0), 60);
    REQUIRE(charted);
    CHECK(*charted == doctest::Approx(15 / std::sin(37.5 * std::numbers::pi / 180)).epsilon(0.02));
    CHECK(room.explainedByChart(downwardBeam(*charted + 0.2), 60, 0.1));
    CHECK_FALSE(room.explainedByChart(downwardBeam(*charted - 8), 60, 0.1));
    BeamReturn level = downwardBeam(30);
    level.elevation = 20 * std::numbers::pi / 180;  // pointing up: no seabed in the fan
    CHECK_FALSE(room.chartedRange(level, 60));
    CHECK_FALSE(room.explainedByChart(level, 60, 0.1));  // nothing charted there: the return is new
  }

  TEST_CASE("the Chart Room: a charted up-slope ahead is known terrain, not an obstacle") {
    // The seabed rises from 30 m to 10 m over the 100 m north of the vehicle.
    std::vector<float> depths;
    for (int row = 0; row < 41; ++row)
      for (int col = 0; col < 41; ++col) depths.push_back(static_cast<float>(30 - 20 * std::clamp(row * 5.0 / 100, 0.0, 1.0)));
    const ChartRoom room(Chart(41, 41, 5, 0, -100, depths));
    BeamReturn r = downwardBeam(0);
    r.elevation = -5 * std::numbers::pi / 180;
    const auto charted = room.chartedRange(r, 60);
    REQUIRE(charted);
    CHECK(*charted < 60);
    r.range = *charted;
    CHECK(room.explainedByChart(r, 60, 0.1));
  }

  TEST_CASE("the Chart Room keeps new obstacles and merges overlapping ones") {
    // {centre, radius, top bound, foot, highest lower beam edge that had an echo}
    ChartRoom room(Chart::flat(20, 500, 5));
    CHECK(room.mark({{100, 0}, 3, -12, -20, -16}));
    CHECK_FALSE(room.mark({{100.5, 0}, 1, -13, -20, -15}));  // inside it, within its bound: nothing new
    CHECK(room.obstacles()[0].top_z == -12);
    CHECK(room.mark({{103, 0}, 2.5, -10, -20, -11}));  // overlaps, and an echo from above the bound: taller
    REQUIRE(room.obstacles().size() == 1);
    CHECK(room.obstacles()[0].radius == doctest::Approx(4.25));
    CHECK(room.obstacles()[0].centre.x() == doctest::Approx(101.25));
    CHECK(room.obstacles()[0].top_z == -10);
    CHECK(room.mark({{109.5, 0}, 3, -10, -20, -12}));  // end to end: one circle round both would double the area
    CHECK(room.obstacles().size() == 2);
    room.forgetObstacles();
    CHECK(room.mark({{100, 0}, 3, -12, -20, -16}));
    CHECK(room.mark({{200, 0}, 2, -10, -20, -12}));  // far away: a second one
    CHECK(room.obstacles().size() == 2);
  }

  TEST_CASE("a fan that sweeps over an obstacle without an echo lowers its top bound, never below an echo") {
    ChartRoom room(Chart::flat(20, 500, 5));
    room.mark({{100, 0}, 3, -8, -20, -14});
    CHECK(room.lowerTop(0, -12));
    CHECK(room.obstacles()[0].top_z == -12);
    CHECK_FALSE(room.lowerTop(0, -11));  // a looser bound changes nothing
    CHECK(room.lowerTop(0, -17));        // below the highest echo: held there
    CHECK(room.obstacles()[0].top_z == -14);
    // An echo from above the sweep's edge: taller than the sweep said, back to the echoes' bound.
    CHECK(room.mark({{100, 0}, 1, -9, -20, -13}));
    CHECK(room.obstacles()[0].top_z == -8);
  }
}

#include "vehicle/chart_checker/chart_checker.hpp"

namespace {
// A level sonar 10 m deep over a flat 30 m chart, heading north, one beam every 3 deg over 90 deg.
constexpr double kBeamWidth = 3 * std::numbers::pi / 180, kBeamHeight = 35 * std::numbers::pi / 180;
sonar_scan_t levelScan(TimeUs utime, double range_everywhere) {
  sonar_scan_t scan{};
  scan.utime = utime;
  scan.beam_count = 30;
  for (int b = 0; b < 30; ++b) {
    scan.beam_angle_rad.push_back(static_cast<float>((-43.5 + 3 * b) * std::numbers::pi / 180));
    scan.range_m.push_back(static_cast<float>(range_everywhere));
  }
  scan.max_range_m = 60;
  scan.beam_width_rad = static_cast<float>(kBeamWidth);
  scan.beam_height_rad = static_cast<float>(kBeamHeight);
  scan.valid = true;
  return scan;
}
// The detector's report of returns at `range` dead ahead on the beams `first`..`last`.
obstacle_report_t aheadReport(TimeUs utime, double range, int first, int last) {
  obstacle_report_t r{};
  r.utime = utime;
  r.sonar_z_m = -10;
  r.beam_height_rad = kBeamHeight;
  for (int b = first; b <= last; ++b) {
    const double angle = (-43.5 + 3 * b) * std::numbers::pi / 180;
    r.x_m.push_back(range * std::cos(angle));
    r.y_m.push_back(range * std::sin(angle));
    r.z_m.push_back(-10);
    r.z_beam_bottom_m.push_back(-10 - range * std::tan(kBeamHeight / 2));
    r.z_beam_top_m.push_back(-10 + range * std::tan(kBeamHeight / 2));
    r.range_m.push_back(range);
    r.beam_angle_rad.push_back(angle);
  }
  r.count = static_cast<std::int16_t>(r.x_m.size());
  return r;
}
}  // namespace

TEST_SUITE("test_chart_checker") {
  TEST_CASE("the Chart_Checker marks returns the chart does not explain, and finds them on the path") {
    ChartChecker checker(Chart::flat(30, 500, 5), {});
    checker.onScan(levelScan(1, 60));
    CHECK(checker.onReport(aheadReport(1, 20, 14, 15)));  // two beams dead ahead at 20 m: one obstacle
    REQUIRE(checker.room().obstacles().size() == 1);
    const MarkedObstacle& o = checker.room().obstacles()[0];
    CHECK(o.centre.x() == doctest::Approx(20).epsilon(0.01));
    CHECK(o.top_z == doctest::Approx(-10 + 20 * std::tan(kBeamHeight / 2)));
    CHECK(o.bottom_z == doctest::Approx(-30));

    mission_path_t path{};
    path.count = 1;
    path.x_m = {100};
    path.y_m = {0};
    path.z_m = {-10};
    path.leg = {0};
    path.leg_end = {true};
    mission_tasks_t tasks{};
    mission_task_t leg{};
    leg.safety_distance_m = 4;
    tasks.tasks = {leg};
    tasks.task_count = 1;
    const obstacle_threat_t on_path = checker.threats({{0, 0, -10}, {100, 0, -10}}, 0, path, tasks);
    REQUIRE(on_path.count == 1);
    CHECK(on_path.safety_distance_m[0] == 4);
    CHECK(on_path.entry_x_m[0] == doctest::Approx(o.centre.x() - o.radius - 4));
    const obstacle_threat_t beside = checker.threats({{0, 30, -10}, {100, 30, -10}}, 0, path, tasks);
    CHECK(beside.count == 0);
  }

  TEST_CASE("the Chart_Checker: a return the charted seabed explains marks nothing") {
    ChartChecker checker(Chart::flat(30, 500, 5), {});
    checker.onScan(levelScan(1, 60));
    // The fan's lower edge (17.5 deg down) meets the seabed 20 m below at 20 / sin(17.5 deg) = 66.5 m:
    // put the sonar 5 m above the seabed instead, where that is 16.6 m.
    obstacle_report_t seabed = aheadReport(1, 16.7, 14, 15);
    seabed.sonar_z_m = -25;
    for (auto& z : seabed.z_m) z = -25;
    CHECK_FALSE(checker.onReport(seabed));
    CHECK(checker.room().obstacles().empty());
  }

  TEST_CASE("the Chart_Checker lowers a top bound when the fans sweep over the obstacle without an echo") {
    ChartChecker checker(Chart::flat(30, 500, 5), {});
    checker.onScan(levelScan(1, 60));
    checker.onReport(aheadReport(1, 20, 14, 15));
    const double before = checker.room().obstacles()[0].top_z;
    checker.onScan(levelScan(2, 60));  // every beam clear to 60 m
    obstacle_report_t clear = aheadReport(2, 20, 14, 13);  // no returns
    clear.sonar_x_m = 5;                                   // 15 m short of it now
    CHECK(checker.onReport(clear));
    const double after = checker.room().obstacles()[0].top_z;
    CHECK(after < before);
    // The fan's lower edge over the obstacle's near side, taken a degree of pitch higher and
    // 3 deg and 0.5 m inside the fan (docs/obstacles.md).
    const double near_side = checker.room().obstacles()[0].centre.x() - 5 - checker.room().obstacles()[0].radius;
    const double degree = std::numbers::pi / 180;
    const double edge = -10 + near_side * std::tan(std::asin(std::sin(degree) * std::cos(1.5 * degree)) - kBeamHeight / 2 + 3 * degree) + 0.5;
    CHECK(after == doctest::Approx(std::max(edge, -10 - 20 * std::tan(kBeamHeight / 2))).epsilon(0.01));
  }
}
