#pragma once
#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "ccl/command.hpp"
#include "common/diagnostics.hpp"
#include "run_summary.hpp"
#include "sim/acoustic_modems.hpp"
#include "sim/scenario.hpp"

namespace starfish {

// An operator command the operator sends at a sim time (`--command NAME@T`); its message ID is
// the operator link's to give.
struct TimedCommand {
  TimeUs at = 0;
  ccl::Command command{};
};
std::optional<TimedCommand> parseTimedCommand(const std::string& text, int default_mission, std::string& error);
// A MODIFY_PATH point as the operator writes it, X,Y,DEPTH: three finite numbers (whether the
// frame can carry it is ccl::fitsSlot's to say); nullopt otherwise.
std::optional<ccl::Waypoint> parseWaypoint(const std::string& text);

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
  // The mothership's network bridged to this LCM URL (`--mothership-url`): the operator is then
  // the program outside that commands over it, and none is run in process (no commands, no START).
  std::string mothership_url;
  sim::AcousticModems::Settings modems;  // the link; its mothership position is set from the start unless given
  bool mothership_given = false;
  std::uint64_t seed = 1;
  std::string log_file;
  double warp = 0;                  // sim seconds per wall second; 0 = as fast as possible
  double max_time_s = 0;            // 0 = the mission's TimeOut plus 15 minutes
  // Once set (SIGINT/SIGTERM), the run ends at the next step as at a limit, its log whole.
  const std::atomic<bool>* stop = nullptr;
};

// Runs one simulated mission; nullopt (with `FILE:LINE` or field errors) on bad input.
std::optional<HeadlessResult> runHeadless(const HeadlessOptions& options, Diagnostics& errors);

}  // namespace starfish
