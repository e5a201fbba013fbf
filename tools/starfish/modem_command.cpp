#include <spdlog/spdlog.h>

#include <chrono>
#include <iostream>
#include <thread>

#include "commands.hpp"
#include "stderr_line.hpp"
#include "finite_range.hpp"
#include "data_dir.hpp"
#include "common/clock.hpp"
#include "common/lcm_bus.hpp"
#include "common/operator_config.hpp"
#include "common/vehicle_config.hpp"
#include "link_options.hpp"
#include "network_recorder.hpp"
#include "signals.hpp"
#include "sim/mothership_clock.hpp"

namespace starfish::cli {
namespace {

struct ModemOptions {
  std::string config, operator_config, vehicle_url, mothership_url;  // the URLs override the configurations'

  LinkOptions link;
  std::uint64_t seed = 1;
  double duration_s = 0;
  bool log = false;      // --log [STEM]: record the mothership's network
  std::string log_stem;  // empty: NetworkRecorder's default
};

// `starfish modem`: the two acoustic modems of the simulation as one process between the vehicle's
// LCM network and the mothership's (docs/acoustic.md). In sim time when the vehicle's simulator
// drives the clock, which it passes on to the mothership's network as MOTHERSHIP_SIM_CLOCK.
int runModem(const ModemOptions& o) {
  Diagnostics diagnostics;
  auto config = loadVehicleConfig(o.config, diagnostics);
  for (const Diagnostic& d : diagnostics.all()) StderrLine() << d.str() << "\n";
  if (!config) return kExitBadInput;
  OperatorConfig mothership_config;
  if (!o.operator_config.empty()) {
    const auto loaded = loadOperatorConfig(o.operator_config, diagnostics);
    for (const Diagnostic& d : diagnostics.all()) StderrLine() << d.str() << "\n";
    if (!loaded) return kExitBadInput;
    mothership_config = *loaded;
  }
  sim::AcousticModems::Settings settings;
  settings.mothership_address = mothership_config.modem_address;
  settings.mothership_x = mothership_config.x;
  settings.mothership_y = mothership_config.y;
  bool mothership_given = false;
  if (const std::string problem = applyLinkOptions(o.link, settings, mothership_given); !problem.empty()) {
    StderrLine() << "starfish modem: " << problem << "\n";
    return kExitBadInput;
  }
  settings.vehicle_address = config->modem_address;
  settings.seed = o.seed;
  if (mothership_config.vehicle_address != config->modem_address) {
    StderrLine() << "starfish modem: " << o.operator_config << " names vehicle address " << mothership_config.vehicle_address
              << ", but " << o.config << " has modem_address " << config->modem_address << "\n";
    return kExitBadInput;
  }
  const std::string vehicle_url = o.vehicle_url.empty() ? config->lcm_url : o.vehicle_url;
  const std::string mothership_url = o.mothership_url.empty() ? mothership_config.lcm_url : o.mothership_url;
  if (networkOf(vehicle_url) == networkOf(mothership_url)) {
    StderrLine() << "starfish modem: the vehicle's and the mothership's networks must differ (both " << networkOf(vehicle_url) << ")\n";
    return kExitBadInput;
  }
  // The recorder first, so that the log holds the whole run.
  std::unique_ptr<NetworkRecorder> recorder;
  if (o.log) {
    try {
      recorder = std::make_unique<NetworkRecorder>(mothership_url, o.log_stem, "mothership");
    } catch (const NetworkRecorder::BadStem& e) {
      StderrLine() << "starfish modem: " << e.what() << "\n";
      return kExitBadInput;
    } catch (const std::exception& e) {
      StderrLine() << "starfish modem: " << e.what() << "\n";
      return 1;
    }
    spdlog::info("modem: {}", recorder->description());
  }
  std::string error;
  std::unique_ptr<LcmBus> vehicle_bus = openLcmBus(vehicle_url, {}, error);
  if (!vehicle_bus) {
    StderrLine() << "starfish modem: " << error << " (" << (o.vehicle_url.empty() ? "the lcm_url of " + o.config : "--vehicle-url") << ")\n";
    return kExitBadInput;
  }
  std::unique_ptr<LcmBus> mothership_bus = openLcmBus(mothership_url, {}, error);
  if (!mothership_bus) {
    StderrLine() << "starfish modem: " << error << " ("
              << (o.mothership_url.empty() ? "the lcm_url of " + o.operator_config : "--mothership-url") << ")\n";
    return kExitBadInput;
  }
  LcmBus& vehicle = *vehicle_bus;
  LcmBus& mothership = *mothership_bus;
  const Channels channels(config->channel_prefix);
  sim::AcousticModems modems(vehicle, channels, mothership, settings);
  const bool follow_sim = config->hasClockDriver();
  SimClockFollower sim_clock(vehicle, channels(channel::kSimClock));
  sim::MothershipClock mothership_clock(mothership);
  WallClock wall;
  installStopSignalHandlers();
  vehicle.start();
  mothership.start();
  spdlog::info("modem: vehicle {} (address {}), mothership {} (address {}), {} link, {} time", vehicle_url,
               settings.vehicle_address, mothership_url, settings.mothership_address, o.link.link,
               follow_sim ? "the simulator's" : "wall");
  std::atomic<bool>& stop = stopRequested();
  TimeUs last = -1, first = -1;
  const auto started = std::chrono::steady_clock::now();
  bool told_waiting = false;
  int exit_code = 0;
  while (!stop.load()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (const auto end = recorder ? recorder->died() : std::nullopt) {
      StderrLine() << "starfish modem: " << recorder->description() << " " << *end << ": stopping\n";
      if (const std::string cut = recorder->keepWholeEvents(); !cut.empty()) StderrLine() << "starfish modem: " << cut << "\n";
      exit_code = 1;
      recorder.reset();
      break;
    }
    const TimeUs now = follow_sim ? sim_clock.now() : wall.now();
    if (now < 0 && !told_waiting && std::chrono::steady_clock::now() - started > std::chrono::seconds(2)) {
      told_waiting = true;
      spdlog::warn("modem: waiting for the simulator's {} on {}", channels(channel::kSimClock), vehicle_url);
    }
    if (now <= last) continue;  // no SIM_CLOCK yet, or not moved on
    if (first < 0) first = now;
    last = now;
    modems.tick(now);
    if (follow_sim) mothership_clock.tick(now);
    if (o.duration_s > 0 && now - first >= fromSeconds(o.duration_s)) break;
  }
  vehicle.stop();
  mothership.stop();
  const auto up = modems.toMothership(), down = modems.toVehicle();
  std::cout << "modem: to the mothership " << up.received << "/" << up.sent << " frames (" << up.lost << " lost), to the vehicle "
            << down.received << "/" << down.sent << " (" << down.lost << " lost)\n";
  if (recorder) {
    const std::string problem = recorder->stop();
    if (!problem.empty()) StderrLine() << "starfish modem: " << problem << "\n";
    const std::string cut = recorder->keepWholeEvents();
    if (!cut.empty()) StderrLine() << "starfish modem: " << cut << "\n";
    if (!problem.empty() || !cut.empty()) return 1;
    std::cout << "modem: recorded " << recorder->file() << "\n";
  }
  return exit_code;
}

}  // namespace

void addModemCommand(CLI::App& app, Runner& run) {
  auto o = std::make_shared<ModemOptions>();
  if (const auto data = dataDir(); !data.empty()) o->config = (data / "vehicle/config/starfish-sim.xml").string();
  CLI::App* modem = app.add_subcommand("modem", "the simulated acoustic modems between the vehicle's LCM network and the mothership's");
  modem->add_option("--config", o->config, "vehicle configuration (its LCM URL, modem address, clock)")->check(CLI::ExistingFile);
  modem->add_option("--vehicle-url", o->vehicle_url, "the vehicle's LCM URL (default: the configuration's)")->check(NonEmpty());
  if (const auto data = dataDir(); !data.empty())
    o->operator_config = (data / "operator/config/mothership.xml").string();
  modem->add_option("--operator-config", o->operator_config,
                    "the mothership's configuration: its LCM URL, modem address, position (default operator/config/mothership.xml)")
      ->check(CLI::ExistingFile);
  modem->add_option("--mothership-url", o->mothership_url, "the mothership's LCM URL (default: the operator configuration's)")->check(NonEmpty());
  addLinkOptions(*modem, o->link);
  modem->add_option("--seed", o->seed, "random seed of the channel (frame losses)");
  modem->add_option("--duration", o->duration_s, "stop after this many clock seconds from the first (0 = on SIGINT/SIGTERM)")->check(FiniteRange(0.0, 1e9));
  CLI::Option* log = modem->add_option("--log", o->log_stem,
                                       "record the mothership's network with lcm-logger to STEM-mothership.lcm "
                                       "(default stem logs/YYYYMMDD-HHMMSS, UTC)")
                          ->expected(0, 1);
  modem->callback([&run, o, log] {
    o->log = log->count() > 0;
    run = [o] { return runModem(*o); };
  });
}

}  // namespace starfish::cli
