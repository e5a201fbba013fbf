#include "health_monitor_component.hpp"

#include <cmath>
#include <starfish/actuator_status_t.hpp>
#include <starfish/altimeter_t.hpp>
#include <starfish/attitude_t.hpp>
#include <starfish/battery_t.hpp>
#include <starfish/depth_t.hpp>
#include <starfish/dvl_t.hpp>
#include <starfish/gps_fix_t.hpp>
#include <starfish/health_report_t.hpp>
#include <starfish/imu_t.hpp>
#include <starfish/leak_t.hpp>
#include <starfish/sonar_scan_t.hpp>
#include <starfish/temperature_t.hpp>

#include "common/request_reply.hpp"
#include "health_monitor.hpp"

namespace starfish {
namespace {

constexpr TimeUs kActuatorGrace = 2 * kMicrosPerSecond;  // longer than a thruster spin-up or a fin slew

// Wiring only: sensor messages become device reports; records go out on HEALTH and to GET "health".
class HealthMonitorComponent final : public C2Component {
 public:
  HealthMonitorComponent(const std::string& name, ComponentContext& context, const ComponentSettings& settings,
                         const VehicleConfig& config)
      : C2Component(name, context),
        responder_(name, context),
        publish_period_(fromSeconds(settings.number("publish_period_s", 1.0))),
        max_temperature_c_(config.limits.maximum_temperature_c),
        min_battery_fraction_(config.limits.minimum_battery_fraction) {
    const TimeUs timeout = fromSeconds(settings.number("device_timeout_s", 3.0));
    for (const char* device : {"depth", "attitude", "imu", "battery", "fls", "thruster", "rudder", "elevator"})
      monitor_.expect(device, {health_record_t::ABORT, timeout});
    for (const char* device : {"altimeter", "dvl", "gps"}) monitor_.expect(device, {health_record_t::INFO, timeout});
    subscribeSensors();
    responder_.serve<health_report_t>("health", [this] { return std::optional(report()); });
  }

 protected:
  void run(TimeUs now) override { publishIfDue(now); }
  void standby(TimeUs now) override { publishIfDue(now); }
  void initialise(TimeUs) override { apply(Event::Initialised, "monitoring devices"); }
  // The monitor runs in every live state: vehicle health matters before and after a mission.
  void suspended(TimeUs now) override { publishIfDue(now); }

 private:
  void subscribeSensors() {
    subscribe<depth_t>(channel::kDepth, [this](const depth_t& m) { monitor_.report("depth", m.utime, m.valid, "no reading"); });
    subscribe<altimeter_t>(channel::kAltimeter,
                           [this](const altimeter_t& m) { monitor_.report("altimeter", m.utime, m.valid, "no reading"); });
    subscribe<attitude_t>(channel::kAttitude, [this](const attitude_t& m) { monitor_.report("attitude", m.utime, m.valid, "no reading"); });
    subscribe<imu_t>(channel::kImu, [this](const imu_t& m) { monitor_.report("imu", m.utime, m.valid, "no reading"); });
    subscribe<dvl_t>(channel::kDvl, [this](const dvl_t& m) { monitor_.report("dvl", m.utime, m.valid, "no reading"); });
    subscribe<gps_fix_t>(channel::kGps, [this](const gps_fix_t& m) { monitor_.report("gps", m.utime, true); });
    subscribe<sonar_scan_t>(channel::kSonar, [this](const sonar_scan_t& m) { monitor_.report("fls", m.utime, m.valid, "no reading"); });
    subscribe<leak_t>(channel::kLeak, [this](const leak_t& m) {
      const std::string device = "leak." + m.section;
      if (!m.valid) monitor_.reportWithSeverity(device, m.utime, health_record_t::FAILED, health_record_t::ABORT, "detector dead");
      else if (m.leak) monitor_.reportWithSeverity(device, m.utime, health_record_t::FAILED, health_record_t::EMERGENCY, "water in " + m.section);
      else monitor_.reportWithSeverity(device, m.utime, health_record_t::HEALTHY, health_record_t::EMERGENCY, "dry");
    });
    subscribe<temperature_t>(channel::kTemperature, [this](const temperature_t& m) {
      const std::string device = "temperature." + m.section;
      if (!m.valid) monitor_.reportWithSeverity(device, m.utime, health_record_t::FAILED, health_record_t::INFO, "no reading");
      else if (m.celsius > max_temperature_c_)
        monitor_.reportWithSeverity(device, m.utime, health_record_t::DEGRADED, health_record_t::ABORT,
                                    std::to_string(static_cast<int>(m.celsius)) + " C over limit");
      else monitor_.reportWithSeverity(device, m.utime, health_record_t::HEALTHY, health_record_t::ABORT, "ok");
    });
    subscribe<actuator_status_t>(channel::kActuators, [this](const actuator_status_t& m) {
      const bool thruster = m.device == "thruster";
      // A thruster must turn at a fifth of its command or more; a fin must be within 5 degrees.
      const bool following = thruster ? std::abs(m.commanded) < 10 || std::abs(m.measured) >= 0.2 * std::abs(m.commanded)
                                      : std::abs(m.commanded - m.measured) < 0.0873;
      monitor_.reportActuator(m.device, m.utime, m.valid, following, kActuatorGrace);
    });
    subscribe<battery_t>(channel::kBattery, [this](const battery_t& m) {
      if (!m.valid) monitor_.report("battery", m.utime, false, "gauge unreadable");
      else if (m.remaining_fraction < min_battery_fraction_)
        monitor_.report("battery", m.utime, false,
                        std::to_string(static_cast<int>(m.remaining_fraction * 100)) + "% left", health_record_t::DEGRADED);
      else monitor_.report("battery", m.utime, true);
    });
  }

  health_report_t report() const {
    health_report_t r;
    r.utime = now();
    r.records = monitor_.records(now());
    r.count = static_cast<std::int16_t>(r.records.size());
    return r;
  }

  void publishIfDue(TimeUs now) {
    if (now < next_publish_) return;
    next_publish_ = now + publish_period_;
    send(channel::kHealth, report());
  }

  HealthMonitor monitor_;
  Responder responder_;
  TimeUs publish_period_;
  TimeUs next_publish_ = 0;
  double max_temperature_c_;
  double min_battery_fraction_;
};

}  // namespace

std::unique_ptr<C2Component> makeHealthMonitorComponent(const std::string& name, ComponentContext& context,
                                                        const ComponentSettings& settings,
                                                        const VehicleConfig& config) {
  return std::make_unique<HealthMonitorComponent>(name, context, settings, config);
}

}  // namespace starfish
