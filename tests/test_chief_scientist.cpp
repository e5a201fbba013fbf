#include <doctest/doctest.h>

#include <set>
#include <tuple>

#include "vehicle/captain/captain.hpp"
#include "vehicle/chief_scientist/chief_scientist.hpp"

using namespace starfish;

namespace {

using S = PayloadSwitchState;
using E = PayloadSwitchEvent;
using C = PayloadSwitchAction::Command;
constexpr TimeUs kS = kMicrosPerSecond;

mission_task_t task(std::int8_t type, int leg, const std::string& device = "", double duration_s = -1) {
  mission_task_t t{};
  t.type = type;
  t.leg = static_cast<std::int16_t>(leg);
  t.device = device;
  t.duration_s = duration_s;
  return t;
}

// Mission 1: leg 0 a dive, leg 1 with the side scan (for `duration_s`), leg 2 home.
mission_tasks_t surveyTasks(double duration_s = -1) {
  mission_tasks_t tasks{};
  tasks.mission = 1;
  tasks.timeout_s = 1800;
  tasks.tasks = {task(mission_task_t::STEER, 0), task(mission_task_t::PAYLOAD_ON, 1, "SIDESONARSCAN", duration_s),
                 task(mission_task_t::STEER, 1), task(mission_task_t::PAYLOAD_OFF, 1, "SIDESONARSCAN"),
                 task(mission_task_t::STEER, 2)};
  tasks.task_count = static_cast<std::int16_t>(tasks.tasks.size());
  return tasks;
}

mission_state_t missionState(std::int8_t mode) {
  mission_state_t m{};
  m.mission = 1;
  m.mode = mode;
  return m;
}

payload_state_t healthy(TimeUs t) {
  payload_state_t s{};
  s.utime = t;
  s.device = "SIDESONARSCAN";
  s.scientist = "Side_Scan_Scientist";
  s.health = payload_state_t::HEALTHY;
  return s;
}

struct Chief {
  ChiefScientist chief{ChiefScientist::Settings{}, {{"ADVANCED_NAVIGATION", ""}, {"SIDESONARSCAN", "Side_Scan_Scientist"}}};
  // The Scientist reports at every step, as it does at 1 Hz.
  ChiefScientist::Orders at(TimeUs t, int leg) {
    chief.onLeg(leg);
    chief.onPayloadState(healthy(t), t);
    return chief.tick(t);
  }
};

}  // namespace

