#include "common/clock.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <thread>

namespace starfish {
namespace {
constexpr auto kStopCheck = std::chrono::milliseconds(20);
// A followed source is gone once silent for this many of its periods (in wall time at its warp),
// and never sooner than kShortestSilence: a respawned simulator needs longer to start.
constexpr double kSilentPeriods = 5;
constexpr auto kShortestSilence = std::chrono::milliseconds(500);

std::string hostName() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "localhost";
  return name;
}
}  // namespace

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

std::string processClockSource() {
  static const std::string host = hostName();
  return host + " pid " + std::to_string(getpid());
}

std::int64_t processClockSince() {
  static const std::int64_t since = std::chrono::duration_cast<std::chrono::microseconds>(
                                        std::chrono::system_clock::now().time_since_epoch()).count();
  return since;
}

SimClockFollower::SimClockFollower(MessageBus& bus, const std::string& clock_channel, std::string own_source, WallTime wall)
    : inbox_(bus), fixed_source_(!own_source.empty()), wall_(std::move(wall)) {
  if (fixed_source_) {
    own_since_us_ = processClockSince();
    own_source_ = own_source;
    followed_ = std::move(own_source);
  }
  inbox_.on<sim_clock_t>(clock_channel, [this, clock_channel](const sim_clock_t& clock) { hear(clock_channel, clock); });
}

void SimClockFollower::hear(const std::string& channel, const sim_clock_t& clock) {
  const auto wall = wall_();
  if (followed_ && clock.source != *followed_) {
    if (fixed_source_ || wall - last_heard_ < silence_) {
      if (other_.empty()) {
        other_ = clock.source;
        spdlog::error("{}: ticks from a second clock source, '{}', ignored: following '{}' (two clock drivers on one LCM network?)",
                      channel, clock.source, *followed_);
      }
      const bool began_first = clock.source_since_us < own_since_us_ ||
                               (clock.source_since_us == own_since_us_ && clock.source < own_source_);
      if (fixed_source_ && elder_.empty() && began_first) elder_ = clock.source;
      return;
    }
    spdlog::info("{}: clock source '{}' silent: following '{}'", channel, *followed_, clock.source);
  }
  followed_ = clock.source;
  last_heard_ = wall;
  const double period_wall_s = clock.warp > 0 ? toSeconds(clock.period_us) / clock.warp : 0;
  silence_ = std::max<std::chrono::steady_clock::duration>(
      kShortestSilence, std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(kSilentPeriods * std::min(period_wall_s, 3600.0))));
  if (clock.utime > now_.load()) now_.store(clock.utime);
}

TimeUs SimClockFollower::now() {
  poll();
  return now_.load();
}

void SimClockFollower::poll() {
  std::lock_guard lock(mutex_);
  if (inbox_.drain() > 0) changed_.notify_all();
}

std::string SimClockFollower::elderSource() {
  poll();
  std::lock_guard lock(mutex_);
  return elder_;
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
