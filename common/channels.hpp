#pragma once
#include <string>
#include <string_view>
#include <vector>

#include <starfish/acoustic_link_t.hpp>
#include <starfish/actuator_inhibit_t.hpp>
#include <starfish/actuator_status_t.hpp>
#include <starfish/altimeter_t.hpp>
#include <starfish/attitude_t.hpp>
#include <starfish/ballast_release_t.hpp>
#include <starfish/battery_t.hpp>
#include <starfish/chart_room_t.hpp>
#include <starfish/command_record_t.hpp>
#include <starfish/component_command_t.hpp>
#include <starfish/component_status_t.hpp>
#include <starfish/depth_t.hpp>
#include <starfish/dvl_t.hpp>
#include <starfish/fin_cmd_t.hpp>
#include <starfish/gps_fix_t.hpp>
#include <starfish/ground_truth_t.hpp>
#include <starfish/health_report_t.hpp>
#include <starfish/imu_t.hpp>
#include <starfish/leak_t.hpp>
#include <starfish/leg_progress_t.hpp>
#include <starfish/mission_command_t.hpp>
#include <starfish/mission_path_t.hpp>
#include <starfish/mission_state_t.hpp>
#include <starfish/mission_tasks_t.hpp>
#include <starfish/modem_frame_t.hpp>
#include <starfish/modem_stats_t.hpp>
#include <starfish/nav_state_t.hpp>
#include <starfish/obstacle_report_t.hpp>
#include <starfish/obstacle_threat_t.hpp>
#include <starfish/operator_command_t.hpp>
#include <starfish/operator_reply_t.hpp>
#include <starfish/payload_cmd_t.hpp>
#include <starfish/payload_fault_t.hpp>
#include <starfish/payload_state_t.hpp>
#include <starfish/plan_status_t.hpp>
#include <starfish/power_cut_t.hpp>
#include <starfish/replan_request_t.hpp>
#include <starfish/safety_action_t.hpp>
#include <starfish/seabed_targets_t.hpp>
#include <starfish/side_scan_t.hpp>
#include <starfish/reply_t.hpp>
#include <starfish/request_t.hpp>
#include <starfish/sim_clock_t.hpp>
#include <starfish/sim_event_t.hpp>
#include <starfish/sonar_scan_t.hpp>
#include <starfish/temperature_t.hpp>
#include <starfish/thruster_cmd_t.hpp>

