#pragma once
#include <optional>
#include <string>
#include <vector>

#include <starfish/operator_command_t.hpp>

#include "common/diagnostics.hpp"
#include "sim/mission_evaluator.hpp"
#include "sim/scenario.hpp"

namespace starfish {

// An operator command delivered at a sim time (`--command NAME@T`).
struct TimedCommand {
  TimeUs at = 0;
  operator_command_t command{};
};
std::optional<TimedCommand> parseTimedCommand(const std::string& text, int default_mission, std::string& error);

// Everything `starfish sim` needs: the whole vehicle stack and the simulator, lockstep.
struct HeadlessOptions {
  std::string mission_file;
  int mission = 1;
  std::string config_file;
  std::string chart_file;           // what the vehicle knows; empty: flat seabed of seabed_depth_m
  std::string world_chart_file;     // the sea it flies in; empty: the same as it knows
  std::string avoidance;            // depth or altitude on every leg; empty: each leg's AvoidanceMode
  double seabed_depth_m = 50;
  sim::CurrentSettings current;
  std::string navigation = "path";  // or waypoint
  std::string planner = "theta";    // or particle
  std::vector<sim::Obstacle> obstacles;
  std::vector<sim::SeabedTarget> targets;  // on the seabed, for the side scan (`--target X,Y`)
  sim::StartPose start;
  std::vector<sim::Fault> faults;
  std::vector<std::pair<std::string, double>> limits;  // <limits> attributes replaced for this run
  std::vector<TimedCommand> commands;  // START is added at 2 s unless one is given
  std::uint64_t seed = 1;
  std::string log_file;
  double warp = 0;                  // sim seconds per wall second; 0 = as fast as possible
  double max_time_s = 0;            // 0 = the mission's TimeOut plus 15 minutes
};

struct HeadlessResult {
  std::string outcome;      // COMPLETED, ABORTED, EMERGENCY, TIMEOUT, FAILED
  std::string abort_mode;   // none, immediate, next_point, start, destination, stop
  std::string abort_reason;
  double sim_time_s = 0;
  double wall_time_s = 0;
  sim::MissionEvaluator evaluation;
  std::string log_file;
  std::int64_t log_events = 0;
};

// Runs one simulated mission; nullopt (with `FILE:LINE` or field errors) on bad input.
std::optional<HeadlessResult> runHeadless(const HeadlessOptions& options, Diagnostics& errors);

}  // namespace starfish
