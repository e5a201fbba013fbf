#include "sensors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <numbers>
#include <starfish/actuator_status_t.hpp>
#include <starfish/altimeter_t.hpp>
#include <starfish/attitude_t.hpp>
#include <starfish/battery_t.hpp>
#include <starfish/depth_t.hpp>
#include <starfish/dvl_t.hpp>
#include <starfish/gps_fix_t.hpp>
#include <starfish/imu_t.hpp>
#include <starfish/leak_t.hpp>
#include <starfish/side_scan_t.hpp>
#include <starfish/sonar_scan_t.hpp>
#include <starfish/temperature_t.hpp>

#include "common/channels.hpp"
#include "common/numbers.hpp"

namespace starfish::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kAltimeterMaxRange = 60;  // m
constexpr double kDvlMaxRange = 80;        // m, bottom lock
constexpr double kDvlWaterLayerM = 3;      // m, far edge of the water-track layer below the transducer
constexpr double kGpsAntennaDepth = 0.15;  // m: the tower clears the water only this shallow
constexpr double kGpsDropProbability = 0.02;
const std::vector<std::string> kSections{"nose", "c3", "tail", "payload"};

struct SensorRate {
  std::string_view name;
  double hz;
};
// In the order of SensorSuite::Id.
constexpr std::array<SensorRate, 12> kRates{{
    {"depth", 10}, {"altimeter", 5}, {"compass", 10}, {"imu", 20}, {"dvl", 5}, {"gps", 1},
    {"fls", 5},    {"leak", 4},      {"temperature", 1}, {"battery", 1}, {"actuators", 5}, {"side_scan", 10}}};
// The sonar clutter's generator stream: the number it had before the side scan joined kRates,
// so that the clutter of every run stays as it was.
constexpr std::uint64_t kClutterStream = 12;

Eigen::Vector3d nedToUp(const Eigen::Vector3d& ned) { return {ned.x(), ned.y(), -ned.z()}; }

}  // namespace

TimeUs periodicTime(double rate_hz, std::int64_t index) {
  return static_cast<TimeUs>(std::llround(static_cast<double>(index) * kMicrosPerSecond / rate_hz));
}

const std::vector<std::string>& SensorSuite::names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const SensorRate& rate : kRates) n.emplace_back(rate.name);
    return n;
  }();
  return names;
}

SensorSuite::SensorSuite(std::uint64_t seed, const LocalFrame& frame, SonarGeometry sonar, PayloadSensors payloads)
    : frame_(frame), sonar_(sonar), payloads_(payloads) {
  static_assert(kRates.size() == static_cast<std::size_t>(Id::Count), "one rate per sensor");
  for (std::size_t i = 0; i < kRates.size(); ++i) {
    Sensor& s = sensors_[i];
    s.rate_hz = i == static_cast<std::size_t>(Id::Fls) ? sonar_.rate_hz : kRates[i].hz;
    if (i == static_cast<std::size_t>(Id::SideScan) && payloads_.side_scan) s.rate_hz = payloads_.side_scan->rate_hz;
    s.rng.seed(seed * 1000003u + i + 1);
  }
  // A sensor whose payload section is not attached is never due.
  if (!payloads_.dvl) sensor(Id::Dvl).next_due = std::numeric_limits<TimeUs>::max();
  if (!payloads_.side_scan) sensor(Id::SideScan).next_due = std::numeric_limits<TimeUs>::max();
  clutter_rng_.seed(seed * 1000003u + kClutterStream);
  // The rays' directions in the body frame never change: their trigonometry was a third of a scan.
  for (int b = 0; b < sonar_.beams; ++b) {
    const double azimuth = beamAzimuth(b);
    for (int k = 0; k < sonar_.rays_per_beam; ++k) {
      const double elevation =
          (-sonar_.beam_height_deg / 2 + sonar_.beam_height_deg * k / (sonar_.rays_per_beam - 1)) * kDeg;
      fls_rays_.emplace_back(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                             -std::sin(elevation));
    }
  }
}

double SensorSuite::beamAzimuth(int beam) const {
  return (-sonar_.sector_deg / 2 + sonar_.beam_width_deg * (beam + 0.5)) * kDeg;
}

