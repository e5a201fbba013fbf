#pragma once
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "common/message.hpp"

namespace starfish {

class Inbox;

// The C2Server of the thesis (4.4.2): routes messages by channel. Implementations: InMemoryBus
// (one process, no syscalls) and LcmBus (between processes, and for recording).
class MessageBus {
 public:
  virtual ~MessageBus() = default;
  virtual void publish(const std::string& channel, std::shared_ptr<const AnyMessage> message) = 0;
  // Every message later published on `channel` is queued in `inbox`.
  virtual void attach(const std::string& channel, Inbox& inbox) = 0;
  virtual void detach(Inbox& inbox) = 0;

  template <class M>
  void send(const std::string& channel, const M& message) {
    publish(channel, AnyMessage::of(message));
  }
};

// Sees every message published on an InMemoryBus, e.g. to record a log.
using BusTap = std::function<void(const std::string& channel, const AnyMessage& message)>;

class InMemoryBus final : public MessageBus {
 public:
  void publish(const std::string& channel, std::shared_ptr<const AnyMessage> message) override;
  void attach(const std::string& channel, Inbox& inbox) override;
  void detach(Inbox& inbox) override;
  void addTap(BusTap tap);

 private:
  // Each list is replaced, never changed in place, so publish() takes a snapshot by copying a
  // pointer under the lock rather than the list (that copy was an allocation per message).
  using Receivers = std::shared_ptr<const std::vector<Inbox*>>;
  std::mutex mutex_;
  std::unordered_map<std::string, Receivers> routes_;
  std::shared_ptr<const std::vector<BusTap>> taps_;  // null while there is none
};

}  // namespace starfish
