#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "vehicle/navigator/navigator.hpp"
#include "vehicle/path_executor/control.hpp"
#include "vehicle/path_executor/path_executor.hpp"
#include "vehicle/path_executor/station_keeping.hpp"
#include "vehicle/path_executor/wheel_over.hpp"

using namespace starfish;

namespace {
constexpr double kDeg = std::numbers::pi / 180;

mission_task_t task(std::int8_t type, int leg, double x, double y, double z, double duration = -1) {
  mission_task_t t{};
  t.type = type;
  t.leg = static_cast<std::int16_t>(leg);
  t.x_m = x, t.y_m = y, t.z_m = z;
  t.duration_s = duration;
  t.cruising_speed_m_s = 1.5;
  t.waypoint_radius_m = 10;
  t.maximum_depth_m = 50;
  t.minimum_altitude_m = 1;
  return t;
}

void addPoint(mission_path_t& p, double x, double y, double z, int leg, bool end) {
  p.x_m.push_back(x), p.y_m.push_back(y), p.z_m.push_back(z);
  p.leg.push_back(static_cast<std::int16_t>(leg));
  p.leg_end.push_back(end);
  ++p.count;
}
}  // namespace

TEST_SUITE("test_navigation") {
  TEST_CASE("the Navigator dead-reckons on the DVL and pulls towards GPS fixes") {
    Navigator nav;
    CHECK_FALSE(nav.propagate(0));  // no position before a first fix
    nav.onGpsFix(10, 20);
    nav.onAttitude(0, 90 * kDeg, 0, 0);  // heading east
    const double forward[3] = {2, 0, 0};
    CHECK(nav.propagate(0));
    for (TimeUs t = 0; t <= 5 * kMicrosPerSecond; t += 200'000) {  // a DVL at 5 Hz
      nav.onDvl(t, true, forward);
      CHECK(nav.propagate(t + 200'000 > 5 * kMicrosPerSecond ? 5 * kMicrosPerSecond : t + 200'000));
    }
    const nav_state_t s = nav.state(5 * kMicrosPerSecond);
    CHECK(s.position_m[0] == doctest::Approx(10).epsilon(1e-6));
    CHECK(s.position_m[1] == doctest::Approx(30));  // 2 m/s east for 5 s
    CHECK(s.velocity_m_s[1] == doctest::Approx(2));
    nav.onGpsFix(10, 40);
    CHECK(nav.state(5 * kMicrosPerSecond).position_m[1] == doctest::Approx(33));  // 30% of the way
  }

  TEST_CASE("a failed depth sensor: the depth is its last changing reading plus the DVL's vertical travel; a GPS fix puts it at the surface") {
    Navigator nav;
    nav.onGpsFix(0, 0);
    nav.onAttitude(0, 0, -30 * kDeg, 0);  // 30 deg nose down at 1 m/s: 0.5 m/s down
    const double ahead[3] = {1, 0, 0};
    TimeUs t = 0;
    for (; t <= 10 * kMicrosPerSecond; t += 100'000) {
      nav.onDvl(t, true, ahead);
      // a pressure sensor that sticks at 12 m after 4 s (its reading stops changing at the sample of 4 s)
      nav.onDepth(t <= 4 * kMicrosPerSecond ? 10 + 0.5 * toSeconds(t) : 12.0);
    }
    CHECK(nav.state(t).depth_m == doctest::Approx(12.0));  // trusted until the Health_Monitor says otherwise
    nav.onDepthTrusted(false);
    const nav_state_t s = nav.state(t);
    CHECK(s.depth_m == doctest::Approx(12 + 0.5 * 6).epsilon(1e-6));  // the travel from the sample of 4 s to the DVL's last, at 10 s
    CHECK(s.position_m[2] == doctest::Approx(-s.depth_m));
    nav.onGpsFix(0, 0);
    CHECK(nav.state(t).depth_m == doctest::Approx(0));
    nav.onDepthTrusted(true);
    CHECK(nav.state(t).depth_m == doctest::Approx(12.0));  // the sensor again, however wrong
  }

  TEST_CASE("a vehicle put in the water submerged starts from its entered launch position") {
    Navigator nav;
    nav.setInitialPosition(100, 50, 2);
    CHECK(nav.propagate(0));
    const nav_state_t s = nav.state(0);
    CHECK(s.position_m[0] == 100);
    CHECK(s.position_m[1] == 50);
    CHECK(s.position_error_m == 2);
  }

  TEST_CASE("a NaN or infinite sensor sample is ignored, not folded into the estimate") {
    Navigator nav;
    nav.onAttitude(0, 0.5, 0, 0);
    nav.onAttitude(fromSeconds(0.1), std::nan(""), 0, 0);
    nav.onGyro(fromSeconds(0.1), 0, std::numeric_limits<double>::infinity());
    nav.onGyro(fromSeconds(0.2), 0, std::nan(""));
    const double bad[3] = {std::nan(""), 0, 0};
    nav.onDvl(fromSeconds(0.2), true, bad);
    nav.onWaterTrack(fromSeconds(0.2), bad);
    const nav_state_t s = nav.state(fromSeconds(0.2));
    CHECK(s.heading_rad == doctest::Approx(0.5));
    CHECK_FALSE(s.velocity_valid);
    CHECK_FALSE(s.water_velocity_valid);
  }

  TEST_CASE("eq. 3.5.3: altitude is the altimeter range times cos(pitch)") {
    Navigator nav;
    nav.onAttitude(0, 0, 10 * kDeg, 0);
    nav.onAltimeter(0, 20, true);
    CHECK(nav.state(0).altitude_m == doctest::Approx(20 * std::cos(10 * kDeg)));
    nav.onAltimeter(0, 60, false);
    CHECK(std::isnan(nav.state(0).altitude_m));
  }

  TEST_CASE("a silent altimeter gives no altitude after 2 s, not the last one held") {
    Navigator nav;
    nav.onAltimeter(0, 20, true);
    CHECK(nav.state(fromSeconds(1.9)).altitude_m == doctest::Approx(20));
    CHECK(std::isnan(nav.state(fromSeconds(2.1)).altitude_m));
  }

  TEST_CASE("eq. 3.5.7: the current is ground velocity minus the thrust-based bearing velocity") {
    CurrentEstimator estimator(2.0, 1.0, 10.0);
    const Eigen::Vector2d current(0.0, 0.5);  // 0.5 m/s towards the east
    CurrentEstimator::Sample s;
    s.thrust_percent = 50;  // heading north at 1 m/s through the water, plus the current
    s.ground_velocity = Eigen::Vector2d(1.0, 0.0) + current;
    s.ground_valid = true;
    for (int i = 0; i < 600; ++i) estimator.update(0.1, s);
    CHECK(estimator.waterSpeed() == doctest::Approx(1.0).epsilon(0.01));
    CHECK(estimator.current().x() == doctest::Approx(0.0).scale(1).epsilon(0.02));
    CHECK(estimator.current().y() == doctest::Approx(0.5).epsilon(0.02));
    s.yaw_rate = 0.3;  // turning: the thrust model would read the sideslip as current
    s.ground_velocity = {5.0, 5.0};
    estimator.update(0.1, s);
    CHECK(estimator.current().y() == doctest::Approx(0.5).epsilon(0.02));
  }

  TEST_CASE("eq. 3.5.7 with the DVL water track: the estimate holds within 2 s, turning or not") {
    CurrentEstimator estimator(2.0);
    const Eigen::Vector2d current(-0.6, 0.9);
    CurrentEstimator::Sample s;
    s.ground_valid = s.water_valid = true;
    s.yaw_rate = 0.2;  // in a turn, slipping sideways: the water track sees the slip too
    s.water_velocity = {0.3, 1.2};
    s.ground_velocity = s.water_velocity + current;
    for (int i = 0; i < 10; ++i) estimator.update(0.2, s);
    CHECK((estimator.current() - current).norm() < 0.01);
  }

  TEST_CASE("the current estimate follows a change quickly, then filters noise over 30 s") {
    CurrentEstimator estimator(2.0);
    CurrentEstimator::Sample s;
    s.ground_valid = s.water_valid = true;
    s.water_velocity = {1.0, 0.0};
    s.ground_velocity = {1.0, 0.0};
    for (int i = 0; i < 300; ++i) estimator.update(0.2, s);  // settled in still water
    s.ground_velocity = {1.0, 1.0};                           // then a 1 m/s cross current
    for (int i = 0; i < 50; ++i) estimator.update(0.2, s);   // 10 s
    CHECK(estimator.current().y() > 0.85);
    // Settled: one wild sample (0.4 m/s off) moves it by little more than its share of 30 s.
    for (int i = 0; i < 300; ++i) estimator.update(0.2, s);
    const double before = estimator.current().y();
    s.ground_velocity = {1.0, 1.4};
    estimator.update(0.2, s);
    CHECK(estimator.current().y() - before < 0.4 * 0.2 / 30 * 1.05);
  }

  TEST_CASE("eq. 3.5.8: the bearing crabs into the current so the ground track holds") {
    const Eigen::Vector2d north(1, 0), east_current(0, 0.5);
    const Compensation c = compensateCurrent(north, east_current, 1.0);
    REQUIRE(c.feasible);
    CHECK(c.bearing == doctest::Approx(-std::asin(0.5)));  // steer 30 deg west of north
    CHECK(c.ground_speed == doctest::Approx(std::sqrt(0.75)));
    CHECK_FALSE(compensateCurrent(north, Eigen::Vector2d(0, 1.5), 1.0).feasible);
    CHECK_FALSE(compensateCurrent(north, Eigen::Vector2d(-2.0, 0), 1.0).feasible);
  }

  TEST_CASE("the heading gains are scheduled with 1/u on the speed through the water") {
    HeadingController cruise, slow;
    const double at_reference = cruise.rudder(2 * kDeg, 0, 0, cruise.reference_speed, 0.1);
    CHECK(slow.rudder(2 * kDeg, 0, 0, cruise.reference_speed / 2, 0.1) == doctest::Approx(2 * at_reference));
    HeadingController damped, slow_damped;
    const double damping = damped.rudder(0, 0, 0.01, damped.reference_speed, 0.1);
    CHECK(slow_damped.rudder(0, 0, 0.01, damped.reference_speed / 2, 0.1) == doctest::Approx(2 * damping));
  }

  TEST_CASE("the heading filter: the gyro carries it between compass fixes, the compass noise is smoothed") {
    Navigator nav;
    nav.onAttitude(0, 0, 0, 0);
    // Turning at 0.1 rad/s for 1 s on the gyro alone (20 Hz), no compass sample in between.
    for (int i = 1; i <= 20; ++i) nav.onGyro(fromSeconds(0.05 * i), 0, 0.1);
    CHECK(nav.state(0).heading_rad == doctest::Approx(0.1).epsilon(0.02));
    // A compass reading 5 degrees off moves the heading by only its share of the 5 s filter.
    nav.onAttitude(fromSeconds(1.1), 0.1 + 5 * kDeg, 0, 0);
    CHECK(nav.state(0).heading_rad - 0.1 < 5 * kDeg * 1.1 / 5 * 1.01);
    CHECK(nav.state(0).heading_rad - 0.1 > 0);
  }

  TEST_CASE("wheel-over: in still water a 90 degree turn starts one turn radius before the corner") {
    TurnGeometry g;
    g.incoming = {1, 0};
    g.outgoing = {0, 1};
    g.heading_in = 0;
    g.heading_out = std::numbers::pi / 2;
    g.water_speed = 1.5;
    g.turn_rate = 0.25;  // radius 6 m
    CHECK(wheelOverDistance(g, 100) == doctest::Approx(6.0).epsilon(0.02));
    CHECK(wheelOverDistance(g, 4) == 4);  // never before the segment starts
    // The arc passes 6 (sqrt 2 - 1) = 2.5 m from the corner: a 2 m limit makes it start later.
    const double held = wheelOverDistance(g, 100, 2.0);
    CHECK(held < 6.0 * 0.9);
    g.outgoing = {1, 0};  // no turn at all
    g.heading_out = 0;
    CHECK(wheelOverDistance(g, 100) == 0);
  }

  TEST_CASE("wheel-over: a current behind the vehicle makes the turn start earlier") {
    TurnGeometry still;
    still.incoming = {1, 0};
    still.outgoing = {0, 1};
    still.heading_out = std::numbers::pi / 2;
    still.water_speed = 1.5;
    still.turn_rate = 0.25;
    TurnGeometry following = still;
    following.current = {1.0, 0};  // carries the hull on past the corner while it turns
    following.heading_out = compensateCurrent(following.outgoing, following.current, 1.5).bearing;
    CHECK(wheelOverDistance(following, 100) > wheelOverDistance(still, 100) + 5);
  }

  TEST_CASE("controllers: rudder towards the bearing, elevator up when too deep") {
    HeadingController heading;
    CHECK(heading.rudder(20 * kDeg, 0, 0, 1.5, 0.1) > 0);
    CHECK(heading.rudder(350 * kDeg, 10 * kDeg, 0, 1.5, 0.1) < 0);  // the short way round
    CHECK(std::abs(heading.rudder(180 * kDeg, 0, 0, 1.5, 0.1)) <= heading.limit_rad);
    DepthController depth;
    CHECK(depth.elevator(5, 8, 0, 0, 0.1) > 0);
    CHECK(depth.elevator(5, 2, 0, 0, 0.1) < 0);
  }

  TEST_CASE("the Path_Executor reaches waypoints, keeps station for the duration, then completes") {
    mission_tasks_t tasks{};
    tasks.tasks = {task(mission_task_t::STEER, 0, 100, 0, -5), task(mission_task_t::STATIONKEEPING, 1, 100, 0, -5, 30)};
    tasks.task_count = 2;
    mission_path_t path{};
    addPoint(path, 100, 0, -5, 0, true);
    addPoint(path, 100, 0, -5, 1, true);
    PathExecutor executor({});
    VehicleEstimate v;
    executor.load(tasks, path, v);
    ActuatorCommand cmd = executor.step(0, 0.1, v);
    CHECK(cmd.thrust_percent == doctest::Approx(75));  // 1.5 m/s of a 2 m/s top speed
    CHECK(cmd.elevator_rad < 0);                        // dive towards 5 m
    CHECK(executor.progress().behaviour == +leg_progress_t::STEER);
    v.position = {95, 0};
    v.depth = 5;
    executor.step(kMicrosPerSecond, 0.1, v);
    CHECK(executor.takeReachedWaypoint() == 0);
    executor.step(2 * kMicrosPerSecond, 0.1, v);
    CHECK(executor.progress().behaviour == +leg_progress_t::STATIONKEEPING);
    executor.step(31 * kMicrosPerSecond, 0.1, v);
    CHECK_FALSE(executor.complete());
    executor.step(33 * kMicrosPerSecond, 0.1, v);
    CHECK(executor.complete());
    CHECK(executor.step(34 * kMicrosPerSecond, 0.1, v).thrust_percent == 0);
  }

  TEST_CASE("altitude mode: the depth setpoint follows the measured seabed; the altitude floor lifts a leg too deep") {
    mission_tasks_t tasks{};
    mission_task_t terrain = task(mission_task_t::STEER, 0, 1000, 0, 0);
    terrain.altitude_m = 4;
    terrain.maximum_depth_m = 30;
    tasks.tasks = {terrain, task(mission_task_t::STEER, 1, 2000, 0, -15)};
    mission_path_t path{};
    addPoint(path, 1000, 0, -10, 0, true);  // the chart's depth less the altitude
    addPoint(path, 2000, 0, -15, 1, true);
    PathExecutor executor({});
    VehicleEstimate v;
    v.depth = 6;
    executor.load(tasks, path, v);
    TimeUs now = 0;
    auto fly = [&](double seconds) {
      for (int i = 0; i < seconds * 10; ++i) executor.step(now += 100'000, 0.1, v);
      return executor.progress().depth_setpoint_m;
    };
    CHECK(fly(1) == 10);  // no echo yet: the path's chart-derived depth
    v.altitude = 14;      // seabed at 20 m
    CHECK(fly(1) == doctest::Approx(16));
    v.altitude = 10;  // the seabed rises to 16 m: followed through the 2 s filter
    const double filtered = fly(1);
    CHECK(filtered > 12.5);
    CHECK(filtered < 15.5);
    CHECK(fly(20) == doctest::Approx(12).epsilon(1e-3));
    v.altitude = std::nan("");  // no echo: the last seabed holds
    CHECK(fly(5) == doctest::Approx(12).epsilon(1e-3));
    v.altitude = 74;  // 80 m of water: the leg's MaximumDepth less the 1 m depth-keeping margin
    CHECK(fly(30) == 29);
    CHECK(executor.takeNotes().empty());

    v.altitude = 10;  // 16 m of water under a depth leg at 15 m: MinimumAltitude 1 m plus the 0.8 m margin
    fly(30);
    v.position = {995, 0};
    CHECK(fly(0.2) == doctest::Approx(14.2).epsilon(1e-3));  // the step after the waypoint is reached
    CHECK(executor.progress().waypoint == 1);
    CHECK(executor.takeNotes() ==
          std::vector<std::string>{"depth setpoint 15 m raised to 14.2 m: seabed at 16 m, MinimumAltitude 1 m plus a 0.8 m dive margin"});
    fly(5);
    CHECK(executor.takeNotes().empty());  // once per waypoint
  }

  TEST_CASE("an open-ended keep waits for CONTINUE; no headway is reported as lack of progress") {
    mission_tasks_t tasks{};
    tasks.tasks = {task(mission_task_t::STATIONKEEPING, 0, 0, 0, -5), task(mission_task_t::STEER, 1, 500, 0, -5)};
    mission_path_t path{};
    addPoint(path, 0, 0, -5, 0, true);
    addPoint(path, 500, 0, -5, 1, true);
    PathExecutor executor({});
    VehicleEstimate v;
    executor.load(tasks, path, v);
    CHECK_FALSE(executor.continueMission());  // not keeping yet: nothing to continue
    for (int i = 0; i < 10; ++i) executor.step(i * 10 * kMicrosPerSecond, 0.1, v);
    CHECK(executor.progress().behaviour == +leg_progress_t::STATIONKEEPING);  // the early CONTINUE was not kept
    CHECK(executor.continueMission());
    executor.step(101 * kMicrosPerSecond, 0.1, v);
    CHECK(executor.progress().waypoint == 1);
    for (int s = 102; s < 400; s += 10) executor.step(s * kMicrosPerSecond, 0.1, v);  // never gets closer
    CHECK(executor.noProgress());
  }
  TEST_CASE("speed reserve: a head current that leaves under 0.3 m/s over ground raises the speed to the top") {
    mission_tasks_t tasks{};
    tasks.tasks = {task(mission_task_t::STEER, 0, 1000, 0, -5)};
    mission_path_t path{};
    addPoint(path, 1000, 0, -5, 0, true);
    // Heading north through the water at 1.5 m/s against a 1.4 m/s current: 0.1 m/s made good.
    VehicleEstimate v;
    v.depth = 5;
    v.water_velocity = {1.5, 0};
    v.ground_velocity = {0.1, 0};
    v.velocity_valid = v.water_velocity_valid = true;
    auto fly = [&](PathExecutor& executor) {
      executor.load(tasks, path, VehicleEstimate{});
      ActuatorCommand cmd;
      for (int i = 0; i < 50; ++i) cmd = executor.step(i * kMicrosPerSecond / 5, 0.2, v);
      return cmd;
    };
    PathExecutor enough_battery({});
    v.battery_valid = true;
    v.battery_remaining_wh = 1000;
    v.power_w = 60;
    CHECK(fly(enough_battery).thrust_percent == doctest::Approx(100).epsilon(0.05));
    const auto notes = enough_battery.takeNotes();
    REQUIRE(notes.size() == 1);
    CHECK(notes[0] == "speed raised to 2 m/s: the current (1.4 m/s) leaves less than 0.3 m/s over ground at 1.5 m/s");
    // Too little energy left to come back 500 m at the raised speed: keep the ordered one.
    PathExecutor low_battery({});
    v.battery_remaining_wh = 1;
    v.position = {500, 0};
    CHECK(fly(low_battery).thrust_percent < 90);
    const auto refused = low_battery.takeNotes();
    REQUIRE(refused.size() == 1);
    CHECK(refused[0] == "speed reserve refused: the battery could not bring the vehicle home at 2 m/s");
  }
  TEST_CASE("station keeping: the strategy follows the current; a current faster than the hull is said once") {
    StationKeeper keeper({}, {});
    StationKeeper::Situation s{{0, 0}, {0, 0}, {0, 0}, 0, 10, 0.2};
    // Still water: a clockwise circle (at the point's north, steer east) at the circling speed.
    StationKeeper::Steering circling = keeper.steer({{6.4, 0}, {0, 0}, {0, 0}, 0, 10, 0.2});  // on the circle
    CHECK(std::abs(wrapAngle(circling.bearing - std::numbers::pi / 2)) < 0.01);
    CHECK(circling.speed == doctest::Approx(1.0));
    // 1 m/s towards the north, 3 m down-current of the point: stem, nose south, faster than the current.
    s.current = {1.0, 0};
    s.offset = {3, 0};
    s.heading = std::numbers::pi;
    const StationKeeper::Steering stemming = keeper.steer(s);
    CHECK(std::abs(wrapAngle(stemming.bearing - std::numbers::pi)) < 0.05);
    CHECK(stemming.speed > 1.0);
    s.offset = {-3, 0};  // up-current of it: let the current carry it back
    CHECK(keeper.steer(s).speed < 1.0);
    CHECK_FALSE(keeper.takeNote());
    s.current = {2.5, 0};  // faster than the 2 m/s hull
    keeper.steer(s);
    keeper.steer(s);
    const auto note = keeper.takeNote();
    REQUIRE(note);
    CHECK(*note == "current 2.5 m/s exceeds the top speed 2 m/s: station keeping holds up-current as near as it can");
    CHECK_FALSE(keeper.takeNote());
  }

  TEST_CASE("ferry-glide: the sweep crosses the current, and a reversal turns through up-current") {
    StationKeeper keeper({}, {});
    const Eigen::Vector2d north_current(0.5, 0);  // 0.75 m/s through the water: 48 deg off up-current
    const double south_east = std::numbers::pi - std::acos(0.5 / 0.75), south_west = std::numbers::pi + std::acos(0.5 / 0.75);
    CHECK(keeper.steer({{0, 0}, north_current, {0, 0}, south_east, 10, 0.2}).bearing == doctest::Approx(south_east));
    // 9 m east: the sweep reverses. The 96 deg swing is first steered straight up-current (south).
    const StationKeeper::Steering reversal = keeper.steer({{0, 9}, north_current, {0, 0}, south_east, 10, 0.2});
    CHECK(std::abs(wrapAngle(reversal.bearing - std::numbers::pi)) < 1e-9);
    CHECK(reversal.speed == doctest::Approx(0.75));
    // Once the nose is past south, within 90 deg of the new course: straight onto it.
    const StationKeeper::Steering onward = keeper.steer({{0, 9}, north_current, {0, 0}, 3.0, 10, 0.2});
    CHECK(std::abs(wrapAngle(onward.bearing - south_west)) < 1e-9);
  }
}
