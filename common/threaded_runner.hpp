#pragma once
#include <atomic>
#include <thread>
#include <vector>

#include "common/clock.hpp"
#include "common/container.hpp"

namespace starfish {

struct ClockedMember {
  Tickable* member;
  Clock* clock;
};

// Starts one thread per member, each ticking at its heartbeat on its clock until `stop` is raised.
// The returned threads join when destroyed.
std::vector<std::jthread> startThreaded(const std::vector<ClockedMember>& members, const std::atomic<bool>& stop);

}  // namespace starfish
