#include "safety_officer_component.hpp"

#include <cmath>
#include <numbers>

#include "common/chart_setting.hpp"
#include "common/request_reply.hpp"
#include "safety_officer.hpp"

namespace starfish {
namespace {

constexpr TimeUs kHealthTimeout = kMicrosPerSecond;

// Wiring only: every tick GET health from the Health_Monitor; LEAK, NAV_STATE, MISSION_TASKS and the
// operator's EMERGENCY in;
// on an emergency BALLAST_RELEASE, POWER_CUT and ACTUATOR_INHIBIT with the safety authority, itself;
// every action on SAFETY_ACTION for the Captain, and on EVENTS.
class SafetyOfficerComponent final : public C2Component {
 public:
  SafetyOfficerComponent(const std::string& name, ComponentContext& context, SafetyLimits limits, SafetyDebounce debounce,
                         std::string health_monitor)
      : C2Component(name, context),
        limits_(limits),
        debounce_(debounce),
        health_monitor_(std::move(health_monitor)),
        officer_(limits, debounce),
        requester_(name, context, &declarations()) {
    subscribe(channel::kLeak, [this](const leak_t& m) { officer_.onLeak(m, now()); });
    subscribe(channel::kNavState, [this](const nav_state_t& m) { officer_.onNav(m, now()); });
    subscribe(channel::kMissionTasks, [this](const mission_tasks_t& m) { officer_.onMission(m); });
    subscribe(channel::kMissionState, [this](const mission_state_t& m) { officer_.onMissionMode(m.mode); });
    subscribe(channel::kBattery, [this](const battery_t& m) { officer_.onBattery(m, now()); });
    subscribe(channel::kLegProgress, [this](const leg_progress_t& m) { officer_.onLeg(m.leg); });
    subscribe(channel::kFinCmd, [this](const fin_cmd_t& m) {
      if (m.authority == fin_cmd_t::AUTHORITY_CONTROLLER && std::isfinite(m.elevator_rad)) officer_.onElevatorCommand(m.elevator_rad);
    });
    subscribe(channel::kOperatorCommand, [this](const operator_command_t& m) {
      if (m.command == operator_command_t::EMERGENCY) officer_.onOperatorEmergency(now());
    });
  }

 protected:
  void initialise(TimeUs) override { apply(Event::Initialised, "watching"); }
  // The vehicle is watched whether or not a mission runs (thesis: as long as it is turned on).
  void standby(TimeUs now) override { watch(now); }
  void run(TimeUs now) override { watch(now); }
  void suspended(TimeUs now) override { watch(now); }
  // RESET forgets the breaches it was timing; an emergency already taken stays taken on the vehicle.
  void clear() override { officer_ = SafetyOfficer(limits_, debounce_); }

 private:
  void watch(TimeUs now) {
    requester_.expire(now);
    if (requester_.pending() == 0)
      requester_.ask(health_monitor_, "health", now, kHealthTimeout, [this](const Reply& reply) {
        health_report_t report;
        if (reply.decode(report)) officer_.onHealth(report, this->now());
      });
    officer_.watchHealthMonitor(health_monitor_, now);
    for (const safety_action_t& a : officer_.take()) act(a);
  }
  void act(const safety_action_t& a) {
    if (a.action == safety_action_t::EMERGENCY) {
      // Thesis 3.3.3: drop the ballast and cut the power at once, without the Captain.
      ballast_release_t ballast{};
      ballast.source = name();
      ballast.reason = a.reason;
      ballast.authority = ballast_release_t::AUTHORITY_SAFETY;
      ballast_out_.send(ballast);
      power_cut_t power{};
      power.source = name();
      power.reason = a.reason;
      power.authority = power_cut_t::AUTHORITY_SAFETY;
      power_out_.send(power);
      actuator_inhibit_t inhibit{};
      inhibit.source = name();
      inhibit.authority = actuator_inhibit_t::AUTHORITY_SAFETY;
      inhibit.thruster_inhibited = true;
      inhibit.reason = a.reason;
      inhibit_out_.send(inhibit);
      event("EMERGENCY: ballast released and power cut: " + a.reason);
    } else if (a.action == safety_action_t::RESTART) {
      event(a.reason + ": the Captain is to restart it");
    } else {
      event("ABORT demanded of the Captain: " + a.reason);
    }
    action_out_.sendAt(a.utime, a);
  }

