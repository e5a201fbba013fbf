#pragma once
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <unordered_map>
#include <vector>

#include "common/bus.hpp"

struct _lcm_recv_buf_t;
namespace lcm {
class LCM;
}

namespace starfish {

// Which LCM URL ("lane") carries a channel: 0 is the configured URL, lane k the same multicast
// group on port + k. A process opens a lane only when it publishes or subscribes to one of its
// channels, so a process that never touches sensor traffic never receives it.
using LaneOf = std::function<int(std::string_view channel)>;

// The lanes of the stack (one list, here, until channel descriptors carry it):
//   0 control: commands, statuses, mission and plan messages, NAV_STATE, actuator commands;
//   1 navigation sensors: DEPTH ALTIMETER ATTITUDE IMU DVL GPS (Navigator, Path_Executor, and
//              the Health_Monitor);
//   2 other sensors: FLS scans, LEAK TEMPERATURE BATTERY ACTUATORS, and SIM_TRUTH (only the
//              Health_Monitor, lcm-logger and evaluators read them);
//   3 clock:   SIM_CLOCK, which every follower needs but the simulator, its publisher, does not:
//              on lane 0 the simulator would receive its own 50 Hz x warp clock back.
// `prefix` is the vehicle's channel prefix ("SF1_"); a channel without it is on lane 0.
LaneOf stackLanes(const std::string& prefix = "");
inline constexpr int kLaneCount = 4;

// The URL of `lane` for the configured `url`: udpm://GROUP:PORT?OPTS becomes GROUP:(PORT+lane);
// any other provider (memq://, file://) has one lane, so every lane is the URL itself.
std::string laneUrl(const std::string& url, int lane);
// The network a URL names, without its options and with LCM's defaults filled in, so two URLs
// for one network compare equal (`udpm://239.255.76.67:7667?ttl=0` and `udpm://`).
std::string networkOf(const std::string& url);

// Echoes of this process's own datagrams, which LCM loops back. publish() remembers a 64-bit
// hash of (channel, bytes) per datagram; the first arrival with a remembered hash is dropped and
// the entry consumed. Entries expire after `ttl` and at most `capacity` are kept (oldest go
// first), so memory stays bounded when echoes never arrive (lost, or nobody handles the lane).
//
// Why a hash is enough: a foreign datagram is dropped wrongly only when (a) its hash equals a
// remembered, unconsumed one by accident, probability <= capacity / 2^64 (< 4e-15 per datagram at
// 65536 entries), or (b) it is byte-identical to one of our own recent publishes on the same
// channel. In case (b) the receiver still sees exactly as many copies of those bytes as were
// published: the foreign copy consumes the entry and our own echo, arriving later, is delivered
// in its place. An echo that arrives after its entry expired or was evicted is delivered a second
// time, which the latched one-shot messages tolerate (receivers de-duplicate).
class EchoFilter {
 public:
  using Clock = std::chrono::steady_clock;
  EchoFilter(std::size_t capacity, Clock::duration ttl) : capacity_(capacity), ttl_(ttl) {}
  static std::uint64_t hashOf(std::string_view channel, const void* data, std::size_t size);
  void remember(std::uint64_t hash, Clock::time_point now);
  // True (and the entry consumed) when `hash` is a remembered own publish.
  bool consume(std::uint64_t hash, Clock::time_point now);
  std::size_t size() const { return order_.size(); }
  bool empty() const { return outstanding_ == 0; }
  std::uint64_t expired() const { return expired_; }

 private:
  struct Entry {
    std::uint64_t hash;
    Clock::time_point at;
    bool consumed;
  };
  void expire(Clock::time_point now);

