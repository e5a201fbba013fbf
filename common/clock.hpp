#pragma once
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>

#include "common/inbox.hpp"
#include "common/time.hpp"

namespace starfish {

// Where a threaded or multi-process runner gets its time from.
class Clock {
 public:
  virtual ~Clock() = default;
  virtual TimeUs now() = 0;
  // Blocks until now() >= t; false when `stop` was raised first.
  virtual bool waitUntil(TimeUs t, const std::atomic<bool>& stop) = 0;
};

// Wall time since construction, optionally sped up by `warp`.
class WallClock final : public Clock {
 public:
  explicit WallClock(double warp = 1.0);
  TimeUs now() override;
  bool waitUntil(TimeUs t, const std::atomic<bool>& stop) override;

 private:
  std::chrono::steady_clock::time_point start_;
  double warp_;
};

// Simulation time taken from the simulator's SIM_CLOCK channel.
class SimClockFollower final : public Clock {
 public:
  SimClockFollower(MessageBus& bus, const std::string& clock_channel);
  TimeUs now() override;
  bool waitUntil(TimeUs t, const std::atomic<bool>& stop) override;
  // Raised by whoever delivers bus traffic, so waiters re-check the time.
  void poll();

 private:
  Inbox inbox_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::atomic<TimeUs> now_{-1};
};

}  // namespace starfish
