#include "common/bus.hpp"

#include <algorithm>

#include "common/inbox.hpp"

namespace starfish {

void InMemoryBus::publish(const std::string& channel, std::shared_ptr<const AnyMessage> message) {
  std::vector<Inbox*> receivers;
  std::vector<BusTap> taps;
  {
    std::lock_guard lock(mutex_);
    if (auto it = routes_.find(channel); it != routes_.end()) receivers = it->second;
    taps = taps_;
  }
  for (const BusTap& tap : taps) tap(channel, *message);
  for (Inbox* inbox : receivers) inbox->push(channel, message);
}

void InMemoryBus::attach(const std::string& channel, Inbox& inbox) {
  std::lock_guard lock(mutex_);
  auto& list = routes_[channel];
  if (std::find(list.begin(), list.end(), &inbox) == list.end()) list.push_back(&inbox);
}

void InMemoryBus::detach(Inbox& inbox) {
  std::lock_guard lock(mutex_);
  for (auto& [channel, list] : routes_) std::erase(list, &inbox);
}

void InMemoryBus::addTap(BusTap tap) {
  std::lock_guard lock(mutex_);
  taps_.push_back(std::move(tap));
}

}  // namespace starfish
