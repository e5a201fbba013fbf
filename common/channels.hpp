#pragma once
#include <string>
#include <string_view>

namespace starfish {

// Channel names of the whole stack (documented in docs/channels.md). A vehicle's prefix
// ("SF1_") lets two vehicles share one LCM network.
namespace channel {
inline constexpr std::string_view kDepth = "DEPTH";
inline constexpr std::string_view kAltimeter = "ALTIMETER";
inline constexpr std::string_view kAttitude = "ATTITUDE";
inline constexpr std::string_view kImu = "IMU";
inline constexpr std::string_view kDvl = "DVL";
inline constexpr std::string_view kGps = "GPS";
inline constexpr std::string_view kSonar = "FLS";
inline constexpr std::string_view kLeak = "LEAK";
inline constexpr std::string_view kTemperature = "TEMPERATURE";
inline constexpr std::string_view kBattery = "BATTERY";
inline constexpr std::string_view kThrusterCmd = "THRUSTER_CMD";
inline constexpr std::string_view kFinCmd = "FIN_CMD";
inline constexpr std::string_view kActuators = "ACTUATORS";
inline constexpr std::string_view kBallastRelease = "BALLAST_RELEASE";
inline constexpr std::string_view kPowerCut = "POWER_CUT";
inline constexpr std::string_view kActuatorInhibit = "ACTUATOR_INHIBIT";
inline constexpr std::string_view kNavState = "NAV_STATE";
inline constexpr std::string_view kOperatorCommand = "OPERATOR_COMMAND";
inline constexpr std::string_view kMissionTasks = "MISSION_TASKS";
inline constexpr std::string_view kMissionPath = "MISSION_PATH";
inline constexpr std::string_view kMissionState = "MISSION_STATE";
inline constexpr std::string_view kMissionCommand = "MISSION_COMMAND";
inline constexpr std::string_view kPlanStatus = "PLAN_STATUS";
inline constexpr std::string_view kLegProgress = "LEG_PROGRESS";
inline constexpr std::string_view kObstacles = "OBSTACLES";
inline constexpr std::string_view kPathObstacles = "PATH_OBSTACLES";
inline constexpr std::string_view kHealth = "HEALTH";
inline constexpr std::string_view kPayloadCmd = "PAYLOAD_CMD";
inline constexpr std::string_view kModemTx = "MODEM_TX";
inline constexpr std::string_view kModemRx = "MODEM_RX";
inline constexpr std::string_view kSimClock = "SIM_CLOCK";
inline constexpr std::string_view kGroundTruth = "SIM_TRUTH";
inline constexpr std::string_view kEvents = "EVENTS";
inline constexpr std::string_view kStatusPrefix = "C2_STATUS_";
inline constexpr std::string_view kCommandPrefix = "C2_COMMAND_";
inline constexpr std::string_view kRequestPrefix = "C2_REQUEST_";
inline constexpr std::string_view kReplyPrefix = "C2_REPLY_";
}  // namespace channel

class Channels {
 public:
  explicit Channels(std::string prefix = "") : prefix_(std::move(prefix)) {}
  std::string operator()(std::string_view base) const { return prefix_ + std::string(base); }
  // Per-component channels, e.g. C2_STATUS_SAFETY_OFFICER.
  std::string of(std::string_view base, std::string_view component) const;
  const std::string& prefix() const { return prefix_; }

 private:
  std::string prefix_;
};

// True for names LCM treats literally in a subscription: [A-Z0-9_], at most 63 characters.
bool isValidChannelName(std::string_view name);

}  // namespace starfish
