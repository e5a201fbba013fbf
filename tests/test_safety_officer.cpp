// The Safety_Officer's law (thesis 3.3.3, Algorithm 1): which breach is an EMERGENCY and which an
// ABORT, after how long (docs/safety.md), once per cause, and nothing after an emergency.
#include <doctest/doctest.h>

#include <cmath>

#include <starfish/mission_state_t.hpp>

#include "vehicle/safety_officer/safety_officer.hpp"

using namespace starfish;

namespace {
constexpr TimeUs kSecond = kMicrosPerSecond;

nav_state_t at(double depth, double altitude = 20, double pitch = 0, double roll = 0) {
  nav_state_t n{};
  n.depth_m = depth;
  n.altitude_m = altitude;
  n.pitch_rad = pitch;
  n.roll_rad = roll;
  return n;
}
health_report_t oneRecord(const std::string& device, std::int8_t health, std::int8_t severity) {
  health_report_t r{};
  health_record_t rec{};
  rec.device = device;
  rec.health = health;
  rec.severity = severity;
  rec.detail = "detail";
  r.records = {rec};
  r.count = 1;
  return r;
}
SafetyOfficer officer() { return SafetyOfficer(SafetyLimits{}, SafetyDebounce{}); }
}  // namespace

TEST_SUITE("test_safety_officer") {
  TEST_CASE("a wet leak detector is an emergency at once; a dry or dead one is not") {
    SafetyOfficer o = officer();
    leak_t dry{0, "nose", false, true}, dead{0, "nose", true, false}, wet{0, "c3", true, true};
    o.onLeak(dry, 0);
    o.onLeak(dead, 0);
    CHECK(o.take().empty());
    o.onLeak(wet, 5 * kSecond);
    const auto actions = o.take();
    REQUIRE(actions.size() == 1);
    CHECK(actions[0].action == +safety_action_t::EMERGENCY);
    CHECK(actions[0].utime == 5 * kSecond);
    CHECK(actions[0].reason == "water in c3");
    CHECK(o.emergency());
  }

  TEST_CASE("Algorithm 1 lines 2-10: unhealthy records by severity; healthy and INFO ones do nothing") {
    SafetyOfficer o = officer();
    o.onHealth(oneRecord("depth", health_record_t::HEALTHY, health_record_t::ABORT), 0);
    o.onHealth(oneRecord("gps", health_record_t::NO_DATA, health_record_t::INFO), 0);
    CHECK(o.take().empty());
    o.onHealth(oneRecord("depth", health_record_t::FAILED, health_record_t::ABORT), kSecond);
    o.onHealth(oneRecord("depth", health_record_t::FAILED, health_record_t::ABORT), 2 * kSecond);  // once per cause
    auto actions = o.take();
    REQUIRE(actions.size() == 1);
    CHECK(actions[0].action == +safety_action_t::ABORT);
    CHECK(actions[0].reason == "depth: detail");
    o.onHealth(oneRecord("leak.tail", health_record_t::FAILED, health_record_t::EMERGENCY), 3 * kSecond);
    actions = o.take();
    REQUIRE(actions.size() == 1);
    CHECK(actions[0].action == +safety_action_t::EMERGENCY);
    o.onHealth(oneRecord("thruster", health_record_t::FAILED, health_record_t::ABORT), 4 * kSecond);
    CHECK(o.take().empty());  // after an emergency, nothing more: it is latched
  }

  TEST_CASE("MaximumDepth: an abort after 1 s beyond it, an emergency 3 m deeper after 0.5 s; the mission's tighter") {
    SafetyOfficer o = officer();
    mission_tasks_t tasks{};
    mission_task_t leg{};
    leg.maximum_depth_m = 30;
    tasks.tasks = {leg};
    o.onMission(tasks);
    o.onNav(at(30.5), 0);
    o.onNav(at(30.5), kSecond - 1);
    CHECK(o.take().empty());  // not yet for the debounce
    o.onNav(at(30.5), kSecond);
    auto actions = o.take();
    REQUIRE(actions.size() == 1);
    CHECK(actions[0].action == +safety_action_t::ABORT);
    CHECK(actions[0].reason == "depth 30.5 m beyond MaximumDepth 30 m");
    o.onNav(at(33.5), 2 * kSecond);
    o.onNav(at(33.5), 2 * kSecond + kSecond / 2);
    actions = o.take();
    REQUIRE(actions.size() == 1);
    CHECK(actions[0].action == +safety_action_t::EMERGENCY);
  }

  TEST_CASE("a breach that clears before its debounce counts for nothing, and may count again later") {
    SafetyOfficer o = officer();
    o.onNav(at(10, 0.5), 0);            // below the 1 m MinimumAltitude
    o.onNav(at(10, 3), kSecond);        // back above: the timer restarts
    o.onNav(at(10, 0.5), 2 * kSecond);
    o.onNav(at(10, 0.5), 3 * kSecond);
    CHECK(o.take().empty());
    o.onNav(at(10, 0.5), 4 * kSecond);  // 2 s below
    const auto actions = o.take();
    REQUIRE(actions.size() == 1);
    CHECK(actions[0].reason == "altitude 0.5 m below MinimumAltitude 1 m");
  }

  TEST_CASE("pitch and roll beyond their limits for 3 s abort; NaN navigation trips nothing") {
    SafetyOfficer o = officer();
    o.onNav(at(10, 20, 0.8), 0);
    o.onNav(at(10, 20, 0.8), 3 * kSecond);
    auto actions = o.take();
    REQUIRE(actions.size() == 1);
    CHECK(actions[0].reason == "pitch 46 deg beyond 40 deg");
    SafetyOfficer quiet = officer();
    const double nan = std::nan("");
    quiet.onNav(at(nan, nan), 0);
    quiet.onNav(at(nan, nan), 10 * kSecond);
    CHECK(quiet.take().empty());
  }

  TEST_CASE("outside the operating area for 5 s aborts: the chart's extent, or the mission's OperatingArea while one runs") {
    SafetyLimits limits;
    limits.operating_area = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
    SafetyOfficer o(limits, SafetyDebounce{});
    const auto where = [](double x, double y) {
      nav_state_t n = at(5);
      n.position_m[0] = x, n.position_m[1] = y;
      return n;
    };
    o.onNav(where(50, 50), 0);
    o.onNav(where(120, 50), kSecond);
    o.onNav(where(120, 50), 5 * kSecond + kSecond - 1);
    CHECK(o.take().empty());  // not yet 5 s
    o.onNav(where(121, 50), 6 * kSecond);
    auto actions = o.take();
    REQUIRE(actions.size() == 1);
    CHECK(actions[0].action == +safety_action_t::ABORT);
    CHECK(actions[0].reason == "position x=121 y=50 outside the chart's extent");

    mission_tasks_t tasks{};
    tasks.area_x_m = {0, 40, 40, 0};
    tasks.area_y_m = {0, 0, 40, 40};
    tasks.area_count = 4;
    SafetyOfficer m(limits, SafetyDebounce{});
    m.onMission(tasks);
    m.onNav(where(50, 50), 0);  // inside the chart, outside the mission's area
    m.onNav(where(50, 50), 5 * kSecond);
    actions = m.take();
    REQUIRE(actions.size() == 1);
    CHECK(actions[0].reason == "position x=50 y=50 outside the mission's OperatingArea");
  }

  TEST_CASE("an ABORT cause still standing when a mission starts is demanded again; an emergency is not") {
    SafetyOfficer o = officer();
    o.onMissionMode(mission_state_t::IDLE);
    o.onHealth(oneRecord("battery", health_record_t::FAILED, health_record_t::ABORT), 0);
    REQUIRE(o.take().size() == 1);  // before any mission: the Captain lets it pass
    o.onHealth(oneRecord("battery", health_record_t::FAILED, health_record_t::ABORT), kSecond);
    CHECK(o.take().empty());  // once per cause
    o.onMissionMode(mission_state_t::RUNNING);
    o.onMissionMode(mission_state_t::STATION_KEEPING);
    o.onMissionMode(mission_state_t::RUNNING);  // not a new mission: nothing re-armed twice
    o.onHealth(oneRecord("battery", health_record_t::FAILED, health_record_t::ABORT), 2 * kSecond);
    auto again = o.take();
    REQUIRE(again.size() == 1);
    CHECK(again[0].action == +safety_action_t::ABORT);
    o.onHealth(oneRecord("battery", health_record_t::FAILED, health_record_t::ABORT), 3 * kSecond);
    CHECK(o.take().empty());
  }

  TEST_CASE("a runaway: still descending fast for 3 s with the elevator hard nose up is an emergency; a dive nose down is not") {
    const auto dive = [](double elevator, double seconds) {
      SafetyOfficer o = officer();
      o.onElevatorCommand(elevator);
      for (TimeUs t = 0; t <= fromSeconds(seconds); t += 100'000) o.onNav(at(10 + 0.5 * toSeconds(t)), t);  // 0.5 m/s down
      return o.take();
    };
    CHECK(dive(-0.4, 10).empty());  // an ordinary dive: nose down
    CHECK(dive(0.4, 3.5).empty());  // nose up while the descent rate is still being learnt and the debounce runs
    const auto runaway = dive(0.4, 6);
    REQUIRE(runaway.size() == 1);
    CHECK(runaway[0].action == +safety_action_t::EMERGENCY);
    CHECK(runaway[0].reason.starts_with("runaway dive: descending 0.4"));  // the rate low-passed over about a second
    CHECK(runaway[0].reason.ends_with(" m/s with the elevator hard nose up"));
  }

  TEST_CASE("a battery about to go flat is an emergency: below 3 % the ballast goes while there is power") {
    SafetyOfficer o = officer();
    battery_t battery{};
    battery.valid = true;
    battery.remaining_fraction = 0.031;
    o.onBattery(battery, 0);
    CHECK(o.take().empty());
    battery.remaining_fraction = 0.029;
    o.onBattery(battery, kSecond);
    const auto actions = o.take();
    REQUIRE(actions.size() == 1);
    CHECK(actions[0].action == +safety_action_t::EMERGENCY);
    CHECK(actions[0].reason == "battery 2.9% left, below the critical 3%: the ballast goes while there is power to release it");
    battery.valid = false;
    battery.remaining_fraction = 0;
    SafetyOfficer unread = officer();
    unread.onBattery(battery, 0);
    CHECK(unread.take().empty());  // an unreadable gauge is the Health_Monitor's record, not a flat battery
  }

  TEST_CASE("the Health_Monitor watched: silent 2 s, restart it; still silent 10 s later, abort; records reset it") {
    SafetyOfficer o = officer();
    o.watchHealthMonitor("Health_Monitor", 0);
    o.onHealth(health_report_t{}, 0);
    o.watchHealthMonitor("Health_Monitor", 2 * kSecond - 1);
    CHECK(o.take().empty());
    o.watchHealthMonitor("Health_Monitor", 2 * kSecond);
    auto actions = o.take();
    REQUIRE(actions.size() == 1);
    CHECK(actions[0].action == +safety_action_t::RESTART);
    CHECK(actions[0].cause == "Health_Monitor");
    o.watchHealthMonitor("Health_Monitor", 12 * kSecond);
    actions = o.take();
    REQUIRE(actions.size() == 1);
    CHECK(actions[0].action == +safety_action_t::ABORT);
    CHECK(actions[0].reason == "no health records from Health_Monitor for 12 s, restart included");

    SafetyOfficer recovered = officer();
    recovered.watchHealthMonitor("Health_Monitor", 0);
    recovered.watchHealthMonitor("Health_Monitor", 3 * kSecond);  // restart asked
    recovered.onHealth(health_report_t{}, 4 * kSecond);           // it answers again
    recovered.watchHealthMonitor("Health_Monitor", 13 * kSecond);  // silent 9 s since: a second restart, no abort
    actions = recovered.take();
    REQUIRE(actions.size() == 2);
    CHECK(actions[0].action == +safety_action_t::RESTART);
    CHECK(actions[1].action == +safety_action_t::RESTART);
  }
}
