#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <map>
#include <thread>

#include "child_process.hpp"
#include "stderr_line.hpp"
#include "commands.hpp"
#include "finite_range.hpp"
#include "common/channels.hpp"
#include "common/lcm_bus.hpp"
#include "common/numbers.hpp"
#include "common/threaded_runner.hpp"
#include "network_recorder.hpp"
#include "signals.hpp"
#include "sim/simulator_component.hpp"
#include "vehicle/components.hpp"

namespace starfish::cli {
namespace {

// A follower that has heard no SIM_CLOCK for this long (wall seconds) says what it waits for.
constexpr double kClockWaitNotice_s = 2;
constexpr std::chrono::milliseconds kListenBeforeDriving{500};  // a driver at 1 Hz or more ticks in it

struct RunnerOptions {
  std::string config;
  std::string container;   // `container` only
  std::string clock = "auto";
  double warp = 1.0;
  double duration_s = 0;   // 0 = until SIGINT/SIGTERM
  std::string lcm_url;     // overrides the configuration's
  int respawn_limit = 3;          // launch: respawns of one container allowed within the window
  double respawn_window_s = 60;   // wall seconds
  bool log = false;               // launch --log [STEM]: record the vehicle's network
  std::string log_stem;           // empty: NetworkRecorder's default
};

std::optional<VehicleConfig> loadConfigOrReport(const RunnerOptions& options) {
  Diagnostics diagnostics;
  auto config = loadVehicleConfig(options.config, diagnostics);
  for (const Diagnostic& d : diagnostics.all()) StderrLine() << d.str() << "\n";
  if (config && !options.lcm_url.empty()) config->lcm_url = options.lcm_url;
  return config;
}

// The configured containers (or just `only`) built on `bus`; nullopt, with the components' own
// FILE:LINE findings printed, when any is wrong.
std::optional<std::vector<std::unique_ptr<Container>>> buildOrReport(const VehicleConfig& config, MessageBus& bus,
                                                                     const std::string& only) {
  ComponentRegistry registry;
  registerVehicleComponents(registry);
  sim::registerSimComponents(registry);
  Diagnostics diagnostics;
  auto containers = registry.build(config, bus, diagnostics, only);
  for (const Diagnostic& d : diagnostics.all()) StderrLine() << d.str() << "\n";
  if (diagnostics.hasErrors()) return std::nullopt;
  return containers;
}

// The bus on the run's URL; nullptr, with one line naming where the URL came from, when LCM
// refuses it.
std::unique_ptr<LcmBus> openBusOrReport(const std::string& command, const RunnerOptions& options, const VehicleConfig& config,
                                        const LcmBusOptions& bus_options = {}) {
  std::string error;
  auto bus = openLcmBus(config.lcm_url, bus_options, error);
  if (!bus)
    StderrLine() << "starfish " << command << ": " << error << " ("
              << (options.lcm_url.empty() ? "the lcm_url of " + options.config : std::string("--lcm-url")) << ")\n";
  return bus;
}

// "pilot (Captain, Navigator) at 10 Hz": what a container runs, for the start-up lines.
std::string describeContainer(const ContainerConfig& container) {
  std::string components;
  for (const ComponentConfig& c : container.components) components += (components.empty() ? "" : ", ") + c.name;
  return container.name + " (" + components + ") at " + formatNumber(container.rate_hz) + " Hz" +
         (container.drives_clock ? ", driving the clock" : "");
}

// Runs the configured containers (or just one) as threads of this process on one LcmBus.
int runContainers(const RunnerOptions& options, const std::string& only) {
  const std::string command = only.empty() ? "vehicle" : "container";
  // What a vehicle does is what an operator watches: its state changes show without -v.
  if (spdlog::get_level() > spdlog::level::info) spdlog::set_level(spdlog::level::info);
  auto config = loadConfigOrReport(options);
  if (!config) return kExitBadInput;
  // STARFISH_LCM_LANES=1 puts sensor, sonar and clock traffic on lanes of their own
  // (common/lcm_bus.hpp), so a process only receives the lanes it subscribes to. Off by default:
  // measured on a loaded 2-core machine, the extra LCM receive threads cost the pilot more than the
  // datagrams saved (docs/bus-performance.md).
  LcmBusOptions bus_options;
  if (const char* lanes = std::getenv("STARFISH_LCM_LANES"); lanes && std::string(lanes) == "1")
    bus_options.lane_of = stackLanes(config->channel_prefix);
  const std::unique_ptr<LcmBus> opened = openBusOrReport(command, options, *config, bus_options);
  if (!opened) return kExitBadInput;
  LcmBus& bus = *opened;
  auto built = buildOrReport(*config, bus, only);
  if (!built) return kExitBadInput;
  auto& containers = *built;
  // One container per process (under launch): RESTART means a new process.
  if (!only.empty())
    for (auto& c : containers) c->setRestartBy(Container::RestartBy::NewProcess);

  // Containers that drive the clock tick on wall time; the rest follow their SIM_CLOCK.
  const bool follow_sim = options.clock == "sim" || (options.clock == "auto" && config->hasClockDriver());
  WallClock wall(options.warp);
  const auto drives = [&](const auto& c) { return config->findContainer(c->name())->drives_clock; };
  const bool drives_here = std::any_of(containers.begin(), containers.end(), drives);
  const bool any_follower = !std::all_of(containers.begin(), containers.end(), drives);
  // A process that drives the clock follows its own ticks only, and hears any other clock on the
  // network; one that follows takes the first source it hears.
  const std::string clock_channel = Channels(config->channel_prefix)(channel::kSimClock);
  std::unique_ptr<SimClockFollower> sim_clock;
  if ((follow_sim && any_follower) || drives_here)
    sim_clock = std::make_unique<SimClockFollower>(bus, clock_channel, drives_here ? processClockSource() : "");
  const bool followers_on_sim = sim_clock && follow_sim && any_follower;
  installStopSignalHandlers();
  bus.start();
  std::vector<ClockedMember> members;
  for (auto& c : containers)
    members.push_back({c.get(), followers_on_sim && !drives(c) ? static_cast<Clock*>(sim_clock.get()) : &wall});
  for (const ContainerConfig& c : config->containers)
    if (only.empty() || c.name == only) spdlog::info("starfish {}: container {}", command, describeContainer(c));
  spdlog::info("starfish {}: {} as pid {} on {}, {} time", command,
               only.empty() ? std::to_string(containers.size()) + " containers" : "one container", getpid(), config->lcm_url,
               followers_on_sim ? "the simulator's" : "wall");
  // Followers only, on a clock that has not come: the wait is said, and --duration counts in
  // wall time until it comes, so a missing simulator does not hold the run for ever.
  const bool waits_for_clock = followers_on_sim && !drives_here;
  // A driver's --duration is the time it has published, not the wall time times the warp: its
  // last tick can come after the wall clock's end (a busy machine), and the followers, which end
  // on the ticks they hear, would otherwise wait for one that never comes.
  Clock& run_clock = sim_clock ? static_cast<Clock&>(*sim_clock) : wall;
  std::atomic<bool>& stop = stopRequested();
  bool restart = false, ran_its_duration = false, no_clock = false;
  std::string other_clock;
  // Of two drivers on one network the newcomer, the one that began later, stops and the run
  // already going is left alone, whichever hears the other first. It listens before it ticks, so
  // that the run going on mostly never hears a tick of the newcomer's.
  for (const auto listen_until = std::chrono::steady_clock::now() + kListenBeforeDriving;
       drives_here && other_clock.empty() && std::chrono::steady_clock::now() < listen_until;
       std::this_thread::sleep_for(std::chrono::milliseconds(20)))
    other_clock = sim_clock->elderSource();
  if (other_clock.empty()) {
    auto threads = startThreaded(members, stop);
    const TimeUs end = options.duration_s > 0 ? fromSeconds(options.duration_s) : 0;
    const auto started = std::chrono::steady_clock::now();
    bool told_waiting = false;
    while (!stop.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      const TimeUs now = run_clock.now();
      const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      if (waits_for_clock && now < 0) {
        if (!told_waiting && wall_s >= kClockWaitNotice_s) {
          told_waiting = true;
          spdlog::warn("starfish {}: waiting for {} on {}: no simulator is driving the clock{}", command, clock_channel,
                       config->lcm_url, end > 0 ? " (--duration counts in wall time until it comes)" : "");
        }
        if (end > 0 && wall_s >= options.duration_s) no_clock = true, stop.store(true);
      } else if (end > 0 && now >= end) {
        ran_its_duration = true, stop.store(true);
      }
      // Also drains the follower's inbox of the ticks this process publishes itself.
      if (drives_here && other_clock.empty()) {
        other_clock = sim_clock->elderSource();
        if (!other_clock.empty()) stop.store(true);
      }
      for (const auto& c : containers) restart |= c->processRestartRequested();
      if (restart) stop.store(true);
    }
  }
  bus.stop();
  // "NAME: bus in_process=... lane0{...} ...", read by bench/multiprocess_bench.cpp, which sets
  // STARFISH_BUS_STATS to see it without --verbose.
  spdlog::log(std::getenv("STARFISH_BUS_STATS") ? spdlog::level::warn : spdlog::level::info, "{}: bus {}",
              only.empty() ? config->name : only, bus.stats().str());
  if (!other_clock.empty()) {
    StderrLine() << "starfish " << command << ": " << clock_channel << " on " << config->lcm_url << " also comes from '" << other_clock
              << "', another clock source: two vehicles on one network share every channel (give each its own --lcm-url or "
                 "channel_prefix); stopped\n";
    return 1;
  }
  if (no_clock) {
    StderrLine() << "starfish " << command << ": no " << clock_channel << " came on " << config->lcm_url << " in the "
              << formatNumber(options.duration_s) << " s of --duration (wall time): nothing ran\n";
    return 1;
  }
  if (restart) {
    spdlog::warn("{}: a component was ordered to RESTART: exiting for a new process", only);
    return kExitRestart;
  }
  spdlog::info("{}: stopped cleanly", only.empty() ? config->name : only);
  return !only.empty() && !ran_its_duration ? kExitStoppedBySignal : 0;
}

std::vector<std::string> childArguments(const RunnerOptions& options, const std::string& container) {
  std::vector<std::string> args{"starfish", "container", "--config", options.config, "--name", container,
                                "--clock", options.clock, "--warp", std::to_string(options.warp)};
  if (options.duration_s > 0) args.insert(args.end(), {"--duration", std::to_string(options.duration_s)});
  if (!options.lcm_url.empty()) args.insert(args.end(), {"--lcm-url", options.lcm_url});
  return args;
}

// The process supervisor (thesis 3.3.1 leaves a dead Captain to no one): every container is a
// process of its own. One that exits for a RESTART of one of its components starts again; one
// that dies, or exits when it was not asked to, is respawned, at most respawn_limit times in
// respawn_window_s, and launch stops everything and exits 1 when one needs more. SIGINT/SIGTERM
// stop them all; exit 0 then. docs/component-model.md.
int runLaunch(const RunnerOptions& options) {
  auto config = loadConfigOrReport(options);
  if (!config) return kExitBadInput;
  // What the children would find wrong, found once here: a bad component setting or URL is the
  // configuration's error (exit 2), not a container to respawn.
  {
    InMemoryBus scratch;
    if (!buildOrReport(*config, scratch, "")) return kExitBadInput;
    if (!openBusOrReport("launch", options, *config)) return kExitBadInput;
  }
  installStopSignalHandlers();
  // The recorder first, so that the log holds the whole run.
  std::unique_ptr<NetworkRecorder> recorder;
  if (options.log) {
    if (std::getenv("STARFISH_LCM_LANES"))
      StderrLine() << "starfish launch: --log records " << config->lcm_url << " only, not the other lanes STARFISH_LCM_LANES opens\n";
    try {
      recorder = std::make_unique<NetworkRecorder>(config->lcm_url, options.log_stem, "vehicle");
    } catch (const NetworkRecorder::BadStem& e) {
      StderrLine() << "starfish launch: " << e.what() << "\n";
      return kExitBadInput;
    } catch (const std::exception& e) {
      StderrLine() << "starfish launch: " << e.what() << "\n";
      return 1;
    }
    StderrLine() << "starfish launch: " << recorder->description() << "\n";
  }
  std::map<pid_t, std::string> children;
  std::map<std::string, std::vector<std::chrono::steady_clock::time_point>> respawns;
  const auto start = [&](const std::string& name) {
    std::string error;
    const pid_t pid = spawnChild({"/proc/self/exe", childArguments(options, name), {}, false, "", ""}, error);
    if (pid > 0) children[pid] = name;
    else StderrLine() << "starfish launch: cannot start container " << name << ": " << error << "\n";
    return pid;
  };
  for (const ContainerConfig& c : config->containers) {
    if (start(c.name) < 0) {
      stopRequested().store(true);
      break;
    }
  }
  for (const auto& [pid, name] : children)
    StderrLine() << "starfish launch: container " << name << " started, pid " << pid << ": "
              << describeContainer(*config->findContainer(name)) << "\n";
  StderrLine() << "starfish launch: " << children.size() << " containers on " << config->lcm_url << " (launch pid " << getpid() << ")\n";
  bool forwarded = false, logger_died = false;
  int exit_code = 0;
  while (!children.empty()) {
    if (stopRequested().load() && !forwarded) {
      for (const auto& [pid, name] : children) kill(pid, SIGTERM);
      forwarded = true;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    if (recorder && recorder->reaped(pid, status)) {
      if (!stopRequested().load()) {
        logger_died = true;
        StderrLine() << "starfish launch: " << recorder->description() << " " << howEnded(status) << ": stopping every container\n";
        exit_code = 1;
        stopRequested().store(true);
      }
      continue;
    }
    const std::string name = children[pid];
    children.erase(pid);
    if (stopRequested().load()) continue;  // stopping: every exit is expected
    const bool restart = WIFEXITED(status) && WEXITSTATUS(status) == kExitRestart;
    // Exit 0 is a container that ran the --duration it was given, the end of the run; without
    // one, or any other end, is an exit launch did not ask for.
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && options.duration_s > 0) {
      StderrLine() << "starfish launch: container " << name << " (pid " << pid << ") ran its --duration\n";
      continue;
    }
    std::string why = "restarts (RESTART of one of its components)";
    if (!restart) {
      auto& times = respawns[name];
      const auto now = std::chrono::steady_clock::now();
      std::erase_if(times, [&](auto t) { return std::chrono::duration<double>(now - t).count() > options.respawn_window_s; });
      if (static_cast<int>(times.size()) >= options.respawn_limit) {
        StderrLine() << "starfish launch: container " << name << " (pid " << pid << ") " << howEnded(status) << ", its respawn budget ("
                  << options.respawn_limit << " in " << formatNumber(options.respawn_window_s) << " s) spent: stopping every container\n";
        exit_code = 1;
        stopRequested().store(true);
        continue;
      }
      times.push_back(now);
      why = "(pid " + std::to_string(pid) + ") " + howEnded(status) + ": respawned (" + std::to_string(times.size()) + " of " +
            std::to_string(options.respawn_limit) + " in " + formatNumber(options.respawn_window_s) + " s)";
    }
    if (const pid_t again = start(name); again > 0) {
      StderrLine() << "starfish launch: container " << name << " " << why << ", pid " << again << "\n";
    } else {
      StderrLine() << "starfish launch: stopping every container\n";
      exit_code = 1;
      stopRequested().store(true);
    }
  }
  // Every container has gone: the log now holds all they sent.
  if (recorder) {
    const std::string problem = recorder->stop();
    if (!problem.empty() && !logger_died) StderrLine() << "starfish launch: " << problem << "\n";
    const std::string cut = recorder->keepWholeEvents();
    if (!cut.empty()) StderrLine() << "starfish launch: " << cut << "\n";
    if (problem.empty() && cut.empty()) StderrLine() << "starfish launch: recorded " << recorder->file() << "\n";
    else exit_code = 1;
  }
  return exit_code;
}

void addCommonOptions(CLI::App* command, RunnerOptions& options) {
  command->add_option("--config", options.config, "vehicle configuration (XML)")->required()->check(CLI::ExistingFile);
  command->add_option("--clock", options.clock,
                      "wall time, the simulator's SIM_CLOCK, or auto (SIM_CLOCK when a container drives the clock)")
      ->check(CLI::IsMember({"auto", "wall", "sim"}));
  command->add_option("--warp", options.warp, "wall clock speed-up")->check(FiniteRange(0.001, 1e6));
  command->add_option("--duration", options.duration_s, "stop after this many clock seconds (0 = on SIGINT/SIGTERM)")
      ->check(FiniteRange(0.0, 1e9));
  command->add_option("--lcm-url", options.lcm_url, "LCM URL, overrides the configuration")->check(NonEmpty());
}

}  // namespace

void addRunnerCommands(CLI::App& app, Runner& run) {
  auto options = std::make_shared<RunnerOptions>();
  CLI::App* vehicle = app.add_subcommand("vehicle", "run every configured container as threads of one process");
  addCommonOptions(vehicle, *options);
  vehicle->callback([&run, options] { run = [options] { return runContainers(*options, ""); }; });

  CLI::App* container = app.add_subcommand("container", "run one configured container (used by launch)");
  addCommonOptions(container, *options);
  container->add_option("--name", options->container, "container name")->required();
  container->callback([&run, options] { run = [options] { return runContainers(*options, options->container); }; });

  CLI::App* launch = app.add_subcommand("launch", "start every configured container as its own process, and respawn any that dies");
  addCommonOptions(launch, *options);
  launch->add_option("--respawn-limit", options->respawn_limit, "respawns of one container allowed within the window (default 3)")
      ->check(FiniteRange(0, 1000));
  launch->add_option("--respawn-window", options->respawn_window_s, "the respawn window, wall seconds (default 60)")
      ->check(FiniteRange(1.0, 86400.0));
  CLI::Option* log = launch->add_option("--log", options->log_stem,
                     "record the vehicle's network with lcm-logger to STEM-vehicle.lcm (default stem logs/YYYYMMDD-HHMMSS, UTC)")
      ->expected(0, 1);
  launch->callback([&run, options, log] {
    options->log = log->count() > 0;
    run = [options] { return runLaunch(*options); };
  });
}

}  // namespace starfish::cli
