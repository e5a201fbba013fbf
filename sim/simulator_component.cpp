#include "simulator_component.hpp"

#include <starfish/actuator_inhibit_t.hpp>
#include <starfish/ballast_release_t.hpp>
#include <starfish/fin_cmd_t.hpp>
#include <starfish/power_cut_t.hpp>
#include <starfish/sim_clock_t.hpp>
#include <starfish/sim_event_t.hpp>
#include <starfish/thruster_cmd_t.hpp>

#include <limits>
#include <memory>
#include <stdexcept>

#include "common/actuator_arbiter.hpp"
#include "sim_world.hpp"

namespace starfish::sim {
namespace {

constexpr TimeUs kTruthPeriod = 100'000;  // 10 Hz

// An output due on a fixed grid of sim time, not at the last send plus the period: with ticks
// that do not divide the period (30 Hz against 100 ms) the latter would stretch every period to
// the next tick, as issue 7 found for the sensors.
struct OutputGrid {
  TimeUs period;
  TimeUs next = 0;
  bool due(TimeUs now) {
    if (now < next) return false;
    while (next <= now) next += period;
    return true;
  }
};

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
  SimulatorComponent(const std::string& name, ComponentContext& context, SimSettings settings, double warp,
                     TimeUs clock_period)
      : C2Component(name, context), targets_(settings.targets), warp_(warp), clock_grid_{clock_period} {
    // A start that is not in open water builds no world: the component fails with the reason at
    // INIT (the callers check the start first; this is the last guard before ODE).
    try {
      world_ = std::make_unique<SimWorld>(std::move(settings));
    } catch (const std::invalid_argument& e) {
      failure_ = e.what();
    }
    subscribe(channel::kThrusterCmd, [this](const thruster_cmd_t& m) {
      arbiter_.commandThruster(worldNow(), m.authority, m.source, m.percent);
      actuate();
    });
    subscribe(channel::kFinCmd, [this](const fin_cmd_t& m) {
      arbiter_.commandFins(worldNow(), m.authority, m.source, m.rudder_rad, m.elevator_rad);
      actuate();
    });
    subscribe(channel::kActuatorInhibit, [this](const actuator_inhibit_t& m) {
      arbiter_.setThrusterInhibit(worldNow(), m.authority, m.source, m.thruster_inhibited, m.reason);
      actuate();
    });
    subscribe(channel::kBallastRelease, [this](const ballast_release_t& m) {
      arbiter_.releaseBallast(worldNow(), m.authority, m.source, m.reason);
      actuate();
    });
    subscribe(channel::kPowerCut, [this](const power_cut_t& m) {
      arbiter_.cutPower(worldNow(), m.authority, m.source, m.reason);
      actuate();
    });
    // The sensor suite emits by name; these are the channels it uses.
    for (const ChannelInfo& sensor :
         {channel::kDepth.info(), channel::kAltimeter.info(), channel::kAttitude.info(), channel::kImu.info(),
          channel::kDvl.info(), channel::kGps.info(), channel::kSonar.info(), channel::kLeak.info(),
          channel::kTemperature.info(), channel::kBattery.info(), channel::kActuators.info(), channel::kSideScan.info()})
      declarations().publish({sensor, ""});
  }

 protected:
  void initialise(TimeUs now) override {
    if (!world_) {
      apply(Event::Fail, failure_);
      return;
    }
    simulate(now);
    announceTargets(now);
    apply(Event::Initialised, "sea ready");
  }
  void standby(TimeUs now) override { simulate(now); }
  void run(TimeUs now) override { simulate(now); }
  void suspended(TimeUs now) override { simulate(now); }
  void failed(TimeUs now) override { simulate(now); }

 public:
  const std::string& failure() const { return failure_; }

 private:
  void aborting(TimeUs now) override { simulate(now); }
  // RESET keeps the world: the sea and the vehicle in it are not the simulator's own data.
  // RESTART rebuilds it from its settings, which starts a new run (docs/component-model.md).

