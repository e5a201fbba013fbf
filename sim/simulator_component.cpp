#include "simulator_component.hpp"

#include <starfish/actuator_inhibit_t.hpp>
#include <starfish/ballast_release_t.hpp>
#include <starfish/fin_cmd_t.hpp>
#include <starfish/power_cut_t.hpp>
#include <starfish/sim_clock_t.hpp>
#include <starfish/sim_event_t.hpp>
#include <starfish/thruster_cmd_t.hpp>

#include <filesystem>

#include "common/actuator_arbiter.hpp"
#include "sim_world.hpp"

namespace starfish::sim {
namespace {

constexpr TimeUs kTruthPeriod = 100'000;  // 10 Hz

// The arbiter's authorities are the wire's.
static_assert(thruster_cmd_t::AUTHORITY_CONTROLLER == static_cast<std::int8_t>(Authority::Controller));
static_assert(thruster_cmd_t::AUTHORITY_SAFETY == static_cast<std::int8_t>(Authority::Safety));
static_assert(fin_cmd_t::AUTHORITY_SAFETY == static_cast<std::int8_t>(Authority::Safety));
static_assert(actuator_inhibit_t::AUTHORITY_SAFETY == static_cast<std::int8_t>(Authority::Safety));
static_assert(ballast_release_t::AUTHORITY_SAFETY == static_cast<std::int8_t>(Authority::Safety));
static_assert(power_cut_t::AUTHORITY_SAFETY == static_cast<std::int8_t>(Authority::Safety));

// Wiring only: actuator channels through the ActuatorArbiter into the SimWorld (the simulator is
// the actuator driver, docs/actuator-authority.md), its sensor messages, the arbiter's decisions,
// the sim clock and the ground truth onto the bus. It simulates in every state: the sea does not
// stop for a mission.
class SimulatorComponent final : public C2Component {
 public:
  SimulatorComponent(const std::string& name, ComponentContext& context, SimSettings settings, double warp)
      : C2Component(name, context), world_(std::move(settings)), warp_(warp) {
    subscribe<thruster_cmd_t>(channel::kThrusterCmd, [this](const thruster_cmd_t& m) {
      arbiter_.commandThruster(world_.now(), m.authority, m.source, m.percent);
      actuate();
    });
    subscribe<fin_cmd_t>(channel::kFinCmd, [this](const fin_cmd_t& m) {
      arbiter_.commandFins(world_.now(), m.authority, m.source, m.rudder_rad, m.elevator_rad);
      actuate();
    });
    subscribe<actuator_inhibit_t>(channel::kActuatorInhibit, [this](const actuator_inhibit_t& m) {
      arbiter_.setThrusterInhibit(world_.now(), m.authority, m.source, m.thruster_inhibited, m.reason);
      actuate();
    });
    subscribe<ballast_release_t>(channel::kBallastRelease, [this](const ballast_release_t& m) {
      arbiter_.releaseBallast(world_.now(), m.authority, m.source, m.reason);
      actuate();
    });
    subscribe<power_cut_t>(channel::kPowerCut, [this](const power_cut_t& m) {
      arbiter_.cutPower(world_.now(), m.authority, m.source, m.reason);
      actuate();
    });
  }

 protected:
  void initialise(TimeUs now) override {
    simulate(now);
    apply(Event::Initialised, "sea ready");
  }
  void standby(TimeUs now) override { simulate(now); }
  void run(TimeUs now) override { simulate(now); }
  void suspended(TimeUs now) override { simulate(now); }
  void failed(TimeUs now) override { simulate(now); }
  void aborting(TimeUs now) override { simulate(now); }