SensorSuite::Sensor& SensorSuite::sensorNamed(const std::string& name) {
  const auto& all = names();
  const auto found = std::find(all.begin(), all.end(), name);
  if (found == all.end()) throw std::out_of_range("no sensor named '" + name + "'");
  return sensors_[static_cast<std::size_t>(found - all.begin())];
}

TimeUs SensorSuite::nextDue() const {
  TimeUs earliest = std::numeric_limits<TimeUs>::max();
  for (const Sensor& s : sensors_) earliest = std::min(earliest, s.next_due);
  return earliest;
}

void SensorSuite::setStuck(const std::string& sensor, bool stuck) { sensorNamed(sensor).stuck = stuck; }
void SensorSuite::setDropout(const std::string& sensor, TimeUs until) { sensorNamed(sensor).dropout_until = until; }
void SensorSuite::setNoiseFactor(const std::string& sensor, double factor) { sensorNamed(sensor).noise_factor = factor; }

double SensorSuite::noise(Sensor& sensor, double sigma) { return sigma * sensor.noise_factor * normal_(sensor.rng); }

template <class M>
void SensorSuite::publish(Sensor& sensor, const Channel<M>& channel, M message, TimeUs now, const Emit& emit) {
  if (sensor.stuck && sensor.last.has_value()) message = std::any_cast<M>(sensor.last);
  else sensor.last = message;
  message.utime = now;
  emit(channel.name, AnyMessage::of(std::move(message)));
}