 private:
  void simulate(TimeUs now) {
    if (!failure_.empty()) return;  // the world is past simulating: it stays where it failed
    auto& ctx = context();
    try {
      world_->advanceTo(now, [&ctx](std::string_view channel, std::shared_ptr<const AnyMessage> message) {
        ctx.bus.publish(ctx.channels.prefix() + std::string(channel), std::move(message));
      });
    } catch (const PhysicsError& e) {
      failure_ = std::string("physics engine error: ") + e.what();
      event(failure_);
      apply(Event::Fail, failure_);
      return;
    }
    if (clock_grid_.due(world_->now())) {
      sim_clock_t clock{};
      clock.warp = warp_;
      clock.period_us = clock_grid_.period;
      clock_out_.sendAt(world_->now(), clock);
    }
    if (truth_grid_.due(world_->now())) truth_out_.sendAt(world_->now(), world_->truth());
  }

  // The sea's targets, for the log and the evaluator: what the side scan should find.
  void announceTargets(TimeUs now) {
    seabed_targets_t list{};
    for (const SeabedTarget& t : targets_) {
      seabed_target_t target{};
      target.utime = now;
      target.sequence = static_cast<std::int32_t>(list.targets.size() + 1);
      target.device = "sim";
      target.x_m = t.x;
      target.y_m = t.y;
      target.depth_m = NAN;
      target.confidence = 1;
      list.targets.push_back(target);
    }
    list.count = static_cast<std::int16_t>(list.targets.size());
    targets_out_.sendAt(now, list);
  }

  // The arbiter's outputs onto the hull, and its decisions onto EVENTS.
  TimeUs worldNow() const { return world_ ? world_->now() : 0; }

  void actuate() {
    if (!world_) return;
    world_->commandThruster(arbiter_.thrusterPercent());
    world_->commandFins(arbiter_.rudderRad(), arbiter_.elevatorRad());
    if (arbiter_.ballastReleased()) world_->releaseBallast(arbiter_.ballastReason());  // both only once
    if (arbiter_.powerCut()) world_->cutPower(arbiter_.powerCutReason());
    for (const ArbitrationDecision& decision : arbiter_.takeDecisions())
      actuator_events_.sendAt(decision.utime, eventNote("actuators", decision.text));
  }

