#include "common/inbox.hpp"

#include <spdlog/spdlog.h>

namespace starfish {
void Inbox::push(const std::string& channel, std::shared_ptr<const AnyMessage> message) {
  std::lock_guard lock(mutex_);
  queue_.emplace_back(channel, std::move(message));
}

std::size_t Inbox::drain() {
  std::deque<std::pair<std::string, std::shared_ptr<const AnyMessage>>> batch;
  {
    std::lock_guard lock(mutex_);
    batch.swap(queue_);
  }
  for (const auto& [channel, message] : batch) {
    auto it = handlers_.find(channel);
    if (it == handlers_.end()) continue;
    for (const auto& handler : it->second) handler(*message);
  }
  return batch.size();
}

void Inbox::reportUndecodable(const std::string& channel, const AnyMessage& message, const char* expected) {
  ++undecodable_;
  spdlog::warn("channel {}: dropped a message that is not a valid {} (fingerprint {:#018x})", channel, expected,
               static_cast<std::uint64_t>(message.fingerprint()));
}

}  // namespace starfish