  std::size_t capacity_;
  Clock::duration ttl_;
  std::deque<Entry> order_;                            // publish order
  std::unordered_map<std::uint64_t, std::uint32_t> pending_;  // hash -> unconsumed entries
  std::size_t outstanding_ = 0;
  std::uint64_t expired_ = 0;  // entries that went without their echo
};

struct LcmBusOptions {
  LaneOf lane_of;  // empty: every channel on lane 0
  std::size_t echo_capacity = 1 << 16;
  std::chrono::milliseconds echo_ttl{2000};
  // Kernel receive buffer asked for on udpm lanes whose URL does not set recv_buf_size (the
  // kernel caps it at net.core.rmem_max); 0 keeps the OS default (208 KiB on Debian 12, about
  // 300 small datagrams: 20 ms of SIM_CLOCK at warp 300, shorter than one scheduling hiccup).
  int receive_buffer_bytes = 4 << 20;
  // Messages LCM queues per subscription, per lane, before handle() takes them; beyond it LCM
  // drops new ones silently (LCM's default is 30). Lane 0 carries commands and one-shot messages:
  // a deep queue, nothing dropped. On the sensor lanes and the clock lane the newest message
  // supersedes the older ones, and a deep queue would turn a process that falls behind into one
  // that acts on stale time (measured: 30-180 s of sim time behind at warp 100 with 10000), so
  // they are short and shed stale messages instead. 0 = unbounded.
  std::array<int, kLaneCount> queue_capacity{10000, 500, 500, 50};
};

// What one LcmBus did, per lane, for the benchmark and the runner's exit line.
struct LcmLaneStats {
  bool open = false;
  std::uint64_t published = 0;      // datagrams sent
  std::uint64_t received = 0;       // datagrams LCM handed to us (subscribed channels only)
  std::uint64_t echoes_dropped = 0; // of those, our own publishes coming back
};
struct LcmBusStats {
  std::array<LcmLaneStats, kLaneCount> lanes;
  std::uint64_t delivered_in_process = 0;  // inbox pushes straight from publish()
  std::uint64_t echoes_expired = 0;        // own publishes whose echo never came back in time
  std::string str() const;
};

class LcmBus;

// An LcmBus on `url`; null when LCM cannot open it, with `error` saying "cannot open LCM at 'URL'"
// and the reason LCM printed (it writes it to stderr, taken here for the one line the caller
// prints). Redirects this process's stderr meanwhile: call it before other threads write there.
std::unique_ptr<LcmBus> openLcmBus(const std::string& url, LcmBusOptions options, std::string& error);

// The bus between processes. publish() delivers at once, as the typed message, to the inboxes
// attached in this process, and puts the message on LCM for other processes and lcm-logger; the
// dispatch thread (or handleFor) delivers what other processes sent, dropping our own echoes.
class LcmBus final : public MessageBus {
 public:
  // Throws std::runtime_error naming the URL when LCM cannot be opened (lane 0 is opened here,
  // other lanes on first use).
  explicit LcmBus(const std::string& url, LcmBusOptions options = {});
  ~LcmBus() override;
  void publish(const std::string& channel, std::shared_ptr<const AnyMessage> message) override;
  void attach(const std::string& channel, Inbox& inbox) override;
  void detach(Inbox& inbox) override;
  // Starts the dispatch thread; attach() everything first (LCM subscribes are not thread-safe).
  void start();
  void stop();
  // Handles what has arrived for up to timeout_ms, on the caller's thread (when not started).
  // Returns the number of datagrams handled, 0 on timeout, -1 on error or signal (EINTR).
  int handleFor(int timeout_ms);
  LcmBusStats stats() const;
  std::size_t echoTableSize() const;
  std::string urlOf(int lane) const;

 private:
  struct Route;
  struct Lane;
  static void onMessage(const ::_lcm_recv_buf_t* buffer, const char* channel, void* user);
  Lane& laneFor(const std::string& channel);  // opens it when needed; mutex_ held

  std::string url_;
  LcmBusOptions options_;
  mutable std::mutex mutex_;  // routes_, lanes_ (opening), stats
  std::array<std::unique_ptr<Lane>, kLaneCount> lanes_;
  std::map<std::string, std::unique_ptr<Route>, std::less<>> routes_;
  mutable std::mutex echo_mutex_;
  EchoFilter echoes_;
  std::atomic<std::uint64_t> delivered_in_process_{0};
  std::atomic<bool> running_{false};
  std::thread dispatcher_;
};

}  // namespace starfish
