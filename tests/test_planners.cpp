#include <doctest/doctest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <random>

#include "vehicle/task_planner/particle_planner.hpp"
#include "vehicle/task_planner/task_planner.hpp"
#include "vehicle/task_planner/theta_star.hpp"
#include "test_support.hpp"

using namespace starfish;

namespace {

// 100 x 100 cells of 2 m with a wall across the middle and one gap at its east end.
PlanningGrid wallWithGap() {
  std::vector<std::uint8_t> cells(100 * 100, 0);
  for (int c = 0; c < 85; ++c)
    for (int r = 48; r < 52; ++r) cells[static_cast<std::size_t>(r) * 100 + c] = 1;
  return PlanningGrid(100, 100, 2.0, 0, 0, cells);
}

// 200 x 200 cells of 2 m, a tenth covered by discs of 1 to 12 cells' radius: open water of
// every width between them.
PlanningGrid scatteredDiscs(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> where(0, 200), size(1, 12);
  std::vector<std::uint8_t> cells(200 * 200, 0);
  for (int disc = 0; disc < 60; ++disc) {
    const double cx = where(rng), cy = where(rng), radius = size(rng);
    for (int r = 0; r < 200; ++r)
      for (int c = 0; c < 200; ++c)
        if ((r - cx) * (r - cx) + (c - cy) * (c - cy) <= radius * radius) cells[static_cast<std::size_t>(r) * 200 + c] = 1;
  }
  return PlanningGrid(200, 200, 2.0, 0, 0, cells);
}

bool pathClear(const PlanningGrid& grid, const std::vector<Point2>& points) {
  for (std::size_t i = 1; i < points.size(); ++i)
    if (!grid.lineClear(points[i - 1], points[i])) return false;
  return true;
}

}  // namespace

