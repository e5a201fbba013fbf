// ObstacleAvoidance (thesis 3.5.3), the law alone: which way round, when the manoeuvre ends, when
// it asks for a new path, and when going over is given up (docs/obstacles.md).
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "vehicle/path_executor/obstacle_avoidance.hpp"

using namespace starfish;
using Kind = ObstacleAvoidance::Order::Kind;

namespace {
// A northbound track along y = 0 at 20 m, an obstacle of radius 5 at x = 100 whose top is 15 m deep.
struct Case {
  std::vector<ObstacleAvoidance::Threat> threats;
  std::vector<KnownObstacle> known;
  ObstacleAvoidance::Situation at(Eigen::Vector2d position, ObstacleAvoidance::Mode mode = ObstacleAvoidance::Mode::Depth,
                                  double depth = 20) const {
    ObstacleAvoidance::Situation s;
    s.mode = mode;
    s.position = position;
    s.depth = depth;
    s.minimum_altitude = 2;
    s.segment_from = {0, 0};
    s.segment_to = {400, 0};
    s.threats = &threats;
    s.known = &known;
    return s;
  }
};
Case obstacleAt(double y, double radius = 5, double top_z = -15, double safety = 5) {
  const KnownObstacle o{{100, y}, radius, top_z};
  return {{{o, safety, {100 - radius - safety, 0}}}, {o}};
}
double bearingDeg(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  return std::atan2(to.y() - from.y(), to.x() - from.x()) * 180 / std::numbers::pi;
}
}  // namespace

TEST_SUITE("test_obstacle_avoidance") {
  TEST_CASE("depth mode: round the side away from where the obstacle lies, on the tangent") {
    ObstacleAvoidance starboard_of_path;
    const Case east = obstacleAt(1);  // a metre east of the track: pass it to port (west)
    const auto order = starboard_of_path.guide(east.at({60, 0}));
    REQUIRE(order.kind == Kind::SteerTo);
    const double inflated = 5 + 5 + AvoidanceSettings{}.margin_m;
    const double expected = bearingDeg({60, 0}, {100, 1}) - std::asin(inflated / std::hypot(40, 1)) * 180 / std::numbers::pi;
    CHECK(bearingDeg({60, 0}, order.steer_to) == doctest::Approx(expected).epsilon(0.01));
    CHECK(starboard_of_path.manoeuvres() == 1);

    ObstacleAvoidance port_of_path;
    const auto other = port_of_path.guide(obstacleAt(-1).at({60, 0}));
    REQUIRE(other.kind == Kind::SteerTo);
    CHECK(bearingDeg({60, 0}, other.steer_to) > 0);  // to starboard (east)
  }

  TEST_CASE("depth mode: the manoeuvre ends abeam with the way ahead clear, and not before") {
    ObstacleAvoidance avoidance;
    const Case c = obstacleAt(1);
    REQUIRE(avoidance.guide(c.at({60, 0})).kind == Kind::SteerTo);
    CHECK(avoidance.guide(c.at({95, -14})).kind == Kind::SteerTo);  // not yet abeam
    CHECK(avoidance.avoiding());
    const auto after = avoidance.guide(c.at({104, -14}));  // abeam, 15 m off: the line ahead clears it
    CHECK(after.kind == Kind::FollowPath);
    CHECK_FALSE(avoidance.avoiding());
  }

  TEST_CASE("depth mode: a way round longer than the detour limit asks for a new path") {
    ObstacleAvoidance avoidance;
    const auto order = avoidance.guide(obstacleAt(0, 150).at({-100, 0}));
    CHECK(order.kind == Kind::Replan);
    CHECK(order.reason.find("over the 250 m limit") != std::string::npos);
  }

  TEST_CASE("depth mode: obstacles too close to pass between are gone round together") {
    Case c = obstacleAt(1);
    c.known.push_back({{100, -14}, 5, -15});  // 15 m west: their inflated discs overlap
    ObstacleAvoidance avoidance;
    const auto order = avoidance.guide(c.at({60, 0}));
    REQUIRE(order.kind == Kind::SteerTo);
    const double inflated = 5 + 5 + AvoidanceSettings{}.margin_m;
    const double outer = bearingDeg({60, 0}, {100, -14}) - std::asin(inflated / std::hypot(40, 14)) * 180 / std::numbers::pi;
    CHECK(bearingDeg({60, 0}, order.steer_to) == doctest::Approx(outer).epsilon(0.01));  // round the western one too
  }

  TEST_CASE("altitude mode: hold SafetyDistance above the top bound, on the path") {
    ObstacleAvoidance avoidance;
    const auto order = avoidance.guide(obstacleAt(1, 5, -15, 2).at({60, 0}, ObstacleAvoidance::Mode::Altitude));
    REQUIRE(order.kind == Kind::HoldAbove);
    CHECK(order.depth_ceiling == doctest::Approx(13));
    CHECK_FALSE(order.stop_to_rise);  // 33 m out: climb on ahead
  }

  TEST_CASE("altitude mode: near it and still too deep, stop and rise; risen to the limit with no room, give up") {
    ObstacleAvoidance avoidance;
    const Case shallow_top = obstacleAt(1, 5, -1.5, 2);  // its bound 1.5 m deep: no room over it
    const auto near = avoidance.guide(shallow_top.at({85, 0}, ObstacleAvoidance::Mode::Altitude, 20));
    REQUIRE(near.kind == Kind::HoldAbove);
    CHECK(near.stop_to_rise);
    const auto risen = avoidance.guide(shallow_top.at({85, 0}, ObstacleAvoidance::Mode::Altitude, 1.2));
    CHECK(risen.kind == Kind::Blocked);
    CHECK(risen.reason == "cannot go over the obstacle at x=100 y=1: its top may be 1.5 m deep, and 2 m above it is within 1 m of the surface");
  }
}
