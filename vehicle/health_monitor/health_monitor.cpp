#include "health_monitor.hpp"

namespace starfish {

void HealthMonitor::expect(const std::string& device, DevicePolicy policy) {
  Device& d = devices_[device];
  d.policy = policy;
  d.severity = policy.severity;
}

void HealthMonitor::report(const std::string& device, TimeUs t, bool healthy, const std::string& detail,
                           std::int8_t health_when_bad) {
  auto [it, added] = devices_.try_emplace(device);
  Device& d = it->second;
  reportWithSeverity(device, t, healthy ? health_record_t::HEALTHY : health_when_bad, d.policy.severity,
                     healthy ? "ok" : detail);
}

void HealthMonitor::reportWithSeverity(const std::string& device, TimeUs t, std::int8_t health, std::int8_t severity,
                                       const std::string& detail) {
  Device& d = devices_[device];
  d.seen = true;
  d.last = t;
  d.health = health;
  d.severity = severity;
  d.detail = detail;
}

void HealthMonitor::reportActuator(const std::string& device, TimeUs t, bool valid, bool following, TimeUs grace) {
  Device& d = devices_[device];
  if (!valid) return report(device, t, false, "driver not answering");
  if (following) d.disagreeing_since = -1;
  else if (d.disagreeing_since < 0) d.disagreeing_since = t;
  const bool failed = d.disagreeing_since >= 0 && t - d.disagreeing_since >= grace;
  report(device, t, !failed, "not following its command");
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
    if (!d.seen || now - d.last > d.policy.timeout) {
      r.health = health_record_t::NO_DATA;
      r.severity = d.policy.severity;
      r.detail = d.seen ? "silent for " + std::to_string(toSeconds(now - d.last)).substr(0, 5) + " s" : "no report yet";
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace starfish