 private:
  void simulate(TimeUs now) {
    auto& ctx = context();
    world_.advanceTo(now, [&ctx](std::string_view channel, std::shared_ptr<const AnyMessage> message) {
      ctx.bus.publish(ctx.channels(channel), std::move(message));
    });
    sim_clock_t clock{};
    clock.utime = world_.now();
    clock.warp = warp_;
    ctx.bus.send(ctx.channels(channel::kSimClock), clock);
    if (world_.now() >= next_truth_) {
      // A fixed 10 Hz grid, not now + period: with ticks that do not divide 100 ms (30 Hz) the
      // latter would stretch every period to the next tick, as issue 7 found for the sensors.
      while (next_truth_ <= world_.now()) next_truth_ += kTruthPeriod;
      ctx.bus.send(ctx.channels(channel::kGroundTruth), world_.truth());
    }
  }

  // The arbiter's outputs onto the hull, and its decisions onto EVENTS.
  void actuate() {
    world_.commandThruster(arbiter_.thrusterPercent());
    world_.commandFins(arbiter_.rudderRad(), arbiter_.elevatorRad());
    if (arbiter_.ballastReleased()) world_.releaseBallast(arbiter_.ballastReason());  // both only once
    if (arbiter_.powerCut()) world_.cutPower(arbiter_.powerCutReason());
    auto& ctx = context();
    for (const ArbitrationDecision& decision : arbiter_.takeDecisions()) {
      sim_event_t e{};
      e.utime = decision.utime;
      e.source = "actuators";
      e.event = decision.text;
      ctx.bus.send(ctx.channels(channel::kEvents), e);
    }
  }

  SimWorld world_;
  ActuatorArbiter arbiter_;
  double warp_;
  TimeUs next_truth_ = 0;
};

// Reads the component's settings into SimSettings; problems are reported as configuration errors.
SimSettings settingsFrom(const ComponentSettings& s, const VehicleConfig& config) {
  SimSettings settings;
  std::string error;
  std::string chart = s.text("chart", "");
  if (!chart.empty() && std::filesystem::path(chart).is_relative())
    chart = (std::filesystem::path(config.file).parent_path() / chart).string();
  if (!chart.empty()) {
    Diagnostics d;
    if (auto loaded = Chart::load(chart, d)) settings.chart = std::move(*loaded);
    for (const auto& item : d.all()) s.invalid("chart: " + item.str());
  } else {
    settings.chart = Chart::flat(s.number("seabed_depth", 50));
  }
  if (auto current = parseCurrent(s.text("current", "0@0"), error)) settings.current = *current;
  else s.invalid(error);
  settings.current.variation_m_s = s.number("current_variation", 0);
  if (auto start = parseStartPose(s.text("start", "0,0,0,0"), error)) settings.start = *start;
  else s.invalid(error);
  for (const std::string& text : splitList(s.text("obstacles", ""), ';')) {
    if (auto o = parseObstacle(text, error)) settings.obstacles.push_back(*o);
    else s.invalid(error);
  }
  for (const std::string& text : splitList(s.text("faults", ""), ';')) {
    if (auto f = parseFault(text, error)) settings.faults.push_back(*f);
    else s.invalid(error);
  }
  settings.seed = static_cast<std::uint64_t>(s.number("seed", 1));
  settings.physics_hz = s.number("physics_hz", 50);
  if (!(settings.physics_hz > 0 && settings.physics_hz <= 10'000)) {
    s.invalid("physics_hz must be in (0, 10000]");
    settings.physics_hz = 50;
  }
  settings.max_fin_deg = config.limits.maximum_fin_deg;
  return settings;
}

}  // namespace

std::unique_ptr<C2Component> makeSimulatorComponent(const std::string& name, ComponentContext& context,
                                                    SimSettings settings, double warp) {
  return std::make_unique<SimulatorComponent>(name, context, std::move(settings), warp);
}

void registerSimComponents(ComponentRegistry& registry) {
  registry.add("Simulator", [](const std::string& name, ComponentContext& context, const ComponentSettings& s,
                               const VehicleConfig& config) -> std::unique_ptr<C2Component> {
    return makeSimulatorComponent(name, context, settingsFrom(s, config), s.number("warp", 0));
  });
}

}  // namespace starfish::sim
