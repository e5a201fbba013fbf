#pragma once
#include <cstdint>
#include <optional>
#include <string_view>

namespace starfish {

// The seven component states of thesis 4.3.1; values match component_status_t's constants.
enum class State : std::int8_t { Init = 0, Standby = 1, Run = 2, Error = 3, Suspend = 4, Abort = 5, Stop = 6 };

// What can move a component between states: commands from above or its own events.
// Values match component_command_t's constants.
enum class Event : std::int8_t {
  Initialised = 0, Start = 1, Suspend = 2, Resume = 3, Abort = 4, Stop = 5,
  Fail = 6, Reset = 7, Restart = 8, Complete = 9,
};

// The transition table of Fig. 4.5 (as decided in docs/component-model.md); nullopt = refused.
std::optional<State> nextState(State from, Event event);

std::string_view nameOf(State state);
std::string_view nameOf(Event event);
std::optional<State> parseState(std::string_view text);
std::optional<Event> parseEvent(std::string_view text);

constexpr int kStateCount = 7;
constexpr int kEventCount = 10;

}  // namespace starfish
