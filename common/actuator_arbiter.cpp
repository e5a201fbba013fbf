#include "actuator_arbiter.hpp"

#include <cmath>
#include <cstdio>

namespace starfish {
namespace {

constexpr std::int8_t kController = static_cast<std::int8_t>(Authority::Controller);
constexpr std::int8_t kSafety = static_cast<std::int8_t>(Authority::Safety);

std::string authorityName(std::int8_t authority) {
  if (authority == kController) return "controller";
  if (authority == kSafety) return "safety";
  return "authority " + std::to_string(authority);
}

std::string percentText(double percent) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %%", percent);
  return text;
}

// Condition keys: kind of command, source, cause; a latch's conditions are ("latch", latch, kind).
std::string key(const std::string& kind, const std::string& source, const std::string& cause) {
  return kind + '\x1f' + source + '\x1f' + cause;
}

}  // namespace

void ActuatorArbiter::report(TimeUs now, const std::string& text) { decisions_.push_back({now, text}); }

void ActuatorArbiter::reportOnce(TimeUs now, const std::string& condition, const std::string& text) {
  if (reported_.insert(condition).second) report(now, text);
}

void ActuatorArbiter::endCondition(const std::string& condition) { reported_.erase(condition); }

void ActuatorArbiter::endConditionsOf(const std::string& kind, const std::string& source) {
  const std::string prefix = kind + '\x1f' + source + '\x1f';
  for (auto it = reported_.lower_bound(prefix); it != reported_.end() && it->starts_with(prefix);) it = reported_.erase(it);
}

bool ActuatorArbiter::knownAuthority(TimeUs now, std::int8_t authority, const std::string& kind, const std::string& source) {
  if (authority == kController || authority == kSafety) return true;
  reportOnce(now, key(kind, source, "authority"),
             kind + " command from " + source + " refused: unknown " + authorityName(authority));
  return false;
}

bool ActuatorArbiter::commandThruster(TimeUs now, std::int8_t authority, const std::string& source, double percent) {
  if (!knownAuthority(now, authority, "thruster", source)) return false;
  if (!std::isfinite(percent)) {
    reportOnce(now, key("thruster", source, "not finite"), "thruster command from " + source + " refused: not a finite percent");
    return false;
  }
  // A command of zero agrees with a stopped thruster: nothing is overridden, nothing to log.
  if (power_cut_) {
    if (percent != 0)
      reportOnce(now, key("latch", "power cut", "thruster"),
                 "power is cut (" + power_cut_reason_ + "): thruster commands have no effect, first from " + source);
    return false;
  }
  if (thruster_inhibited_) {
    if (percent != 0)
      reportOnce(now, key("latch", "thruster inhibit", "thruster"),
                 "thruster inhibited (" + inhibit_reason_ + "): overriding thruster commands, first " + percentText(percent) +
                     " from " + source + " (" + authorityName(authority) + ")");
    return false;
  }
  endConditionsOf("thruster", source);
  thruster_percent_ = percent;
  return true;
}

bool ActuatorArbiter::commandFins(TimeUs now, std::int8_t authority, const std::string& source, double rudder_rad,
                                  double elevator_rad) {
  if (!knownAuthority(now, authority, "fin", source)) return false;
  if (!std::isfinite(rudder_rad) || !std::isfinite(elevator_rad)) {
    reportOnce(now, key("fin", source, "not finite"), "fin command from " + source + " refused: not a finite angle");
    return false;
  }
  // Fins stay with the controllers under a thruster inhibit: a coasting hull still needs steering
  // and pitch to clear obstacles and rise (docs/actuator-authority.md). Only a power cut stops them.
  if (power_cut_) {
    reportOnce(now, key("latch", "power cut", "fin"),
               "power is cut (" + power_cut_reason_ + "): fin commands have no effect, first from " + source);
    return false;
  }
  endConditionsOf("fin", source);
  rudder_rad_ = rudder_rad;
  elevator_rad_ = elevator_rad;
  return true;
}

bool ActuatorArbiter::setThrusterInhibit(TimeUs now, std::int8_t authority, const std::string& source, bool inhibited,
                                         const std::string& reason) {
  if (!knownAuthority(now, authority, "inhibit", source)) return false;
  const std::string action = inhibited ? "latch" : "clear";
  if (authority != kSafety) {
    reportOnce(now, key("inhibit", source, action),
               "thruster inhibit " + action + " from " + source + " refused: only the safety authority may " + action + " it");
    return false;
  }
  endConditionsOf("inhibit", source);
  if (inhibited && !thruster_inhibited_) {
    thruster_inhibited_ = true;
    // The setpoint from before the latch is dropped, so a clear does not restart the thruster on it.
    thruster_percent_ = 0;
    inhibit_reason_ = source + ": " + reason;
    report(now, "thruster inhibit latched by " + source + ": " + reason);
  } else if (!inhibited && thruster_inhibited_) {
    thruster_inhibited_ = false;
    endCondition(key("latch", "thruster inhibit", "thruster"));  // a new latch logs its overrides afresh
    report(now, "thruster inhibit cleared by " + source + ": " + reason + "; the thruster waits for its next command");
  }
  return true;
}

bool ActuatorArbiter::releaseBallast(TimeUs now, std::int8_t authority, const std::string& source,
                                     const std::string& reason) {
  if (!knownAuthority(now, authority, "ballast release", source)) return false;
  if (authority != kSafety) {
    reportOnce(now, key("ballast release", source, "not safety"),
               "ballast release from " + source + " refused: only the safety authority may release it");
    return false;
  }
  if (!ballast_released_) {  // irreversible: later orders change nothing
    ballast_released_ = true;
    ballast_reason_ = source + ": " + reason;
  }
  return true;
}

bool ActuatorArbiter::cutPower(TimeUs now, std::int8_t authority, const std::string& source, const std::string& reason) {
  if (!knownAuthority(now, authority, "power cut", source)) return false;
  if (authority != kSafety) {
    reportOnce(now, key("power cut", source, "not safety"),
               "power cut from " + source + " refused: only the safety authority may cut power");
    return false;
  }
  if (!power_cut_) {  // irreversible until recovery on deck
    power_cut_ = true;
    power_cut_reason_ = source + ": " + reason;
    thruster_percent_ = 0;
  }
  return true;
}

std::vector<ArbitrationDecision> ActuatorArbiter::takeDecisions() {
  std::vector<ArbitrationDecision> out;
  out.swap(decisions_);
  return out;
}

}  // namespace starfish
