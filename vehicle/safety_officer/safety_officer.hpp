#pragma once
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <starfish/health_report_t.hpp>
#include <starfish/battery_t.hpp>
#include <starfish/leak_t.hpp>
#include <starfish/mission_tasks_t.hpp>
#include <starfish/nav_state_t.hpp>
#include <starfish/safety_action_t.hpp>

#include "common/polygon.hpp"
#include "common/time.hpp"

namespace starfish {

// The limits the Safety_Officer holds the vehicle to: the vehicle config's `<limits>`, tightened by
// the mission's MaximumDepth and MinimumAltitude while one runs.
struct SafetyLimits {
  double maximum_depth_m = 50;
  double runaway_margin_m = 3;     // this much deeper than MaximumDepth is a runaway: EMERGENCY
  double runaway_descent_m_s = 0.3;   // still descending this fast ...
  double hard_nose_up_rad = 0.38;     // ... with the elevator commanded this far nose up: a runaway
  double minimum_altitude_m = 1;
  double maximum_pitch_rad = 0.7;
  double maximum_roll_rad = 0.61;
  // Below this the battery is about to leave the vehicle dark: drop the ballast while it can.
  double critical_battery_fraction = 0.03;
  // The operating area: the mission's OperatingArea while one runs, else the known chart's extent;
  // empty: anywhere.
  std::vector<Point2> operating_area;
  std::string operating_area_name = "the chart's extent";
};

// How long each breach must last before it counts (docs/safety.md gives the reasons).
struct SafetyDebounce {
  TimeUs depth = kMicrosPerSecond;
  TimeUs runaway = kMicrosPerSecond / 2;
  TimeUs runaway_descent = 3 * kMicrosPerSecond;
  TimeUs altitude = 2 * kMicrosPerSecond;
  TimeUs attitude = 3 * kMicrosPerSecond;
  TimeUs area = 5 * kMicrosPerSecond;
  TimeUs blind_altitude = 5 * kMicrosPerSecond;  // no altitude this long on an altitude leg: ABORT
  TimeUs health_silence = 2 * kMicrosPerSecond;   // no health records this long: restart the Health_Monitor
  TimeUs health_restart = 10 * kMicrosPerSecond;  // still none this long after: ABORT
};

// Thesis 3.3.3, Algorithm 1: the vehicle's health records and its limits, checked every tick; an
// EMERGENCY (water in a section, a runaway dive) is acted on at once and latched, an ABORT is
// demanded of the Captain, once per cause. Knows nothing of the bus.
class SafetyOfficer {
 public:
  SafetyOfficer(SafetyLimits vehicle, SafetyDebounce debounce) : vehicle_(vehicle), limits_(vehicle), debounce_(debounce) {}
  // The mission's own limits, where tighter than the vehicle's.
  void onMission(const mission_tasks_t& tasks);
  // Algorithm 1, lines 2-10.
  void onHealth(const health_report_t& report, TimeUs now);
  // Watches the Health_Monitor itself: records missing for health_silence ask the Captain to
  // restart it, still missing health_restart later demand an ABORT.
  void watchHealthMonitor(const std::string& health_monitor, TimeUs now);
  // A wet leak detector is an emergency the moment it is read (it does not wait for the Health_Monitor).
  void onLeak(const leak_t& leak, TimeUs now);
  // The battery about to go flat is an emergency: without power nothing brings the vehicle up.
  void onBattery(const battery_t& battery, TimeUs now);
  // The elevator the controllers command (FIN_CMD), radians, nose up positive.
  void onElevatorCommand(double elevator_rad) { elevator_command_ = elevator_rad; }
  // The leg being flown (LEG_PROGRESS): an altitude leg needs the altimeter.
  void onLeg(int leg) { leg_ = leg; }
  // The Captain's mission mode: when a mission starts, every ABORT cause that still stands is
  // demanded again (the Captain acts on an ABORT only while a mission runs).
  void onMissionMode(std::int8_t mode);
  // The operator's EMERGENCY: the same action as for a leak.
  void onOperatorEmergency(TimeUs now) { act("operator", safety_action_t::EMERGENCY, "operator EMERGENCY", now); }
  // Algorithm 1, lines 11-15: depth, altitude, pitch and roll against the limits, and the
  // position against the operating area.
  void onNav(const nav_state_t& nav, TimeUs now);
  // What to do since the last call, in order.
  std::vector<safety_action_t> take();
  bool emergency() const { return emergency_; }

 private:
  void breach(const std::string& cause, bool over, TimeUs now, TimeUs debounce, std::int8_t action,
              const std::string& reason);
  // `component`: for RESTART, the one to restart (SAFETY_ACTION's cause).
  void act(const std::string& cause, std::int8_t action, const std::string& reason, TimeUs now,
           const std::string& component = {});

  SafetyLimits vehicle_, limits_;
  SafetyDebounce debounce_;
  std::map<std::string, TimeUs> over_since_;  // per cause: when its threshold was first crossed
  std::map<std::string, bool> acted_;         // per cause: already reported
  std::set<std::string> aborts_;              // the causes reported as ABORT
  std::int8_t mission_mode_ = -1;
  std::set<int> altitude_legs_;
  double elevator_command_ = 0;
  double last_depth_ = std::nan("");
  TimeUs last_depth_at_ = -1;
  double descent_m_s_ = 0;  // the depth's rate, low-passed over about a second  // the mission's legs that hold an altitude over the seabed
  int leg_ = -1;
  bool emergency_ = false;
  TimeUs last_records_ = -1;  // the last GET health answered; -1 = none yet
  std::vector<safety_action_t> actions_;
};

}  // namespace starfish
