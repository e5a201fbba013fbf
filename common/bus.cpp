#include "common/bus.hpp"

#include <algorithm>

#include "common/inbox.hpp"

namespace starfish {

void InMemoryBus::publish(const std::string& channel, std::shared_ptr<const AnyMessage> message) {
  Receivers receivers;
  std::shared_ptr<const std::vector<BusTap>> taps;
  {
    std::lock_guard lock(mutex_);
    if (auto it = routes_.find(channel); it != routes_.end()) receivers = it->second;
    taps = taps_;
  }
  if (taps)
    for (const BusTap& tap : *taps) tap(channel, *message);
  if (receivers)
    for (Inbox* inbox : *receivers) inbox->push(channel, message);
}

void InMemoryBus::attach(const std::string& channel, Inbox& inbox) {
  std::lock_guard lock(mutex_);
  Receivers& list = routes_[channel];
  if (list && std::find(list->begin(), list->end(), &inbox) != list->end()) return;
  auto grown = list ? std::make_shared<std::vector<Inbox*>>(*list) : std::make_shared<std::vector<Inbox*>>();
  grown->push_back(&inbox);
  list = std::move(grown);
}

void InMemoryBus::detach(Inbox& inbox) {
  std::lock_guard lock(mutex_);
  for (auto& [channel, list] : routes_) {
    if (!list || std::find(list->begin(), list->end(), &inbox) == list->end()) continue;
    auto shrunk = std::make_shared<std::vector<Inbox*>>(*list);
    std::erase(*shrunk, &inbox);
    list = std::move(shrunk);
  }
}

void InMemoryBus::addTap(BusTap tap) {
  std::lock_guard lock(mutex_);
  auto grown = taps_ ? std::make_shared<std::vector<BusTap>>(*taps_) : std::make_shared<std::vector<BusTap>>();
  grown->push_back(std::move(tap));
  taps_ = std::move(grown);
}

}  // namespace starfish
