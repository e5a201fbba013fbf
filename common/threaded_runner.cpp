#include "common/threaded_runner.hpp"

namespace starfish {

std::vector<std::jthread> startThreaded(const std::vector<ClockedMember>& members, const std::atomic<bool>& stop) {
  std::vector<std::jthread> threads;
  threads.reserve(members.size());
  for (const auto& [member, clock] : members) {
    threads.emplace_back([member = member, clock = clock, &stop] {
      // The first tick on a multiple of the period, so a simulator's ticks fall on its physics steps
      // and SIM_CLOCK advances by whole periods; and not before the clock has begun, so a follower
      // that joins a run going on (a respawned container) starts at its time, not with a burst of
      // ticks through the time before it was there.
      const TimeUs period = member->period();
      if (!clock->waitUntil(0, stop)) return;
      TimeUs next = (clock->now() + period - 1) / period * period;
      while (clock->waitUntil(next, stop)) {
        member->tick(next);
        next += period;
      }
    });
  }
  return threads;
}

}  // namespace starfish