void SensorSuite::sample(TimeUs now, const SensedWorld& w, const Environment& env, const Emit& emit) {
  const HullState& h = w.hull;
  const Eigen::Matrix3d& r = h.body_to_world;
  const double depth = -h.position.z();
  auto due = [&](Id id) -> Sensor* {
    Sensor& s = sensor(id);
    if (now < s.next_due) return nullptr;
    // The next slot follows this slot, not `now` (issue 7: taking it from `now` stretched every
    // period to the next physics step, 20 Hz became 16.7 Hz). Slots a late caller missed are
    // skipped in one jump, never emitted in a burst.
    s.next_index = std::max(s.next_index + 1, static_cast<std::int64_t>(std::floor(toSeconds(now) * s.rate_hz)));
    while ((s.next_due = periodicTime(s.rate_hz, s.next_index)) <= now) ++s.next_index;
    return now < s.dropout_until ? nullptr : &s;
  };
  const bool on = w.powered;
  if (Sensor* s = due(Id::Depth)) {
    depth_t m{};
    m.depth_m = std::max(0.0, depth + noise(*s, 0.02));
    m.valid = on;
    publish(*s, channel::kDepth, m, now, emit);
  }
  if (Sensor* s = due(Id::Altimeter)) {
    altimeter_t m{};
    m.max_range_m = kAltimeterMaxRange;
    const Eigen::Vector3d down_axis = nedToUp(r.col(2));
    auto hit = env.castRay(h.position, down_axis, kAltimeterMaxRange);
    m.echo = on && hit && hit->target != RayHit::Target::Surface;
    m.range_m = m.echo ? std::max(0.0, hit->range + noise(*s, 0.05)) : kAltimeterMaxRange;
    m.valid = on;
    publish(*s, channel::kAltimeter, m, now, emit);
  }
  if (Sensor* s = due(Id::Compass)) {
    attitude_t m{};
    m.heading_rad = wrapTwoPi(h.euler.z() + noise(*s, 0.5 * kDeg));
    m.pitch_rad = h.euler.y() + noise(*s, 0.2 * kDeg);
    m.roll_rad = h.euler.x() + noise(*s, 0.2 * kDeg);
    m.valid = on;
    publish(*s, channel::kAttitude, m, now, emit);
  }
  if (Sensor* s = due(Id::Imu)) {
    imu_t m{};
    for (int i = 0; i < 3; ++i) {
      m.rate_rad_s[i] = h.body_rates[i] + noise(*s, 0.002);
      m.accel_m_s2[i] = h.body_acceleration[i] + noise(*s, 0.02);
    }
    m.valid = on;
    publish(*s, channel::kImu, m, now, emit);
  }
  if (Sensor* s = due(Id::Dvl)) {
    dvl_t m{};
    const double altitude = env.seabedDepth(h.position.x(), h.position.y()) - depth;
    m.bottom_lock = on && altitude < kDvlMaxRange && altitude > 0.3;
    const Eigen::Vector3d ground_ned(h.velocity.x(), h.velocity.y(), -h.velocity.z());
    const Eigen::Vector3d v_body = r.transpose() * ground_ned;
    for (int i = 0; i < 3; ++i) m.velocity_m_s[i] = m.bottom_lock ? v_body[i] + noise(*s, 0.01) : 0.0;
    // Water track measures a layer a few metres below the transducer, so it needs that much water.
    m.water_track = on && altitude > kDvlWaterLayerM;
    const Eigen::Vector3d water_ned(h.velocity.x() - w.current.x(), h.velocity.y() - w.current.y(), -h.velocity.z());
    const Eigen::Vector3d water_body = r.transpose() * water_ned;
    for (int i = 0; i < 3; ++i) m.water_velocity_m_s[i] = m.water_track ? water_body[i] + noise(*s, 0.02) : 0.0;
    m.altitude_m = m.bottom_lock ? altitude + noise(*s, 0.05) : 0.0;
    m.valid = on;
    publish(*s, channel::kDvl, m, now, emit);
  }
  if (Sensor* s = due(Id::Gps)) {
    gps_fix_t m{};
    m.fix = on && !w.gps_lost && depth < kGpsAntennaDepth && uniform_(s->rng) > kGpsDropProbability;
    if (m.fix) {
      m.x_m = h.position.x() + noise(*s, 1.5);
      m.y_m = h.position.y() + noise(*s, 1.5);
      frame_.toGeodetic(m.x_m, m.y_m, m.latitude_deg, m.longitude_deg);
      m.hdop = 1.2f;
      m.satellites = 9;
    }
    publish(*s, channel::kGps, m, now, emit);
  }
  if (Sensor* s = due(Id::Fls)) sampleFls(*s, now, w, env, emit);
  if (Sensor* s = due(Id::SideScan)) sampleSideScan(*s, now, w, env, emit);
  if (Sensor* s = due(Id::Leak)) {
    for (const std::string& section : kSections) {
      leak_t m{};
      m.section = section;
      m.leak = w.leaking_sections.contains(section);
      m.valid = on;
      publish(*s, channel::kLeak, m, now, emit);
    }
  }
  if (Sensor* s = due(Id::Temperature)) {
    temperature_t m{};
    m.section = "c3";
    m.celsius = w.internal_temperature_c + noise(*s, 0.2);
    m.valid = on;
    publish(*s, channel::kTemperature, m, now, emit);
  }
  if (Sensor* s = due(Id::Battery)) {
    battery_t m{};
    m.capacity_wh = w.battery_capacity_wh;
    m.remaining_wh = w.battery_remaining_wh;
    m.remaining_fraction = w.battery_remaining_wh / w.battery_capacity_wh;
    m.current_a = w.battery_current_a + noise(*s, 0.05);
    m.voltage_v = w.bus_voltage_v;
    m.valid = true;  // the gauge lives on the battery side of the power cut
    publish(*s, channel::kBattery, m, now, emit);
  }
  if (due(Id::Actuators) != nullptr) {
    auto actuator = [&](const char* name, double commanded, double measured, double current) {
      actuator_status_t m{};
      m.utime = now;
      m.device = name;
      m.commanded = commanded;
      m.measured = on ? measured : 0.0;
      m.current_a = on ? current : 0.0;
      m.valid = on;
      emit(channel::kActuators.name, AnyMessage::of(m));
    };
    actuator("thruster", w.thruster_command_percent, w.thruster_measured_percent, w.thruster_current_a);
    actuator("rudder", w.rudder_command_rad, w.rudder_rad, 0.3);
    actuator("elevator", w.elevator_command_rad, w.elevator_rad, 0.3);
  }
}

