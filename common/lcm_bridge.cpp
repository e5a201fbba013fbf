#include "common/lcm_bridge.hpp"

#include <lcm/lcm-cpp.hpp>
#include <mutex>
#include <stdexcept>

#include "common/lcm_bus.hpp"

namespace starfish {
namespace {
// The message tick() is publishing in process, so the bus's tap does not send it straight back
// out. Per thread: the tap runs on the publisher's thread, inside InMemoryBus::publish.
thread_local const AnyMessage* bringing_in = nullptr;
constexpr int kMaxHandledPerTick = 1000;  // a flood from outside cannot stall the run
}  // namespace

struct LcmBridge::Network {
  std::string prefix;
  std::mutex mutex;               // lcm (publish against close), echoes, stats
  std::unique_ptr<lcm::LCM> lcm;  // null once the bridge is gone
  EchoFilter echoes{1 << 12, std::chrono::milliseconds(2000)};
  Stats stats;
  // Set by tick() for the handler it runs.
  InMemoryBus* local = nullptr;
  TimeUs now = 0;

  void sendOut(const std::string& channel, const AnyMessage& message) {
    if (&message == bringing_in || !channel.starts_with(prefix)) return;
    const std::vector<std::uint8_t> bytes = message.encode();
    std::lock_guard lock(mutex);
    if (!lcm) return;
    echoes.remember(EchoFilter::hashOf(channel, bytes.data(), bytes.size()), EchoFilter::Clock::now());
    lcm->publish(channel, bytes.data(), static_cast<unsigned>(bytes.size()));
    ++stats.sent;
  }

  static void onMessage(const lcm_recv_buf_t* buffer, const char* channel, void* user) {
    auto& self = *static_cast<Network*>(user);
    {
      std::lock_guard lock(self.mutex);
      if (self.echoes.consume(EchoFilter::hashOf(channel, buffer->data, buffer->data_size), EchoFilter::Clock::now())) {
        ++self.stats.echoes_dropped;
        return;
      }
      ++self.stats.received;
    }
    const auto message = AnyMessage::fromBytes(buffer->data, buffer->data_size, self.now);
    bringing_in = message.get();
    self.local->publish(channel, message);
    bringing_in = nullptr;
  }
};

LcmBridge::LcmBridge(InMemoryBus& local, const std::string& url, const std::string& prefix)
    : network_(std::make_shared<Network>()) {
  network_->prefix = prefix;
  network_->local = &local;
  network_->lcm = std::make_unique<lcm::LCM>(url);
  if (!network_->lcm->good()) throw std::runtime_error("cannot open LCM at '" + url + "'");
  // Channel names are regular expressions to LCM; the prefix is [A-Z0-9_] only.
  lcm_subscribe(network_->lcm->getUnderlyingLCM(), (prefix + ".*").c_str(), &Network::onMessage, network_.get());
  local.addTap([network = network_](const std::string& channel, const AnyMessage& message) { network->sendOut(channel, message); });
}

LcmBridge::~LcmBridge() {
  std::lock_guard lock(network_->mutex);
  network_->lcm.reset();
}

void LcmBridge::tick(TimeUs now) {
  network_->now = now;
  // Handling needs no lock: only this thread handles, and the handler takes the lock itself.
  for (int handled = 0; handled < kMaxHandledPerTick; ++handled)
    if (network_->lcm->handleTimeout(0) <= 0) break;  // nothing more queued, or a signal: next tick
}

LcmBridge::Stats LcmBridge::stats() const {
  std::lock_guard lock(network_->mutex);
  return network_->stats;
}

}  // namespace starfish
