#pragma once
#include <memory>
#include <string>
#include <vector>

#include <starfish/ground_truth_t.hpp>

#include "common/geodesy.hpp"
#include "common/vehicle_config.hpp"
#include "emergency_beacon.hpp"
#include "scenario.hpp"
#include "sensors.hpp"
#include "vehicle_body.hpp"

namespace starfish::sim {

// Electrical draw of each section apart from propulsion, at the 48 V bus (docs/simulator.md, Power).
struct HotelLoad {
  double nose_w = 17;     // forward-looking sonar, altimeter, pressure sensor, section MCU
  double c3_w = 20;       // PC/104+ computer, compass, IMU, GPS, WLAN, GSM and acoustic modems, switch
  double tail_w = 4;      // motor controller at rest, fin servos holding, section MCU
  double payload_w = 6;   // DVL and its MCU
  double total() const { return nose_w + c3_w + tail_w + payload_w; }
};

struct SimSettings {
  Chart chart = Chart::flat(50);
  std::vector<Obstacle> obstacles;
  std::vector<SeabedTarget> targets;
  CurrentSettings current;
  StartPose start;
  std::vector<Fault> faults;
  std::uint64_t seed = 1;
  double physics_hz = 50;              // fixed physics step; sensor samples sub-step it (docs/simulator.md)
  double max_fin_deg = 25;
  double fin_slew_deg_s = 90;
  double thruster_time_constant_s = 0.3;
  double battery_capacity_wh = 1350;   // thesis 6.2.3
  HotelLoad hotel;
  double propulsive_efficiency = 0.4;  // thrust power / electrical power: motor x propeller x hull
  SonarGeometry sonar;
  PayloadSensors payloads;             // from the vehicle config's payload sections
};

// Why the settings' start pose (with its obstacles) is not in open water: "" when it is, else one
// line naming the option at fault ("--start ..." or "--obstacle ..."). SimWorld refuses such a
// start with std::invalid_argument: ODE must never begin with the hull inside something.
std::string startPoseProblem(const SimSettings& settings);

// The sensors the vehicle config's payload sections bring (docs/payloads.md).
PayloadSensors payloadSensorsOf(const VehicleConfig& config);

// The STARFISH AUV and its sea, without any bus: actuator commands in, sensor messages out
// through `emit`, deterministic for a seed.
class SimWorld {
 public:
  explicit SimWorld(SimSettings settings);

  void commandThruster(double percent);
  void commandFins(double rudder_rad, double elevator_rad);
  void releaseBallast(const std::string& reason);
  void cutPower(const std::string& reason);
  // Integrates to `now`, stopping at every physics step boundary and at every sensor's scheduled
  // sample time, whichever comes first: each sample sees the state at its own scheduled time.
  // Injects due faults at each stop.
  void advanceTo(TimeUs now, const Emit& emit);

  ground_truth_t truth() const;
  TimeUs now() const { return now_; }
  const Environment& environment() const { return environment_; }

 private:
  void injectFaults(const Emit& emit);
  void integrate(double dt);
  SensedWorld sensedWorld() const;
  void stepActuators(double dt);
  void stepPower(double dt);
  void event(const Emit& emit, const std::string& text, const std::string& source = "sim");

  SimSettings settings_;
  Environment environment_;
  LocalFrame frame_;
  VehicleBody body_;
  SeaCurrent current_;
  SensorSuite sensors_;
  std::int64_t physics_steps_ = 0;  // physics boundaries passed; the next is at periodicTime(physics_hz, +1)
  TimeUs now_ = 0;
  std::size_t next_fault_ = 0;
  std::vector<std::string> pending_events_;
  int reported_collisions_ = 0, reported_seabed_contacts_ = 0;
  // Actuators and power
  double thruster_command_ = 0, thruster_ = 0;
  double rudder_command_ = 0, rudder_ = 0, elevator_command_ = 0, elevator_ = 0;
  bool powered_ = true, thruster_failed_ = false, gps_lost_ = false;
  double drain_factor_ = 1;
  double battery_wh_;
  double power_w_ = 0, propulsion_w_ = 0;
  double energy_used_wh_ = 0;  // drawn by the loads: a battery_drain fault's extra loss is not in it
  double temperature_c_ = 28;
  std::set<std::string> leaks_;
  EmergencyBeacon beacon_;
};

}  // namespace starfish::sim
