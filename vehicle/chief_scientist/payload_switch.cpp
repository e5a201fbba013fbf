#include "payload_switch.hpp"

#include <array>

namespace starfish {
namespace {

using S = PayloadSwitchState;
using E = PayloadSwitchEvent;
using C = PayloadSwitchAction::Command;

struct Row {
  S from;
  E event;
  PayloadSwitchAction action;
};

// Thesis 3.3.2: the Chief_Scientist turns a Scientist on in the mission area and off after.
// A failed payload is reported once and switched off; it is not switched on again until its
// Scientist recovers.
constexpr std::array kRows{
    Row{S::Off, E::LegBegan, {S::On, C::SwitchOn, false}},
    Row{S::On, E::DurationElapsed, {S::Off, C::SwitchOff, false}},
    Row{S::On, E::LegEnded, {S::Off, C::SwitchOff, false}},
    Row{S::On, E::MissionEnded, {S::Off, C::SwitchOff, false}},
    Row{S::Off, E::Failed, {S::Failed, C::None, true}},
    Row{S::On, E::Failed, {S::Failed, C::SwitchOff, true}},
    Row{S::Failed, E::Recovered, {S::Off, C::None, false}},
};

constexpr std::array<std::string_view, kPayloadSwitchStateCount> kStateNames{"OFF", "ON", "FAILED"};
constexpr std::array<std::string_view, kPayloadSwitchEventCount> kEventNames{
    "LEG_BEGAN", "DURATION_ELAPSED", "LEG_ENDED", "MISSION_ENDED", "FAILED", "RECOVERED"};

}  // namespace

std::optional<PayloadSwitchAction> nextPayloadSwitch(PayloadSwitchState from, PayloadSwitchEvent event) {
  for (const Row& row : kRows)
    if (row.from == from && row.event == event) return row.action;
  return std::nullopt;
}

std::string_view nameOf(PayloadSwitchState state) {
  const auto i = static_cast<std::size_t>(state);
  return i < kStateNames.size() ? kStateNames[i] : "UNKNOWN";
}

std::string_view nameOf(PayloadSwitchEvent event) {
  const auto i = static_cast<std::size_t>(event);
  return i < kEventNames.size() ? kEventNames[i] : "UNKNOWN";
}

}  // namespace starfish
