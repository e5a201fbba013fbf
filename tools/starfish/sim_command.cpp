#include <algorithm>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "finite_range.hpp"
#include "data_dir.hpp"
#include "link_options.hpp"
#include "summary_json.hpp"
#include "common/numbers.hpp"
#include "common/vehicle_config.hpp"
#include "tools/headless/headless_run.hpp"

namespace starfish::cli {
namespace {

struct SimOptions {
  HeadlessOptions run;
  std::string current, start;
  double current_variation = 0;
  std::vector<std::string> obstacles, targets, commands, faults, limits;
  LinkOptions link;
  bool realtime = false, json = false;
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

bool translate(SimOptions& o) {
  std::string error;
  auto fail = [&](const std::string& message) {
    std::cerr << "starfish sim: " << message << "\n";
    return false;
  };
  if (o.run.config_file.empty())
    return fail("no default vehicle configuration: no data directory found (looked at " + dataDirSearchDescription() +
                "); pass --config FILE or set STARFISH_DATA_DIR");
  if (!o.current.empty()) {
    auto c = sim::parseCurrent(o.current, error);
    if (!c) return fail(error);
    o.run.current = *c;
  }
  o.run.current.variation_m_s = o.current_variation;
  if (!o.start.empty()) {
    auto s = sim::parseStartPose(o.start, error);
    if (!s) return fail(error);
    o.run.start = *s;
  }
  for (const auto& text : o.obstacles) {
    auto obstacle = sim::parseObstacle(text, error);
    if (!obstacle) return fail(error);
    o.run.obstacles.push_back(*obstacle);
  }
  for (const auto& text : o.targets) {
    auto target = sim::parseTarget(text, error);
    if (!target) return fail(error);
    o.run.targets.push_back(*target);
  }
  for (const auto& text : o.faults) {
    auto fault = sim::parseFault(text, error);
    if (!fault) return fail(error);
    o.run.faults.push_back(*fault);
  }
  for (const auto& text : o.limits) {
    auto limit = parseLimit(text, error);
    if (!limit) return fail(error);
    o.run.limits.push_back(*limit);
  }
  for (const auto& text : o.commands) {
    auto command = parseTimedCommand(text, o.run.mission, error);
    if (!command) return fail(error);
    o.run.commands.push_back(*command);
  }
  if (const std::string problem = applyLinkOptions(o.link, o.run.modems, o.run.mothership_given); !problem.empty())
    return fail(problem);
  if (o.realtime) o.run.warp = 1;
  return true;
}

// The track figures of docs/scenarios.md: one line for the whole path, one per segment and turn.
void printTrack(const sim::TrackScorer& track) {
  auto oscillation = [](const std::optional<double>& deg) {
    std::ostringstream text;
    text << std::fixed << std::setprecision(1);
    if (deg) text << *deg << " deg peak to peak";
    else text << "not measured (no straight part)";
    return text.str();
  };
  std::cout << "turn overshoot max " << track.turnOvershootMax() << " m over " << track.turns().size()
            << " turns; bearing oscillation max " << oscillation(track.bearingOscillationMaxDeg()) << "\n";
  for (const auto& s : track.segments())
    std::cout << "  segment to waypoint " << s.waypoint << " (leg " << s.leg << ", path " << s.path_revision << "), "
              << s.steering_s << " s: cross-track rms " << s.cross_track_rms_m << " m, max " << s.cross_track_max_m
              << " m; bearing oscillation " << oscillation(s.bearing_oscillation_pp_deg) << "\n";
  for (const auto& t : track.turns())
    std::cout << "  turn of " << t.angle_deg << " deg about waypoint " << t.waypoint << " (path " << t.path_revision
              << "): overshoot " << t.overshoot_m << " m\n";
}

void printSummary(const HeadlessResult& r) {
  const auto& e = r.evaluation;
  std::cout << std::fixed << std::setprecision(1);
  std::cout << "outcome: " << r.outcome;
  if (!r.abort_reason.empty()) std::cout << " (" << r.abort_mode << ": " << r.abort_reason << ")";
  std::cout << "\nsim time " << r.sim_time_s << " s in " << std::setprecision(2) << r.wall_time_s << " s wall ("
            << std::setprecision(0) << (r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0) << "x real time)\n"
            << std::setprecision(1) << "distance " << e.distance() << " m, waypoints " << e.waypointsReached() << "/"
            << e.waypointsTotal() << "\ncross-track rms " << e.track().crossTrackRms() << " m, max "
            << e.track().crossTrackMax() << " m (to the active segment); mean bearing error " << e.bearingErrorMeanDeg()
            << " deg\n";
  printTrack(e.track());
  std::cout
            << "obstacles detected " << e.obstaclesDetected() << ", avoidance manoeuvres "
            << e.avoidanceManoeuvres().depth << " in depth mode and " << e.avoidanceManoeuvres().altitude
            << " in altitude mode, replans " << e.replans() << "\n"
            << "collisions " << e.collisions() << ", min clearance " << e.minClearance() << " m, max depth " << e.maxDepth()
            << " m, min altitude " << e.minAltitude() << " m\n";
  for (const auto& d : e.targets().detections()) {
    std::cout << "target detected at x=" << d.x << " y=" << d.y << " (t=" << d.t << " s, confidence "
              << std::setprecision(0) << d.confidence * 100 << " %" << std::setprecision(1);
    if (d.target >= 0) std::cout << "): " << d.error_m << " m from target " << d.target << "\n";
    else std::cout << "): no target in the world\n";
  }
  for (const auto& k : e.stationKeeping())
    std::cout << "station keeping " << k.duration_s << " s: " << std::setprecision(0) << k.within_radius_fraction * 100
              << "% inside the radius, depth error max " << std::setprecision(2) << k.depth_error_max_m << " m\n"
              << std::setprecision(1);
  for (const auto& a : e.altitudeLegs()) {
    std::cout << "altitude leg " << a.leg << " at " << a.ordered_m << " m: ";
    if (a.settled) std::cout << "held " << a.min_m << "-" << a.max_m << " m above the seabed\n";
    else std::cout << "never within " << sim::MissionEvaluator::kAltitudeSettledM << " m of it\n";
  }
  if (e.lastTruth())
    std::cout << "final position x=" << e.lastTruth()->position_m[0] << " y=" << e.lastTruth()->position_m[1]
              << " z=" << e.lastTruth()->position_m[2] << "\n";
  std::cout << "events:\n";
  for (const auto& ev : e.events()) std::cout << "  [" << std::setw(7) << ev.t << "] " << ev.source << ": " << ev.event << "\n";
  std::cout << "acoustic link: " << r.link.to_vehicle.received << "/" << r.link.to_vehicle.sent << " frames reached the vehicle, "
            << r.link.to_mothership.received << "/" << r.link.to_mothership.sent << " the mothership\n";
  for (const auto& c : r.link.commands) {
    std::cout << "  command " << c.id << " " << c.name << " at " << c.sent_s << " s: " << c.outcome;
    if (c.acted_s) std::cout << ", answered on the vehicle after " << *c.acted_s - c.sent_s << " s";
    std::cout << " (" << c.sends << (c.sends == 1 ? " send" : " sends") << ")";
    if (!c.reason.empty()) std::cout << ": " << c.reason;
    std::cout << "\n";
  }
  if (!r.log_file.empty()) std::cout << "log: " << r.log_file << " (" << r.log_events << " messages)\n";
}

int runSim(SimOptions& options) {
  if (!translate(options)) return kExitBadInput;
  Diagnostics errors;
  std::optional<HeadlessResult> result = runHeadless(options.run, errors);
  for (const Diagnostic& d : errors.all()) std::cerr << d.str() << "\n";
  if (!result) return kExitBadInput;
  if (options.json) std::cout << toJson(*result).dump(2) << "\n";
  else printSummary(*result);
  return result->outcome == "COMPLETED" ? 0 : 1;
}

}  // namespace

void addSimCommand(CLI::App& app, Runner& run) {
  auto o = std::make_shared<SimOptions>();
  // The default configuration comes from the data directory found at run time (data_dir.hpp).
  if (const auto data = dataDir(); !data.empty()) o->run.config_file = (data / "vehicle/config/starfish.xml").string();
  CLI::App* sim = app.add_subcommand("sim", "run a whole simulated mission headless and print its summary");
  sim->add_option("MISSION", o->run.mission_file, "mission script (XML)")->required();
  sim->add_option("--mission", o->run.mission, "mission number")->check(FiniteRange(1, 255));
  sim->add_option("--config", o->run.config_file, "vehicle configuration")->check(CLI::ExistingFile);
  auto* chart = sim->add_option("--chart", o->run.chart_file, "chart (seabed and forbidden zones)");
  auto* depth = sim->add_option("--seabed-depth", o->run.seabed_depth_m, "flat seabed depth in metres (default 50)")
                    ->check(FiniteRange(1.0, 11000.0));
  chart->excludes(depth);
  sim->add_option("--world-chart", o->run.world_chart_file,
                  "the seabed the simulator flies in; --chart or --seabed-depth stays what the vehicle knows");
  sim->add_option("--avoidance", o->run.avoidance, "ObstacleAvoidance mode on every leg (overrides AvoidanceMode)")
      ->check(CLI::IsMember({"depth", "altitude"}));
  sim->add_option("--current", o->current, "sea current KNOTS@BEARING (towards), e.g. 2@90");
  sim->add_option("--current-variation", o->current_variation, "slow current variation, m/s (Gauss-Markov)")
      ->check(FiniteRange(0.0, 5.0));
  sim->add_option("--nav", o->run.navigation, "path following (current compensated) or waypoint following")
      ->check(CLI::IsMember({"path", "waypoint"}));
  sim->add_option("--planner", o->run.planner, "path planner")->check(CLI::IsMember({"theta", "particle"}));
  sim->add_option("--obstacle", o->obstacles, "unknown obstacle X,Y,RADIUS,HEIGHT (repeatable)");
  sim->add_option("--target", o->targets, "seabed target X,Y for the side scan (repeatable)");
  sim->add_option("--start", o->start, "start pose X,Y,Z,HEADING (default 0,0,0,0: surface, heading north)");
  sim->add_option("--command", o->commands, "operator command NAME@SECONDS, e.g. continue@400 (repeatable)");
  addLinkOptions(*sim, o->link);
  sim->add_option("--limit", o->limits, "replace a vehicle limit for this run NAME=VALUE, e.g. maximum_pitch_deg=10 (repeatable)");
  sim->add_option("--fault", o->faults, "fault KIND[:ARG[,FACTOR]]@SECONDS[+DURATION] (repeatable)");
  sim->add_option("--seed", o->run.seed, "random seed (runs are deterministic for a seed)");
  sim->add_option("--log", o->run.log_file, "record every channel to this LCM log");
  sim->add_option("--mothership-url", o->run.mothership_url,
                  "put the mothership's network on this LCM URL, both ways: the operator is a program there "
                  "(needs --warp or --realtime; no --command)");
  auto* warp = sim->add_option("--warp", o->run.warp, "run at this many times real time")->check(FiniteRange(0.001, 1e6));
  auto* realtime = sim->add_flag("--realtime", o->realtime, "run in real time");
  warp->excludes(realtime);
  sim->add_option("--max-time", o->run.max_time_s, "stop after this many simulated seconds")->check(FiniteRange(1.0, 1e7));
  sim->add_flag("--json", o->json, "print the summary as one JSON object");
  sim->callback([&run, o] { run = [o] { return runSim(*o); }; });
}

}  // namespace starfish::cli
