#include "common/component.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

namespace starfish {
namespace {
constexpr TimeUs kStatusPeriod = kMicrosPerSecond;
constexpr TimeUs kLatchPeriod = kMicrosPerSecond;  // how often a Latched message is re-sent

void addOnce(std::vector<PortInfo>& ports, PortInfo port) {
  const bool known = std::any_of(ports.begin(), ports.end(), [&](const PortInfo& p) {
    return p.channel.name == port.channel.name && p.member == port.member;
  });
  if (!known) ports.push_back(std::move(port));
}
}  // namespace

void ComponentInterface::subscribe(PortInfo port) { addOnce(subscribes, std::move(port)); }
void ComponentInterface::publish(PortInfo port) { addOnce(publishes, std::move(port)); }

C2Component::C2Component(std::string name, ComponentContext& context)
    : name_(std::move(name)),
      context_(context),
      status_out_(*this, context.channels.of(channel::kStatus, name_), channel::kStatus.delivery),
      events_out_(publishes(channel::kEvents)) {
  interface_.publish({channel::kStatus.info(), name_});
  subscribe(channel::kCommand, name_, [this](const component_command_t& command) { onCommand(command); });
}

C2Component::~C2Component() { context_.inbox.forget(this); }

void C2Component::onCommand(const component_command_t& command) {
  // A Latched command is re-sent every second: one sent before this component existed was
  // meant for its predecessor (e.g. the RESTART that rebuilt it).
  if (command.utime < born_) return;
  if (command.event < 0 || command.event >= kEventCount) {
    publishStatus("refused: unknown event " + std::to_string(command.event) + " from " + command.source);
    return;
  }
  command_argument_ = command.argument;
  apply(static_cast<Event>(command.event), command.source + ": " + command.reason);
}

bool C2Component::apply(Event event, const std::string& reason) {
  const State from = state_;
  const auto to = nextState(from, event);
  if (!to) {
    const std::string detail = "refused " + std::string(nameOf(event)) + " in " + std::string(nameOf(from)) +
                               " (" + reason + ")";
    spdlog::warn("[{:.3f}] {}: {}", toSeconds(now_), name_, detail);
    publishStatus(detail);
    return false;
  }
  state_ = *to;
  const std::string detail = std::string(nameOf(from)) + " -> " + std::string(nameOf(*to)) + " on " +
                             std::string(nameOf(event)) + " (" + reason + ")";
  spdlog::info("[{:.3f}] {}: {}", toSeconds(now_), name_, detail);
  publishStatus(detail);
  if (event == Event::Reset || event == Event::Restart) clear();
  if (event == Event::Restart) wants_rebuild_ = true;
  entered(from, event);
  return true;
}

void C2Component::beginTick(TimeUs now) {
  now_ = now;
  if (born_ < 0) born_ = now;
}

void C2Component::tick(TimeUs now) {
  beginTick(now);
  if (wants_rebuild_) return;
  switch (state_) {
    case State::Init: initialise(now); break;
    case State::Standby: standby(now); break;
    case State::Run: run(now); break;
    case State::Error: failed(now); break;
    case State::Suspend: suspended(now); break;
    case State::Abort: aborting(now); break;
    case State::Stop: stopped(now); break;
  }
  if (now_ >= next_status_) publishStatus(last_detail_);
  resendLatched();
}

void C2Component::publish(const std::string& channel, std::shared_ptr<const AnyMessage> message, Delivery delivery) {
  if (delivery == Delivery::Latched) latched_[channel] = Latched{message, now_};
  context_.bus.publish(channel, std::move(message));
}

void C2Component::resendLatched() {
  for (auto& [channel, latched] : latched_) {
    if (now_ - latched.sent < kLatchPeriod) continue;
    latched.sent = now_;
    context_.bus.publish(channel, latched.message);
  }
}

void C2Component::event(const std::string& text) {
  events_out_.send(eventNote(name_, text));
}

void C2Component::publishStatus(const std::string& detail) {
  component_status_t status;
  status.name = name_;
  status.state = static_cast<std::int8_t>(state_);
  status.detail = detail;
  status.sequence = status_sequence_++;
  last_detail_ = detail;
  next_status_ = now_ + kStatusPeriod;
  status_out_.send(std::move(status));
}

}  // namespace starfish
