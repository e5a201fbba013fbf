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
      allowed.insert({idle, E::Start, std::int8_t{M::RUNNING}});
      allowed.insert({idle, E::StartRefused, std::int8_t{M::FAULT}});
    }
    allowed.insert({std::int8_t{M::RUNNING}, E::StartRefused, std::int8_t{M::FAULT}});  // a payload not attached, found in the plan
    allowed.insert({std::int8_t{M::RUNNING}, E::PlanFailed, std::int8_t{M::SURFACED}});
    allowed.insert({std::int8_t{M::RUNNING}, E::KeepingBegan, std::int8_t{M::STATION_KEEPING}});
    allowed.insert({std::int8_t{M::STATION_KEEPING}, E::KeepingEnded, std::int8_t{M::RUNNING}});
    for (std::int8_t active : {M::RUNNING, M::STATION_KEEPING}) {
      allowed.insert({active, E::PathComplete, std::int8_t{M::COMPLETED}});
      allowed.insert({active, E::Abort, std::int8_t{M::ABORTING}});
      allowed.insert({active, E::Stop, std::int8_t{M::IDLE}});
    }
    allowed.insert({std::int8_t{M::ABORTING}, E::AbortFinished, std::int8_t{M::SURFACED}});
    allowed.insert({std::int8_t{M::ABORTING}, E::Stop, std::int8_t{M::IDLE}});
    for (std::int8_t mode = 0; mode < 8; ++mode)
      if (mode != std::int8_t{M::EMERGENCY}) allowed.insert({mode, E::Emergency, std::int8_t{M::EMERGENCY}});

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
