#include <algorithm>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "sim_arguments.hpp"
#include "signals.hpp"
#include "summary_json.hpp"
#include "common/numbers.hpp"

namespace starfish::cli {
namespace {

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
  if (!r.abort_reason.empty()) std::cout << " (" << r.abort_mode << ": " << r.abort_reason << "; cause " << r.abort_cause << ")";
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
            << "collisions " << e.collisions() << ", seabed contacts " << e.seabedContacts() << ", energy used "
            << e.energyUsedWh() << " Wh, min clearance " << e.minClearance() << " m, max depth " << e.maxDepth()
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

// Each error line on stderr and, with --json, all of them as {"errors": [...]} on stdout too: a
// program reading the JSON learns why there is no summary (docs/simulator.md).
void reportErrors(const std::vector<std::string>& lines, bool json) {
  for (const std::string& line : lines) std::cerr << line << "\n";
  if (json) std::cout << nlohmann::json{{"errors", lines}}.dump() << "\n";
}

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

int runSim(const std::vector<std::string>& arguments) {
  std::ostringstream parse_errors;
  const ParsedSimArguments parsed = parseSimArguments(arguments, std::cout, parse_errors);
  if (!parsed.arguments) {
    // --json as a word: the parse that would have said so failed.
    reportErrors(linesOf(parse_errors.str()), std::ranges::find(arguments, "--json") != arguments.end());
    return parsed.exit_code;
  }
  SimArguments options = *parsed.arguments;
  installStopSignalHandlers();
  options.run.stop = &stopRequested();
  Diagnostics errors;
  std::optional<HeadlessResult> result = runHeadless(options.run, errors);
  std::vector<std::string> lines;
  for (const Diagnostic& d : errors.all()) lines.push_back(d.str());
  if (!result) {
    reportErrors(lines, options.json);
    return kExitBadInput;
  }
  for (const std::string& line : lines) std::cerr << line << "\n";  // warnings of a run that went ahead
  if (options.json) std::cout << toJson(*result).dump(2) << "\n";
  else printSummary(*result);
  return result->outcome == "COMPLETED" ? 0 : 1;
}

}  // namespace

void addSimCommand(CLI::App& app, Runner& run) {
  auto arguments = std::make_shared<std::vector<std::string>>();
  CLI::App* sim = app.add_subcommand("sim", "run a whole simulated mission headless and print its summary");
  // Every argument goes to parseSimArguments (sim_arguments.hpp), --help included: one parser for
  // the command and for its fuzz target, and --json known even when the parse fails.
  sim->prefix_command();
  sim->set_help_flag();
  sim->callback([&run, sim, arguments] {
    *arguments = sim->remaining();
    run = [arguments] { return runSim(*arguments); };
  });
}

}  // namespace starfish::cli
