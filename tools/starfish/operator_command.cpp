#include <spdlog/spdlog.h>

#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "ccl/json.hpp"
#include "commands.hpp"
#include "finite_range.hpp"
#include "common/chart.hpp"
#include "common/file_checksum.hpp"
#include "common/lcm_bus.hpp"
#include "common/mission_script.hpp"
#include "common/numbers.hpp"
#include "common/operator_config.hpp"
#include "data_dir.hpp"
#include "operator/backend/operator_clock.hpp"
#include "operator/backend/operator_link.hpp"
#include "operator/backend/script_check.hpp"
#include "signals.hpp"
#include "tools/headless/headless_run.hpp"

namespace starfish::cli {
namespace {

struct OperatorOptions {
  std::string config, lcm_url, chart;  // the URL and chart override the configuration's
  std::string action;  // start, abort, emergency, stop, continue, modify, watch
  std::vector<std::string> arguments;
  std::string mission_file;  // start: the script the vehicle should be running (its script check)
  int retries = 5;
  double retry_s = 28, wait_s = 40, duration_s = 0;
  bool json = false;
  std::vector<std::string> until;  // watch: stop at the first status in one of these vehicle modes
};

// The command the arguments name; "" when good, else why not.
std::string commandOf(const OperatorOptions& o, ccl::Command& c) {
  using Code = ccl::Command::Code;
  const auto& args = o.arguments;
  const auto count = [&](std::size_t n) { return args.size() == n; };
  if (o.action == "start") {
    const auto mission = count(1) ? parseInteger(args[0]) : std::nullopt;
    if (!mission || *mission < 1 || *mission > 255) return "start: expected a mission number 1..255";
    c.code = Code::Start;
    c.mission = static_cast<int>(*mission);
  } else if (o.action == "abort") {
    const std::pair<const char*, Code> modes[] = {{"immediate", Code::AbortImmediate}, {"next_point", Code::AbortNextPoint},
                                                  {"to_start", Code::AbortToStart}, {"to_destination", Code::AbortToDestination}};
    const auto mode = count(1) ? std::ranges::find_if(modes, [&](const auto& m) { return args[0] == m.first; }) : std::end(modes);
    if (mode == std::end(modes)) return "abort: expected immediate, next_point, to_start or to_destination";
    c.code = mode->second;
  } else if (o.action == "emergency" || o.action == "stop" || o.action == "continue") {
    if (!count(0)) return o.action + ": takes no arguments";
    c.code = o.action == "emergency" ? Code::Emergency : o.action == "stop" ? Code::Stop : Code::Continue;
  } else if (o.action == "modify") {
    const auto index = args.empty() ? std::nullopt : parseInteger(args[0]);
    if (!index || *index < 0 || *index > 255 || args.size() < 2 || args.size() > 5)
      return "modify: expected INDEX (a leg 0..255) and 1 to 4 points X,Y,DEPTH";
    c.code = Code::ModifyPath;
    c.first_index = static_cast<int>(*index);
    for (std::size_t k = 1; k < args.size(); ++k) {
      const std::optional<ccl::Waypoint> w = parseWaypoint(args[k]);
      if (!w || !ccl::fitsSlot(*w)) return "modify: point '" + args[k] + "': " + ccl::kSlotProblem;
      c.waypoints.push_back(*w);
    }
  } else {
    return "unknown action '" + o.action + "'";
  }
  return "";
}

// start --mission FILE: the CRC-32 the vehicle's script report must carry; nullopt (problems
// printed) when the file does not read, does not parse or has no such mission.
std::optional<std::uint32_t> scriptToCheck(const std::string& file, int mission) {
  Diagnostics d;
  const auto script = loadMissionScript(file, d);
  const auto crc = script ? fileCrc32(file, d) : std::nullopt;
  for (const Diagnostic& e : d.all()) std::cerr << e.str() << "\n";
  if (!crc) return std::nullopt;
  if (!script->find(mission)) {
    std::cerr << file << ": no mission number " << mission << "\n";
    return std::nullopt;
  }
  return crc;
}

// The script check's verdict: a line on standard output when it matches, else a warning on
// standard error. Either way the START was acknowledged, and the exit code stays 0.
void printScriptCheck(const ScriptCheck& check, const std::string& file, double waited_s) {
  if (check.result == ScriptCheck::Result::Matches) {
    std::cout << "script check: " << describe(check, file) << "\n";
    return;
  }
  std::cerr << "starfish operator: WARNING: " << describe(check, file)
            << (check.reported ? "" : " (no report in " + formatNumber(waited_s) + " s)")
            << "; the START was acknowledged, so the exit code is still 0\n";
}

void printFrame(const OperatorLink::LinkFrame& f, bool json) {
  if (!f.received) return;
  nlohmann::json line = {{"arrival_s", toSeconds(f.at)}, {"hex", ccl::toHex(f.data)}};
  const auto decoded = ccl::toJson(f.data);
  if (const auto* frame = std::get_if<nlohmann::json>(&decoded)) line["frame"] = *frame;
  else line["problem"] = std::get<ccl::DecodeError>(decoded).str();
  if (json) std::cout << line.dump() << std::endl;
  else std::cout << formatRounded(toSeconds(f.at), 1) << " s  " << (line.contains("frame") ? line["frame"].dump() : line["problem"].dump()) << std::endl;
}

int runOperator(const OperatorOptions& o) {
  ccl::Command command;
  const bool watching = o.action == "watch";
  if (!watching) {
    if (const std::string problem = commandOf(o, command); !problem.empty()) {
      std::cerr << "starfish operator: " << problem << "\n";
      return kExitBadInput;
    }
  }
  std::optional<std::uint32_t> script_crc;
  if (!o.mission_file.empty()) {
    if (o.action != "start") {
      std::cerr << "starfish operator: --mission: only with start\n";
      return kExitBadInput;
    }
    script_crc = scriptToCheck(o.mission_file, command.mission);
    if (!script_crc) return kExitBadInput;
  }
  OperatorConfig config;
  if (!o.config.empty()) {
    Diagnostics d;
    const auto loaded = loadOperatorConfig(o.config, d);
    for (const Diagnostic& e : d.all()) std::cerr << e.str() << "\n";
    if (!loaded) return kExitBadInput;
    config = *loaded;
  }
  const std::string lcm_url = o.lcm_url.empty() ? config.lcm_url : o.lcm_url;
  const std::string chart_file = o.chart.empty() ? config.chart : o.chart;
  OperatorLink::Settings settings = OperatorLink::from(config);
  settings.retries = {o.retry_s, o.retries + 1};
  if (!chart_file.empty()) {
    Diagnostics d;
    const auto chart = Chart::load(chart_file, d);
    for (const Diagnostic& e : d.all()) std::cerr << e.str() << "\n";
    if (!chart) return kExitBadInput;
    settings.datum_lat_deg = chart->datumLatitude();
    settings.datum_lon_deg = chart->datumLongitude();
  }
  std::string lcm_error;
  const std::unique_ptr<LcmBus> lcm = openLcmBus(lcm_url, {}, lcm_error);
  if (!lcm) {
    const std::string from = !o.lcm_url.empty() ? "--lcm-url" : o.config.empty() ? "the default URL" : "the lcm_url of " + o.config;
    std::cerr << "starfish operator: " << lcm_error << " (" << from << ")\n";
    return kExitBadInput;
  }
  LcmBus& bus = *lcm;
  OperatorLink link(bus, settings);
  OperatorClock clock(bus);
  std::optional<std::string> reached;  // watch --until: the mode seen
  link.observe([&](const OperatorLink::LinkFrame& f) {
    if (watching) printFrame(f, o.json);
    if (f.received && f.problem.empty() && f.data[0] == ccl::kModeStatus && link.picture().status) {
      const std::string mode = ccl::nameOf(link.picture().status->value.mode);
      if (std::ranges::find(o.until, mode) != o.until.end()) reached = mode;
    }
  });
  installStopSignalHandlers();
  bus.start();
  std::atomic<bool>& stop = stopRequested();
  const auto wall_start = std::chrono::steady_clock::now();
  const auto wall_s = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(); };
  std::optional<int> id;
  std::optional<double> checking_since;  // start --mission: acknowledged at this wall time, the script report awaited
  int exit_code = 0;
  while (!stop.load()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    link.tick(clock.now());
    if (watching) {
      if (reached) break;
      if (o.duration_s > 0 && wall_s() >= o.duration_s) {
        if (!o.until.empty()) exit_code = 1;
        break;
      }
      continue;
    }
    // Numbering continues after the vehicle's echo, so the vehicle waits to be heard first.
    if (!id) {
      if (link.picture().status) id = link.send(command, clock.now());
      else if (wall_s() > o.wait_s) {
        std::cerr << "starfish operator: no status frame from the vehicle in " << formatNumber(o.wait_s)
                  << " s (is `starfish modem` running, on " << lcm_url << "?)\n";
        exit_code = 1;
        break;
      }
      continue;
    }
    const CommandQueue::Entry* e = link.commands().find(*id);
    if (checking_since) {
      // The report follows the echo in the vehicle's next slot; one heard since the START was
      // queued is this start's.
      const ScriptCheck check = checkScript(link.picture(), *script_crc, command.mission, e->queued);
      if (check.result == ScriptCheck::Result::NotReported && wall_s() - *checking_since < o.wait_s) continue;
      printScriptCheck(check, o.mission_file, o.wait_s);
      break;
    }
    if (e->outcome == CommandQueue::Outcome::Pending) continue;
    std::cout << "command " << e->id << " " << ccl::nameOf(e->command.code) << ": " << nameOf(e->outcome);
    if (!e->reason.empty()) std::cout << " (" << e->reason << ")";
    std::cout << " after " << e->sends << (e->sends == 1 ? " send" : " sends") << std::endl;
    exit_code = e->outcome == CommandQueue::Outcome::Acknowledged ? 0 : 1;
    if (exit_code == 0 && script_crc) {
      checking_since = wall_s();
      continue;
    }
    break;
  }
  bus.stop();
  return exit_code;
}

}  // namespace

