#include <doctest/doctest.h>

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

  TEST_CASE("a container refuses a non-positive rate") {
    InMemoryBus bus;
    CHECK_THROWS_AS(Container("bad", 0, bus, Channels()), std::invalid_argument);
  }
}
