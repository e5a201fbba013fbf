#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include <starfish/actuator_inhibit_t.hpp>
#include <starfish/actuator_status_t.hpp>
#include <starfish/fin_cmd_t.hpp>
#include <starfish/ground_truth_t.hpp>
#include <starfish/sim_event_t.hpp>
#include <starfish/thruster_cmd_t.hpp>

#include "common/actuator_arbiter.hpp"
#include "common/container.hpp"
#include "sim/simulator_component.hpp"
#include "test_support.hpp"

using namespace starfish;

namespace {
constexpr std::int8_t kController = static_cast<std::int8_t>(Authority::Controller);
constexpr std::int8_t kSafety = static_cast<std::int8_t>(Authority::Safety);
constexpr TimeUs kTick = 100'000;  // the Path_Executor's 10 Hz

// How many of `decisions` contain `text`.
std::size_t countContaining(const std::vector<ArbitrationDecision>& decisions, const std::string& text) {
  std::size_t n = 0;
  for (const auto& d : decisions) n += d.text.find(text) != std::string::npos;
  return n;
}
}  // namespace

TEST_SUITE("test_actuator_arbiter") {
  TEST_CASE("without a latch the last command of either authority is the setpoint, and nothing is logged") {
    ActuatorArbiter arbiter;
    CHECK(arbiter.thrusterPercent() == 0);
    CHECK(arbiter.commandThruster(0, kController, "Path_Executor", 60));
    CHECK(arbiter.thrusterPercent() == 60);
    CHECK(arbiter.commandThruster(kTick, kSafety, "Safety_Officer", 20));
    CHECK(arbiter.thrusterPercent() == 20);
    CHECK(arbiter.commandFins(kTick, kController, "Path_Executor", 0.1, -0.2));
    CHECK(arbiter.rudderRad() == 0.1);
    CHECK(arbiter.elevatorRad() == -0.2);
    CHECK(arbiter.takeDecisions().empty());
  }

  TEST_CASE("a controller cannot undo a safety inhibit: thrust stays 0 and the override is logged once") {
    ActuatorArbiter arbiter;
    arbiter.commandThruster(0, kController, "Path_Executor", 80);
    REQUIRE(arbiter.setThrusterInhibit(kTick, kSafety, "Safety_Officer", true, "pitch 40 deg"));
    CHECK(arbiter.thrusterInhibited());
    CHECK(arbiter.thrusterPercent() == 0);
    std::vector<ArbitrationDecision> log = arbiter.takeDecisions();
    REQUIRE(log.size() == 1);
    CHECK(log[0].utime == kTick);
    CHECK(log[0].text == "thruster inhibit latched by Safety_Officer: pitch 40 deg");

    for (int i = 2; i < 100; ++i) {
      CHECK_FALSE(arbiter.commandThruster(i * kTick, kController, "Path_Executor", 100));
      CHECK(arbiter.thrusterPercent() == 0);
      for (auto& d : arbiter.takeDecisions()) log.push_back(d);
    }
    CHECK(log.size() == 2);
    CHECK(countContaining(log, "overriding thruster commands, first 100.0 % from Path_Executor (controller)") == 1);
    CHECK(log[1].utime == 2 * kTick);
    // Neither may a controller clear it, and that refusal too is logged once.
    for (int i = 0; i < 5; ++i) CHECK_FALSE(arbiter.setThrusterInhibit(i, kController, "Path_Executor", false, "resume"));
    CHECK(arbiter.thrusterInhibited());
    CHECK(countContaining(arbiter.takeDecisions(), "clear from Path_Executor refused: only the safety authority") == 1);
  }

  TEST_CASE("the inhibit holds against safety thruster commands too; fins stay with the controller") {
    ActuatorArbiter arbiter;
    arbiter.setThrusterInhibit(0, kSafety, "Safety_Officer", true, "roll");
    CHECK_FALSE(arbiter.commandThruster(kTick, kSafety, "Safety_Officer", -30));
    CHECK(arbiter.thrusterPercent() == 0);
    CHECK(arbiter.commandFins(kTick, kController, "Path_Executor", 0.3, 0.2));
    CHECK(arbiter.rudderRad() == 0.3);
    CHECK(arbiter.elevatorRad() == 0.2);
    // A zero command agrees with a stopped thruster: nothing was overridden.
    arbiter.takeDecisions();
    CHECK_FALSE(arbiter.commandThruster(2 * kTick, kController, "Path_Executor", 0));
    CHECK(arbiter.takeDecisions().empty());
  }

  TEST_CASE("only a safety clear releases the inhibit; the thruster then waits for a fresh command") {
    ActuatorArbiter arbiter;
    arbiter.commandThruster(0, kController, "Path_Executor", 70);
    arbiter.setThrusterInhibit(kTick, kSafety, "Safety_Officer", true, "pitch");
    arbiter.commandThruster(2 * kTick, kController, "Path_Executor", 70);
    REQUIRE(arbiter.setThrusterInhibit(3 * kTick, kSafety, "Safety_Officer", false, "pitch back in limits"));
    CHECK_FALSE(arbiter.thrusterInhibited());
    CHECK(arbiter.thrusterPercent() == 0);  // the setpoint from before the latch is not resumed
    CHECK(arbiter.commandThruster(4 * kTick, kController, "Path_Executor", 50));
    CHECK(arbiter.thrusterPercent() == 50);
    const auto log = arbiter.takeDecisions();
    CHECK(countContaining(log, "thruster inhibit cleared by Safety_Officer: pitch back in limits") == 1);

    // A second latch logs its own override once more.
    arbiter.setThrusterInhibit(5 * kTick, kSafety, "Safety_Officer", true, "pitch again");
    arbiter.commandThruster(6 * kTick, kController, "Path_Executor", 50);
    arbiter.commandThruster(7 * kTick, kController, "Path_Executor", 50);
    CHECK(countContaining(arbiter.takeDecisions(), "overriding thruster commands") == 1);
  }

  TEST_CASE("ballast release and power cut: safety only, irreversible, and a cut stops every actuator") {
    ActuatorArbiter arbiter;
    CHECK_FALSE(arbiter.releaseBallast(0, kController, "Path_Executor", "surface"));
    CHECK_FALSE(arbiter.cutPower(0, kController, "Path_Executor", "done"));
    CHECK_FALSE(arbiter.ballastReleased());
    CHECK_FALSE(arbiter.powerCut());
    auto log = arbiter.takeDecisions();
    CHECK(countContaining(log, "ballast release from Path_Executor refused: only the safety authority") == 1);
    CHECK(countContaining(log, "power cut from Path_Executor refused: only the safety authority") == 1);

    arbiter.commandThruster(kTick, kController, "Path_Executor", 60);
    arbiter.commandFins(kTick, kController, "Path_Executor", 0.1, 0.1);
    CHECK(arbiter.releaseBallast(2 * kTick, kSafety, "Safety_Officer", "leak in nose"));
    CHECK(arbiter.cutPower(2 * kTick, kSafety, "Safety_Officer", "leak in nose"));
    CHECK(arbiter.ballastReleased());
    CHECK(arbiter.ballastReason() == "Safety_Officer: leak in nose");
    CHECK(arbiter.powerCut());
    CHECK(arbiter.powerCutReason() == "Safety_Officer: leak in nose");
    CHECK(arbiter.thrusterPercent() == 0);
    // Nothing restores power, not even a safety clear of the inhibit.
    arbiter.setThrusterInhibit(3 * kTick, kSafety, "Safety_Officer", false, "all clear");
    for (int i = 4; i < 20; ++i) {
      CHECK_FALSE(arbiter.commandThruster(i * kTick, kController, "Path_Executor", 100));
      CHECK_FALSE(arbiter.commandFins(i * kTick, kController, "Path_Executor", 0.4, 0.4));
    }
    CHECK(arbiter.powerCut());
    CHECK(arbiter.thrusterPercent() == 0);
    CHECK(arbiter.rudderRad() == 0.1);  // unpowered servos hold where they were
    log = arbiter.takeDecisions();
    CHECK(countContaining(log, "power is cut (Safety_Officer: leak in nose): thruster commands have no effect") == 1);
    CHECK(countContaining(log, "power is cut (Safety_Officer: leak in nose): fin commands have no effect") == 1);
    CHECK(log.size() == 2);
  }

  TEST_CASE("an unknown authority is refused on every kind of command, logged once per kind and source") {
    ActuatorArbiter arbiter;
    const std::int8_t unknown = 7;
    for (int i = 0; i < 3; ++i) {
      CHECK_FALSE(arbiter.commandThruster(i, unknown, "rogue", 90));
      CHECK_FALSE(arbiter.commandFins(i, unknown, "rogue", 0.2, 0.2));
      CHECK_FALSE(arbiter.setThrusterInhibit(i, unknown, "rogue", true, "x"));
      CHECK_FALSE(arbiter.releaseBallast(i, unknown, "rogue", "x"));
      CHECK_FALSE(arbiter.cutPower(i, unknown, "rogue", "x"));
      CHECK_FALSE(arbiter.commandThruster(i, -1, "other", 90));
    }
    CHECK(arbiter.thrusterPercent() == 0);
    CHECK(arbiter.rudderRad() == 0);
    CHECK_FALSE(arbiter.thrusterInhibited());
    CHECK_FALSE(arbiter.ballastReleased());
    CHECK_FALSE(arbiter.powerCut());
    const auto log = arbiter.takeDecisions();
    CHECK(log.size() == 6);
    CHECK(countContaining(log, "from rogue refused: unknown authority 7") == 5);
    CHECK(countContaining(log, "thruster command from other refused: unknown authority -1") == 1);
  }

  TEST_CASE("NaN and infinite setpoints are refused and the last good setpoint holds") {
    ActuatorArbiter arbiter;
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    arbiter.commandThruster(0, kController, "Path_Executor", 40);
    arbiter.commandFins(0, kController, "Path_Executor", 0.1, 0.2);
    CHECK_FALSE(arbiter.commandThruster(kTick, kController, "Path_Executor", nan));
    CHECK_FALSE(arbiter.commandThruster(2 * kTick, kController, "Path_Executor", -inf));
    CHECK_FALSE(arbiter.commandFins(kTick, kController, "Path_Executor", nan, 0));
    CHECK_FALSE(arbiter.commandFins(2 * kTick, kController, "Path_Executor", 0, inf));
    CHECK(arbiter.thrusterPercent() == 40);
    CHECK(arbiter.rudderRad() == 0.1);
    CHECK(arbiter.elevatorRad() == 0.2);
    auto log = arbiter.takeDecisions();
    REQUIRE(log.size() == 2);
    CHECK(log[0].text == "thruster command from Path_Executor refused: not a finite percent");
    CHECK(log[0].utime == kTick);
    CHECK(log[1].text == "fin command from Path_Executor refused: not a finite angle");
    // A good command ends the condition; the next bad one is logged again.
    CHECK(arbiter.commandThruster(3 * kTick, kController, "Path_Executor", 30));
    CHECK_FALSE(arbiter.commandThruster(4 * kTick, kController, "Path_Executor", nan));
    log = arbiter.takeDecisions();
    REQUIRE(log.size() == 1);
    CHECK(log[0].utime == 4 * kTick);
  }

  TEST_CASE("through the simulator: the hull's thruster stays stopped while a controller keeps commanding") {
    InMemoryBus bus;
    Container container("sim", 50, bus, Channels());
    sim::SimSettings settings;
    settings.chart = Chart::flat(40, 500, 10);
    settings.start = {0, 0, -20, 0};
    container.add(sim::makeSimulatorComponent("Simulator", container.context(), std::move(settings), 0, container.period()));
    test::Capture<actuator_status_t> actuators(bus, "ACTUATORS");
    test::Capture<ground_truth_t> truth(bus, "SIM_TRUTH");
    test::Capture<sim_event_t> events(bus, "EVENTS");

    const TimeUs inhibit_at = 20'000'000, end = 60'000'000;
    double speed_at_inhibit = 0, speed_at_end = 0;
    for (TimeUs t = 0; t <= end; t += 20'000) {
      if (t % kTick == 0) {  // a Path_Executor: full ahead and a little rudder, every tick, whatever happens
        thruster_cmd_t thrust{};
        thrust.utime = t;
        thrust.percent = 100;
        thrust.source = "Path_Executor";
        bus.send("THRUSTER_CMD", thrust);
        fin_cmd_t fins{};
        fins.utime = t;
        fins.rudder_rad = t < inhibit_at ? 0.0 : 0.2;
        fins.source = "Path_Executor";
        bus.send("FIN_CMD", fins);
      }
      if (t == inhibit_at) {
        actuator_inhibit_t inhibit{};
        inhibit.utime = t;
        inhibit.source = "Safety_Officer";
        inhibit.authority = actuator_inhibit_t::AUTHORITY_SAFETY;
        inhibit.thruster_inhibited = true;
        inhibit.reason = "pitch out of limits";
        bus.send("ACTUATOR_INHIBIT", inhibit);
      }
      container.tick(t);
      const auto& truths = truth.messages();
      if (!truths.empty()) {
        const double speed = std::hypot(truths.back().velocity_m_s[0], truths.back().velocity_m_s[1]);
        if (t == inhibit_at) speed_at_inhibit = speed;
        speed_at_end = speed;
      }
    }

    bool spinning_before = false, stopped_after = true, rudder_followed = false;
    for (const actuator_status_t& a : actuators.messages()) {
      if (a.device == "thruster" && a.utime < inhibit_at) spinning_before = spinning_before || a.measured > 90;
      if (a.device == "thruster" && a.utime > inhibit_at + 2'000'000) stopped_after = stopped_after && std::abs(a.measured) < 1;
      if (a.device == "rudder" && a.utime > inhibit_at + 2'000'000) rudder_followed = std::abs(a.measured - 0.2) < 1e-6;
    }
    CHECK(spinning_before);
    CHECK(stopped_after);
    CHECK(rudder_followed);  // fins stay with the controller under the inhibit
    CHECK(speed_at_inhibit > 1.5);
    CHECK(speed_at_end < 0.5 * speed_at_inhibit);

    std::vector<ArbitrationDecision> decisions;
    for (const sim_event_t& e : events.messages())
      if (e.source == "actuators") decisions.push_back({e.utime, e.event});
    CHECK(countContaining(decisions, "thruster inhibit latched by Safety_Officer: pitch out of limits") == 1);
    CHECK(countContaining(decisions, "overriding thruster commands, first 100.0 % from Path_Executor") == 1);
    CHECK(decisions.size() == 2);
  }
}