void addOperatorCommand(CLI::App& app, Runner& run) {
  auto o = std::make_shared<OperatorOptions>();
  CLI::App* op = app.add_subcommand("operator", "the mothership's side of the acoustic link: send one command, or watch");
  op->add_option("ACTION", o->action, "start N | abort immediate|next_point|to_start|to_destination | emergency | stop | continue | "
                                      "modify INDEX X,Y,DEPTH... | watch")
      ->required()
      ->check(CLI::IsMember({"start", "abort", "emergency", "stop", "continue", "modify", "watch"}));
  op->add_option("ARGUMENTS", o->arguments, "the action's arguments");
  if (const auto data = dataDir(); !data.empty()) o->config = (data / "operator/config/mothership.xml").string();
  op->add_option("--config", o->config, "the mothership's configuration (default operator/config/mothership.xml)")
      ->check(CLI::ExistingFile);
  op->add_option("--lcm-url", o->lcm_url, "the mothership's LCM URL (default: the configuration's)")->check(NonEmpty());
  op->add_option("--chart", o->chart, "the chart whose datum turns latitude and longitude into local metres (default: the configuration's)");
  op->add_option("--retries", o->retries, "sends after the first before giving up (default 5)")->check(FiniteRange(0, 100));
  op->add_option("--retry", o->retry_s, "seconds between sends (default 28: two TDMA cycles)")->check(FiniteRange(1.0, 3600.0));
  op->add_option("--mission", o->mission_file,
                 "start: the mission script the vehicle should run; after the acknowledgement, wait (--wait) for the "
                 "vehicle's script report and warn if its CRC-32 differs (docs/acoustic.md, \"Script check\")");
  op->add_option("--wait", o->wait_s, "wall seconds to wait for the vehicle's first status, and with --mission for its script report (default 40)")->check(FiniteRange(1.0, 86400.0));
  op->add_flag("--json", o->json, "watch: one JSON object per frame");
  op->add_option("--until", o->until, "watch: stop at the first status in this vehicle mode (repeatable, e.g. surfaced)")
      ->check(CLI::IsMember({"idle", "running", "station_keeping", "aborting", "surfaced", "completed", "emergency", "fault"}));
  op->add_option("--duration", o->duration_s, "watch: stop after this many wall seconds (exit 1 with --until unmet)")
      ->check(FiniteRange(0.0, 1e9));
  op->callback([&run, o] { run = [o] { return runOperator(*o); }; });
}

}  // namespace starfish::cli
