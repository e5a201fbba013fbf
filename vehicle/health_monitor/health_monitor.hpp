#pragma once
#include <map>
#include <string>
#include <vector>

#include <starfish/health_record_t.hpp>

#include "common/time.hpp"

namespace starfish {

// Thesis 3.5.5: keeps one health record per device from what each device reports of itself.
// A device that stops reporting for longer than its timeout is NO_DATA.
class HealthMonitor {
 public:
  struct DevicePolicy {
    std::int8_t severity = health_record_t::ABORT;  // what an unhealthy state of this device demands
    TimeUs timeout = 3 * kMicrosPerSecond;
  };

  void expect(const std::string& device, DevicePolicy policy);
  // A device's own report: healthy, or unhealthy with a reason. Unknown devices are added.
  void report(const std::string& device, TimeUs t, bool healthy, const std::string& detail = "",
              std::int8_t health_when_bad = health_record_t::FAILED);
  // Overrides the device's usual severity for this report (e.g. a leak is always EMERGENCY).
  void reportWithSeverity(const std::string& device, TimeUs t, std::int8_t health, std::int8_t severity,
                          const std::string& detail);
  // An actuator is failed once its feedback has disagreed with its command for `grace`.
  void reportActuator(const std::string& device, TimeUs t, bool valid, bool following, TimeUs grace);
  std::vector<health_record_t> records(TimeUs now) const;

 private:
  struct Device {
    DevicePolicy policy;
    bool seen = false;
    TimeUs last = 0;
    std::int8_t health = health_record_t::NO_DATA;
    std::int8_t severity = health_record_t::ABORT;
    std::string detail = "no report yet";
    TimeUs disagreeing_since = -1;
  };
  std::map<std::string, Device> devices_;
};

}  // namespace starfish
