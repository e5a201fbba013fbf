#include "common/threaded_runner.hpp"

namespace starfish {

std::vector<std::jthread> startThreaded(const std::vector<ClockedMember>& members, const std::atomic<bool>& stop) {
  std::vector<std::jthread> threads;
  threads.reserve(members.size());
  for (const auto& [member, clock] : members) {
    threads.emplace_back([member = member, clock = clock, &stop] {
      TimeUs next = std::max<TimeUs>(clock->now(), 0);
      while (clock->waitUntil(next, stop)) {
        member->tick(next);
        next += member->period();
      }
    });
  }
  return threads;
}

}  // namespace starfish
