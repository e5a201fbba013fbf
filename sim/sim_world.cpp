#include "sim_world.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <starfish/sim_event_t.hpp>

#include "ccl/state.hpp"
#include "common/channels.hpp"
#include "common/modem_frame.hpp"
#include "common/numbers.hpp"

namespace starfish::sim {
namespace {

// The beacon's report as real CCL equipment sends one: a standard MDAT_STATE, the mission mode
// "fault" (the vehicle is dark), the fix fresh.
modem_frame_t beaconFrame(const EmergencyBeacon::Fix& fix, TimeUs now) {
  ccl::State state;
  state.latitude = fix.latitude;
  state.longitude = fix.longitude;
  state.time = ccl::timeDateOf(now);
  state.mission_mode = 3;
  return modemFrame(ccl::encoded(state).value_or(ccl::Frame{}), now, kEmergencyBeaconAddress, kModemBroadcast);
}
constexpr double kDeg = std::numbers::pi / 180;
constexpr double kWaterTemperatureC = 28;  // Singapore coastal water
constexpr double kHeatingCPerW = 0.02;
constexpr double kThermalTimeConstantS = 600;
constexpr double kBusVoltage = 48;

double approach(double value, double target, double max_change) {
  return value + std::clamp(target - value, -max_change, max_change);
}

std::string startProblem(const Environment& environment, const StartPose& start) {
  const HullCoefficients hull = HullCoefficients::starfish();
  const auto problem = openWaterProblem(environment, {start.x, start.y, start.z}, start.heading_deg * kDeg, hull.length_m,
                                        hull.diameter_m / 2);
  if (!problem) return "";
  const std::string pose = formatNumber(start.x) + "," + formatNumber(start.y) + "," + formatNumber(start.z) + "," +
                           formatNumber(start.heading_deg);
  // Inside an obstacle, the obstacle is what is misplaced: the start alone is open water.
  if (const auto& o = problem->obstacle)
    return "obstacle " + formatNumber(o->x) + "," + formatNumber(o->y) + "," + formatNumber(o->radius) + "," +
           formatNumber(o->height) + " overlaps the start " + pose + ": " + problem->text;
  return "start " + pose + " is not in open water: " + problem->text;
}

const StartPose& checkedStart(const Environment& environment, const StartPose& start) {
  if (const std::string problem = startProblem(environment, start); !problem.empty()) throw std::invalid_argument(problem);
  return start;
}
}  // namespace

std::string startPoseProblem(const SimSettings& settings) {
  return startProblem(Environment(settings.chart, settings.obstacles), settings.start);
}

SimWorld::SimWorld(SimSettings settings)
    : settings_(std::move(settings)),
      environment_(settings_.chart, settings_.obstacles, settings_.targets),
      frame_(environment_.chart().datumLatitude(), environment_.chart().datumLongitude()),
      body_(HullCoefficients::starfish(), environment_,
            {checkedStart(environment_, settings_.start).x, settings_.start.y, settings_.start.z},
            settings_.start.heading_deg * kDeg),
      current_(settings_.current, settings_.seed ^ 0x5eaULL),
      sensors_(settings_.seed, frame_, settings_.sonar, settings_.payloads),
      battery_wh_(settings_.battery_capacity_wh),
      beacon_(EmergencyBeacon::Settings(), settings_.seed ^ 0xbeaULL) {
  if (!(settings_.physics_hz > 0 && std::isfinite(settings_.physics_hz)))
    throw std::invalid_argument("physics_hz must be positive");
  std::stable_sort(settings_.faults.begin(), settings_.faults.end(),
                   [](const Fault& a, const Fault& b) { return a.at < b.at; });
}

PayloadSensors payloadSensorsOf(const VehicleConfig& config) {
  PayloadSensors sensors;
  sensors.dvl = config.carriesDvl();
  for (const PayloadConfig& p : config.payloads)
    if (p.type == PayloadConfig::Type::SideScan) {
      SideScanGeometry g;
      g.range_m = p.range_m;
      g.minimum_altitude_m = p.minimum_altitude_m;
      g.maximum_altitude_m = p.maximum_altitude_m;
      sensors.side_scan = g;
    }
  return sensors;
}

void SimWorld::commandThruster(double percent) { thruster_command_ = std::clamp(percent, -100.0, 100.0); }

void SimWorld::commandFins(double rudder_rad, double elevator_rad) {
  const double limit = settings_.max_fin_deg * kDeg;
  rudder_command_ = std::clamp(rudder_rad, -limit, limit);
  elevator_command_ = std::clamp(elevator_rad, -limit, limit);
}

void SimWorld::releaseBallast(const std::string& reason) {
  if (body_.ballastReleased()) return;
  body_.releaseBallast();
  pending_events_.push_back("ballast released (" + reason + ")");
}

void SimWorld::cutPower(const std::string& reason) {
  if (!powered_) return;
  powered_ = false;
  beacon_.arm(now_);
  pending_events_.push_back("power cut (" + reason + ")");
}

void SimWorld::event(const Emit& emit, const std::string& text, const std::string& source) {
  emit(channel::kEvents.name, AnyMessage::of(eventNote(source, text, now_)));
}

void SimWorld::injectFaults(const Emit& emit) {
  while (next_fault_ < settings_.faults.size() && settings_.faults[next_fault_].at <= now_) {
    const Fault& f = settings_.faults[next_fault_++];
    switch (f.kind) {
      case Fault::Kind::Leak: leaks_.insert(f.target); break;
      case Fault::Kind::Stuck: sensors_.setStuck(f.target, true); break;
      case Fault::Kind::Dropout:
        sensors_.setDropout(f.target, f.duration > 0 ? f.at + f.duration : std::numeric_limits<TimeUs>::max());
        break;
      case Fault::Kind::Noisy: sensors_.setNoiseFactor(f.target, f.factor); break;
      case Fault::Kind::ThrusterFailure: thruster_failed_ = true; break;
      case Fault::Kind::GpsLoss: gps_lost_ = true; break;
      case Fault::Kind::BatteryDrain: drain_factor_ = f.factor; break;
      case Fault::Kind::Kill:
      case Fault::Kind::Hang: break;  // the run stops ticking that component's container (tools/headless)
    }
    event(emit, "fault injected: " + f.text);
  }
}

void SimWorld::stepActuators(double dt) {
  const bool alive = powered_ && battery_wh_ > 0;
  const double target = alive && !thruster_failed_ ? thruster_command_ / 100.0 : 0.0;
  thruster_ += (target - thruster_) * (1 - std::exp(-dt / settings_.thruster_time_constant_s));
  if (alive) {  // unpowered servos hold where they are
    const double slew = settings_.fin_slew_deg_s * kDeg * dt;
    rudder_ = approach(rudder_, rudder_command_, slew);
    elevator_ = approach(elevator_, elevator_command_, slew);
  }
}

void SimWorld::stepPower(double dt) {
  const bool alive = powered_ && battery_wh_ > 0;
  // Propulsion draws the thrust power over the propulsive efficiency; the sections their hotel load.
  propulsion_w_ = alive ? body_.thrustPowerW() / settings_.propulsive_efficiency : 0.0;
  power_w_ = alive ? settings_.hotel.total() + propulsion_w_ : 0.0;
  battery_wh_ = std::max(0.0, battery_wh_ - power_w_ * drain_factor_ * dt / 3600.0);
  energy_used_wh_ += power_w_ * dt / 3600.0;
  if (battery_wh_ <= 0) beacon_.arm(now_);  // a flat battery leaves the vehicle as dark as a power cut
  const double target = kWaterTemperatureC + kHeatingCPerW * power_w_;
  temperature_c_ += (target - temperature_c_) * dt / kThermalTimeConstantS;
}

void SimWorld::integrate(double dt) {
  stepActuators(dt);
  stepPower(dt);
  current_.step(dt);
  body_.step(dt, Actuation{thruster_, rudder_, elevator_}, current_.velocity());
  const auto report = [&](int count, int& reported, const char* what) {
    if (count <= reported) return;
    reported = count;
    const auto p = body_.state().position;
    std::string text = what;  // appended: GCC 12's false -Wrestrict on a literal plus a string (its bug 105651)
    text += std::to_string(count) + " at x=" + formatRounded(p.x(), 0) + " y=" + formatRounded(p.y(), 0) + " z=" + formatRounded(p.z(), 1);
    pending_events_.push_back(std::move(text));
  };
  report(body_.collisions(), reported_collisions_, "collision ");
  report(body_.seabedContacts(), reported_seabed_contacts_, "seabed contact ");
}

SensedWorld SimWorld::sensedWorld() const {
  SensedWorld w;
  w.hull = body_.state();
  w.current = current_.velocity();
  w.powered = powered_ && battery_wh_ > 0;
  w.gps_lost = gps_lost_;
  w.leaking_sections = leaks_;
  w.internal_temperature_c = temperature_c_;
  w.battery_remaining_wh = battery_wh_;
  w.battery_capacity_wh = settings_.battery_capacity_wh;
  w.battery_current_a = power_w_ / kBusVoltage;
  w.bus_voltage_v = battery_wh_ > 0 ? kBusVoltage - 4 * (1 - battery_wh_ / settings_.battery_capacity_wh) : 0.0;
  w.thruster_command_percent = thruster_command_;
  w.thruster_measured_percent = thruster_ * 100;
  w.thruster_current_a = propulsion_w_ / kBusVoltage;
  w.rudder_command_rad = rudder_command_;
  w.rudder_rad = rudder_;
  w.elevator_command_rad = elevator_command_;
  w.elevator_rad = elevator_;
  return w;
}

// Sub-stepping rather than interpolating between physics steps: every sample is the integrated
// state at its scheduled time (no interpolation error in attitude or acceleration), at the cost of
// an extra, shorter ODE step when a sample falls inside a step (the 20 Hz IMU in 50 Hz physics).
void SimWorld::advanceTo(TimeUs now, const Emit& emit) {
  for (;;) {
    const TimeUs next_boundary = periodicTime(settings_.physics_hz, physics_steps_ + 1);
    const TimeUs next_sample = sensors_.nextDue();
    const TimeUs next = std::min(next_boundary, next_sample);
    if (next > now) break;
    const double dt = toSeconds(next - now_);
    now_ = next;
    if (next == next_boundary) ++physics_steps_;
    injectFaults(emit);
    if (dt > 0) integrate(dt);  // zero only for the samples at time zero, before the first step
    for (const std::string& text : pending_events_) event(emit, text);
    pending_events_.clear();
    const HullState hull = body_.state();
    if (auto fix = beacon_.report(now_, hull.position.x(), hull.position.y(), -hull.position.z(), frame_)) {
      event(emit, fix->text(), "Emergency_Beacon");
      emit(channel::kBeaconTx.name, AnyMessage::of(beaconFrame(*fix, now_)));
    }
    if (next == next_sample) sensors_.sample(now_, sensedWorld(), environment_, emit);
  }
}

ground_truth_t SimWorld::truth() const {
  const HullState s = body_.state();
  ground_truth_t t{};
  t.utime = now_;
  const Eigen::Vector2d c = current_.velocity();
  const Eigen::Vector3d water_ned(s.velocity.x() - c.x(), s.velocity.y() - c.y(), -s.velocity.z());
  const Eigen::Vector3d water_body = s.body_to_world.transpose() * water_ned;
  for (int i = 0; i < 3; ++i) {
    t.position_m[i] = s.position[i];
    t.euler_rad[i] = s.euler[i];
    t.velocity_m_s[i] = s.velocity[i];
    t.water_velocity_m_s[i] = water_body[i];
  }
  t.current_m_s[0] = c.x();
  t.current_m_s[1] = c.y();
  t.seabed_depth_m = environment_.chart().depthAt(s.position.x(), s.position.y());
  t.clearance_m = body_.clearance();
  t.collisions = body_.collisions();
  t.seabed_contacts = body_.seabedContacts();
  t.energy_used_wh = energy_used_wh_;
  t.powered = powered_ && battery_wh_ > 0;
  t.ballast_released = body_.ballastReleased();
  return t;
}

}  // namespace starfish::sim
