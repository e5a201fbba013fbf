#include <doctest/doctest.h>

#include <set>
#include <starfish/mission_state_t.hpp>
#include <string>
#include <tuple>

#include "vehicle/captain/mission_mode.hpp"

using namespace starfish;

TEST_SUITE("test_mission_mode") {
  TEST_CASE("every allowed change of the Captain's mission mode and every refused one") {
    using M = mission_state_t;
    using E = MissionEvent;
    // Written out independently of the implementation's table (docs/captain.md).
    std::set<std::tuple<std::int8_t, MissionEvent, std::int8_t>> allowed;
    for (std::int8_t idle : {M::IDLE, M::SURFACED, M::COMPLETED, M::FAULT}) {
      allowed.insert({idle, E::Start, M::RUNNING});
      allowed.insert({idle, E::StartRefused, M::FAULT});
    }
    allowed.insert({M::RUNNING, E::StartRefused, M::FAULT});  // a payload not attached, found in the plan
    allowed.insert({M::RUNNING, E::PlanFailed, M::SURFACED});
    allowed.insert({M::RUNNING, E::KeepingBegan, M::STATION_KEEPING});
    allowed.insert({M::STATION_KEEPING, E::KeepingEnded, M::RUNNING});
    for (std::int8_t active : {M::RUNNING, M::STATION_KEEPING}) {
      allowed.insert({active, E::PathComplete, M::COMPLETED});
      allowed.insert({active, E::Abort, M::ABORTING});
      allowed.insert({active, E::Stop, M::IDLE});
    }
    allowed.insert({M::ABORTING, E::AbortFinished, M::SURFACED});
    allowed.insert({M::ABORTING, E::Stop, M::IDLE});
    for (std::int8_t mode = 0; mode < 8; ++mode)
      if (mode != M::EMERGENCY) allowed.insert({mode, E::Emergency, M::EMERGENCY});

    int rows = 0;
    for (std::int8_t mode = 0; mode < 8; ++mode) {
      for (int e = 0; e < kMissionEventCount; ++e) {
        const auto event = static_cast<MissionEvent>(e);
        const std::string row = std::string(missionModeName(mode)) + " + " + std::string(nameOf(event));
        CAPTURE(row);
        const auto to = nextMissionMode(mode, event);
        std::optional<std::int8_t> expected;
        for (const auto& [from, ev, target] : allowed)
          if (from == mode && ev == event) expected = target;
        CHECK(to == expected);
        rows += expected.has_value();
      }
    }
    CHECK(rows == static_cast<int>(allowed.size()));
  }

  TEST_CASE("an emergency is final: nothing leaves EMERGENCY") {
    for (int e = 0; e < kMissionEventCount; ++e)
      CHECK_FALSE(nextMissionMode(mission_state_t::EMERGENCY, static_cast<MissionEvent>(e)).has_value());
  }
}
