#include "mission_mode.hpp"

#include <array>
#include <starfish/mission_state_t.hpp>

namespace starfish {
namespace {

using M = mission_state_t;
using E = MissionEvent;

struct Row {
  std::int8_t from;
  MissionEvent event;
  std::int8_t to;
};

// A mission can start again from any mode in which the vehicle is idle at the surface, except
// after an emergency (ballast dropped, power cut: the vehicle must be recovered).
constexpr std::array kRows{
    Row{M::IDLE, E::Start, M::RUNNING},           Row{M::SURFACED, E::Start, M::RUNNING},
    Row{M::COMPLETED, E::Start, M::RUNNING},      Row{M::FAULT, E::Start, M::RUNNING},
    Row{M::IDLE, E::StartRefused, M::FAULT},      Row{M::SURFACED, E::StartRefused, M::FAULT},
    Row{M::COMPLETED, E::StartRefused, M::FAULT}, Row{M::FAULT, E::StartRefused, M::FAULT},
    Row{M::RUNNING, E::StartRefused, M::FAULT},   // the plan names a payload not attached
    Row{M::RUNNING, E::PlanFailed, M::SURFACED},
    Row{M::RUNNING, E::KeepingBegan, M::STATION_KEEPING},
    Row{M::STATION_KEEPING, E::KeepingEnded, M::RUNNING},
    Row{M::RUNNING, E::PathComplete, M::COMPLETED}, Row{M::STATION_KEEPING, E::PathComplete, M::COMPLETED},
    Row{M::RUNNING, E::Abort, M::ABORTING},         Row{M::STATION_KEEPING, E::Abort, M::ABORTING},
    Row{M::ABORTING, E::AbortFinished, M::SURFACED},
    Row{M::RUNNING, E::Stop, M::IDLE},              Row{M::STATION_KEEPING, E::Stop, M::IDLE},
    Row{M::ABORTING, E::Stop, M::IDLE},
    Row{M::IDLE, E::Emergency, M::EMERGENCY},       Row{M::RUNNING, E::Emergency, M::EMERGENCY},
    Row{M::STATION_KEEPING, E::Emergency, M::EMERGENCY}, Row{M::ABORTING, E::Emergency, M::EMERGENCY},
    Row{M::SURFACED, E::Emergency, M::EMERGENCY},   Row{M::COMPLETED, E::Emergency, M::EMERGENCY},
    Row{M::FAULT, E::Emergency, M::EMERGENCY},
};

constexpr std::array<std::string_view, kMissionEventCount> kEventNames{
    "START", "START_REFUSED", "PLAN_FAILED", "KEEPING_BEGAN", "KEEPING_ENDED",
    "PATH_COMPLETE", "ABORT", "ABORT_FINISHED", "STOP", "EMERGENCY"};
constexpr std::array<std::string_view, 8> kModeNames{"IDLE", "RUNNING", "STATION_KEEPING", "ABORTING",
                                                     "SURFACED", "COMPLETED", "EMERGENCY", "FAULT"};

}  // namespace

std::optional<std::int8_t> nextMissionMode(std::int8_t mode, MissionEvent event) {
  for (const Row& row : kRows)
    if (row.from == mode && row.event == event) return row.to;
  return std::nullopt;
}

std::string_view nameOf(MissionEvent event) {
  const auto index = static_cast<std::size_t>(event);
  return index < kEventNames.size() ? kEventNames[index] : "UNKNOWN";
}

std::string_view missionModeName(std::int8_t mode) {
  return mode >= 0 && static_cast<std::size_t>(mode) < kModeNames.size() ? kModeNames[static_cast<std::size_t>(mode)]
                                                                          : "UNKNOWN";
}

}  // namespace starfish