// Thesis 3.5.1: vertical fan beams across the horizontal sector; each returns its first echo.
void SensorSuite::sampleFls(Sensor& s, TimeUs now, const SensedWorld& w, const Environment& env, const Emit& emit) {
  const HullState& h = w.hull;
  sonar_scan_t m{};
  m.beam_count = static_cast<std::int16_t>(sonar_.beams);
  m.max_range_m = static_cast<float>(sonar_.max_range_m);
  m.beam_width_rad = static_cast<float>(sonar_.beam_width_deg * kDeg);
  m.beam_height_rad = static_cast<float>(sonar_.beam_height_deg * kDeg);
  m.valid = w.powered;
  const Eigen::Vector3d nose = h.position + nedToUp(h.body_to_world.col(0)) * 0.8;
  for (int b = 0; b < sonar_.beams; ++b) {
    const double azimuth = beamAzimuth(b);
    double range = sonar_.max_range_m;
    if (w.powered) {
      for (int k = 0; k < sonar_.rays_per_beam; ++k) {
        const Eigen::Vector3d& body = fls_rays_[static_cast<std::size_t>(b * sonar_.rays_per_beam + k)];
        if (auto hit = env.castRay(nose, nedToUp(h.body_to_world * body), range)) range = std::min(range, hit->range);
      }
      if (range < sonar_.max_range_m) range = std::clamp(range + noise(s, sonar_.range_noise_m), 0.0, sonar_.max_range_m);
      if (const auto clutter = clutterRange()) range = std::min(range, *clutter);  // the first echo wins
    }
    m.beam_angle_rad.push_back(static_cast<float>(azimuth));
    m.range_m.push_back(static_cast<float>(range));
  }
  publish(s, channel::kSonar, m, now, emit);
}

// A target passed abeam (its along-track offset changed sign since the last ping) inside a
// side's swath is a contact with the probability of detectionProbability().
void SensorSuite::sampleSideScan(Sensor& s, TimeUs now, const SensedWorld& w, const Environment& env, const Emit& emit) {
  const SideScanGeometry& g = *payloads_.side_scan;
  const HullState& h = w.hull;
  const Eigen::Vector3d forward_ned = h.body_to_world.col(0);
  const Eigen::Vector2d forward = Eigen::Vector2d(forward_ned.x(), forward_ned.y()).normalized();
  const Eigen::Vector2d starboard(-forward.y(), forward.x());
  const double depth = -h.position.z();
  const double altitude = env.seabedDepth(h.position.x(), h.position.y()) - depth;
  side_scan_t m{};
  m.valid = w.powered;
  m.range_m = g.range_m;
  m.altitude_m = w.powered ? std::max(0.0, altitude + g.altitude_noise_m * s.noise_factor * side_scan_normal_(s.rng)) : 0.0;
  const auto& targets = env.targets();
  target_along_.resize(targets.size(), -1);
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const Eigen::Vector2d offset(targets[i].x - h.position.x(), targets[i].y - h.position.y());
    const double along = offset.dot(forward), previous = target_along_[i];
    target_along_[i] = along;
    if (!(w.powered && previous > 0 && along <= 0)) continue;
    const double across = offset.dot(starboard);
    const double height = env.seabedDepth(targets[i].x, targets[i].y) - depth;
    const auto swath = swathAt(g, height);
    const double p = swath ? detectionProbability(g, *swath, std::abs(across)) : 0.0;
    if (p <= 0 || uniform_(s.rng) >= p) continue;
    side_scan_contact_t c{};
    c.side = across >= 0 ? side_scan_contact_t::STARBOARD : side_scan_contact_t::PORT;
    c.slant_range_m = std::hypot(across, height) + g.range_noise_m * s.noise_factor * side_scan_normal_(s.rng);
    c.strength = p;
    m.contacts.push_back(c);
  }
  m.contact_count = static_cast<std::int16_t>(m.contacts.size());
  publish(s, channel::kSideScan, m, now, emit);
}

std::optional<double> SensorSuite::clutterRange() {
  const SonarClutter& c = sonar_.clutter;
  if (c.rate_per_beam <= 0 || uniform_(clutter_rng_) >= c.rate_per_beam) return std::nullopt;
  const double u = uniform_(clutter_rng_);
  const double band = c.far_m - c.near_m;
  if (c.spread == SonarClutter::Spread::Uniform || band <= 0) return c.near_m + u * std::max(band, 0.0);
  // Inverse of the exponential distribution's CDF, truncated to the band.
  const double decay = band / 3;
  return c.near_m - decay * std::log1p(-u * (1 - std::exp(-band / decay)));
}

}  // namespace starfish::sim
