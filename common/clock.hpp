#pragma once
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <starfish/sim_clock_t.hpp>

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

// The source every SIM_CLOCK names, "HOST pid N" for this process (Output stamps it): two clock
// drivers on one network, two vehicles sharing every channel, are then told apart.
std::string processClockSource();
// When this process began, as wall microseconds since 1970 (taken at the first call, which a
// clock driver makes before it ticks): of two drivers on one network, the later one is the newcomer.
std::int64_t processClockSince();

// Simulation time taken from the simulator's SIM_CLOCK channel, from one source only. Given
// `own_source` (a process that drives the clock itself), that one; otherwise the first heard,
// until it has been silent for a few of its periods (a simulator respawned by launch, whose
// successor then takes over). Ticks from any other source are dropped, and the first such
// source is reported once, as an error.
class SimClockFollower final : public Clock {
 public:
  // When ticks were heard, by the wall: steady_clock's, or a test's own.
  using WallTime = std::function<std::chrono::steady_clock::time_point()>;
  SimClockFollower(MessageBus& bus, const std::string& clock_channel, std::string own_source = "",
                   WallTime wall = std::chrono::steady_clock::now);
  TimeUs now() override;
  bool waitUntil(TimeUs t, const std::atomic<bool>& stop) override;
  // Raised by whoever delivers bus traffic, so waiters re-check the time.
  void poll();
  // For a driver's own follower: the first other source that began before this process did (a
  // tie goes to the smaller name), which this process must give way to; "" while there is none.
  std::string elderSource();

 private:
  void hear(const std::string& channel, const sim_clock_t& clock);

  Inbox inbox_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::atomic<TimeUs> now_{-1};
  // Written by hear(), under mutex_ (poll drains the inbox holding it).
  std::optional<std::string> followed_;
  const bool fixed_source_;
  const WallTime wall_;
  std::chrono::steady_clock::time_point last_heard_;
  std::chrono::steady_clock::duration silence_{};  // the followed source is gone after this
  std::string other_, elder_;  // the first other source heard; the first that began before this process
  std::int64_t own_since_us_ = 0;
  std::string own_source_;
};

}  // namespace starfish
