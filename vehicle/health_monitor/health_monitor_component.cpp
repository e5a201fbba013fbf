#include "health_monitor_component.hpp"

#include "common/request_reply.hpp"
#include "health_monitor.hpp"

namespace starfish {
namespace {

// Wiring only: sensor messages into the HealthMonitor; records go out on HEALTH and to GET "health".
class HealthMonitorComponent final : public C2Component {
 public:
  HealthMonitorComponent(const std::string& name, ComponentContext& context, HealthMonitor::Thresholds thresholds,
                         std::vector<std::string> payloads, TimeUs publish_period)
      : C2Component(name, context),
        thresholds_(thresholds),
        payloads_(std::move(payloads)),
        monitor_(thresholds, payloads_),
        responder_(name, context, &declarations()),
        publish_period_(publish_period) {
    subscribeSensors();
    responder_.serve<health_report_t>("health", [this] { return std::optional(report()); });
  }

 protected:
  void run(TimeUs now) override { publishIfDue(now); }
  void standby(TimeUs now) override { publishIfDue(now); }
  void initialise(TimeUs now) override {
    monitor_.watchFrom(now);
    apply(Event::Initialised, "monitoring devices");
  }
  // The monitor runs in every live state: vehicle health matters before and after a mission.
  void suspended(TimeUs now) override { publishIfDue(now); }
  // RESET forgets every device's history: each is NO_DATA until it reports again.
  void clear() override {
    monitor_ = HealthMonitor(thresholds_, payloads_);
    next_publish_ = 0;
  }

 private:
  void subscribeSensors() {
    subscribe(channel::kDepth, [this](const depth_t& m) { monitor_.onDepth(m.utime, m.valid, m.depth_m); });
    subscribe(channel::kAltimeter, [this](const altimeter_t& m) { monitor_.onSensor("altimeter", m.utime, m.valid); });
    subscribe(channel::kAttitude,
              [this](const attitude_t& m) { monitor_.onAttitude(m.utime, m.valid, m.heading_rad, m.pitch_rad, m.roll_rad); });
    subscribe(channel::kImu, [this](const imu_t& m) { monitor_.onImu(m.utime, m.valid, m.rate_rad_s); });
    subscribe(channel::kDvl, [this](const dvl_t& m) {
      // Over ground when bottom-locked, else through the water: no current moves the hull vertically.
      monitor_.onDvl(m.utime, m.valid, m.bottom_lock ? m.velocity_m_s : m.water_velocity_m_s, m.bottom_lock || m.water_track);
    });
    subscribe(channel::kGps, [this](const gps_fix_t& m) { monitor_.onSensor("gps", m.utime, true); });
    subscribe(channel::kSonar, [this](const sonar_scan_t& m) { monitor_.onSensor("fls", m.utime, m.valid); });
    subscribe(channel::kLeak, [this](const leak_t& m) { monitor_.onLeak(m.section, m.utime, m.valid, m.leak); });
    subscribe(channel::kTemperature,
              [this](const temperature_t& m) { monitor_.onTemperature(m.section, m.utime, m.valid, m.celsius); });
    subscribe(channel::kActuators, [this](const actuator_status_t& m) {
      monitor_.onActuator(m.device, m.utime, m.valid, m.commanded, m.measured);
    });
    // A payload's health is its Scientist's report (the Chief_Scientist reads the same, docs/payloads.md).
    subscribe(channel::kPayloadState,
              [this](const payload_state_t& m) { monitor_.onPayload(m.device, m.utime, m.health, m.detail); });
    subscribe(channel::kBattery, [this](const battery_t& m) { monitor_.onBattery(m.utime, m.valid, m.remaining_fraction); });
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
    health_out_.send(report());
  }

  HealthMonitor::Thresholds thresholds_;
  std::vector<std::string> payloads_;  // those with a Scientist to report on them
  HealthMonitor monitor_;
  Responder responder_;
  TimeUs publish_period_;
  TimeUs next_publish_ = 0;
  Output<health_report_t> health_out_ = publishes(channel::kHealth);
};

}  // namespace

std::unique_ptr<C2Component> makeHealthMonitorComponent(const std::string& name, ComponentContext& context,
                                                        const ComponentSettings& settings,
                                                        const VehicleConfig& config) {
  HealthMonitor::Thresholds t;
  t.device_timeout = fromSeconds(settings.real(
      {"device_timeout_s", "s", 3, 0.1, 600, "a device silent for longer (or for 2.5 of its own reporting periods, if longer) is NO_DATA"}));
  t.maximum_temperature_c = config.limits.maximum_temperature_c;
  t.minimum_battery_fraction = config.limits.minimum_battery_fraction;
  const double period_s = settings.real({"publish_period_s", "s", 1, 0.05, 60, "how often HEALTH is published"});
  // The Advanced Navigation payload has no Scientist: its DVL is the "dvl" record.
  std::vector<std::string> payloads;
  for (const PayloadConfig& p : config.payloads)
    if (!p.scientist.empty()) payloads.push_back(p.name);
  return std::make_unique<HealthMonitorComponent>(name, context, t, std::move(payloads), fromSeconds(period_s));
}

}  // namespace starfish
