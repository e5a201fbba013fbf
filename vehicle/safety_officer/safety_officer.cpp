#include "safety_officer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include <starfish/mission_state_t.hpp>

#include "common/numbers.hpp"

namespace starfish {

void SafetyOfficer::onMission(const mission_tasks_t& tasks) {
  limits_ = vehicle_;
  altitude_legs_.clear();
  for (const mission_task_t& t : tasks.tasks) {
    if (t.altitude_m > 0) altitude_legs_.insert(t.leg);
    if (t.maximum_depth_m > 0) limits_.maximum_depth_m = std::min(limits_.maximum_depth_m, t.maximum_depth_m);
    limits_.minimum_altitude_m = std::max(limits_.minimum_altitude_m, t.minimum_altitude_m);
  }
  if (tasks.area_count >= 3) {
    limits_.operating_area.clear();
    for (int k = 0; k < tasks.area_count; ++k) limits_.operating_area.push_back({tasks.area_x_m[k], tasks.area_y_m[k]});
    limits_.operating_area_name = "the mission's OperatingArea";
  }
}

void SafetyOfficer::onHealth(const health_report_t& report, TimeUs now) {
  last_records_ = now;
  acted_.erase("restart");
  acted_.erase("no health records");
  for (const health_record_t& r : report.records) {
    const bool unhealthy = r.health != health_record_t::HEALTHY;
    const std::string cause = "health." + r.device;
    if (!unhealthy) {
      acted_.erase(cause);
      continue;
    }
    if (r.severity == health_record_t::EMERGENCY) act(cause, safety_action_t::EMERGENCY, r.device + ": " + r.detail, now);
    else if (r.severity == health_record_t::ABORT) act(cause, safety_action_t::ABORT, r.device + ": " + r.detail, now);
  }
}

void SafetyOfficer::watchHealthMonitor(const std::string& health_monitor, TimeUs now) {
  if (last_records_ < 0) last_records_ = now;  // from the first look, not from time zero
  const TimeUs silent = now - last_records_;
  if (silent >= debounce_.health_silence)
    act("restart", safety_action_t::RESTART,
        "no health records from " + health_monitor + " for " + formatRounded(toSeconds(silent), 1) + " s", now,
        health_monitor);
  if (silent >= debounce_.health_silence + debounce_.health_restart)
    act("no health records", safety_action_t::ABORT,
        "no health records from " + health_monitor + " for " + formatRounded(toSeconds(silent), 0) + " s, restart included",
        now);
}

void SafetyOfficer::onBattery(const battery_t& battery, TimeUs now) {
  if (battery.valid && std::isfinite(battery.remaining_fraction) && battery.remaining_fraction < limits_.critical_battery_fraction)
    act("battery flat", safety_action_t::EMERGENCY,
        "battery " + formatRounded(battery.remaining_fraction * 100, 1) + "% left, below the critical " +
            formatNumber(limits_.critical_battery_fraction * 100) + "%: the ballast goes while there is power to release it",
        now);
}

void SafetyOfficer::onMissionMode(std::int8_t mode) {
  const bool started = mode == mission_state_t::RUNNING && mission_mode_ != mission_state_t::RUNNING &&
                       mission_mode_ != mission_state_t::STATION_KEEPING;
  mission_mode_ = mode;
  if (!started) return;
  for (const std::string& cause : aborts_) acted_.erase(cause);
  aborts_.clear();
}

void SafetyOfficer::onLeak(const leak_t& leak, TimeUs now) {
  if (leak.valid && leak.leak) act("leak." + leak.section, safety_action_t::EMERGENCY, "water in " + leak.section, now);
}

void SafetyOfficer::onNav(const nav_state_t& nav, TimeUs now) {
  const double depth = nav.depth_m;
  if (std::isfinite(depth)) {
    breach("MaximumDepth", depth > limits_.maximum_depth_m, now, debounce_.depth, safety_action_t::ABORT,
           "depth " + formatRounded(depth, 1) + " m beyond MaximumDepth " + formatNumber(limits_.maximum_depth_m) + " m");
    const double runaway = limits_.maximum_depth_m + limits_.runaway_margin_m;
    breach("runaway depth", depth > runaway, now, debounce_.runaway, safety_action_t::EMERGENCY,
           "runaway dive: " + formatRounded(depth, 1) + " m, beyond MaximumDepth plus " +
               formatNumber(limits_.runaway_margin_m) + " m");
    if (last_depth_at_ >= 0 && now > last_depth_at_) {
      const double dt = toSeconds(now - last_depth_at_);
      descent_m_s_ += std::min(1.0, dt) * ((depth - last_depth_) / dt - descent_m_s_);
    }
    last_depth_ = depth;
    last_depth_at_ = now;
    // Thesis 3.3.3: still diving fast although the elevator is hard nose up: the hull no longer answers.
    breach("runaway descent", descent_m_s_ > limits_.runaway_descent_m_s && elevator_command_ >= limits_.hard_nose_up_rad, now,
           debounce_.runaway_descent, safety_action_t::EMERGENCY,
           "runaway dive: descending " + formatRounded(descent_m_s_, 2) + " m/s with the elevator hard nose up");
  }
  // An altitude leg flown without an altitude has lost what keeps it off the seabed.
  breach("no altitude", altitude_legs_.contains(leg_) && mission_mode_ == mission_state_t::RUNNING && !std::isfinite(nav.altitude_m),
         now, debounce_.blind_altitude, safety_action_t::ABORT,
         "no altitude for " + formatRounded(toSeconds(debounce_.blind_altitude), 0) + " s on altitude leg " + std::to_string(leg_));
  if (std::isfinite(nav.altitude_m))
    breach("MinimumAltitude", nav.altitude_m < limits_.minimum_altitude_m, now, debounce_.altitude, safety_action_t::ABORT,
           "altitude " + formatRounded(nav.altitude_m, 1) + " m below MinimumAltitude " +
               formatNumber(limits_.minimum_altitude_m) + " m");
  const double x = nav.position_m[0], y = nav.position_m[1];
  if (!limits_.operating_area.empty() && std::isfinite(x) && std::isfinite(y))
    breach("operating area", !polygonContains(limits_.operating_area, x, y), now, debounce_.area, safety_action_t::ABORT,
           "position x=" + formatRounded(x, 0) + " y=" + formatRounded(y, 0) + " outside " + limits_.operating_area_name);
  const auto degrees = [](double rad) { return formatRounded(rad * 180 / std::numbers::pi, 0); };
  breach("maximum pitch", std::abs(nav.pitch_rad) > limits_.maximum_pitch_rad, now, debounce_.attitude,
         safety_action_t::ABORT, "pitch " + degrees(nav.pitch_rad) + " deg beyond " + degrees(limits_.maximum_pitch_rad) + " deg");
  breach("maximum roll", std::abs(nav.roll_rad) > limits_.maximum_roll_rad, now, debounce_.attitude,
         safety_action_t::ABORT, "roll " + degrees(nav.roll_rad) + " deg beyond " + degrees(limits_.maximum_roll_rad) + " deg");
}

// A threshold crossed for its whole debounce time counts; crossing back resets it.
void SafetyOfficer::breach(const std::string& cause, bool over, TimeUs now, TimeUs debounce, std::int8_t action,
                           const std::string& reason) {
  if (!over) {
    over_since_.erase(cause);
    acted_.erase(cause);
    return;
  }
  const TimeUs since = over_since_.try_emplace(cause, now).first->second;
  if (now - since >= debounce) act(cause, action, reason, now);
}

// Each cause once until it clears; nothing after an emergency, which is latched.
void SafetyOfficer::act(const std::string& cause, std::int8_t action, const std::string& reason, TimeUs now,
                        const std::string& component) {
  if (emergency_ || acted_[cause]) return;
  acted_[cause] = true;
  if (action == safety_action_t::ABORT) aborts_.insert(cause);
  emergency_ = action == safety_action_t::EMERGENCY;
  safety_action_t a{};
  a.utime = now;
  a.action = action;
  a.cause = component.empty() ? cause : component;
  a.reason = reason;
  actions_.push_back(std::move(a));
}

std::vector<safety_action_t> SafetyOfficer::take() { return std::exchange(actions_, {}); }

}  // namespace starfish
