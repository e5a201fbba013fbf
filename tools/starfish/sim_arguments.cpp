#include "sim_arguments.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>

#include "commands.hpp"
#include "data_dir.hpp"
#include "finite_range.hpp"
#include "link_options.hpp"
#include "common/numbers.hpp"
#include "common/vehicle_config.hpp"

namespace starfish::cli {
namespace {

// The options as typed; translate() turns them into the run's.
struct SimOptions {
  SimArguments parsed;
  std::string current, start;
  double current_variation = 0;
  std::vector<std::string> obstacles, targets, commands, faults, limits;
  LinkOptions link;
  bool realtime = false;
};

// NAME=VALUE, NAME one of the <limits> attributes, VALUE finite and non-negative.
std::optional<std::pair<std::string, double>> parseLimit(const std::string& text, std::string& error) {
  const auto equals = text.find('=');
  const std::string name = text.substr(0, equals);
  std::string names;
  for (const LimitField& f : limitFields()) names += std::string(names.empty() ? "" : ", ") + f.name;
  if (std::ranges::none_of(limitFields(), [&](const LimitField& f) { return name == f.name; })) {
    error = "limit '" + text + "': expected NAME=VALUE with NAME one of " + names;
    return std::nullopt;
  }
  if (equals == std::string::npos) {
    error = "limit '" + text + "': expected NAME=VALUE";
    return std::nullopt;
  }
  const LimitField& field = *std::ranges::find_if(limitFields(), [&](const LimitField& f) { return name == f.name; });
  const auto value = parseReal(text.substr(equals + 1));
  if (!value || *value < field.minimum || *value > field.maximum) {
    error = "limit '" + text + "': " + name + " must be a number from " + formatNumber(field.minimum) + " to " +
            formatNumber(field.maximum);
    return std::nullopt;
  }
  return std::pair{name, *value};
}

// Every list option through its parser (sim/scenario.hpp: each number finite and in range).
bool translate(SimOptions& o, std::ostream& err) {
  HeadlessOptions& run = o.parsed.run;
  std::string error;
  auto fail = [&](const std::string& message) {
    err << "starfish sim: " << message << "\n";
    return false;
  };
  if (run.config_file.empty())
    return fail("no default vehicle configuration: no data directory found (looked at " + dataDirSearchDescription() +
                "); pass --config FILE or set STARFISH_DATA_DIR");
  if (!o.current.empty()) {
    auto c = sim::parseCurrent(o.current, error);
    if (!c) return fail(error);
    run.current = *c;
  }
  run.current.variation_m_s = o.current_variation;
  if (!o.start.empty()) {
    auto s = sim::parseStartPose(o.start, error);
    if (!s) return fail(error);
    run.start = *s;
  }
  for (const auto& text : o.obstacles) {
    auto obstacle = sim::parseObstacle(text, error);
    if (!obstacle) return fail(error);
    run.obstacles.push_back(*obstacle);
  }
  for (const auto& text : o.targets) {
    auto target = sim::parseTarget(text, error);
    if (!target) return fail(error);
    run.targets.push_back(*target);
  }
  for (const auto& text : o.faults) {
    auto fault = sim::parseFault(text, error);
    if (!fault) return fail(error);
    run.faults.push_back(*fault);
  }
  for (const auto& text : o.limits) {
    auto limit = parseLimit(text, error);
    if (!limit) return fail(error);
    run.limits.push_back(*limit);
  }
  for (const auto& text : o.commands) {
    auto command = parseTimedCommand(text, run.mission, error);
    if (!command) return fail(error);
    run.commands.push_back(*command);
  }
  if (const std::string problem = applyLinkOptions(o.link, run.modems, run.mothership_given); !problem.empty())
    return fail(problem);
  if (o.realtime) run.warp = 1;
  return true;
}

void addSimOptions(CLI::App& sim, SimOptions& o) {
  HeadlessOptions& run = o.parsed.run;
  sim.add_option("MISSION", run.mission_file, "mission script (XML)")->required();
  sim.add_option("--mission", run.mission, "mission number")->check(FiniteRange(1, 255));
  sim.add_option("--config", run.config_file, "vehicle configuration")->check(CLI::ExistingFile);
  auto* chart = sim.add_option("--chart", run.chart_file, "chart (seabed and forbidden zones)");
  auto* depth = sim.add_option("--seabed-depth", run.seabed_depth_m, "flat seabed depth in metres (default 50)")
                    ->check(FiniteRange(1.0, 11000.0));
  chart->excludes(depth);
  sim.add_option("--world-chart", run.world_chart_file,
                 "the seabed the simulator flies in; --chart or --seabed-depth stays what the vehicle knows");
  sim.add_option("--avoidance", run.avoidance, "ObstacleAvoidance mode on every leg (overrides AvoidanceMode)")
      ->check(CLI::IsMember({"depth", "altitude"}));
  sim.add_option("--current", o.current, "sea current KNOTS@BEARING (towards), e.g. 2@90");
  sim.add_option("--current-variation", o.current_variation, "slow current variation, m/s (Gauss-Markov)")
      ->check(FiniteRange(0.0, 5.0));
  sim.add_option("--nav", run.navigation, "path following (current compensated) or waypoint following")
      ->check(CLI::IsMember({"path", "waypoint"}));
  sim.add_option("--planner", run.planner, "path planner")->check(CLI::IsMember({"theta", "particle"}));
  sim.add_option("--obstacle", o.obstacles, "unknown obstacle X,Y,RADIUS,HEIGHT (repeatable)");
  sim.add_option("--target", o.targets, "seabed target X,Y for the side scan (repeatable)");
  sim.add_option("--start", o.start, "start pose X,Y,Z,HEADING (default 0,0,0,0: surface, heading north)");
  sim.add_option("--command", o.commands, "operator command NAME@SECONDS, e.g. continue@400 (repeatable)");
  addLinkOptions(sim, o.link);
  sim.add_option("--limit", o.limits, "replace a vehicle limit for this run NAME=VALUE, e.g. maximum_pitch_deg=10 (repeatable)");
  sim.add_option("--fault", o.faults, "fault KIND[:ARG[,FACTOR]]@SECONDS[+DURATION] (repeatable)");
  // The seed reaches the Task_Planner as a 64-bit signed setting: check the text, before CLI11
  // wraps "-1" round to 2^64 - 1.
  sim.add_option("--seed", run.seed, "random seed (runs are deterministic for a seed)")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            const auto seed = parseInteger(text);
            return seed && *seed >= 0 ? "" : "must be a whole number 0 to 9223372036854775807, got " + text;
          },
          "0..2^63-1"));
  sim.add_option("--log", run.log_file, "record every channel to this LCM log");
  sim.add_option("--mothership-url", run.mothership_url,
                 "put the mothership's network on this LCM URL, both ways: the operator is a program there "
                 "(needs --warp or --realtime; no --command)");
  auto* warp = sim.add_option("--warp", run.warp, "run at this many times real time")->check(FiniteRange(0.001, 1e6));
  auto* realtime = sim.add_flag("--realtime", o.realtime, "run in real time");
  warp->excludes(realtime);
  sim.add_option("--max-time", run.max_time_s, "stop after this many simulated seconds")->check(FiniteRange(1.0, 1e7));
  sim.add_flag("--json", o.parsed.json, "print the summary (or the errors) as one JSON object");
}

}  // namespace

ParsedSimArguments parseSimArguments(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err) {
  SimOptions options;
  // The default configuration comes from the data directory found at run time (data_dir.hpp).
  if (const auto data = dataDir(); !data.empty())
    options.parsed.run.config_file = (data / "vehicle/config/starfish.xml").string();
  CLI::App sim{"run a whole simulated mission headless and print its summary", "starfish sim"};
  addSimOptions(sim, options);
  std::vector<std::string> reversed(arguments.rbegin(), arguments.rend());  // CLI11 takes them last first
  try {
    sim.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    out << sim.help();
    return {std::nullopt, 0};
  } catch (const CLI::ParseError& e) {
    err << "starfish sim: " << e.what() << " (see starfish sim --help)\n";
    return {std::nullopt, kExitBadInput};
  }
  if (!translate(options, err)) return {std::nullopt, kExitBadInput};
  return {std::move(options.parsed), 0};
}

}  // namespace starfish::cli
