#pragma once
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <starfish/acoustic_link_t.hpp>
#include <starfish/chart_room_t.hpp>
#include <starfish/mission_tasks_t.hpp>
#include <starfish/modem_frame_t.hpp>
#include <starfish/operator_command_t.hpp>
#include <starfish/operator_reply_t.hpp>
#include <starfish/safety_action_t.hpp>
#include <starfish/seabed_targets_t.hpp>

#include "command_window.hpp"
#include "common/geodesy.hpp"
#include "frame_schedule.hpp"
#include "status_report.hpp"

namespace starfish {

// Thesis 3.6.1 (Fig. 3.9): the vehicle's side of the acoustic link. Turns the vehicle's state into
// CCL frames on a schedule, and the operator's MDAT_COMMAND frames into operator commands for the
// Captain, each acted on once (shared CCL.md). Knows nothing of the bus: inputs are calls, and what
// it sends is collected in Orders.
class SignallingOfficer {
 public:
  struct Settings {
    FrameSchedule::Settings schedule;
    double lost_link_s = 300;    // nothing heard from the mothership this long: the link is lost
    int address = 1;             // this vehicle's modem address
    int mothership_address = 2;  // commands are taken from this modem only
    std::string window_file;     // where the command window is kept; "": not across a restart
    double datum_lat_deg = 1.3171, datum_lon_deg = 103.7482;  // the chart's
  };
  struct Orders {
    std::vector<modem_frame_t> frames;           // to the modem
    std::vector<operator_command_t> commands;    // to the Captain (and the Safety_Officer)
    std::vector<std::string> events;
    std::optional<acoustic_link_t> link;         // at 1 Hz
  };

  explicit SignallingOfficer(Settings settings);
  void onFrame(const modem_frame_t& frame, TimeUs now);
  void onReply(const operator_reply_t& reply);
  void onMissionState(const mission_state_t& state);
  void onSafety(const safety_action_t& action);
  void onChartRoom(const chart_room_t& room);
  void onTargets(const seabed_targets_t& targets);
  // The mission's tasks, with the CRC-32 of the script they were read from.
  void onTasks(const mission_tasks_t& tasks);
  // Navigation, battery, thruster, temperature, health, path and progress: kept as they come.
  VehicleSnapshot& snapshot() { return snapshot_; }
  Orders tick(TimeUs now);
  // Status byte 28: the last command handled, a repeat included (its echo acknowledges it again).
  int echoedCommandId() const { return echo_id_; }

 private:
  void onCommandFrame(const ccl::Frame& frame, TimeUs now);
  void queueText(const std::string& text, bool answers_command = false);
  void queueScriptReport();
  void reportIfOwed();

  Settings settings_;
  std::shared_ptr<const LocalFrame> datum_;  // shared: a LocalFrame does not copy
  CommandWindow window_;
  FrameSchedule schedule_;
  VehicleSnapshot snapshot_;
  std::map<int, TimeUs> passed_on_;  // commands with the Captain, not yet answered
  std::string last_reply_;           // OPERATOR_REPLY is latched: its repeats are dropped
  std::optional<TimeUs> last_heard_, started_, next_link_;
  bool link_lost_ = false, emergency_told_ = false;
  std::int8_t last_mode_ = -1;
  int echo_id_ = 0;
  // The script check (docs/acoustic.md): an accepted START owes the operator a report of the
  // script of the first MISSION_TASKS planned after its answer; a repeat of that START is
  // answered with the report again.
  std::optional<mission_tasks_t> tasks_;
  std::optional<TimeUs> report_owed_since_;
  int started_id_ = 0;
  std::size_t dropped_told_ = 0;  // queue drops already named in an event
  int status_sequence_ = 0, obstacle_sequence_ = 0, target_sequence_ = 0;
  int obstacles_sent_ = 0, targets_sent_ = 0, targets_mission_ = 0;
  acoustic_link_t link_{};
  Orders orders_;
};

}  // namespace starfish
