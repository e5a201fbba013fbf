#include "common/lcm_bus.hpp"

#include <algorithm>
#include <lcm/lcm-cpp.hpp>
#include <stdexcept>

#include "common/inbox.hpp"

namespace starfish {

struct LcmBus::Route {
  LcmBus* bus;
  std::string channel;
  std::vector<Inbox*> inboxes;
};

LcmBus::LcmBus(const std::string& url) : lcm_(std::make_unique<lcm::LCM>(url)) {
  if (!lcm_->good()) throw std::runtime_error("cannot open LCM at '" + url + "'");
}

LcmBus::~LcmBus() { stop(); }

void LcmBus::publish(const std::string& channel, std::shared_ptr<const AnyMessage> message) {
  std::vector<std::uint8_t> bytes = message->encode();
  lcm_->publish(channel, bytes.data(), static_cast<unsigned>(bytes.size()));
}

void LcmBus::onMessage(const ::_lcm_recv_buf_t* buffer, const char* channel, void* user) {
  auto* route = static_cast<Route*>(user);
  auto message = AnyMessage::fromBytes(buffer->data, buffer->data_size, buffer->recv_utime);
  std::vector<Inbox*> inboxes;
  {
    std::lock_guard lock(route->bus->mutex_);
    inboxes = route->inboxes;
  }
  for (Inbox* inbox : inboxes) inbox->push(channel, message);
}

void LcmBus::attach(const std::string& channel, Inbox& inbox) {
  std::lock_guard lock(mutex_);
  auto& route = routes_[channel];
  if (!route) {
    route = std::make_unique<Route>(Route{this, channel, {}});
    lcm_subscribe(lcm_->getUnderlyingLCM(), channel.c_str(), &LcmBus::onMessage, route.get());
  }
  // An inbox with several handlers on one channel still gets each message once.
  if (std::find(route->inboxes.begin(), route->inboxes.end(), &inbox) == route->inboxes.end())
    route->inboxes.push_back(&inbox);
}

void LcmBus::detach(Inbox& inbox) {
  std::lock_guard lock(mutex_);
  for (auto& [channel, route] : routes_) std::erase(route->inboxes, &inbox);
}

void LcmBus::start() {
  if (running_.exchange(true)) return;
  dispatcher_ = std::thread([this] {
    while (running_.load()) handleFor(50);
  });
}

void LcmBus::stop() {
  if (!running_.exchange(false)) return;
  if (dispatcher_.joinable()) dispatcher_.join();
}

int LcmBus::handleFor(int timeout_ms) {
  // -1 with EINTR when a signal arrives: the caller re-checks its stop flag.
  return lcm_->handleTimeout(timeout_ms);
}

}  // namespace starfish
