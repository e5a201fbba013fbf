#include "common/state_machine.hpp"

#include <array>

namespace starfish {
namespace {

struct Transition {
  State from;
  Event event;
  State to;
};

// Fig. 4.5, one row per allowed transition; everything not listed is refused.
constexpr std::array kTransitions{
    Transition{State::Init, Event::Initialised, State::Standby},
    Transition{State::Init, Event::Fail, State::Error},
    Transition{State::Init, Event::Stop, State::Stop},
    Transition{State::Standby, Event::Start, State::Run},
    Transition{State::Standby, Event::Stop, State::Stop},
    Transition{State::Standby, Event::Fail, State::Error},
    Transition{State::Run, Event::Suspend, State::Suspend},
    Transition{State::Run, Event::Abort, State::Abort},
    Transition{State::Run, Event::Stop, State::Stop},
    Transition{State::Run, Event::Fail, State::Error},
    Transition{State::Run, Event::Complete, State::Standby},
    Transition{State::Suspend, Event::Resume, State::Run},
    Transition{State::Suspend, Event::Abort, State::Abort},
    Transition{State::Suspend, Event::Stop, State::Stop},
    Transition{State::Suspend, Event::Fail, State::Error},
    Transition{State::Abort, Event::Complete, State::Standby},
    Transition{State::Abort, Event::Stop, State::Stop},
    Transition{State::Abort, Event::Fail, State::Error},
    Transition{State::Error, Event::Reset, State::Init},
    Transition{State::Error, Event::Restart, State::Init},
    Transition{State::Error, Event::Stop, State::Stop},
    Transition{State::Stop, Event::Restart, State::Init},
};

constexpr std::array<std::string_view, kStateCount> kStateNames{"INIT", "STANDBY", "RUN", "ERROR",
                                                                "SUSPEND", "ABORT", "STOP"};
constexpr std::array<std::string_view, kEventCount> kEventNames{
    "INITIALISED", "START", "SUSPEND", "RESUME", "ABORT", "STOP", "FAIL", "RESET", "RESTART", "COMPLETE"};

}  // namespace

std::optional<State> nextState(State from, Event event) {
  for (const Transition& t : kTransitions)
    if (t.from == from && t.event == event) return t.to;
  return std::nullopt;
}

std::string_view nameOf(State state) {
  auto index = static_cast<std::size_t>(state);
  return index < kStateNames.size() ? kStateNames[index] : "UNKNOWN";
}

std::string_view nameOf(Event event) {
  auto index = static_cast<std::size_t>(event);
  return index < kEventNames.size() ? kEventNames[index] : "UNKNOWN";
}

std::optional<State> parseState(std::string_view text) {
  for (std::size_t i = 0; i < kStateNames.size(); ++i)
    if (kStateNames[i] == text) return static_cast<State>(i);
  return std::nullopt;
}

std::optional<Event> parseEvent(std::string_view text) {
  for (std::size_t i = 0; i < kEventNames.size(); ++i)
    if (kEventNames[i] == text) return static_cast<Event>(i);
  return std::nullopt;
}

}  // namespace starfish