TEST_SUITE("test_chief_scientist") {
  TEST_CASE("the payload on/off table, every row and every refused event") {
    // Written out independently of vehicle/chief_scientist/payload_switch.cpp (docs/payloads.md).
    const std::set<std::tuple<S, E, S, C, bool>> rows{
        {S::Off, E::LegBegan, S::On, C::SwitchOn, false},
        {S::On, E::DurationElapsed, S::Off, C::SwitchOff, false},
        {S::On, E::LegEnded, S::Off, C::SwitchOff, false},
        {S::On, E::MissionEnded, S::Off, C::SwitchOff, false},
        {S::Off, E::Failed, S::Failed, C::None, true},
        {S::On, E::Failed, S::Failed, C::SwitchOff, true},
        {S::Failed, E::Recovered, S::Off, C::None, false},
    };
    int seen = 0;
    for (int s = 0; s < kPayloadSwitchStateCount; ++s)
      for (int e = 0; e < kPayloadSwitchEventCount; ++e) {
        const auto from = static_cast<S>(s);
        const auto event = static_cast<E>(e);
        const std::string row = std::string(nameOf(from)) + " + " + std::string(nameOf(event));
        CAPTURE(row);
        const auto action = nextPayloadSwitch(from, event);
        bool expected = false;
        for (const auto& [f, ev, to, command, report] : rows)
          if (f == from && ev == event) {
            expected = true;
            REQUIRE(action.has_value());
            CHECK(action->to == to);
            CHECK(action->command == command);
            CHECK(action->report_fault == report);
          }
        if (!expected) CHECK_FALSE(action.has_value());
        seen += expected;
      }
    CHECK(seen == static_cast<int>(rows.size()));
  }

  TEST_CASE("a leg's payload goes on when the leg begins and off when it ends") {
    Chief c;
    c.chief.onTasks(surveyTasks());
    c.chief.onMissionState(missionState(mission_state_t::RUNNING));
    CHECK(c.at(0, 0).commands.empty());
    auto on = c.at(kS, 1);
    REQUIRE(on.commands.size() == 1);
    CHECK(on.commands[0].device == "SIDESONARSCAN");
    CHECK(on.commands[0].on);
    CHECK(on.commands[0].leg == 1);
    CHECK(c.at(2 * kS, 1).commands.empty());  // switched once, not on every tick
    auto off = c.at(100 * kS, 2);
    REQUIRE(off.commands.size() == 1);
    CHECK_FALSE(off.commands[0].on);
    CHECK(c.chief.state("SIDESONARSCAN") == S::Off);
  }

  TEST_CASE("a payload duration switches it off within the leg, and not on again in that leg") {
    Chief c;
    c.chief.onTasks(surveyTasks(10));
    c.chief.onMissionState(missionState(mission_state_t::RUNNING));
    REQUIRE(c.at(5 * kS, 1).commands.size() == 1);
    CHECK(c.at(14 * kS, 1).commands.empty());
    auto off = c.at(15 * kS, 1);
    REQUIRE(off.commands.size() == 1);
    CHECK_FALSE(off.commands[0].on);
    CHECK(c.at(20 * kS, 1).commands.empty());
  }

  TEST_CASE("an abort or the end of the mission switches every payload off") {
    Chief c;
    c.chief.onTasks(surveyTasks());
    c.chief.onMissionState(missionState(mission_state_t::RUNNING));
    REQUIRE(c.at(kS, 1).commands.size() == 1);
    c.chief.onMissionState(missionState(mission_state_t::ABORTING));
    auto off = c.at(2 * kS, 1);
    REQUIRE(off.commands.size() == 1);
    CHECK_FALSE(off.commands[0].on);
  }

  TEST_CASE("a failed Scientist is reported once, needed while its leg is to come, not needed after") {
    Chief c;
    c.chief.onTasks(surveyTasks());
    c.chief.onMissionState(missionState(mission_state_t::RUNNING));
    c.at(0, 0);
    c.chief.onScientistStatus("Side_Scan_Scientist", State::Error);
    auto failed = c.chief.tick(kS);
    REQUIRE(failed.faults.size() == 1);
    CHECK(failed.faults[0].device == "SIDESONARSCAN");
    CHECK(failed.faults[0].needed);  // leg 1 is still to come
    CHECK(failed.faults[0].reason == "Side_Scan_Scientist in ERROR");
    CHECK(c.chief.tick(2 * kS).faults.empty());
    CHECK(c.at(3 * kS, 1).commands.empty());  // a failed payload is not switched on
    // Recovered within its leg, it is switched on for the rest of it.
    c.chief.onScientistStatus("Side_Scan_Scientist", State::Standby);
    auto recovered = c.chief.tick(4 * kS);
    REQUIRE(recovered.commands.size() == 1);
    CHECK(recovered.commands[0].on);
    CHECK(c.chief.state("SIDESONARSCAN") == S::On);

    Chief after;
    after.chief.onTasks(surveyTasks());
    after.chief.onMissionState(missionState(mission_state_t::RUNNING));
    after.at(0, 2);
    payload_state_t bad = healthy(kS);
    bad.health = payload_state_t::FAILED;
    bad.detail = "no ping for 3 s";
    after.chief.onPayloadState(bad, kS);
    auto late = after.chief.tick(kS);
    REQUIRE(late.faults.size() == 1);
    CHECK_FALSE(late.faults[0].needed);  // leg 1 is over
    CHECK(late.faults[0].reason == "Side_Scan_Scientist reports FAILED: no ping for 3 s");
  }

  TEST_CASE("a Scientist silent for longer than silence_timeout_s has failed") {
    Chief c;
    c.chief.onTasks(surveyTasks());
    c.chief.onMissionState(missionState(mission_state_t::RUNNING));
    REQUIRE(c.at(kS, 1).commands.size() == 1);
    c.chief.onLeg(1);
    CHECK(c.chief.tick(4 * kS).faults.empty());  // 3 s: not yet
    auto silent = c.chief.tick(4 * kS + 200'000);
    REQUIRE(silent.faults.size() == 1);
    CHECK(silent.faults[0].needed);
    CHECK(silent.faults[0].reason == "Side_Scan_Scientist silent for 3.2 s");
    REQUIRE(silent.commands.size() == 1);
    CHECK_FALSE(silent.commands[0].on);
  }
}

namespace {
// A Captain on a vehicle carrying `payloads`, with the survey mission STARTed and its plan in.
Captain surveyPlanned(std::set<std::string> payloads) {
  Captain::Settings settings;
  settings.payloads = std::move(payloads);
  Captain captain(settings, {"Task_Planner", "Path_Executor"});
  for (const char* n : {"Task_Planner", "Path_Executor"}) captain.onStatus(n, State::Standby);
  operator_command_t start{};
  start.command = operator_command_t::START;
  start.message_id = 1;
  start.mission = 1;
  captain.onOperator(start, 0);
  captain.tick(0);
  captain.onTasks(surveyTasks());
  plan_status_t ok{};
  ok.mission = 1;
  ok.ok = true;
  captain.onPlan(ok, 0);
  return captain;
}
}  // namespace

TEST_SUITE("test_captain") {
  TEST_CASE("rule 3a: a plan whose leg needs a payload the vehicle does not carry is refused before the start") {
    Captain captain = surveyPlanned({"ADVANCED_NAVIGATION"});
    const auto orders = captain.tick(0);
    const std::string reason = "START refused: leg 1 needs payload SIDESONARSCAN, which this vehicle does not carry";
    CHECK(captain.missionState().mode == +mission_state_t::FAULT);
    CHECK(captain.missionState().cause == +mission_state_t::CAUSE_START_REFUSED);
    CHECK(captain.missionState().reason == reason);
    bool path_executor_started = false, planner_aborted = false;
    for (const auto& c : orders.commands) {
      path_executor_started |= c.target == "Path_Executor" && c.event == static_cast<std::int8_t>(Event::Start);
      planner_aborted |= c.target == "Task_Planner" && c.event == static_cast<std::int8_t>(Event::Abort);
    }
    CHECK_FALSE(path_executor_started);
    CHECK(planner_aborted);
    REQUIRE(orders.events.size() == 1);
    CHECK(orders.events[0] == reason);
  }

  TEST_CASE("rule 14: a payload the mission still needs fails: abort; one it no longer needs: go on") {
    auto running = [] {
      Captain captain = surveyPlanned({"SIDESONARSCAN"});
      captain.tick(0);
      return captain;
    };
    payload_fault_t fault{};
    fault.device = "SIDESONARSCAN";
    fault.reason = "Side_Scan_Scientist in ERROR";
    fault.needed = true;
    Captain needed = running();
    REQUIRE(needed.missionState().mode == +mission_state_t::RUNNING);
    needed.onPayloadFault(fault);
    needed.tick(kS);
    CHECK(needed.missionState().mode == +mission_state_t::ABORTING);
    CHECK(needed.missionState().cause == +mission_state_t::CAUSE_COMPONENT_FAILURE);
    CHECK(needed.missionState().reason == "payload SIDESONARSCAN failed: Side_Scan_Scientist in ERROR");

    Captain spare = running();
    fault.needed = false;
    spare.onPayloadFault(fault);
    const auto orders = spare.tick(kS);
    CHECK(spare.missionState().mode == +mission_state_t::RUNNING);
    REQUIRE(orders.events.size() == 1);
    CHECK(orders.events[0] ==
          "payload SIDESONARSCAN failed (Side_Scan_Scientist in ERROR); the mission goes on without it");
  }
}