TEST_SUITE("test_planners") {
  TEST_CASE("Theta* goes straight when it can and around the wall through the gap when it must") {
    const PlanningGrid grid = wallWithGap();
    const PlanResult straight = planThetaStar(grid, {10, 10}, {80, 150});
    REQUIRE(straight.ok);
    CHECK(straight.points.size() == 2);
    const PlanResult around = planThetaStar(grid, {20, 20}, {180, 20});
    REQUIRE(around.ok);
    CHECK(pathClear(grid, around.points));
    // The shortest way bends round the wall's end near y = 170 m.
    const double length = pathLength(around.points);
    const double optimum = std::hypot(96 - 20, 170 - 20) + std::hypot(180 - 104, 170 - 20);
    CHECK(length < optimum * 1.05);
    CHECK(length > optimum * 0.95);
  }

  TEST_CASE("line of sight between cell centres agrees with the general test, corners included") {
    const PlanningGrid grid = wallWithGap();
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> cell(0, 99);
    for (int i = 0; i < 20000; ++i) {
      const int r0 = cell(rng), c0 = cell(rng), r1 = cell(rng), c1 = cell(rng);
      CAPTURE(r0);
      CAPTURE(c0);
      CAPTURE(r1);
      CAPTURE(c1);
      REQUIRE(grid.lineClearCells(r0, c0, r1, c1) == grid.lineClear(grid.centre(r0, c0), grid.centre(r1, c1)));
    }
    CHECK_FALSE(grid.lineClearCells(47, 84, 48, 85));  // diagonally past the wall's corner cell
    CHECK(grid.lineClearCells(47, 85, 52, 90));
  }

  TEST_CASE("line of sight between cell centres agrees with the general test both ways among scattered discs") {
    const PlanningGrid grid = scatteredDiscs(7);
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> cell(0, 199);
    int clear = 0;
    for (int i = 0; i < 40000; ++i) {
      const int r0 = cell(rng), c0 = cell(rng), r1 = cell(rng), c1 = cell(rng);
      CAPTURE(r0);
      CAPTURE(c0);
      CAPTURE(r1);
      CAPTURE(c1);
      const bool expected = grid.lineClear(grid.centre(r0, c0), grid.centre(r1, c1));
      REQUIRE(grid.lineClearCells(r0, c0, r1, c1) == expected);
      REQUIRE(grid.lineClearCells(r1, c1, r0, c0) == expected);
      clear += expected;
    }
    CHECK(clear > 1000);  // enough clear lines, through open water of every width
  }

  TEST_CASE("a target behind a closed wall or on a blocked cell has no path, with a reason") {
    std::vector<std::uint8_t> cells(50 * 50, 0);
    for (int c = 0; c < 50; ++c) cells[25 * 50 + c] = 1;
    const PlanningGrid closed(50, 50, 2.0, 0, 0, cells);
    const PlanResult none = planThetaStar(closed, {10, 10}, {90, 10});
    CHECK_FALSE(none.ok);
    CHECK(none.reason.find("cut off") != std::string::npos);
    CHECK_FALSE(planThetaStar(closed, {10, 10}, {50, 10}).ok);
    CHECK_FALSE(planParticles(closed, {10, 10}, {90, 10}, {}).ok);
  }

  TEST_CASE("the particle planner (eqs 3.4.1-3.4.3) finds a clear path round the wall, deterministically") {
    const PlanningGrid grid = wallWithGap();
    ParticlePlannerSettings settings;
    settings.seed = 4;
    const PlanResult a = planParticles(grid, {20, 20}, {180, 20}, settings);
    const PlanResult b = planParticles(grid, {20, 20}, {180, 20}, settings);
    REQUIRE(a.ok);
    CHECK(pathClear(grid, a.points));
    CHECK(a.points.front().x == 20);
    CHECK(a.points.back().x == 180);
    REQUIRE(a.points.size() == b.points.size());
    for (std::size_t i = 0; i < a.points.size(); ++i) CHECK(a.points[i].y == b.points[i].y);
    const PlanResult theta = planThetaStar(grid, {20, 20}, {180, 20});
    CHECK(pathLength(a.points) < 1.5 * pathLength(theta.points));
  }

  TEST_CASE("the planning grid blocks shallow water, unknown cells and forbidden zones, grown by SafetyDistance") {
    std::vector<float> depths(21 * 21, 30.0f);
    depths[10 * 21 + 10] = 4.0f;                     // a shoal at (100, 100)
    depths[0] = std::numeric_limits<float>::quiet_NaN();  // unknown at (0, 0)
    Chart chart(21, 21, 10, 0, 0, depths);
    chart.addForbiddenZone({"box", {{150, 150}, {190, 150}, {190, 190}, {150, 190}}});
    const PlanningGrid grid(chart, {5, 2, 12});
    CHECK(grid.blocked({100, 100}));
    CHECK(grid.blocked({110, 100}));  // within 12 m of the shoal
    CHECK_FALSE(grid.blocked({130, 100}));
    CHECK(grid.blocked({0, 0}));
    CHECK(grid.blocked({170, 170}));
    CHECK(grid.blocked({-20, 50}));  // outside the chart
    const PlanningGrid shallow_leg(chart, {1, 2, 0});
    CHECK_FALSE(shallow_leg.blocked({100, 100}));  // 4 m of water is enough for 1 m depth + 2 m altitude
  }

  TEST_CASE("SafetyDistance grows blocked cells by exactly the disc of its radius, and costs the grid's size whatever it is") {
    // Scattered shoals: every free cell centre within the radius of one of them is blocked, and no other.
    std::mt19937 random(7);
    std::vector<float> depths(60 * 70, 30.0f);
    std::vector<std::pair<int, int>> shoals;
    for (int k = 0; k < 12; ++k) {
      const int r = static_cast<int>(random() % 60), c = static_cast<int>(random() % 70);
      depths[static_cast<std::size_t>(r) * 70 + c] = 2.0f;
      shoals.emplace_back(r, c);
    }
    const Chart chart(60, 70, 5, 0, 0, depths);
    for (const double radius : {0.0, 4.9, 5.0, 12.5, 37.0}) {
      CAPTURE(radius);
      const PlanningGrid grid(chart, {5, 1, radius});
      for (int r = 0; r < 60; ++r)
        for (int c = 0; c < 70; ++c) {
          const bool near = std::ranges::any_of(shoals, [&](const auto& s) {
            const double dr = r - s.first, dc = c - s.second;
            return (dr * dr + dc * dc) * 25 <= radius * radius;
          });
          CHECK(grid.blockedCell(r, c) == near);
        }
    }
    // The largest SafetyDistance a script may give over a 601 x 601 chart: in time and memory a
    // distance transform of the grid (it was a disc of (2 r / cell)^2 offsets: 4 GB at 1e5 m).
    auto big = Chart::flat(40, 3000, 10);
    std::vector<float> one_shoal(static_cast<std::size_t>(big.rows()) * big.cols(), 40.0f);
    one_shoal[one_shoal.size() / 2] = 1.0f;
    const Chart wide(big.rows(), big.cols(), 10, -3000, -3000, one_shoal);
    // Measured as memory, which a busy machine does not change: the disc would take gigabytes.
    const long peak_before_kib = test::peakMemoryKiB();
    const PlanningGrid grid(wide, {5, 1, MissionRanges::kMaxSafetyDistanceM});
    CHECK(test::peakMemoryKiB() - peak_before_kib < 256 * 1024);
    CHECK(grid.blocked({990, 0}));
    CHECK_FALSE(grid.blocked({1010, 0}));
  }

  TEST_CASE("no position, however far or not finite, overflows a grid index") {
    const PlanningGrid grid = wallWithGap();
    int row = 0, col = 0;
    for (const Point2 p : {Point2{1e308, 0}, Point2{-1e308, 5}, Point2{NAN, 0}, Point2{0, INFINITY}}) {
      CHECK_FALSE(grid.toCell(p, row, col));
      CHECK(grid.blocked(p));
      CHECK_FALSE(grid.lineClear({10, 10}, p));
      CHECK_FALSE(grid.lineClear(p, {10, 10}));
    }
  }

  TEST_CASE("the Task_Planner's messages print positions as numbers, however large") {
    auto chart = std::make_shared<Chart>(Chart::flat(40, 1000, 10));
    TaskPlanner planner(chart, TaskPlanner::Algorithm::ThetaStar, {}, VehicleLimits{});
    Mission mission;
    mission.number = 1;
    mission.timeout_min = 10;
    mission.legs = {Leg{LegType::Steer, 1e6, 0, -10, {}, {}, MissionParameters{1.5, 2.5, 10, 50, 3}, {}, 1}};
    const TaskPlanner::Plan refused = planner.plan(mission, 0, 0, 0, 1);
    CHECK_FALSE(refused.ok);
    CAPTURE(refused.reason);
    CHECK(refused.reason.starts_with("leg 0 (x=1e+06 y=0): "));
    Diagnostics out;
    checkMissionWithin(mission, planner.surroundings(), "m.xml", out);
    REQUIRE(out.size() == 1);
    CHECK(out.all()[0].str() == "m.xml:1: mission 1 leg 0: x=1e+06 y=0 is off the vehicle's chart (x -1000..1000, y -1000..1000)");
  }

  TEST_CASE("the Task_Planner strings legs into one path with leg tags and depths, or names the failing leg") {
    auto chart = std::make_shared<Chart>(Chart::flat(40, 1000, 10));
    chart->addForbiddenZone({"reserve", {{400, -50}, {500, -50}, {500, 50}, {400, 50}}});
    TaskPlanner planner(chart, TaskPlanner::Algorithm::ThetaStar, {}, VehicleLimits{});
    Mission mission;
    mission.number = 3;
    mission.timeout_min = 10;
    MissionParameters p{1.5, 2.5, 10, 50, 3};
    mission.legs = {Leg{LegType::Steer, 200, 0, -10, {}, {}, p, {}, 1}, Leg{LegType::StationKeeping, 200, 0, -10, {}, 30.0, p, {}, 2},
                    Leg{LegType::Steer, 700, 0, -4, {}, {}, p, {}, 3}};
    const TaskPlanner::Plan plan = planner.plan(mission, 0, 0, 0, 7);
    REQUIRE(plan.ok);
    CHECK(plan.path.revision == 7);
    CHECK(plan.tasks.timeout_s == 600);
    CHECK(plan.path.leg.front() == 0);
    CHECK(plan.path.z_m.front() == -10);
    CHECK(plan.path.leg[1] == 1);                 // the station-keeping point
    CHECK(plan.path.leg_end[1]);
    CHECK(plan.path.z_m.back() == -4);
    CHECK(plan.path.leg.back() == 2);
    CHECK(plan.path.count > 3);                   // the last leg bends round the reserve
    for (int i = 0; i < plan.path.count; ++i) CHECK_FALSE(chart->inForbiddenZone(plan.path.x_m[i], plan.path.y_m[i]));

    mission.legs[2].x = 450;
    const TaskPlanner::Plan refused = planner.plan(mission, 0, 0, 0, 8);
    CHECK_FALSE(refused.ok);
    CHECK(refused.reason == "leg 2 (x=450 y=0): target is in the forbidden zone 'reserve'");
  }

  TEST_CASE("the Task_Planner plans round the Chart Room's obstacles, over those deep enough, and replans from a leg") {
    auto chart = std::make_shared<Chart>(Chart::flat(40, 1000, 5));
    TaskPlanner planner(chart, TaskPlanner::Algorithm::ThetaStar, {}, VehicleLimits{});
    Mission mission;
    mission.number = 1;
    mission.timeout_min = 10;
    MissionParameters p{1.5, 2.5, 10, 50, 3};
    mission.legs = {Leg{LegType::Steer, 50, 0, -10, {}, {}, p, {}, 1}, Leg{LegType::Steer, 400, 0, -10, {}, {}, p, {}, 2}};
    CHECK(planner.plan(mission, 0, 0, 0, 1).length_m == doctest::Approx(400).epsilon(0.01));

    chart_room_t room{};
    room.count = 1;
    room.x_m = {200};
    room.y_m = {0};
    room.radius_m = {8};
    room.top_z_m = {-20};  // its top 20 m deep: a leg at 10 m with 3 m MinimumAltitude passes over
    room.bottom_z_m = {-40};
    planner.setObstacles(room);
    CHECK(planner.plan(mission, 0, 0, 0, 2).length_m == doctest::Approx(400).epsilon(0.01));

    room.top_z_m = {-12};  // now within MinimumAltitude of the leg: round it, SafetyDistance off
    planner.setObstacles(room);
    const TaskPlanner::Plan round = planner.plan(mission, 0, 0, 0, 3);
    REQUIRE(round.ok);
    CHECK(round.length_m > 401);
    for (int i = 0; i + 1 < round.path.count; ++i) {
      const Eigen::Vector2d a(round.path.x_m[i], round.path.y_m[i]), b(round.path.x_m[i + 1], round.path.y_m[i + 1]);
      const double t = std::clamp((Eigen::Vector2d(200, 0) - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      CHECK((a + t * (b - a) - Eigen::Vector2d(200, 0)).norm() >= 8 + 2.5);
    }

    const TaskPlanner::Plan replan = planner.plan(mission, 150, 30, -10, 4, 1);  // from beside it, leg 1 on
    REQUIRE(replan.ok);
    CHECK(replan.path.leg.front() == 1);
    CHECK(replan.path.x_m.back() == 400);

    // Its top 14 m deep: 4 m under the leg clears MinimumAltitude (3 m) but not SafetyDistance (5 m),
    // which the Chart_Checker keeps over an obstacle: the plan goes round, not over into a threat.
    for (Leg& leg : mission.legs) leg.parameters.safety_distance_m = 5;
    room.top_z_m = {-14};
    planner.setObstacles(room);
    CHECK(planner.plan(mission, 0, 0, 0, 5).length_m > 401);
  }
}
