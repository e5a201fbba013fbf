#pragma once
#include <functional>
#include <string>

#include "common/channels.hpp"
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

// The C2Component of thesis 4.3: seven states, one activity per state run by tick(now),
// Send (publish) and SET (subscribe handler) I/O. Time is always passed in.
class C2Component {
 public:
  C2Component(std::string name, ComponentContext& context);
  virtual ~C2Component() = default;
  C2Component(const C2Component&) = delete;
  C2Component& operator=(const C2Component&) = delete;

  const std::string& name() const { return name_; }
  State state() const { return state_; }
  void tick(TimeUs now);
  // Applies one transition of the table; a refused event is reported and changes nothing.
  bool apply(Event event, const std::string& reason);

 protected:
  // Activities, one per state. INIT's default declares the component ready.
  virtual void initialise(TimeUs) { apply(Event::Initialised, "ready"); }
  virtual void standby(TimeUs) {}
  virtual void run(TimeUs) {}
  virtual void failed(TimeUs) {}
  virtual void suspended(TimeUs) {}
  virtual void aborting(TimeUs) { apply(Event::Complete, "nothing to abort"); }
  virtual void stopped(TimeUs) {}
  // Called after every transition; RESET and RESTART should clear the component's own data here.
  virtual void entered(State /*from*/, Event /*event*/) {}

  template <class M>
  void send(std::string_view base_channel, M message) {
    message.utime = now_;
    context_.bus.send(context_.channels(base_channel), message);
  }
  template <class M>
  void subscribe(std::string_view base_channel, std::function<void(const M&)> handler) {
    context_.inbox.on<M>(context_.channels(base_channel), std::move(handler));
  }
  TimeUs now() const { return now_; }
  ComponentContext& context() { return context_; }
  // The argument of the last commanded event (e.g. START's mission number).
  int commandArgument() const { return command_argument_; }

 private:
  void publishStatus(const std::string& detail);

  std::string name_;
  ComponentContext& context_;
  State state_ = State::Init;
  TimeUs now_ = 0;
  TimeUs next_status_ = 0;
  std::int64_t status_sequence_ = 0;
  std::string last_detail_;
  int command_argument_ = 0;
};

}  // namespace starfish