namespace starfish {

// How a channel's messages survive a lost datagram between processes.
enum class Delivery {
  Periodic,      // samples or state sent at a rate: the next one replaces a lost one
  Latched,       // sent once: the sender re-sends its last message every second until it sends a
                 // newer one; receivers drop the repeats
  Acknowledged,  // the sender repeats until the receiver's state shows it was acted on
  RequestReply,  // the requester times out and may ask again
  BestEffort,    // notes for the log and the summary; a lost one is not repaired
};
std::string_view nameOf(Delivery delivery);

// What `starfish describe` prints about a channel.
struct ChannelInfo {
  std::string name;  // without the vehicle prefix; per-component families end in <NAME>
  std::string type;
  Delivery delivery;
  std::string description;
};

// A channel's name and its message type together: subscribing or sending the wrong type on it
// does not compile.
template <class M>
struct Channel {
  using Message = M;
  std::string_view name;
  Delivery delivery;
  std::string_view description;
  ChannelInfo info() const { return {std::string(name), M::getTypeName(), delivery, std::string(description)}; }
};

// A family of per-component channels, e.g. C2_STATUS_<NAME>: one per component name.
template <class M>
struct ComponentChannel {
  using Message = M;
  std::string_view prefix;
  Delivery delivery;
  std::string_view description;
  ChannelInfo info() const {
    return {std::string(prefix) + "<NAME>", M::getTypeName(), delivery, std::string(description)};
  }
};

// Every channel of the stack; docs/channels.md is generated from these and the components'
// declarations (`starfish describe --channels --markdown`).
namespace channel {
using D = Delivery;
inline constexpr Channel<depth_t> kDepth{"DEPTH", D::Periodic, "pressure depth"};
inline constexpr Channel<altimeter_t> kAltimeter{"ALTIMETER", D::Periodic, "altitude above the seabed"};
inline constexpr Channel<attitude_t> kAttitude{"ATTITUDE", D::Periodic, "compass heading, pitch and roll"};
inline constexpr Channel<imu_t> kImu{"IMU", D::Periodic, "body rates and accelerations"};
inline constexpr Channel<dvl_t> kDvl{"DVL", D::Periodic, "velocity over ground (bottom lock) or through water"};
inline constexpr Channel<gps_fix_t> kGps{"GPS", D::Periodic, "GPS fix at the surface"};
inline constexpr Channel<sonar_scan_t> kSonar{"FLS", D::Periodic, "forward-looking sonar scan (thesis 3.5.1)"};
inline constexpr Channel<leak_t> kLeak{"LEAK", D::Periodic, "leak detectors, one message per hull section"};
inline constexpr Channel<temperature_t> kTemperature{"TEMPERATURE", D::Periodic, "internal temperature per section"};
inline constexpr Channel<battery_t> kBattery{"BATTERY", D::Periodic, "battery gauge"};
inline constexpr Channel<actuator_status_t> kActuators{"ACTUATORS", D::Periodic,
                                                       "actuator feedback: thruster, rudder, elevator"};
inline constexpr Channel<thruster_cmd_t> kThrusterCmd{"THRUSTER_CMD", D::Periodic,
                                                      "thruster setpoint with its authority, re-sent every control tick"};
inline constexpr Channel<fin_cmd_t> kFinCmd{"FIN_CMD", D::Periodic,
                                            "rudder and elevator setpoints with their authority, every control tick"};
inline constexpr Channel<ballast_release_t> kBallastRelease{"BALLAST_RELEASE", D::Latched,
                                                            "drop the emergency ballast (irreversible)"};
inline constexpr Channel<power_cut_t> kPowerCut{"POWER_CUT", D::Latched, "cut vehicle power (irreversible)"};
inline constexpr Channel<actuator_inhibit_t> kActuatorInhibit{
    "ACTUATOR_INHIBIT", D::Latched, "the safety authority latches or clears the thruster inhibit"};
inline constexpr Channel<nav_state_t> kNavState{"NAV_STATE", D::Periodic, "the Navigator's estimate of the vehicle"};
inline constexpr Channel<operator_command_t> kOperatorCommand{
    "OPERATOR_COMMAND", D::Acknowledged,
    "operator command, decoded by the Signalling_Officer from an MDAT_COMMAND frame; repeats are acted on once"};
inline constexpr Channel<operator_reply_t> kOperatorReply{
    "OPERATOR_REPLY", D::Latched, "the Captain's answer to each operator command: acted on, or refused and why"};
inline constexpr Channel<acoustic_link_t> kAcousticLink{
    "ACOUSTIC_LINK", D::Periodic, "the Signalling_Officer's view of the link: silence, lost or not, frames; 1 Hz"};
inline constexpr Channel<mission_tasks_t> kMissionTasks{"MISSION_TASKS", D::Latched, "the planned mission's tasks"};
inline constexpr Channel<mission_path_t> kMissionPath{"MISSION_PATH", D::Latched, "the planned path, with its revision"};
inline constexpr Channel<mission_state_t> kMissionState{"MISSION_STATE", D::Periodic,
                                                        "the Captain's mission mode, on each change and at 1 Hz"};
inline constexpr Channel<mission_command_t> kMissionCommand{
    "MISSION_COMMAND", D::Latched, "the Captain's orders to the vehicle level: CONTINUE, ABORT with mode and target"};
inline constexpr Channel<plan_status_t> kPlanStatus{"PLAN_STATUS", D::Latched,
                                                    "after each START: the path found, or why not"};
inline constexpr Channel<leg_progress_t> kLegProgress{"LEG_PROGRESS", D::Periodic,
                                                      "progress along the path, waypoints reached"};
inline constexpr Channel<obstacle_report_t> kObstacles{"OBSTACLES", D::Periodic, "obstacles detected"};
inline constexpr Channel<obstacle_threat_t> kPathObstacles{
    "PATH_OBSTACLES", D::Periodic, "Chart Room obstacles the path enters, inflated by SafetyDistance (Algorithm 2), with their geometry"};
inline constexpr Channel<chart_room_t> kChartRoom{
    "CHART_ROOM", D::Latched, "the Chart Room's obstacle layer: every obstacle marked this mission, sent whole on each change"};
inline constexpr Channel<operator_command_t> kPathModification{
    "PATH_MODIFICATION", D::Latched, "the operator's MODIFY_PATH, passed on by the Captain while a mission runs"};
inline constexpr Channel<replan_request_t> kReplanRequest{
    "REPLAN_REQUEST", D::Latched, "the Path_Executor asks for a path from where it is round the Chart Room's obstacles"};
inline constexpr Channel<health_report_t> kHealth{"HEALTH", D::Periodic, "one health record per device"};
inline constexpr Channel<safety_action_t> kSafetyAction{
    "SAFETY_ACTION", D::Latched, "the Safety_Officer's emergency action taken, or the abort it demands of the Captain"};
inline constexpr Channel<payload_cmd_t> kPayloadCmd{"PAYLOAD_CMD", D::Latched,
                                                  "the Chief_Scientist switches a payload's Scientist on or off"};
inline constexpr Channel<payload_state_t> kPayloadState{"PAYLOAD_STATE", D::Periodic,
                                                      "each Scientist's payload: on or off, its health; on change and at 1 Hz"};
inline constexpr Channel<payload_fault_t> kPayloadFault{
    "PAYLOAD_FAULT", D::Latched, "the Chief_Scientist tells the Captain a payload failed, and whether the mission needs it"};
inline constexpr Channel<side_scan_t> kSideScan{"SIDE_SCAN", D::Periodic, "side-scan sonar pings: altitude and contacts"};
inline constexpr Channel<seabed_targets_t> kSeabedTargets{
    "SEABED_TARGETS", D::Latched, "every seabed target detected this mission, located; sent whole on each new one"};
inline constexpr Channel<modem_frame_t> kModemTx{"MODEM_TX", D::BestEffort, "32-byte CCL frames for the acoustic modem to send"};
inline constexpr Channel<modem_frame_t> kModemRx{
    "MODEM_RX", D::BestEffort, "32-byte CCL frames the acoustic modem decoded, stamped with their arrival time"};
inline constexpr Channel<modem_frame_t> kBeaconTx{
    "BEACON_TX", D::BestEffort, "the simulated emergency beacon's MDAT_STATE frames, for its own acoustic modem"};
inline constexpr Channel<modem_stats_t> kModemStats{"MODEM_STATS", D::Periodic,
                                                    "the acoustic modem's link statistics: frames, losses by cause, SNR; 1 Hz"};
// Only on the mothership's network (kMothershipChannels below), from the operator link.
inline constexpr Channel<command_record_t> kCommandRecord{
    "COMMAND_RECORD", D::BestEffort,
    "each operator command as it stands, on every change (queued, sent, answered, failed); the latest per ID and queue time is the command"};
inline constexpr Channel<sim_clock_t> kSimClock{"SIM_CLOCK", D::Periodic, "simulated time, at the fastest follower's rate; the runners of containers that follow sim time read it"};
inline constexpr Channel<ground_truth_t> kGroundTruth{"SIM_TRUTH", D::Periodic,
                                                      "ground truth for the run evaluator and the log, never a C2 input"};
// The seabed targets laid in the simulated sea, once at the simulator's start, so a log holds
// what the side-scan score is measured against.
inline constexpr Channel<seabed_targets_t> kSimTargets{"SIM_TARGETS", D::BestEffort,
                                                       "the simulated sea's seabed targets (truth) for the run evaluator and the log, never a C2 input"};
inline constexpr Channel<sim_event_t> kEvents{"EVENTS", D::BestEffort, "notable events, for the log and the run summary"};
inline constexpr ComponentChannel<component_status_t> kStatus{
    "C2_STATUS_", D::Periodic, "the component's state, on each transition and at 1 Hz"};
inline constexpr ComponentChannel<component_command_t> kCommand{"C2_COMMAND_", D::Latched,
                                                                "state-change orders to the component"};
inline constexpr ComponentChannel<request_t> kRequest{"C2_REQUEST_", D::RequestReply, "GET requests to the component"};
inline constexpr ComponentChannel<reply_t> kReply{"C2_REPLY_", D::RequestReply, "answers to the component's requests"};
}  // namespace channel

// The one way to write a note for EVENTS.
inline sim_event_t eventNote(std::string source, std::string text, std::int64_t utime = 0) {
  sim_event_t e;
  e.utime = utime;
  e.source = std::move(source);
  e.event = std::move(text);
  return e;
}

// Every channel above, for `starfish describe --channels`.
std::vector<ChannelInfo> allChannels();

// Turns channel descriptors into the names on the wire: the vehicle's prefix ("SF1_") lets two
// vehicles share one LCM network.
class Channels {
 public:
  explicit Channels(std::string prefix = "") : prefix_(std::move(prefix)) {}
  template <class M>
  std::string operator()(const Channel<M>& channel) const {
    // Appended, not prefix_ + std::string(...): GCC 12 warns falsely (-Wrestrict) on the latter.
    std::string name = prefix_;
    name.append(channel.name);
    return name;
  }
  // Per-component channels, e.g. C2_STATUS_SAFETY_OFFICER.
  template <class M>
  std::string of(const ComponentChannel<M>& family, std::string_view component) const {
    return member(family.prefix, component);
  }
  const std::string& prefix() const { return prefix_; }

 private:
  std::string member(std::string_view prefix, std::string_view component) const;
  std::string prefix_;
};

// True for names LCM treats literally in a subscription: [A-Z0-9_], at most 63 characters.
bool isValidChannelName(std::string_view name);

// The mothership's network (docs/acoustic.md): its own LCM URL and these names, so a log holding
// both networks tells them apart. The operator side sees only these channels, never a vehicle's.
inline const Channels kMothershipChannels{"MOTHERSHIP_"};

}  // namespace starfish
