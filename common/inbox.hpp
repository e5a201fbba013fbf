#pragma once
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "common/bus.hpp"
#include "common/channels.hpp"

namespace starfish {

// A container's mailbox: the bus queues messages here from any thread; the owning container
// drains it at the start of its tick, so handlers (the thesis's SET methods) run on its thread.
class Inbox {
 public:
  explicit Inbox(MessageBus& bus) : bus_(bus) {}
  ~Inbox() { bus_.detach(*this); }
  Inbox(const Inbox&) = delete;
  Inbox& operator=(const Inbox&) = delete;

  // Handlers are registered by an owner (a component) so that a rebuilt component can forget
  // its old ones. On a Latched channel, a message seen in the last kRepeatMemory is dropped.
  template <class M>
  void on(const std::string& channel, std::type_identity_t<std::function<void(const M&)>> handler,
          Delivery delivery = Delivery::Periodic, const void* owner = nullptr) {
    Route& route = routes_[channel];
    route.drops_repeats = route.drops_repeats || delivery == Delivery::Latched;
    route.handlers.push_back({owner, [this, handler = std::move(handler), channel](const AnyMessage& message) {
                                // An in-process message reaches the handler as it is: copying it
                                // (a scan's vectors, a path's points) was most of a delivery.
                                if (const M* typed = message.as<M>()) return handler(*typed);
                                M decoded;
                                if (!message.extract(decoded))
                                  return reportUndecodable(channel, message, M::getTypeName());
                                handler(decoded);
                              }});
    bus_.attach(channel, *this);
  }
  template <class M>
  void on(const Channels& names, const Channel<M>& channel,
          std::type_identity_t<std::function<void(const M&)>> handler, const void* owner = nullptr) {
    on<M>(names(channel), std::move(handler), channel.delivery, owner);
  }
  // Drops every handler the owner registered (never from inside a handler).
  void forget(const void* owner);

  void push(const std::string& channel, std::shared_ptr<const AnyMessage> message);
  // Runs the handlers of every queued message in arrival order; returns how many were handled.
  std::size_t drain();
  MessageBus& bus() { return bus_; }
  std::size_t undecodableCount() const { return undecodable_; }
  std::size_t repeatsDropped() const { return repeats_dropped_; }

  // How many distinct recent messages a Latched channel remembers, per channel.
  static constexpr std::size_t kRepeatMemory = 32;

 private:
  struct Handler {
    const void* owner;
    std::function<void(const AnyMessage&)> call;
  };
  struct Route {
    std::vector<Handler> handlers;
    bool drops_repeats = false;
    std::deque<std::uint64_t> recent;  // content hashes, newest last
  };
  bool isRepeat(Route& route, const AnyMessage& message);
  void reportUndecodable(const std::string& channel, const AnyMessage& message, const char* expected);

  using Queue = std::vector<std::pair<std::string, std::shared_ptr<const AnyMessage>>>;
  MessageBus& bus_;
  std::mutex mutex_;
  Queue queue_;
  // The batch drain() is handling: a member, swapped with queue_, so both keep their capacity
  // from tick to tick (a fresh deque a drain was two allocations and a free of each).
  Queue draining_;
  std::unordered_map<std::string, Route> routes_;
  std::size_t undecodable_ = 0;
  std::size_t repeats_dropped_ = 0;
};

}  // namespace starfish
