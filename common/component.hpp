#pragma once
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "common/channels.hpp"
#include "common/clock.hpp"
#include "common/inbox.hpp"
#include "common/state_machine.hpp"
#include "common/time.hpp"

namespace starfish {

// What a component may use of the outside world: the bus, its container's inbox, channel names.
struct ComponentContext {
  MessageBus& bus;
  Inbox& inbox;
  Channels channels;
};

// One declared input or output; `member` says which of a per-component family is meant.
struct PortInfo {
  ChannelInfo channel;
  std::string member;  // "" for a plain channel
};

// What a component subscribes to and publishes, declared as it wires itself.
struct ComponentInterface {
  std::vector<PortInfo> subscribes;
  std::vector<PortInfo> publishes;
  void subscribe(PortInfo port);
  void publish(PortInfo port);
};

class C2Component;

// The only way a component publishes: obtained from publishes() in its constructor, so every
// output is declared and of the channel's type. Latched channels are re-sent every second.
template <class M>
class Output {
 public:
  void send(M message) const;
  // For a message stamped with another time than the tick's (the simulator's physics time).
  void sendAt(TimeUs utime, M message) const;

 private:
  friend class C2Component;
  Output(C2Component& owner, std::string channel, Delivery delivery)
      : owner_(&owner), channel_(std::move(channel)), delivery_(delivery) {}
  C2Component* owner_;
  std::string channel_;
  Delivery delivery_;
};

// An output to a per-component family (e.g. C2_COMMAND_<NAME>): the member is chosen per send.
template <class M>
class FamilyOutput {
 public:
  void send(std::string_view member, M message) const;

 private:
  friend class C2Component;
  FamilyOutput(C2Component& owner, ComponentChannel<M> family) : owner_(&owner), family_(family) {}
  C2Component* owner_;
  ComponentChannel<M> family_;
};

// The C2Component of thesis 4.3: seven states, one activity per state run by tick(now),
// Send (publish) and SET (subscribe handler) I/O. Time is always passed in.
class C2Component {
 public:
  C2Component(std::string name, ComponentContext& context);
  virtual ~C2Component();
  C2Component(const C2Component&) = delete;
  C2Component& operator=(const C2Component&) = delete;

  const std::string& name() const { return name_; }
  State state() const { return state_; }
  // The container calls this before draining its inbox, so handlers see this tick's time.
  void beginTick(TimeUs now);
  void tick(TimeUs now);
  // Applies one transition of the table; a refused event is reported and changes nothing.
  bool apply(Event event, const std::string& reason);
  const ComponentInterface& interface() const { return interface_; }
  // True once a RESTART asked for the component to be rebuilt from its configuration.
  // Until then it does nothing more: it is about to be replaced.
  bool wantsRebuild() const { return wants_rebuild_; }
  // For a component that cannot be rebuilt: RESTART has cleared it, and it carries on.
  void carryOnAfterRestart() { wants_rebuild_ = false; }

 protected:
  // Activities, one per state. INIT's default declares the component ready.
  virtual void initialise(TimeUs) { apply(Event::Initialised, "ready"); }
  virtual void standby(TimeUs) {}
  virtual void run(TimeUs) {}
  virtual void failed(TimeUs) {}
  virtual void suspended(TimeUs) {}
  virtual void aborting(TimeUs) { apply(Event::Complete, "nothing to abort"); }
  virtual void stopped(TimeUs) {}
  // Called after every transition.
  virtual void entered(State /*from*/, Event /*event*/) {}
  // RESET: put the component's own data back as it was after construction (each component says
  // what that is). RESTART rebuilds the whole component from its configuration instead.
  virtual void clear() {}

  template <class M>
  void subscribe(const Channel<M>& channel, std::type_identity_t<std::function<void(const M&)>> handler) {
    interface_.subscribe({channel.info(), ""});
    context_.inbox.on<M>(context_.channels(channel), std::move(handler), channel.delivery, this);
  }
  template <class M>
  void subscribe(const ComponentChannel<M>& family, const std::string& member,
                 std::type_identity_t<std::function<void(const M&)>> handler) {
    interface_.subscribe({family.info(), member});
    context_.inbox.on<M>(context_.channels.of(family, member), std::move(handler), family.delivery, this);
  }
  template <class M>
  Output<M> publishes(const Channel<M>& channel) {
    interface_.publish({channel.info(), ""});
    return Output<M>(*this, context_.channels(channel), channel.delivery);
  }
  template <class M>
  FamilyOutput<M> publishes(const ComponentChannel<M>& family, const std::string& member) {
    interface_.publish({family.info(), member});
    return FamilyOutput<M>(*this, family);
  }
  // A note on EVENTS, for the log and the run summary.
  void event(const std::string& text);
  TimeUs now() const { return now_; }
  ComponentContext& context() { return context_; }
  ComponentInterface& declarations() { return interface_; }
  // The argument of the last commanded event (e.g. START's mission number).
  int commandArgument() const { return command_argument_; }

 private:
  template <class M>
  friend class Output;
  template <class M>
  friend class FamilyOutput;
  void publish(const std::string& channel, std::shared_ptr<const AnyMessage> message, Delivery delivery);
  void resendLatched();
  void publishStatus(const std::string& detail);
  void onCommand(const component_command_t& command);

  std::string name_;
  ComponentContext& context_;
  ComponentInterface interface_;
  State state_ = State::Init;
  TimeUs now_ = 0;
  TimeUs born_ = -1;  // the time of the first tick: commands sent before it are stale repeats
  TimeUs next_status_ = 0;
  std::int64_t status_sequence_ = 0;
  std::string last_detail_;
  int command_argument_ = 0;
  bool wants_rebuild_ = false;
  struct Latched {
    std::shared_ptr<const AnyMessage> message;
    TimeUs sent;
  };
  std::map<std::string, Latched, std::less<>> latched_;
  Output<component_status_t> status_out_;
  Output<sim_event_t> events_out_;
};

template <class M>
void Output<M>::send(M message) const {
  sendAt(owner_->now(), std::move(message));
}

template <class M>
void Output<M>::sendAt(TimeUs utime, M message) const {
  message.utime = utime;
  // Whichever component drives the clock, its ticks name this process (common/clock.hpp).
  if constexpr (std::is_same_v<M, sim_clock_t>) {
    message.source = processClockSource();
    message.source_since_us = processClockSince();
  }
  owner_->publish(channel_, AnyMessage::of(std::move(message)), delivery_);
}

template <class M>
void FamilyOutput<M>::send(std::string_view member, M message) const {
  message.utime = owner_->now();
  owner_->publish(owner_->context_.channels.of(family_, member), AnyMessage::of(std::move(message)), family_.delivery);
}

}  // namespace starfish
