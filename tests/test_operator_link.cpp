#include <doctest/doctest.h>

#include <algorithm>

#include "operator/backend/command_queue.hpp"
#include "operator/backend/operator_link.hpp"
#include "test_support.hpp"
#include "tools/headless/headless_run.hpp"

using namespace starfish;

namespace {

constexpr TimeUs kS = kMicrosPerSecond;
using Code = ccl::Command::Code;
using Outcome = CommandQueue::Outcome;

ccl::Command command(Code code) {
  ccl::Command c;
  c.code = code;
  return c;
}

int eventsContaining(const HeadlessResult& r, const std::string& text) {
  return static_cast<int>(std::ranges::count_if(r.evaluation.events(), [&](const auto& e) { return e.event.find(text) != std::string::npos; }));
}

}  // namespace

TEST_SUITE("test_operator_link") {
  TEST_CASE("CommandQueue: IDs 1..255 wrapping; each command resent every retry_s until echoed, then no more") {
    CommandQueue queue({20, 6});
    CHECK(queue.add(command(Code::Start), 0) == 1);
    REQUIRE(queue.due(0));
    CHECK(!queue.due(19 * kS));  // not yet time to repeat
    const auto again = queue.due(20 * kS);
    REQUIRE(again);
    CHECK(again->message_id == 1);
    queue.onEcho(1, 25 * kS);
    CHECK(queue.find(1)->outcome == Outcome::Acknowledged);
    CHECK(queue.find(1)->sends == 2);
    CHECK(!queue.due(60 * kS));
    CHECK(queue.idle());
    for (int i = 2; i <= 255; ++i) queue.add(command(Code::Stop), 0);
    CHECK(queue.add(command(Code::Stop), 0) == 1);  // after 255
  }

  TEST_CASE("CommandQueue: a command unanswered after max_sends fails, naming how often and how long") {
    CommandQueue queue({10, 3});
    queue.add(command(Code::Stop), 0);
    for (TimeUs t = 0; t <= 40 * kS; t += 10 * kS) queue.due(t);
    const auto* e = queue.find(1);
    CHECK(e->sends == 3);
    CHECK(e->outcome == Outcome::Failed);
    CHECK(e->reason == "no acknowledgement after 3 sends (30 s)");
  }

  TEST_CASE("CommandQueue: EMERGENCY goes before older commands; a refusal after the echo turns it refused") {
    CommandQueue queue({20, 6});
    queue.add(command(Code::Start), 0);
    queue.add(command(Code::Emergency), 0);
    CHECK(queue.due(0)->code == Code::Emergency);
    CHECK(queue.due(kS)->code == Code::Start);
    queue.onEcho(1, 2 * kS);
    queue.onRefusal(1, "START: mission 1 is RUNNING", 3 * kS);
    CHECK(queue.find(1)->outcome == Outcome::Refused);
    CHECK(queue.find(1)->reason == "START: mission 1 is RUNNING");
    CHECK(*queue.find(1)->answered == 2 * kS);
  }

  TEST_CASE("CommandQueue: numbering continues after the vehicle's echo when nothing was sent yet") {
    CommandQueue queue({20, 6});
    queue.continueAfter(41);
    CHECK(queue.add(command(Code::Stop), 0) == 42);
    queue.continueAfter(7);  // numbering has begun: ignored
    CHECK(queue.add(command(Code::Stop), 0) == 43);
    CommandQueue wrapped({20, 6});
    wrapped.continueAfter(255);
    CHECK(wrapped.add(command(Code::Stop), 0) == 1);
  }

  TEST_CASE("sim: START goes as a CCL frame through the modem; the Captain acts after the physics' delay") {
    HeadlessOptions o = test::defaultMission();
    o.max_time_s = 60;
    Diagnostics d;
    const auto r = runHeadless(o, d);
    REQUIRE(r);
    REQUIRE(r->link.commands.size() == 1);
    const LinkSummary::Command& start = r->link.commands[0];
    CHECK(start.name == "START");
    CHECK(start.outcome == "acknowledged");
    REQUIRE(start.acted_s);
    // Queued at 2 s, sent in the mothership's slot at 7 s, 3.2 s in the water (range ~0): heard at
    // 10.2 s, acted on at the Captain's next tick.
    CHECK(*start.acted_s >= 10.2);
    CHECK(*start.acted_s < 10.5);
    CHECK(r->link.to_vehicle.received >= 1);
    CHECK(r->link.to_mothership.received >= 4);  // a frame every 14 s
  }

  TEST_CASE("sim over a link losing 30 % of frames: started, then aborted to the start, each command acted on once") {
    HeadlessOptions o = test::defaultMission();
    o.modems.channel.range_table = {{0, 0.3}, {1e5, 0.3}};
    TimedCommand abort;
    abort.at = 300 * kS;
    abort.command.code = Code::AbortToStart;
    o.commands = {abort};
    o.max_time_s = 1500;
    for (std::uint64_t seed : {1, 2, 3}) {
      CAPTURE(seed);
      o.seed = seed;
      Diagnostics d;
      const auto r = runHeadless(o, d);
      REQUIRE(r);
      CHECK(r->outcome == "ABORTED");
      CHECK(r->abort_mode == "start");
      CHECK(eventsContaining(*r, "command 1 START passed to the Captain") == 1);
      CHECK(eventsContaining(*r, "ABORT_TO_START passed to the Captain") == 1);
      CHECK(eventsContaining(*r, "mission 1 started") == 1);
      REQUIRE(r->link.commands.size() == 2);
      for (const auto& c : r->link.commands) CHECK(c.outcome == "acknowledged");
      CHECK(r->link.to_vehicle.lost + r->link.to_mothership.lost > 0);  // the loss was real
    }
  }

  TEST_CASE("sim with --link ideal: the same commands, lossless and instant") {
    HeadlessOptions o = test::defaultMission();
    o.modems.link = sim::AcousticModems::Link::Ideal;
    o.max_time_s = 30;
    Diagnostics d;
    const auto r = runHeadless(o, d);
    REQUIRE(r);
    REQUIRE(r->link.commands.size() == 1);
    REQUIRE(r->link.commands[0].acted_s);
    CHECK(*r->link.commands[0].acted_s < 7.5);  // the mothership's first slot at 7 s, no airtime
    CHECK(r->link.to_vehicle.lost == 0);
  }
}
