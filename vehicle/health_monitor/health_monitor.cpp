#include "health_monitor.hpp"

#include <algorithm>

#include <cmath>

namespace starfish {
namespace {
constexpr double kSilentPeriods = 2.5;
}  // namespace

HealthMonitor::HealthMonitor(Thresholds thresholds, const std::vector<std::string>& payloads) : thresholds_(thresholds) {
  for (const char* device : {"depth", "attitude", "imu", "battery", "fls", "thruster", "rudder", "elevator"})
    expect(device, health_record_t::ABORT);
  for (const char* device : {"altimeter", "dvl", "gps"}) expect(device, health_record_t::INFO);
  // Thesis 3.5.5: "all the devices in the AUV including the optional payload section".
  for (const std::string& payload : payloads) expect("payload." + payload, health_record_t::INFO);
}

void HealthMonitor::expect(const std::string& device, std::int8_t severity) {
  Device& d = devices_[device];
  d.usual_severity = severity;
  d.severity = severity;
}

void HealthMonitor::record(const std::string& device, TimeUs t, std::int8_t health, std::int8_t severity,
                           const std::string& detail) {
  auto [it, added] = devices_.try_emplace(device);
  Device& d = it->second;
  if (added) d.usual_severity = severity;
  if (d.seen) d.period = t - d.last;
  d.seen = true;
  d.last = t;
  d.health = health;
  d.severity = severity;
  d.detail = detail;
}

void HealthMonitor::recordUsual(const std::string& device, TimeUs t, bool healthy, const std::string& detail,
                                std::int8_t health_when_bad) {
  // record() with the device's usual severity, in one look-up and without building the detail
  // text: every sensor message comes through here.
  Device& d = devices_.try_emplace(device).first->second;
  if (d.seen) d.period = t - d.last;
  d.seen = true;
  d.last = t;
  d.health = healthy ? health_record_t::HEALTHY : health_when_bad;
  d.severity = d.usual_severity;
  if (healthy) d.detail = "ok";
  else d.detail = detail;
}

void HealthMonitor::onSensor(const std::string& device, TimeUs t, bool valid) { recordUsual(device, t, valid, "no reading"); }

void HealthMonitor::onDepth(TimeUs t, bool valid, double depth_m) {
  if (valid) depth_check_.onDepth(t, depth_m);
  const std::string why = depth_check_.disagreement();
  recordUsual("depth", t, valid && why.empty(), valid ? why : "no reading");
}

void HealthMonitor::onAttitude(TimeUs t, bool valid, double heading_rad, double pitch_rad, double roll_rad) {
  if (valid) {
    depth_check_.onAttitude(pitch_rad, roll_rad);
    compass_check_.onCompass(t, heading_rad, pitch_rad, roll_rad);
  }
  const std::string why = compass_check_.disagreement();
  recordUsual("attitude", t, valid && why.empty(), valid ? why : "no reading");
}

void HealthMonitor::onImu(TimeUs t, bool valid, const double rate_rad_s[3]) {
  if (valid) compass_check_.onGyro(t, rate_rad_s[1], rate_rad_s[2]);
  onSensor("imu", t, valid);
}

void HealthMonitor::onPayload(const std::string& device, TimeUs t, std::int8_t health, const std::string& detail) {
  const std::string name = "payload." + device;
  if (health == health_record_t::HEALTHY) record(name, t, health, health_record_t::INFO, "ok");
  else if (health == health_record_t::DEGRADED || health == health_record_t::FAILED)
    record(name, t, health, health_record_t::INFO, detail);
  else record(name, t, health_record_t::FAILED, health_record_t::INFO, "unknown health " + std::to_string(health));
}

void HealthMonitor::onDvl(TimeUs t, bool valid, const double velocity_body[3], bool velocity_valid) {
  if (valid && velocity_valid) depth_check_.onDvl(t, velocity_body);
  onSensor("dvl", t, valid);
}

void HealthMonitor::onLeak(const std::string& section, TimeUs t, bool valid, bool leak) {
  const std::string device = "leak." + section;
  if (!valid) record(device, t, health_record_t::FAILED, health_record_t::ABORT, "detector dead");
  else if (leak) record(device, t, health_record_t::FAILED, health_record_t::EMERGENCY, "water in " + section);
  else record(device, t, health_record_t::HEALTHY, health_record_t::EMERGENCY, "dry");
}

void HealthMonitor::onTemperature(const std::string& section, TimeUs t, bool valid, double celsius) {
  const std::string device = "temperature." + section;
  if (!valid || !std::isfinite(celsius)) record(device, t, health_record_t::FAILED, health_record_t::INFO, "no reading");
  else if (celsius > thresholds_.maximum_temperature_c)
    record(device, t, health_record_t::DEGRADED, health_record_t::ABORT,
           std::to_string(static_cast<int>(celsius)) + " C over limit");
  else record(device, t, health_record_t::HEALTHY, health_record_t::ABORT, "ok");
}

void HealthMonitor::onBattery(TimeUs t, bool valid, double remaining_fraction) {
  if (!valid || !std::isfinite(remaining_fraction)) recordUsual("battery", t, false, "gauge unreadable");
  else if (remaining_fraction < thresholds_.minimum_battery_fraction)
    recordUsual("battery", t, false, std::to_string(static_cast<int>(remaining_fraction * 100)) + "% left",
                health_record_t::DEGRADED);
  else recordUsual("battery", t, true, "");
}

void HealthMonitor::onActuator(const std::string& device, TimeUs t, bool valid, double commanded, double measured) {
  if (!valid) return recordUsual(device, t, false, "driver not answering");
  const bool thruster = device == "thruster";
  const bool following = thruster ? std::abs(commanded) < thresholds_.thruster_idle_percent ||
                                        std::abs(measured) >= thresholds_.thruster_follow_fraction * std::abs(commanded)
                                  : std::abs(commanded - measured) < thresholds_.fin_tolerance_rad;
  Device& d = devices_[device];
  if (following) d.disagreeing_since = -1;
  else if (d.disagreeing_since < 0) d.disagreeing_since = t;
  const bool failed = d.disagreeing_since >= 0 && t - d.disagreeing_since >= thresholds_.actuator_grace;
  recordUsual(device, t, !failed, "not following its command");
}

std::vector<health_record_t> HealthMonitor::records(TimeUs now) const {
  std::vector<health_record_t> out;
  out.reserve(devices_.size());
  for (const auto& [name, d] : devices_) {
    health_record_t r;
    r.utime = d.last;
    r.device = name;
    r.health = d.health;
    r.severity = d.severity;
    r.detail = d.detail;
    // Silent for the device timeout, or for several of its own reporting periods if it reports
    // more slowly than that (the temperature sensors report every 5 s).
    const TimeUs timeout = std::max(thresholds_.device_timeout, static_cast<TimeUs>(kSilentPeriods * d.period));
    if (!d.seen || now - d.last > timeout) {
      r.health = health_record_t::NO_DATA;
      r.severity = d.seen || now - watching_since_ > timeout ? d.usual_severity : health_record_t::INFO;
      r.detail = d.seen ? "silent for " + std::to_string(toSeconds(now - d.last)).substr(0, 5) + " s" : "no report yet";
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace starfish
