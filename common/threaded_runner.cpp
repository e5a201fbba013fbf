#include "common/threaded_runner.hpp"

namespace starfish {

std::vector<std::jthread> startThreaded(const std::vector<ClockedMember>& members, const std::atomic<bool>& stop) {
  std::vector<std::jthread> threads;
  threads.reserve(members.size());
  for (const auto& [member, clock] : members) {
    threads.emplace_back([member = member, clock = clock, &stop] {
      // The first tick on a multiple of the period, so a simulator's ticks fall on its physics steps
      // and SIM_CLOCK advances by whole periods.
      const TimeUs period = member->period();
      TimeUs next = (std::max<TimeUs>(clock->now(), 0) + period - 1) / period * period;
      while (clock->waitUntil(next, stop)) {
        member->tick(next);
        next += period;
      }
    });
  }
  return threads;
}

}  // namespace starfish
