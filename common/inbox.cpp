#include "common/inbox.hpp"

#include <algorithm>
#include <spdlog/spdlog.h>

#include "common/hash.hpp"

namespace starfish {
void Inbox::push(const std::string& channel, std::shared_ptr<const AnyMessage> message) {
  std::lock_guard lock(mutex_);
  queue_.emplace_back(channel, std::move(message));
}

void Inbox::forget(const void* owner) {
  for (auto& [channel, route] : routes_)
    std::erase_if(route.handlers, [owner](const Handler& h) { return h.owner == owner; });
}

bool Inbox::isRepeat(Route& route, const AnyMessage& message) {
  // The content of the encoded message recognises a re-sent Latched one.
  const std::vector<std::uint8_t> bytes = message.encode();
  const std::uint64_t hash = Fnv1a().add(bytes.data(), bytes.size()).value();
  if (std::find(route.recent.begin(), route.recent.end(), hash) != route.recent.end()) {
    ++repeats_dropped_;
    return true;
  }
  route.recent.push_back(hash);
  if (route.recent.size() > kRepeatMemory) route.recent.pop_front();
  return false;
}

std::size_t Inbox::drain() {
  draining_.clear();  // full only if a handler threw during the last drain: its batch is dropped
  {
    std::lock_guard lock(mutex_);
    draining_.swap(queue_);
  }
  for (const auto& [channel, message] : draining_) {
    auto it = routes_.find(channel);
    if (it == routes_.end()) continue;
    Route& route = it->second;
    if (route.drops_repeats && isRepeat(route, *message)) continue;
    for (const Handler& handler : route.handlers) handler.call(*message);
  }
  const std::size_t handled = draining_.size();
  draining_.clear();
  return handled;
}

void Inbox::reportUndecodable(const std::string& channel, const AnyMessage& message, const char* expected) {
  ++undecodable_;
  spdlog::warn("channel {}: dropped a message that is not a valid {} (fingerprint {:#018x})", channel, expected,
               static_cast<std::uint64_t>(message.fingerprint()));
}

}  // namespace starfish