  SafetyLimits limits_;
  SafetyDebounce debounce_;
  std::string health_monitor_;
  SafetyOfficer officer_;
  Requester requester_;
  Output<ballast_release_t> ballast_out_ = publishes(channel::kBallastRelease);
  Output<power_cut_t> power_out_ = publishes(channel::kPowerCut);
  Output<actuator_inhibit_t> inhibit_out_ = publishes(channel::kActuatorInhibit);
  Output<safety_action_t> action_out_ = publishes(channel::kSafetyAction);
};

}  // namespace

std::unique_ptr<C2Component> makeSafetyOfficerComponent(const std::string& name, ComponentContext& context,
                                                        const ComponentSettings& settings, const VehicleConfig& config) {
  constexpr double kDegree = std::numbers::pi / 180;
  SafetyLimits limits;
  limits.maximum_depth_m = config.limits.maximum_depth_m;
  limits.minimum_altitude_m = config.limits.minimum_altitude_m;
  limits.maximum_pitch_rad = config.limits.maximum_pitch_deg * kDegree;
  limits.maximum_roll_rad = config.limits.maximum_roll_deg * kDegree;
  // The chart the vehicle knows bounds where it may go (a flat seabed: its square).
  const std::shared_ptr<const Chart> chart = knownChart(settings);
  limits.operating_area = {{chart->originX(), chart->originY()}, {chart->maxX(), chart->originY()},
                           {chart->maxX(), chart->maxY()}, {chart->originX(), chart->maxY()}};
  limits.critical_battery_fraction = settings.real({"critical_battery_fraction", "", limits.critical_battery_fraction, 0, 0.5,
                                                    "below this battery fraction: EMERGENCY, while the ballast can still be released"});
  limits.hard_nose_up_rad = 0.9 * config.limits.maximum_fin_deg * kDegree;
  limits.runaway_descent_m_s = settings.real({"runaway_descent_m_s", "m/s", limits.runaway_descent_m_s, 0.05, 5,
                                              "still descending this fast with the elevator hard nose up: EMERGENCY"});
  limits.runaway_margin_m = settings.real({"runaway_margin_m", "m", limits.runaway_margin_m, 0.5, 50,
                                           "this much deeper than MaximumDepth is a runaway dive: EMERGENCY"});
  SafetyDebounce debounce;
  const auto seconds = [&](const char* key, TimeUs fallback, const char* description) {
    return fromSeconds(settings.real({key, "s", toSeconds(fallback), 0, 60, description}));
  };
  debounce.depth = seconds("depth_debounce_s", debounce.depth, "MaximumDepth crossed this long: ABORT");
  debounce.runaway = seconds("runaway_debounce_s", debounce.runaway, "the runaway depth crossed this long: EMERGENCY");
  debounce.runaway_descent = seconds("runaway_descent_debounce_s", debounce.runaway_descent,
                                     "descending fast with the elevator hard nose up this long: EMERGENCY");
  debounce.altitude = seconds("altitude_debounce_s", debounce.altitude, "below MinimumAltitude this long: ABORT");
  debounce.attitude = seconds("attitude_debounce_s", debounce.attitude, "pitch or roll beyond its limit this long: ABORT");
  debounce.area = seconds("area_debounce_s", debounce.area, "outside the operating area this long: ABORT");
  debounce.blind_altitude = seconds("blind_altitude_debounce_s", debounce.blind_altitude, "no altitude this long on an altitude leg: ABORT");
  const std::string health_monitor =
      settings.text({"health_monitor", "Health_Monitor", "the component asked for health records (GET health)"});
  return std::make_unique<SafetyOfficerComponent>(name, context, limits, debounce, health_monitor);
}

}  // namespace starfish
