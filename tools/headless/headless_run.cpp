#include "headless_run.hpp"

#include <chrono>
#include <filesystem>
#include <limits>
#include <thread>

#include "common/component_registry.hpp"
#include "common/lcm_bridge.hpp"
#include "common/log_recorder.hpp"
#include "common/mission_script.hpp"
#include "common/numbers.hpp"
#include "common/scheduler.hpp"
#include "mortal_container.hpp"
#include "operator/backend/operator_link.hpp"
#include "run_folder.hpp"
#include "sim/mothership_clock.hpp"
#include "sim/simulator_component.hpp"
#include "vehicle/components.hpp"

namespace starfish {
namespace {

constexpr TimeUs kDefaultStart = 2 * kMicrosPerSecond;  // every component is in STANDBY by then

using Code = ccl::Command::Code;
struct CommandName {
  const char* name;
  Code code;
};
constexpr CommandName kCommands[] = {
    {"start", Code::Start},
    {"continue", Code::Continue},
    {"stop", Code::Stop},
    {"abort", Code::AbortImmediate},
    {"abort_immediate", Code::AbortImmediate},
    {"abort_next_point", Code::AbortNextPoint},
    {"abort_to_start", Code::AbortToStart},
    {"abort_to_destination", Code::AbortToDestination},
    {"emergency", Code::Emergency},
    {"modify_path", Code::ModifyPath},
};

// The component type that acts on an operator command (docs/captain.md): EMERGENCY is the
// Safety_Officer's, every other the Captain's; both hear it through the Signalling_Officer.
const char* handlerOf(Code code) { return code == Code::Emergency ? "Safety_Officer" : "Captain"; }

// The operator at the mothership: hands each command to the operator link at its time; the link
// numbers it, sends it over the modem and repeats it until the vehicle acknowledges it.
class OperatorScript final : public Tickable {
 public:
  OperatorScript(OperatorLink& link, std::vector<TimedCommand> commands) : link_(link), commands_(std::move(commands)) {
    std::stable_sort(commands_.begin(), commands_.end(), [](const TimedCommand& a, const TimedCommand& b) { return a.at < b.at; });
  }
  void tick(TimeUs now) override {
    for (; next_ < commands_.size() && commands_[next_].at <= now; ++next_) link_.send(commands_[next_].command, now);
  }
  TimeUs period() const override { return 100'000; }
  const std::string& name() const override { return name_; }
  // Every command handed over and answered (or given up on).
  bool finished() const { return next_ >= commands_.size() && link_.commands().idle(); }

 private:
  OperatorLink& link_;
  std::vector<TimedCommand> commands_;
  std::size_t next_ = 0;  // commands_ is in time order; everything before next_ was handed over
  std::string name_ = "operator";
};

constexpr double kAfloatDepthM = 0.5;

// modify_path:INDEX:X,Y,DEPTH[;X,Y,DEPTH]... (CCL MODIFY_PATH: at most four points).
bool parseModifyPath(const std::string& text, const std::string& spec, ccl::Command& command, std::string& error) {
  const auto colon = spec.find(':');
  const auto index = parseInteger(spec.substr(0, colon));
  if (colon == std::string::npos || !index || *index < 0 || *index > 255) {
    error = "command '" + text + "': expected modify_path:INDEX:X,Y,DEPTH[;X,Y,DEPTH]...@SECONDS with INDEX a leg 0..255";
    return false;
  }
  command.first_index = static_cast<int>(*index);
  std::vector<std::string> points = sim::splitList(spec.substr(colon + 1), ';');
  if (points.empty()) points.emplace_back();  // no point at all is a malformed one
  for (const std::string& point : points) {
    const std::optional<ccl::Waypoint> waypoint = parseWaypoint(point);
    if (!waypoint || waypoint->depth < 0) {
      error = "command '" + text + "': point '" + point + "' is not X,Y,DEPTH (finite numbers, DEPTH not negative)";
      return false;
    }
    if (command.waypoints.size() == 4) {
      error = "command '" + text + "': MODIFY_PATH carries at most 4 points";
      return false;
    }
    if (!ccl::fitsSlot(*waypoint)) {
      error = "command '" + text + "': point '" + point + "': " + ccl::kSlotProblem;
      return false;
    }
    command.waypoints.push_back(*waypoint);
  }
  return true;
}
}  // namespace

std::optional<ccl::Waypoint> parseWaypoint(const std::string& text) {
  const std::vector<std::string> fields = sim::splitList(text, ',');
  if (fields.size() != 3) return std::nullopt;
  const auto x = parseReal(fields[0]), y = parseReal(fields[1]), depth = parseReal(fields[2]);
  if (!x || !y || !depth) return std::nullopt;
  return ccl::Waypoint{*x, *y, *depth};
}

std::optional<TimedCommand> parseTimedCommand(const std::string& text, int default_mission, std::string& error) {
  const auto at = text.find('@');
  std::string names;
  for (const auto& c : kCommands) names += std::string(names.empty() ? "" : ", ") + c.name;
  if (at == std::string::npos) {
    error = "command '" + text + "': expected NAME@SECONDS with NAME one of " + names;
    return std::nullopt;
  }
  std::string name = text.substr(0, at);
  int mission = default_mission;
  TimedCommand modify;
  if (name == "modify_path" || name.starts_with("modify_path:")) {
    // Without its leg and points there is nothing to send: the usage, not a command never sent.
    if (!parseModifyPath(text, name == "modify_path" ? "" : name.substr(12), modify.command, error)) return std::nullopt;
    name = "modify_path";
  } else if (auto colon = name.find(':'); colon != std::string::npos) {
    const auto number = parseInteger(name.substr(colon + 1));
    if (!number || *number < 1 || *number > 255) {
      error = "command '" + text + "': the mission number must be 1..255";
      return std::nullopt;
    }
    mission = static_cast<int>(*number);
    name = name.substr(0, colon);
  }
  const auto parsed = parseReal(text.substr(at + 1));
  const double seconds = parsed.value_or(-1);
  if (!parsed || seconds < 0 || seconds > 1e7) {
    error = "command '" + text + "': the time must be 0 to 10000000 seconds";
    return std::nullopt;
  }
  for (const auto& c : kCommands) {
    if (name != c.name) continue;
    TimedCommand timed = modify;
    timed.at = fromSeconds(seconds);
    timed.command.code = c.code;
    timed.command.mission = c.code == Code::Start ? mission : 0;
    return timed;
  }
  error = "command '" + text + "': unknown command '" + name + "' (one of " + names + ")";
  return std::nullopt;
}

std::optional<HeadlessResult> runHeadless(const HeadlessOptions& options, Diagnostics& errors) {
  const bool outside_operator = !options.mothership_url.empty();
  if (outside_operator && !options.commands.empty()) {
    errors.error("--command", 0, "not with --mothership-url: the operator on that network sends the commands");
    return std::nullopt;
  }
  // Lockstep at full speed, a mission takes seconds: no operator outside could follow it.
  if (outside_operator && options.warp <= 0) {
    errors.error("--mothership-url", 0, "needs --warp X or --realtime, so that an operator can follow the run");
    return std::nullopt;
  }
  auto script = loadMissionScript(options.mission_file, errors);
  if (!script) return std::nullopt;
  const Mission* mission = script->find(options.mission);
  if (!mission) {
    errors.error(options.mission_file, 0, "no mission number " + std::to_string(options.mission) + " in the script");
    return std::nullopt;
  }
  auto config = loadVehicleConfig(options.config_file, errors);
  if (!config) return std::nullopt;
  // `starfish sim` brings its own simulator, lockstep: a second one in the configuration would
  // fly another vehicle beside it.
  for (const ContainerConfig& container : config->containers)
    for (const ComponentConfig& component : container.components)
      if (component.type == "Simulator") {
        errors.error(options.config_file, component.line,
                     "container '" + container.name + "' runs a Simulator: this is a configuration for `starfish vehicle` "
                     "or `launch` with the simulator; starfish sim runs its own, so pass the plain vehicle configuration "
                     "(vehicle/config/starfish.xml)");
        return std::nullopt;
      }
  for (const auto& [name, value] : options.limits)
    for (const LimitField& f : limitFields())
      if (name == f.name) config->limits.*f.field = value;
  sim::SimSettings settings;
  // The sea the simulator flies in: the world chart when given, else the chart the vehicle knows.
  const std::string& world = options.world_chart_file.empty() ? options.chart_file : options.world_chart_file;
  if (!world.empty()) {
    auto chart = Chart::load(world, errors);
    if (!chart) return std::nullopt;
    settings.chart = std::move(*chart);
  } else {
    settings.chart = Chart::flat(options.seabed_depth_m);
  }
  // A target off the chart would lie on no seabed the simulator knows.
  for (const sim::SeabedTarget& t : options.targets)
    if (t.x < settings.chart.originX() || t.x > settings.chart.maxX() || t.y < settings.chart.originY() ||
        t.y > settings.chart.maxY()) {
      errors.error(world.empty() ? "--target" : world, 0,
                   "target " + formatNumber(t.x) + "," + formatNumber(t.y) + " is off the chart (x " +
                       formatNumber(settings.chart.originX()) + ".." + formatNumber(settings.chart.maxX()) + ", y " +
                       formatNumber(settings.chart.originY()) + ".." + formatNumber(settings.chart.maxY()) + ")");
      return std::nullopt;
    }
  // What the vehicle knows is known here too: a leg beyond its limits or off its chart is bad
  // input, refused before the run as `mission check` does, not a planner's abort at START.
  MissionSurroundings surroundings;
  surroundings.maximum_speed_m_s = config->limits.maximum_speed_m_s;
  surroundings.maximum_depth_m = config->limits.maximum_depth_m;
  std::optional<Chart> known = options.chart_file.empty() ? Chart::flat(options.seabed_depth_m) : Chart::load(options.chart_file, errors);
  if (!known) return std::nullopt;
  surroundings.chart = MissionSurroundings::Extent{known->originX(), known->maxX(), known->originY(), known->maxY(),
                                                   options.chart_file.empty() ? "the flat seabed" : "the chart " + options.chart_file};
  checkMissionWithin(*mission, surroundings, options.mission_file, errors);
  if (errors.hasErrors()) return std::nullopt;
  // What the vehicle knows: the Task_Planner plans on it and the Chart_Checker marks what it lacks.
  for (const char* type : {"Task_Planner", "Chart_Checker", "Safety_Officer", "Signalling_Officer"})
    if (ComponentConfig* component = config->findComponentOfType(type)) {
      component->settings.set("chart", options.chart_file.empty() ? "" : std::filesystem::absolute(options.chart_file).string());
      component->settings.set("seabed_depth", std::to_string(options.seabed_depth_m));
    }
  if (ComponentConfig* planner = config->findComponentOfType("Task_Planner")) {
    planner->settings.set("planner", options.planner);
    planner->settings.set("mission_script", std::filesystem::absolute(options.mission_file).string());
    planner->settings.set("seed", std::to_string(options.seed));
  }
  // The launch position, as an operator would enter it: a vehicle started submerged has no GPS.
  if (ComponentConfig* navigator = config->findComponentOfType("Navigator")) {
    navigator->settings.set("initial_x", std::to_string(options.start.x));
    navigator->settings.set("initial_y", std::to_string(options.start.y));
    navigator->settings.set("initial_error_m", "2");
  }
  if (ComponentConfig* executor = config->findComponentOfType("Path_Executor")) {
    executor->settings.set("navigation", options.navigation);
    if (!options.avoidance.empty()) executor->settings.set("avoidance", options.avoidance);
  }
  settings.current = options.current;
  settings.obstacles = options.obstacles;
  settings.targets = options.targets;
  settings.payloads = sim::payloadSensorsOf(*config);
  settings.start = options.start;
  settings.faults = options.faults;
  settings.seed = options.seed;
  settings.max_fin_deg = config->limits.maximum_fin_deg;
  // ODE must never start with the hull inside the seabed, the land or an obstacle.
  if (const std::string problem = sim::startPoseProblem(settings); !problem.empty()) {
    errors.error(problem.starts_with("obstacle") ? "--obstacle" : "--start", 0, problem);
    return std::nullopt;
  }

  // Only the modem carries anything between the vehicle's network and the mothership's: the
  // operator's commands reach the Captain through CCL frames and the Signalling_Officer alone.
  ComponentConfig* signalling = config->findComponentOfType("Signalling_Officer");
  if (!signalling) {
    errors.error(options.config_file, 0, "no Signalling_Officer: the operator's commands could not reach the vehicle");
    return std::nullopt;
  }
  // The command window survives the Signalling_Officer's restarts within this run, and no other.
  const RunFolder run_folder;
  signalling->settings.set("command_window_file", (run_folder.path() / "command-window").string());

  InMemoryBus bus, mothership;
  std::unique_ptr<LogRecorder> recorder;
  if (!options.log_file.empty()) {
    try {
      recorder = std::make_unique<LogRecorder>(options.log_file);
    } catch (const std::exception&) {
      errors.error(options.log_file, 0, "cannot create the log file");
      return std::nullopt;
    }
    // Both networks in one log: the mothership's channels have their own names (MOTHERSHIP_...).
    for (InMemoryBus* network : {&bus, &mothership})
      network->addTap([&recorder](const std::string& channel, const AnyMessage& m) { recorder->record(channel, m); });
  }
  std::unique_ptr<LcmBridge> mothership_bridge;
  if (outside_operator) {
    try {
      mothership_bridge = std::make_unique<LcmBridge>(mothership, options.mothership_url, kMothershipChannels.prefix());
    } catch (const std::exception& e) {
      errors.error("--mothership-url", 0, e.what());
      return std::nullopt;
    }
  }
  const Channels channels(config->channel_prefix);
  Container simulator("sim", settings.physics_hz, bus, channels);
  // One process, lockstep: SIM_CLOCK (only recorded here) on every physics step.
  const TimeUs clock_period = simulator.period();
  auto simulator_component = sim::makeSimulatorComponent("Simulator", simulator.context(), std::move(settings), options.warp, clock_period);
  const C2Component& sea = *simulator_component;
  simulator.add(std::move(simulator_component));
  ComponentRegistry registry;
  registerVehicleComponents(registry);
  auto built = registry.build(*config, bus, errors);
  if (errors.hasErrors()) return std::nullopt;

  std::vector<TimedCommand> commands = options.commands;
  if (!outside_operator && std::ranges::none_of(commands, [](const TimedCommand& c) { return c.command.code == Code::Start; })) {
    TimedCommand start;
    start.at = kDefaultStart;
    start.command.code = Code::Start;
    start.command.mission = options.mission;
    commands.insert(commands.begin(), start);
  }
  sim::AcousticModems::Settings modem_settings = options.modems;
  modem_settings.vehicle_address = config->modem_address;
  modem_settings.seed = options.seed;
  if (!options.mothership_given) {  // the mothership waits where the mission starts
    modem_settings.mothership_x = options.start.x;
    modem_settings.mothership_y = options.start.y;
  }
  // Both ends' transmit slots follow the modem's TDMA cycle, whatever --modem made of it.
  const sim::AcousticModems::Slots slots = sim::AcousticModems::slotsOf(modem_settings);
  signalling->settings.set("frame_period_s", std::to_string(slots.period_s));
  signalling->settings.set("slot_offset_s", std::to_string(slots.vehicle_offset_s));
  OperatorLink::Settings operator_settings;
  operator_settings.frame_period_s = slots.period_s;
  operator_settings.slot_offset_s = slots.mothership_offset_s;
  operator_settings.retries.retry_s = 2 * slots.period_s;
  operator_settings.address = modem_settings.mothership_address;
  operator_settings.vehicle_address = config->modem_address;
  operator_settings.datum_lat_deg = settings.chart.datumLatitude();
  operator_settings.datum_lon_deg = settings.chart.datumLongitude();
  operator_settings.x_m = modem_settings.mothership_x;
  operator_settings.y_m = modem_settings.mothership_y;
  signalling->settings.set("mothership_address", std::to_string(modem_settings.mothership_address));
  // The operator at the mothership: in process, or the program on the bridged network (whose
  // command records the bridge brings in for the summary).
  std::unique_ptr<OperatorLink> operator_link;
  std::unique_ptr<OperatorScript> operator_script;
  if (!outside_operator) {
    operator_link = std::make_unique<OperatorLink>(mothership, operator_settings);
    operator_script = std::make_unique<OperatorScript>(*operator_link, commands);
  }
  sim::AcousticModems modems(bus, channels, mothership, modem_settings);
  sim::MothershipClock mothership_clock(mothership);

  HeadlessResult result;
  RunObserver observer(bus, channels, mothership);
  LockstepScheduler scheduler;
  scheduler.add(simulator);
  // Each container as a process that a `kill:` or `hang:` fault can end (mortal_container.hpp).
  std::vector<std::unique_ptr<MortalContainer>> containers;
  for (auto& container : built) {
    const ContainerConfig& cc = *std::ranges::find(config->containers, container->name(), &ContainerConfig::name);
    std::vector<MortalContainer::Death> deaths;
    for (const sim::Fault& f : options.faults)
      if ((f.kind == sim::Fault::Kind::Kill || f.kind == sim::Fault::Kind::Hang) &&
          std::ranges::any_of(cc.components, [&](const ComponentConfig& c) { return c.name == f.target; }))
        deaths.push_back({f.at, f.kind == sim::Fault::Kind::Hang});
    const auto spawn = [&registry, &config, &bus, name = cc.name] {
      Diagnostics already_checked;
      return std::move(registry.build(*config, bus, already_checked, name).front());
    };
    scheduler.add(*containers.emplace_back(std::make_unique<MortalContainer>(std::move(container), spawn, std::move(deaths), bus)));
  }
  for (const sim::Fault& f : options.faults) {
    const bool known = std::ranges::any_of(containers, [&](const auto& c) {
      return std::ranges::find(c->componentNames(), f.target) != c->componentNames().end();
    });
    if ((f.kind == sim::Fault::Kind::Kill || f.kind == sim::Fault::Kind::Hang) && !known) {
      errors.error("--fault", 0, "fault '" + f.text + "': " +
                                     (f.target == "Simulator" ? std::string("the Simulator is the world, not a component of the vehicle")
                                                              : "no component '" + f.target + "' in the vehicle configuration"));
      return std::nullopt;
    }
  }
  // A command that nothing in this vehicle would act on is an input error, not a silent no-op.
  for (const TimedCommand& c : commands)
    for (const char* type : {"Signalling_Officer", handlerOf(c.command.code)})
      if (config->findComponentOfType(type) == nullptr) {
        errors.error("--command", 0, std::string("command ") + ccl::nameOf(c.command.code) + " at " + formatNumber(toSeconds(c.at)) +
                                         " s: no " + type + " in the vehicle configuration to act on it");
        return std::nullopt;
      }
  scheduler.add(modems);
  scheduler.add(mothership_clock);
  if (mothership_bridge) scheduler.add(*mothership_bridge);
  if (operator_link) {
    scheduler.add(*operator_link);
    scheduler.add(*operator_script);
  }
  scheduler.add(observer);

  const double limit_s = options.max_time_s > 0 ? options.max_time_s : mission->timeout_min * 60 + 900;
  const auto wall_start = std::chrono::steady_clock::now();
  TimeUs finished_at = -1, afloat_since = -1;
  bool hit_limit = false;
  // Let a stopped or completed vehicle settle for a few seconds so the end state is in the log; an
  // operator outside learns it only from a status frame, which the vehicle sends at least every
  // other slot (docs/acoustic.md): then two TDMA cycles more, so the console sees the end.
  const TimeUs settle = 3 * kMicrosPerSecond + (outside_operator ? fromSeconds(2 * slots.period_s) : 0);
  bool sea_failed = false, stopped = false;
  scheduler.runUntil(fromSeconds(limit_s), [&] {
    if ((sea_failed = sim::simulatorFailureOf(sea) != nullptr)) return false;  // the sea stopped: the run ends now
    if ((stopped = options.stop != nullptr && options.stop->load())) return false;  // SIGINT/SIGTERM: end it whole
    const TimeUs now = scheduler.now();
    if (options.warp > 0) {
      const auto due = wall_start + std::chrono::microseconds(static_cast<std::int64_t>(static_cast<double>(now) / options.warp));
      std::this_thread::sleep_until(due);
    }
    const auto mode = observer.evaluation().state().mode;
    // After an emergency the dark vehicle rises on its dropped ballast: the run ends at the surface,
    // once the mothership has heard the emergency beacon's first position (or a minute afloat
    // without one).
    const auto& truth = observer.evaluation().lastTruth();
    const bool at_surface = !truth || -truth->position_m[2] < kAfloatDepthM;
    if (!at_surface) afloat_since = -1;
    else if (afloat_since < 0) afloat_since = now;
    // The Safety_Officer's emergency ends the mission even when the Captain is dead to say so.
    const bool emergency = mode == mission_state_t::EMERGENCY ||
                           std::ranges::any_of(observer.evaluation().safetyActions(),
                                               [](const auto& a) { return a.action == safety_action_t::EMERGENCY; });
    // The mothership knows where the dark vehicle is once it has heard the beacon's MDAT_STATE
    // (an operator outside does not say so: the minute afloat ends that run).
    const auto beaconed = [&] { return operator_link && operator_link->picture().state.has_value(); };
    const bool emergency_afloat = emergency && at_surface && (now - afloat_since >= 60 * kMicrosPerSecond || beaconed());
    const bool ended = mode == mission_state_t::COMPLETED || mode == mission_state_t::SURFACED ||
                       mode == mission_state_t::FAULT || emergency_afloat ||
                       (mode == mission_state_t::IDLE && observer.evaluation().state().mission != 0);
    // The run ends when the mission has ended and the operator has nothing more to say.
    if (ended && (!operator_script || operator_script->finished()) && finished_at < 0) finished_at = now;
    if (!ended) finished_at = -1;
    return finished_at < 0 || now - finished_at < settle;
  });
  hit_limit = finished_at < 0 && !sea_failed && !stopped;
  // The run's end goes into its messages, so that a report of its log reaches the same summary.
  if (hit_limit) bus.send(channels(channel::kEvents), eventNote("sim", limitEvent(limit_s), scheduler.now()));
  if (stopped) bus.send(channels(channel::kEvents), eventNote("sim", "stopped by a signal", scheduler.now()));
  modems.publishStats(scheduler.now());
  observer.drain();
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  decideOutcome(observer, result);
  if (const std::string* failure = sim::simulatorFailureOf(sea)) {  // the sea stopped: nothing after it counts
    result.outcome = "FAILED";
    result.abort_mode = "none";
    result.abort_reason = *failure;
    result.abort_cause = kPhysicsCause;
  }
  result.evaluation = observer.evaluation();
  result.link = observer.link();
  if (recorder) {
    if (!recorder->flush()) {
      errors.error(options.log_file, 0, "the log could not be written: " + recorder->writeError());
      return std::nullopt;
    }
    result.log_file = recorder->path();
    result.log_events = recorder->events();
  }
  return result;
}

}  // namespace starfish
