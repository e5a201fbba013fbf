#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <starfish/mission_state_t.hpp>
#include <starfish/mission_tasks_t.hpp>
#include <starfish/payload_cmd_t.hpp>
#include <starfish/payload_fault_t.hpp>
#include <starfish/payload_state_t.hpp>

#include "common/state_machine.hpp"
#include "common/time.hpp"
#include "payload_switch.hpp"

namespace starfish {

// Thesis 3.3.2: follows the mission's PAYLOAD_ON/OFF tasks, switches each payload's Scientist
// on for the leg that names it (or for its duration) and off after, and tells the Captain when
// a payload fails. Knows nothing of the bus: inputs are calls, outputs are collected in Orders.
class ChiefScientist {
 public:
  struct Payload {
    std::string device;     // as the mission's <payload device="..."/> names it
    std::string scientist;  // its Scientist component; "" when none watches it (the DVL's payload)
  };
  struct Settings {
    double silence_timeout_s = 3;  // a Scientist whose PAYLOAD_STATE stops this long has failed
  };
  struct Orders {
    std::vector<payload_cmd_t> commands;
    std::vector<payload_fault_t> faults;
    std::vector<std::string> events;
  };

  ChiefScientist(Settings settings, std::vector<Payload> payloads);
  void onTasks(const mission_tasks_t& tasks) { tasks_ = tasks; }
  void onLeg(int leg) { leg_ = leg; }
  void onMissionState(const mission_state_t& state);
  void onPayloadState(const payload_state_t& state, TimeUs now);
  void onScientistStatus(const std::string& scientist, State state);
  Orders tick(TimeUs now);
  PayloadSwitchState state(const std::string& device) const;

 private:
  struct Tracked {
    Payload payload;
    PayloadSwitchState state = PayloadSwitchState::Off;
    int on_leg = -1;      // the leg that switched it on
    int served_leg = -1;  // the last leg it was switched on for this mission (once per leg)
    TimeUs on_since = 0;
    double duration_s = -1;
    std::optional<payload_state_t> last_report;
    TimeUs last_report_at = -1;
    std::optional<State> scientist_state;
  };
  void apply(Tracked& t, PayloadSwitchEvent event, const std::string& why, TimeUs now);
  // Why its Scientist counts as failed now, or "" when it does not.
  std::string failure(const Tracked& t, TimeUs now) const;
  bool missionActive() const;
  // The PAYLOAD_ON task of the current leg for this device, if any.
  const mission_task_t* taskNow(const std::string& device) const;
  // On now, or switched on by a leg still to come.
  bool needed(const Tracked& t) const;

  Settings settings_;
  std::vector<Tracked> payloads_;
  std::optional<mission_tasks_t> tasks_;
  std::optional<mission_state_t> mission_;
  int leg_ = -1;
  TimeUs first_tick_ = -1;
  Orders orders_;
};

}  // namespace starfish
