#pragma once
#include <any>
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "common/channels.hpp"
#include "common/geodesy.hpp"
#include "common/message.hpp"
#include "common/time.hpp"
#include "environment.hpp"
#include "side_scan.hpp"
#include "vehicle_body.hpp"

namespace starfish::sim {

// What the sensors can observe: the true world at one instant.
struct SensedWorld {
  HullState hull;
  Eigen::Vector2d current;
  bool powered = true;
  bool gps_lost = false;
  std::set<std::string> leaking_sections;
  double internal_temperature_c = 28;
  double battery_remaining_wh = 0, battery_capacity_wh = 1, battery_current_a = 0, bus_voltage_v = 48;
  double thruster_command_percent = 0, thruster_measured_percent = 0, thruster_current_a = 0;
  double rudder_command_rad = 0, rudder_rad = 0, elevator_command_rad = 0, elevator_rad = 0;
};

using Emit = std::function<void(std::string_view channel, std::shared_ptr<const AnyMessage> message)>;

// The `index`-th tick of a clock running at `rate_hz` from time zero, to the nearest microsecond.
// Computed from the index rather than by adding a rounded period, so a rate whose period is not a
// whole number of microseconds (30 Hz) never drifts off its schedule.
TimeUs periodicTime(double rate_hz, std::int64_t index);

// False echoes of the forward-looking sonar (docs/simulator.md, Sonar clutter): each beam of each
// scan reports one with probability `rate_per_beam`, at a range drawn over [near_m, far_m], unless
// a true echo comes first.
struct SonarClutter {
  enum class Spread { Exponential, Uniform };
  double rate_per_beam = 0.01;
  Spread spread = Spread::Exponential;  // exponential: density falls by e every third of the band
  double near_m = 1;
  double far_m = 60;
};

// Forward-looking sonar geometry of thesis 3.5.1.
struct SonarGeometry {
  int beams = 30;                 // 90 deg sector of 3 deg beams
  double sector_deg = 90;
  double beam_width_deg = 3;
  double beam_height_deg = 35;
  int rays_per_beam = 8;          // vertical samples across the 35 deg fan
  double max_range_m = 60;
  double rate_hz = 5;
  double range_noise_m = 0.1;
  SonarClutter clutter;
};

// The sensors that come with payload sections (docs/payloads.md): the DVL is the Advanced
// Navigation payload's; the side scan is its own payload's.
struct PayloadSensors {
  bool dvl = true;
  std::optional<SideScanGeometry> side_scan;
};

// Every sensor of the STARFISH suite, each at its own rate with its own noise and seeded
// generator, with per-sensor faults: stuck (repeats its last reading), dropout (silent), noisy.
class SensorSuite {
 public:
  SensorSuite(std::uint64_t seed, const LocalFrame& frame, SonarGeometry sonar = {}, PayloadSensors payloads = {});
  // Publishes every sensor whose scheduled time has come, stamped `now`. Each sensor samples on a
  // fixed schedule, k / rate from time zero; the caller (SimWorld) calls at exactly nextDue(), so
  // `now` is the scheduled time. A late caller gets one sample and the missed slots are skipped.
  void sample(TimeUs now, const SensedWorld& world, const Environment& environment, const Emit& emit);
  // The earliest scheduled time of any sensor's next sample.
  TimeUs nextDue() const;

  static const std::vector<std::string>& names();
  // Faults name a sensor; an unknown name throws std::out_of_range.
  void setStuck(const std::string& sensor, bool stuck);
  void setDropout(const std::string& sensor, TimeUs until);
  void setNoiseFactor(const std::string& sensor, double factor);

 private:
  // The sensors in the order of names(): each sample reaches its sensor by index, not by name.
  enum class Id { Depth, Altimeter, Compass, Imu, Dvl, Gps, Fls, Leak, Temperature, Battery, Actuators, SideScan, Count };
  struct Sensor {
    double rate_hz = 0;
    std::int64_t next_index = 0;  // the schedule slot of the next sample
    TimeUs next_due = 0;          // periodicTime(rate_hz, next_index)
    std::mt19937_64 rng;
    bool stuck = false;
    TimeUs dropout_until = 0;
    double noise_factor = 1;
    std::any last;
  };
  Sensor& sensor(Id id) { return sensors_[static_cast<std::size_t>(id)]; }
  Sensor& sensorNamed(const std::string& name);
  double noise(Sensor& sensor, double sigma);
  template <class M>
  void publish(Sensor& sensor, const Channel<M>& channel, M message, TimeUs now, const Emit& emit);
  void sampleFls(Sensor& s, TimeUs now, const SensedWorld& world, const Environment& environment, const Emit& emit);
  void sampleSideScan(Sensor& s, TimeUs now, const SensedWorld& world, const Environment& environment, const Emit& emit);
  double beamAzimuth(int beam) const;  // radians, starboard positive
  // A false echo's range for one beam of one scan, or nullopt when the beam has none.
  std::optional<double> clutterRange();

  const LocalFrame& frame_;
  SonarGeometry sonar_;
  std::vector<Eigen::Vector3d> fls_rays_;  // body frame (x forward, y starboard, z down), beam by beam
  std::array<Sensor, static_cast<std::size_t>(Id::Count)> sensors_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  // Its own generator, so the clutter settings leave every sensor's noise as it was.
  std::mt19937_64 clutter_rng_;
  PayloadSensors payloads_;
  // The side scan's own normal distribution: sharing normal_ (which keeps the second value of
  // each pair it draws) would shift every other sensor's noise whenever the side scan pinged.
  std::normal_distribution<double> side_scan_normal_{0.0, 1.0};
  std::vector<double> target_along_;  // each target's along-track offset at the last ping, metres
};

}  // namespace starfish::sim
