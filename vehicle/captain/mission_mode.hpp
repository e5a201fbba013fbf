#pragma once
#include <cstdint>
#include <optional>
#include <string_view>

namespace starfish {

// What moves the Captain's mission mode (mission_state_t's modes; docs/captain.md).
enum class MissionEvent : std::int8_t {
  Start,          // every component in STANDBY: the Task_Planner is asked for a path
  StartRefused,   // not every component reached STANDBY in time, or the plan needs a payload not attached
  PlanFailed,     // no feasible path: the vehicle never moved
  KeepingBegan,   // the Path_Executor began keeping station
  KeepingEnded,   // it left the station for the next leg
  PathComplete,   // every mission point reached
  Abort,          // operator abort, time-out, no progress, a component that keeps failing
  AbortFinished,  // the abort manoeuvre ended with the vehicle at the surface
  Stop,           // operator STOP
  Emergency,      // the emergency actions were taken (ballast dropped, power cut)
};
constexpr int kMissionEventCount = 10;

// The mission-mode table, one row per allowed change; nullopt = the event does not apply.
std::optional<std::int8_t> nextMissionMode(std::int8_t mode, MissionEvent event);
std::string_view nameOf(MissionEvent event);
std::string_view missionModeName(std::int8_t mode);

}  // namespace starfish
