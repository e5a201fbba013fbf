#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "common/actuator_arbiter.hpp"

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
}
