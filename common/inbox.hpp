#pragma once
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "common/bus.hpp"

namespace starfish {

// A container's mailbox: the bus queues messages here from any thread; the owning container
// drains it at the start of its tick, so handlers (the thesis's SET methods) run on its thread.
class Inbox {
 public:
  explicit Inbox(MessageBus& bus) : bus_(bus) {}
  ~Inbox() { bus_.detach(*this); }
  Inbox(const Inbox&) = delete;
  Inbox& operator=(const Inbox&) = delete;

  template <class M>
  void on(const std::string& channel, std::function<void(const M&)> handler) {
    handlers_[channel].push_back([this, handler = std::move(handler), channel](const AnyMessage& message) {
      M decoded;
      if (!message.extract(decoded)) return reportUndecodable(channel, message, M::getTypeName());
      handler(decoded);
    });
    bus_.attach(channel, *this);
  }

  void push(const std::string& channel, std::shared_ptr<const AnyMessage> message);
  // Runs the handlers of every queued message in arrival order; returns how many were handled.
  std::size_t drain();
  MessageBus& bus() { return bus_; }
  std::size_t undecodableCount() const { return undecodable_; }

 private:
  void reportUndecodable(const std::string& channel, const AnyMessage& message, const char* expected);

  MessageBus& bus_;
  std::mutex mutex_;
  std::deque<std::pair<std::string, std::shared_ptr<const AnyMessage>>> queue_;
  std::map<std::string, std::vector<std::function<void(const AnyMessage&)>>, std::less<>> handlers_;
  std::size_t undecodable_ = 0;
};

}  // namespace starfish
