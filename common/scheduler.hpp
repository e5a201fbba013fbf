#pragma once
#include <functional>
#include <vector>

#include "common/container.hpp"

namespace starfish {

// Deterministic single-thread runner: ticks every member when its period comes due in simulated
// time, earliest first, ties in the order they were added. Runs as fast as the CPU allows.
class LockstepScheduler {
 public:
  void add(Tickable& member, TimeUs first_tick = 0);
  // Ticks until `end` (inclusive) or until `keep_going` returns false; returns the time reached.
  TimeUs runUntil(TimeUs end, const std::function<bool()>& keep_going = {});
  TimeUs now() const { return now_; }

 private:
  struct Entry {
    Tickable* member;
    TimeUs next_due;
  };
  std::vector<Entry> entries_;
  TimeUs now_ = 0;
};

}  // namespace starfish
