#pragma once
#include <cstdint>
#include <optional>
#include <string_view>

namespace starfish {

// One payload as the Chief_Scientist switches it (docs/payloads.md, the on/off table).
enum class PayloadSwitchState : std::int8_t { Off, On, Failed };
constexpr int kPayloadSwitchStateCount = 3;

enum class PayloadSwitchEvent : std::int8_t {
  LegBegan,         // the current leg names the payload
  DurationElapsed,  // its <payload duration="..."/> ran out within the leg
  LegEnded,         // the leg that switched it on is no longer the current one
  MissionEnded,     // no mission running or keeping station (completed, aborting, stopped)
  Failed,           // its Scientist is in ERROR, reports FAILED, or is silent
  Recovered,        // its Scientist reports again, healthy
};
constexpr int kPayloadSwitchEventCount = 6;

// What a row asks for besides the new state.
struct PayloadSwitchAction {
  enum class Command : std::int8_t { None, SwitchOn, SwitchOff };
  PayloadSwitchState to;
  Command command;
  bool report_fault;  // tell the Captain (PAYLOAD_FAULT)
};

// The table; nullopt = the event does not apply in that state (nothing changes).
std::optional<PayloadSwitchAction> nextPayloadSwitch(PayloadSwitchState from, PayloadSwitchEvent event);
std::string_view nameOf(PayloadSwitchState state);
std::string_view nameOf(PayloadSwitchEvent event);

}  // namespace starfish
