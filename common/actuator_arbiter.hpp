#pragma once
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "common/time.hpp"

namespace starfish {

// Who a command comes from; the values are those of the AUTHORITY_* constants of the actuator
// message types, so a zeroed message is a controller's.
enum class Authority : std::int8_t { Controller = 0, Safety = 1 };

// One line for the log: an override of a command, a refused command, or a latch changing.
struct ArbitrationDecision {
  TimeUs utime = 0;
  std::string text;
};

// The safety interlock below the controllers (issue 7, thesis 3.3.3: the Safety_Officer "can take
// over the control of the vehicle without going through the Captain"). Every actuator command
// passes through it with its authority; it holds the thruster inhibit, ballast and power latches
// and gives the setpoints the actuators should follow. The rules are in docs/actuator-authority.md.
// Pure logic: the actuator driver (the simulator, for now) feeds it and applies its outputs.
class ActuatorArbiter {
 public:
  // Each returns true when the command took effect. `authority` is the raw value off the wire so
  // that an unknown one can be refused.
  bool commandThruster(TimeUs now, std::int8_t authority, const std::string& source, double percent);
  bool commandFins(TimeUs now, std::int8_t authority, const std::string& source, double rudder_rad, double elevator_rad);
  bool setThrusterInhibit(TimeUs now, std::int8_t authority, const std::string& source, bool inhibited,
                          const std::string& reason);
  bool releaseBallast(TimeUs now, std::int8_t authority, const std::string& source, const std::string& reason);
  bool cutPower(TimeUs now, std::int8_t authority, const std::string& source, const std::string& reason);

  // The setpoints the actuators should follow now.
  double thrusterPercent() const { return thruster_percent_; }
  double rudderRad() const { return rudder_rad_; }
  double elevatorRad() const { return elevator_rad_; }
  bool thrusterInhibited() const { return thruster_inhibited_; }
  bool ballastReleased() const { return ballast_released_; }
  bool powerCut() const { return power_cut_; }
  // Why the ballast was released or the power cut, "source: reason"; empty until then.
  const std::string& ballastReason() const { return ballast_reason_; }
  const std::string& powerCutReason() const { return power_cut_reason_; }

  // The decisions since the last call, oldest first, each reported once.
  std::vector<ArbitrationDecision> takeDecisions();

 private:
  // Refuses a command unless its authority is known; reports the refusal once per kind and source.
  bool knownAuthority(TimeUs now, std::int8_t authority, const std::string& kind, const std::string& source);
  // Reports `text` once while the condition `key` lasts; `endCondition` re-arms it.
  void reportOnce(TimeUs now, const std::string& key, const std::string& text);
  void endCondition(const std::string& key);
  void endConditionsOf(const std::string& kind, const std::string& source);
  void report(TimeUs now, const std::string& text);

  double thruster_percent_ = 0, rudder_rad_ = 0, elevator_rad_ = 0;
  bool thruster_inhibited_ = false, ballast_released_ = false, power_cut_ = false;
  std::string inhibit_reason_, ballast_reason_, power_cut_reason_;
  std::set<std::string> reported_;  // conditions already in the log and still lasting
  std::vector<ArbitrationDecision> decisions_;
};

}  // namespace starfish