  std::vector<SeabedTarget> targets_;
  std::string failure_;  // why the simulation stopped (or never started); empty while it runs
  std::unique_ptr<SimWorld> world_;
  ActuatorArbiter arbiter_;
  double warp_;
  OutputGrid clock_grid_;
  OutputGrid truth_grid_{kTruthPeriod};
  Output<sim_clock_t> clock_out_ = publishes(channel::kSimClock);
  Output<ground_truth_t> truth_out_ = publishes(channel::kGroundTruth);
  Output<sim_event_t> actuator_events_ = publishes(channel::kEvents);
  Output<seabed_targets_t> targets_out_ = publishes(channel::kSimTargets);
};

SonarClutter clutterFrom(const ComponentSettings& s, const SonarGeometry& sonar) {
  SonarClutter clutter;
  clutter.rate_per_beam = s.real({"sonar_clutter_rate", "", clutter.rate_per_beam, 0, 1,
                                  "probability of a false sonar echo per beam per scan (docs/simulator.md)"});
  clutter.spread = s.choice({"sonar_clutter_spread", {"exponential", "uniform"},
                             "how false echo ranges spread over the band: densest near, or even"}) == "uniform"
                       ? SonarClutter::Spread::Uniform
                       : SonarClutter::Spread::Exponential;
  clutter.near_m = s.real({"sonar_clutter_near", "m", clutter.near_m, 0, sonar.max_range_m, "nearest false echo"});
  clutter.far_m = s.real({"sonar_clutter_far", "m", sonar.max_range_m, 0, sonar.max_range_m, "farthest false echo"});
  if (clutter.far_m <= clutter.near_m) s.invalid("sonar_clutter_far must be beyond sonar_clutter_near");
  return clutter;
}

// Reads the component's settings into SimSettings; problems are reported as configuration errors.
SimSettings settingsFrom(const ComponentSettings& s, const VehicleConfig& config) {
  SimSettings settings;
  std::string error;
  const std::string chart = s.path({"chart", "", "seabed chart (docs/charts.md); none: a flat seabed"});
  const double seabed_depth = s.real({"seabed_depth", "m", 50, 0.5, 11000, "flat seabed depth when no chart is given"});
  if (!chart.empty()) {
    Diagnostics d;
    if (auto loaded = Chart::load(chart, d)) settings.chart = std::move(*loaded);
    for (const auto& item : d.all()) s.invalid("chart: " + item.str());
  } else {
    settings.chart = Chart::flat(seabed_depth);
  }
  if (auto current = parseCurrent(s.text({"current", "0@0", "sea current as KNOTS@BEARING_DEG"}), error))
    settings.current = *current;
  else s.invalid(error);
  settings.current.variation_m_s =
      s.real({"current_variation", "m/s", 0, 0, 2, "Gauss-Markov variation of the current"});
  if (auto start = parseStartPose(s.text({"start", "0,0,0,0", "start pose as X,Y,Z,HEADING_DEG (z up)"}), error))
    settings.start = *start;
  else s.invalid(error);
  for (const std::string& text : splitList(s.text({"obstacles", "", "X,Y,RADIUS,HEIGHT;..."}), ';')) {
    if (auto o = parseObstacle(text, error)) settings.obstacles.push_back(*o);
    else s.invalid(error);
  }
  for (const std::string& text : splitList(s.text({"targets", "", "seabed targets for the side scan, X,Y;..."}), ';')) {
    if (auto t = parseTarget(text, error)) settings.targets.push_back(*t);
    else s.invalid(error);
  }
  for (const std::string& text : splitList(s.text({"faults", "", "KIND[:ARG]@T;... (docs/simulator.md)"}), ';')) {
    if (auto f = parseFault(text, error)) settings.faults.push_back(*f);
    else s.invalid(error);
  }
  settings.seed = static_cast<std::uint64_t>(
      s.integer({"seed", "", 1, 0, std::numeric_limits<std::int64_t>::max(), "random seed of sensors and current"}));
  settings.physics_hz = s.real({"physics_hz", "Hz", 50, 10, 10'000, "physics step rate"});
  const HotelLoad hotel;
  settings.hotel.nose_w = s.real({"hotel_nose_w", "W", hotel.nose_w, 0, 500, "nose: FLS, altimeter, pressure, MCU"});
  settings.hotel.c3_w = s.real({"hotel_c3_w", "W", hotel.c3_w, 0, 500, "C3: computer, compass, IMU, radios, modem"});
  settings.hotel.tail_w = s.real({"hotel_tail_w", "W", hotel.tail_w, 0, 500, "tail: motor controller, servos, MCU"});
  settings.hotel.payload_w = s.real({"hotel_payload_w", "W", hotel.payload_w, 0, 500, "payload sections: DVL, MCU"});
  settings.propulsive_efficiency = s.real({"propulsive_efficiency", "", settings.propulsive_efficiency, 0.05, 1,
                                           "thrust power / propulsion electrical power"});
  settings.max_fin_deg = config.limits.maximum_fin_deg;
  settings.sonar.clutter = clutterFrom(s, settings.sonar);
  settings.payloads = payloadSensorsOf(config);
  if (const std::string problem = startPoseProblem(settings); !problem.empty()) s.invalid(problem);
  return settings;
}

}  // namespace

std::unique_ptr<C2Component> makeSimulatorComponent(const std::string& name, ComponentContext& context,
                                                    SimSettings settings, double warp, TimeUs clock_period) {
  return std::make_unique<SimulatorComponent>(name, context, std::move(settings), warp, clock_period);
}


const std::string* simulatorFailureOf(const C2Component& simulator) {
  const auto* component = dynamic_cast<const SimulatorComponent*>(&simulator);
  return component && !component->failure().empty() ? &component->failure() : nullptr;
}

void registerSimComponents(ComponentRegistry& registry) {
  registry.add("Simulator",
               "the simulated vehicle and sea: ODE hull, current, chart seabed, sensors with faults; drives SIM_CLOCK",
               [](const std::string& name, ComponentContext& context, const ComponentSettings& s,
                  const VehicleConfig& config) -> std::unique_ptr<C2Component> {
                 SimSettings settings = settingsFrom(s, config);
                 const double warp = s.real({"warp", "", 0, 0, 1e6, "reported on SIM_CLOCK; the runner sets the pace"});
                 const double clock_hz = s.real({"clock_hz", "Hz", 0, 0, 1000,
                                                 "SIM_CLOCK rate; 0: the rate of the fastest container that follows it"});
                 // SIM_CLOCK needs no finer grain than its fastest follower; with none, every step.
                 const double follower = config.fastestClockFollowerHz();
                 const double rate = clock_hz > 0 ? clock_hz : follower > 0 ? follower : settings.physics_hz;
                 const TimeUs clock_period = fromSeconds(1.0 / rate);
                 return makeSimulatorComponent(name, context, std::move(settings), warp, clock_period);
               });
}

}  // namespace starfish::sim
