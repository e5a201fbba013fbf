// MODIFY_PATH (CCL command 35): the mission's points from a leg on replaced, each keeping the
// type and parameters of the leg it replaces; refusals named word for word.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <variant>

#include "vehicle/task_planner/path_modification.hpp"

using namespace starfish;

namespace {
Leg leg(LegType type, double x, double y, double z, double maximum_depth, double speed) {
  Leg l;
  l.type = type;
  l.x = x, l.y = y, l.z = z;
  l.parameters.maximum_depth_m = maximum_depth;
  l.parameters.cruising_speed_m_s = speed;
  return l;
}

Mission threeLegs() {
  Mission m;
  m.number = 1;
  m.legs = {leg(LegType::Steer, 100, 0, -5, 50, 1), leg(LegType::StationKeeping, 200, 0, -5, 50, 1.5),
            leg(LegType::Steer, 300, 0, -10, 30, 2)};
  m.legs[1].duration_s = 100;
  return m;
}

std::string refusal(const PathModification& modification, double vehicle_depth = 100) {
  const auto outcome = modifyMission(threeLegs(), modification, vehicle_depth);
  REQUIRE(std::holds_alternative<std::string>(outcome));
  return std::get<std::string>(outcome);
}
}  // namespace

TEST_SUITE("test_path_modification") {
  TEST_CASE("the points from leg INDEX on are replaced; each keeps the replaced leg's type and parameters, the last leg's beyond the end") {
    PathModification m{1, {{210, 10, 6}, {310, 20, 12}, {400, 50, 0}}};
    const auto outcome = modifyMission(threeLegs(), m, 100);
    REQUIRE(std::holds_alternative<Mission>(outcome));
    const Mission& changed = std::get<Mission>(outcome);
    REQUIRE(changed.legs.size() == 4);
    CHECK(changed.legs[0].x == 100);  // before INDEX: untouched
    CHECK(changed.legs[1].type == LegType::StationKeeping);
    CHECK(changed.legs[1].duration_s == 100);
    CHECK(changed.legs[1].x == 210);
    CHECK(changed.legs[1].y == 10);
    CHECK(changed.legs[1].z == -6);
    CHECK(changed.legs[2].type == LegType::Steer);
    CHECK(changed.legs[2].parameters.cruising_speed_m_s == 2);
    CHECK(changed.legs[3].parameters.maximum_depth_m == 30);  // beyond the old end: the last leg's
    CHECK(changed.legs[3].z == 0);
  }

  TEST_CASE("fewer points than legs after INDEX: the mission ends at the last new point") {
    const auto outcome = modifyMission(threeLegs(), PathModification{0, {{50, 50, 3}}}, 100);
    REQUIRE(std::holds_alternative<Mission>(outcome));
    CHECK(std::get<Mission>(outcome).legs.size() == 1);
  }

  TEST_CASE("refusals name the point and the limit") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK(refusal({1, {}}) == "MODIFY_PATH carries 0 points; 1 to 4 are allowed");
    CHECK(refusal({1, {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}}}) == "MODIFY_PATH carries 5 points; 1 to 4 are allowed");
    CHECK(refusal({3, {{0, 0, 1}}}) == "MODIFY_PATH from leg 3: mission 1 has legs 0 to 2");
    CHECK(refusal({-1, {{0, 0, 1}}}) == "MODIFY_PATH from leg -1: mission 1 has legs 0 to 2");
    CHECK(refusal({0, {{nan, 0, 1}}}) == "MODIFY_PATH point 1: x, y and depth must be finite, x and y within 1000 km");
    CHECK(refusal({2, {{0, 0, 29.5}}}) == "MODIFY_PATH point 1: depth 29.5 m is outside 0 to 29 m (MaximumDepth less the 1 m depth-keeping margin)");
    CHECK(refusal({0, {{0, 0, 1}, {0, 0, 20}}}, 15) == "MODIFY_PATH point 2: depth 20 m is outside 0 to 14 m (MaximumDepth less the 1 m depth-keeping margin)");
    CHECK(refusal({0, {{0, 0, -2}}}) == "MODIFY_PATH point 1: depth -2 m is outside 0 to 49 m (MaximumDepth less the 1 m depth-keeping margin)");
  }
}
