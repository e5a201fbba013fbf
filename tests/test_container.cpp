#include <doctest/doctest.h>


#include "common/clock.hpp"
#include "common/container.hpp"
#include "common/scheduler.hpp"

using namespace starfish;

namespace {

struct TickLog {
  std::vector<std::pair<std::string, TimeUs>> ticks;
};

class RecordingComponent final : public C2Component {
 public:
  RecordingComponent(const std::string& name, ComponentContext& context, TickLog& log)
      : C2Component(name, context), log_(log) {}

 protected:
  void standby(TimeUs now) override { log_.ticks.emplace_back(name(), now); }
  void initialise(TimeUs now) override {
    log_.ticks.emplace_back(name(), now);
    apply(Event::Initialised, "ready");
  }

 private:
  TickLog& log_;
};

}  // namespace

TEST_SUITE("test_container") {
  TEST_CASE("a container ticks its components once each, in order, at its rate in sim time") {
    InMemoryBus bus;
    TickLog log;
    Container fast("fast", 10, bus, Channels());
    Container slow("slow", 4, bus, Channels());
    fast.add(std::make_unique<RecordingComponent>("A", fast.context(), log));
    fast.add(std::make_unique<RecordingComponent>("B", fast.context(), log));
    slow.add(std::make_unique<RecordingComponent>("C", slow.context(), log));
    LockstepScheduler scheduler;
    scheduler.add(fast);
    scheduler.add(slow);
    scheduler.runUntil(kMicrosPerSecond);

    int a = 0, b = 0, c = 0;
    for (std::size_t i = 0; i < log.ticks.size(); ++i) {
      const auto& [name, t] = log.ticks[i];
      if (name == "A") {
        CHECK(t == a * 100'000);
        ++a;
        REQUIRE(i + 1 < log.ticks.size());
        CHECK(log.ticks[i + 1].first == "B");  // B always right after A: one heartbeat
        CHECK(log.ticks[i + 1].second == t);
      }
      if (name == "B") ++b;
      if (name == "C") {
        CHECK(t == c * 250'000);
        ++c;
      }
    }
    CHECK(a == 11);  // t = 0.0 .. 1.0 s inclusive
    CHECK(b == 11);
    CHECK(c == 5);   // t = 0, 0.25, 0.5, 0.75, 1.0
    // At equal times members tick in the order they were added.
    CHECK(log.ticks[0].first == "A");
    CHECK(log.ticks[2].first == "C");
  }

  TEST_CASE("the scheduler stops when asked and reports where it stopped") {
    InMemoryBus bus;
    TickLog log;
    Container only("only", 2, bus, Channels());
    only.add(std::make_unique<RecordingComponent>("A", only.context(), log));
    LockstepScheduler scheduler;
    scheduler.add(only);
    const TimeUs reached = scheduler.runUntil(100 * kMicrosPerSecond, [&] { return log.ticks.size() < 3; });
    CHECK(reached == kMicrosPerSecond);
    CHECK(log.ticks.size() == 3);
  }

  TEST_CASE("the clock names its source; a follower keeps to one, drops another's ticks and reports it") {
    InMemoryBus bus;
    // The follower's wall, moved by the test: a silence is what the test says, whatever the machine does.
    auto wall_now = std::chrono::steady_clock::time_point{};
    const SimClockFollower::WallTime wall = [&] { return wall_now; };
    const auto tick = [&](TimeUs utime, const std::string& source, std::int64_t since_us = 0) {
      sim_clock_t clock{};
      clock.utime = utime;
      clock.warp = 100;
      clock.period_us = 100'000;  // 1 ms of wall time: the follower's shortest silence (0.5 s) decides
      clock.source = source;
      clock.source_since_us = since_us;
      bus.send("SIM_CLOCK", clock);
    };
    SUBCASE("a component's SIM_CLOCK names this process") {
      struct Driver final : C2Component {
        Output<sim_clock_t> out = publishes(channel::kSimClock);
        using C2Component::C2Component;
      };
      Container container("sim", 10, bus, Channels());
      std::vector<sim_clock_t> heard;
      Inbox inbox(bus);
      inbox.on<sim_clock_t>("SIM_CLOCK", [&](const sim_clock_t& c) { heard.push_back(c); });
      Driver driver("Simulator", container.context());
      driver.out.sendAt(5, sim_clock_t{});
      inbox.drain();
      REQUIRE(heard.size() == 1);
      CHECK(heard[0].source == processClockSource());
      CHECK(heard[0].source.find(" pid " + std::to_string(getpid())) != std::string::npos);
      CHECK(heard[0].source_since_us == processClockSince());
    }
    SUBCASE("a driver's own follower: only its own ticks; it gives way to a driver that began before it") {
      SimClockFollower follower(bus, "SIM_CLOCK", "here pid 1", wall);
      const std::int64_t since = processClockSince();
      tick(1000, "here pid 1", since);
      CHECK(follower.now() == 1000);
      tick(9000, "later pid 2", since + 1);  // a newcomer: it is the one to stop
      CHECK(follower.now() == 1000);
      CHECK(follower.elderSource().empty());
      tick(9000, "tied pid 3", since);  // began at the same microsecond: the name decides
      CHECK(follower.elderSource().empty());
      tick(9000, "elder pid 4", since - 1);
      CHECK(follower.now() == 1000);
      CHECK(follower.elderSource() == "elder pid 4");
      wall_now += std::chrono::milliseconds(600);
      tick(10000, "elder pid 4", since - 1);  // however long its own is silent
      CHECK(follower.now() == 1000);
    }
    SUBCASE("a follower: the first source heard, until it falls silent") {
      SimClockFollower follower(bus, "SIM_CLOCK", "", wall);
      CHECK(follower.now() < 0);
      tick(1000, "a pid 1");
      tick(9000, "b pid 2");
      tick(2000, "a pid 1");
      CHECK(follower.now() == 2000);
      wall_now += std::chrono::milliseconds(600);
      tick(3000, "c pid 3");  // a respawned simulator: the old one has been silent
      CHECK(follower.now() == 3000);
      tick(4000, "a pid 1");
      CHECK(follower.now() == 3000);
    }
  }

  TEST_CASE("a container refuses a non-positive rate") {
    InMemoryBus bus;
    CHECK_THROWS_AS(Container("bad", 0, bus, Channels()), std::invalid_argument);
  }
}
