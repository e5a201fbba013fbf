#pragma once
#include <map>
#include <string>
#include <vector>

#include <starfish/health_record_t.hpp>

#include "common/time.hpp"
#include "compass_cross_check.hpp"
#include "depth_cross_check.hpp"

namespace starfish {

// Thesis 3.5.5: keeps one health record per device of the STARFISH AUV from what each device
// reports of itself, and decides each record's health and severity by the rules below. A device
// that stops reporting for longer than the device timeout is NO_DATA. Knows nothing of the bus.
class HealthMonitor {
 public:
  struct Thresholds {
    TimeUs device_timeout = 3 * kMicrosPerSecond;
    double maximum_temperature_c = 60;
    double minimum_battery_fraction = 0.1;
    TimeUs actuator_grace = 2 * kMicrosPerSecond;  // longer than a thruster spin-up or a fin slew
    double thruster_idle_percent = 10;             // below: any speed follows the command
    double thruster_follow_fraction = 0.2;         // turning at a fifth of the command follows it
    double fin_tolerance_rad = 0.0873;             // a fin within 5 degrees of its command follows it
  };

  // Expects the STARFISH devices: navigation and safety sensors and the actuators demand an
  // ABORT when unhealthy; the altimeter, DVL and GPS are INFO (navigation copes without them).
  // And each payload that has a Scientist, as "payload.NAME", INFO: the Chief_Scientist and the
  // Captain decide what a payload's failure means for the mission (docs/payloads.md).
  explicit HealthMonitor(Thresholds thresholds, const std::vector<std::string>& payloads = {});

  // A sensor's own validity flag: healthy when valid, FAILED with "no reading" when not.
  void onSensor(const std::string& device, TimeUs t, bool valid);
  // The depth sensor: FAILED when not valid, and when it disagrees with the DVL's vertical travel
  // (stuck, docs/safety.md); the attitude and the DVL feed that cross-check.
  void onDepth(TimeUs t, bool valid, double depth_m);
  // The compass: FAILED when not valid, and when its heading disagrees with the IMU's turn
  // (stuck, docs/safety.md); the IMU's body rates feed that cross-check.
  void onAttitude(TimeUs t, bool valid, double heading_rad, double pitch_rad, double roll_rad);
  void onImu(TimeUs t, bool valid, const double rate_rad_s[3]);
  void onDvl(TimeUs t, bool valid, const double velocity_body[3], bool velocity_valid);
  // Water in a section is an EMERGENCY; a dead detector demands an ABORT.
  void onLeak(const std::string& section, TimeUs t, bool valid, bool leak);
  // Over the limit is DEGRADED and demands an ABORT; an unreadable sensor is only INFO.
  void onTemperature(const std::string& section, TimeUs t, bool valid, double celsius);
  // Below the minimum charge is DEGRADED (ABORT); an unreadable gauge is FAILED.
  void onBattery(TimeUs t, bool valid, double remaining_fraction);
  // A payload's health as its Scientist reports it (payload_state_t's HEALTHY, DEGRADED, FAILED).
  void onPayload(const std::string& device, TimeUs t, std::int8_t health, const std::string& detail);
  // An actuator fails once its feedback has disagreed with its command for the grace time.
  void onActuator(const std::string& device, TimeUs t, bool valid, double commanded, double measured);

  // From when devices are expected to have reported: one not heard from within its timeout of that
  // is NO_DATA with its usual severity; before, NO_DATA for information only (a monitor just started).
  void watchFrom(TimeUs now) { watching_since_ = now; }
  std::vector<health_record_t> records(TimeUs now) const;
  const Thresholds& thresholds() const { return thresholds_; }

 private:
  struct Device {
    std::int8_t usual_severity = health_record_t::ABORT;
    bool seen = false;
    TimeUs last = 0;
    TimeUs period = 0;  // between its last two reports
    std::int8_t health = health_record_t::NO_DATA;
    std::int8_t severity = health_record_t::ABORT;
    std::string detail = "no report yet";
    TimeUs disagreeing_since = -1;
  };
  void expect(const std::string& device, std::int8_t severity);
  void record(const std::string& device, TimeUs t, std::int8_t health, std::int8_t severity, const std::string& detail);
  void recordUsual(const std::string& device, TimeUs t, bool healthy, const std::string& detail,
                   std::int8_t health_when_bad = health_record_t::FAILED);

  Thresholds thresholds_;
  std::map<std::string, Device> devices_;
  DepthCrossCheck depth_check_;
  CompassCrossCheck compass_check_;
  TimeUs watching_since_ = 0;
};

}  // namespace starfish
