#include "common/clock.hpp"

#include <starfish/sim_clock_t.hpp>
#include <thread>

namespace starfish {
namespace {
constexpr auto kStopCheck = std::chrono::milliseconds(20);
}

WallClock::WallClock(double warp) : start_(std::chrono::steady_clock::now()), warp_(warp > 0 ? warp : 1.0) {}

TimeUs WallClock::now() {
  auto elapsed = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - start_);
  return static_cast<TimeUs>(static_cast<double>(elapsed.count()) * warp_);
}

bool WallClock::waitUntil(TimeUs t, const std::atomic<bool>& stop) {
  while (!stop.load()) {
    TimeUs left = t - now();
    if (left <= 0) return true;
    auto wall_left = std::chrono::microseconds(static_cast<std::int64_t>(static_cast<double>(left) / warp_));
    std::this_thread::sleep_for(std::min<std::chrono::microseconds>(wall_left, kStopCheck));
  }
  return false;
}

SimClockFollower::SimClockFollower(MessageBus& bus, const std::string& clock_channel) : inbox_(bus) {
  inbox_.on<sim_clock_t>(clock_channel, [this](const sim_clock_t& clock) {
    if (clock.utime > now_.load()) now_.store(clock.utime);
  });
}

TimeUs SimClockFollower::now() {
  poll();
  return now_.load();
}

void SimClockFollower::poll() {
  std::lock_guard lock(mutex_);
  if (inbox_.drain() > 0) changed_.notify_all();
}

bool SimClockFollower::waitUntil(TimeUs t, const std::atomic<bool>& stop) {
  while (!stop.load()) {
    poll();
    if (now_.load() >= t) return true;
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, std::chrono::milliseconds(2));
  }
  return false;
}

}  // namespace starfish
