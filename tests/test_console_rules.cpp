#include <doctest/doctest.h>

#include <set>
#include <utility>

#include "operator/console/command_rules.hpp"

using namespace starfish;
using Code = ccl::Command::Code;
using Mode = ccl::Status::Mode;

TEST_SUITE("test_console_rules") {
  const Code kCodes[] = {Code::Start,     Code::AbortImmediate, Code::AbortNextPoint, Code::AbortToStart, Code::AbortToDestination,
                         Code::Emergency, Code::Stop,           Code::Continue,       Code::ModifyPath};
  const Mode kModes[] = {Mode::Idle,      Mode::Running,   Mode::StationKeeping, Mode::Aborting,
                         Mode::Surfaced,  Mode::Completed, Mode::Emergency,      Mode::Fault};

  TEST_CASE("each command is enabled in exactly the modes the Captain acts on it in") {
    // Written out from docs/captain.md's rules and mode table, independently of command_rules.cpp.
    const std::set<std::pair<Code, Mode>> enabled{
        {Code::Start, Mode::Idle},           {Code::Start, Mode::Surfaced},          {Code::Start, Mode::Completed},
        {Code::Start, Mode::Fault},          {Code::AbortImmediate, Mode::Running},  {Code::AbortImmediate, Mode::StationKeeping},
        {Code::AbortNextPoint, Mode::Running}, {Code::AbortNextPoint, Mode::StationKeeping},
        {Code::AbortToStart, Mode::Running}, {Code::AbortToStart, Mode::StationKeeping},
        {Code::AbortToDestination, Mode::Running}, {Code::AbortToDestination, Mode::StationKeeping},
        {Code::Stop, Mode::Running},         {Code::Stop, Mode::StationKeeping},     {Code::Stop, Mode::Aborting},
        {Code::Continue, Mode::StationKeeping}, {Code::ModifyPath, Mode::Running},   {Code::ModifyPath, Mode::StationKeeping},
        {Code::Emergency, Mode::Idle},       {Code::Emergency, Mode::Running},       {Code::Emergency, Mode::StationKeeping},
        {Code::Emergency, Mode::Aborting},   {Code::Emergency, Mode::Surfaced},      {Code::Emergency, Mode::Completed},
        {Code::Emergency, Mode::Fault},
    };
    for (const Code code : kCodes)
      for (const Mode mode : kModes) {
        const std::string command(ccl::nameOf(code)), vehicle(ccl::nameOf(mode));
        CAPTURE(command);
        CAPTURE(vehicle);
        CommandContext context;
        context.mode = mode;
        context.script_loaded = context.mission_in_script = true;
        const std::string why = whyNot(code, context);
        if (enabled.contains({code, mode})) {
          CHECK(why == "");
        } else {
          CHECK(why.starts_with("the vehicle is " + vehicle + ": "));
        }
      }
  }

  TEST_CASE("the reasons a button is disabled, word for word") {
    CommandContext context;
    CHECK(whyNot(Code::Emergency, context) == "no status frame from the vehicle yet");
    context.mode = Mode::StationKeeping;
    CHECK(whyNot(Code::Start, context) == "the vehicle is station_keeping: start only when no mission runs");
    context.mode = Mode::Running;
    CHECK(whyNot(Code::Continue, context) == "the vehicle is running: continue only while keeping station");
    context.mode = Mode::Emergency;
    CHECK(whyNot(Code::Emergency, context) == "the vehicle is emergency: the emergency has already been taken: ballast dropped, power cut");
    context.mode = Mode::Idle;
    CHECK(whyNot(Code::Start, context) == "no mission script loaded (--mission FILE)");
    context.script_loaded = true;
    CHECK(whyNot(Code::Start, context) == "the chosen mission is not in the loaded script");
    context.mission_in_script = true;
    CHECK(whyNot(Code::Start, context) == "");
    context.pending_sends = 2;
    CHECK(whyNot(Code::Start, context) == "START is already on its way (send 2 of 6)");
  }
}
