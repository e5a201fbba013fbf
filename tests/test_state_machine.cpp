#include <doctest/doctest.h>

#include <set>
#include <starfish/component_command_t.hpp>
#include <starfish/component_status_t.hpp>

#include "common/component.hpp"
#include "test_support.hpp"

using namespace starfish;

TEST_SUITE("test_state_machine") {
  TEST_CASE("every allowed transition of Fig. 4.5 and every refused one") {
    // Written out independently of the implementation's table.
    const std::set<std::tuple<State, Event, State>> allowed{
        {State::Init, Event::Initialised, State::Standby}, {State::Init, Event::Fail, State::Error},
        {State::Init, Event::Stop, State::Stop},           {State::Standby, Event::Start, State::Run},
        {State::Standby, Event::Stop, State::Stop},        {State::Standby, Event::Fail, State::Error},
        {State::Run, Event::Suspend, State::Suspend},      {State::Run, Event::Abort, State::Abort},
        {State::Run, Event::Stop, State::Stop},            {State::Run, Event::Fail, State::Error},
        {State::Run, Event::Complete, State::Standby},     {State::Suspend, Event::Resume, State::Run},
        {State::Suspend, Event::Abort, State::Abort},      {State::Suspend, Event::Stop, State::Stop},
        {State::Suspend, Event::Fail, State::Error},       {State::Abort, Event::Complete, State::Standby},
        {State::Abort, Event::Stop, State::Stop},          {State::Abort, Event::Fail, State::Error},
        {State::Error, Event::Reset, State::Init},         {State::Error, Event::Restart, State::Init},
        {State::Error, Event::Stop, State::Stop},          {State::Stop, Event::Restart, State::Init},
    };
    int allowed_seen = 0;
    for (int s = 0; s < kStateCount; ++s) {
      for (int e = 0; e < kEventCount; ++e) {
        const auto from = static_cast<State>(s);
        const auto event = static_cast<Event>(e);
        const auto to = nextState(from, event);
        bool expected = false;
        for (const auto& [f, ev, t] : allowed) {
          if (f == from && ev == event) {
            expected = true;
            const std::string from_name(nameOf(from));
            CAPTURE(from_name);
            const std::string event_name(nameOf(event));
            CAPTURE(event_name);
            REQUIRE(to.has_value());
            CHECK(*to == t);
          }
        }
        if (!expected) {
          const std::string from_name(nameOf(from));
            CAPTURE(from_name);
          const std::string event_name(nameOf(event));
            CAPTURE(event_name);
          CHECK_FALSE(to.has_value());
        }
        allowed_seen += expected;
      }
    }
    CHECK(allowed_seen == static_cast<int>(allowed.size()));
  }

  TEST_CASE("names round-trip") {
    for (int s = 0; s < kStateCount; ++s) CHECK(parseState(nameOf(static_cast<State>(s))).value_or(State::Stop) == static_cast<State>(s));
    for (int e = 0; e < kEventCount; ++e) CHECK(parseEvent(nameOf(static_cast<Event>(e))).value_or(Event::Fail) == static_cast<Event>(e));
    CHECK_FALSE(parseState("RUNNING").has_value());
  }

  TEST_CASE("a component publishes each transition and refuses illegal requests without changing state") {
    InMemoryBus bus;
    Inbox inbox(bus);
    ComponentContext context{bus, inbox, Channels("SF1_")};
    C2Component component("Task_Planner", context);
    test::Capture<component_status_t> status(bus, "SF1_C2_STATUS_TASK_PLANNER");

    component.tick(0);  // INIT activity declares it ready
    CHECK(component.state() == State::Standby);
    CHECK_FALSE(component.apply(Event::Resume, "test"));
    CHECK(component.state() == State::Standby);
    REQUIRE(status.messages().size() == 2);
    CHECK(status.messages()[0].state == +component_status_t::STANDBY);
    CHECK(status.messages()[0].detail.find("INIT -> STANDBY") != std::string::npos);
    CHECK(status.messages()[1].detail.find("refused RESUME in STANDBY") != std::string::npos);
    CHECK(status.messages()[1].sequence == status.messages()[0].sequence + 1);

    component_command_t command;
    command.target = "Task_Planner";
    command.source = "Captain";
    command.event = component_command_t::START;
    command.reason = "mission 1";
    bus.send("SF1_C2_COMMAND_TASK_PLANNER", command);
    inbox.drain();
    CHECK(component.state() == State::Run);
    command.event = 42;
    bus.send("SF1_C2_COMMAND_TASK_PLANNER", command);
    inbox.drain();
    CHECK(component.state() == State::Run);
    CHECK(status.messages().back().detail.find("unknown event 42") != std::string::npos);
  }

  TEST_CASE("status is also repeated once a second of the passed-in time") {
    InMemoryBus bus;
    Inbox inbox(bus);
    ComponentContext context{bus, inbox, Channels()};
    C2Component component("Captain", context);
    test::Capture<component_status_t> status(bus, "C2_STATUS_CAPTAIN");
    for (TimeUs t = 0; t <= 3 * kMicrosPerSecond; t += kMicrosPerSecond / 10) component.tick(t);
    // one for the INIT -> STANDBY transition at t=0, then t=1, 2, 3 s
    CHECK(status.messages().size() == 4);
    CHECK(status.messages().back().utime == 3 * kMicrosPerSecond);
  }
}
