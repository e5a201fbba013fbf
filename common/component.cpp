#include "common/component.hpp"

#include <spdlog/spdlog.h>

#include <starfish/component_command_t.hpp>
#include <starfish/component_status_t.hpp>

namespace starfish {
namespace {
constexpr TimeUs kStatusPeriod = kMicrosPerSecond;
}

C2Component::C2Component(std::string name, ComponentContext& context) : name_(std::move(name)), context_(context) {
  context_.inbox.on<component_command_t>(
      context_.channels.of(channel::kCommandPrefix, name_), [this](const component_command_t& command) {
        if (command.event < 0 || command.event >= kEventCount) {
          publishStatus("refused: unknown event " + std::to_string(command.event) + " from " + command.source);
          return;
        }
        command_argument_ = command.argument;
        apply(static_cast<Event>(command.event), command.source + ": " + command.reason);
      });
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
  entered(from, event);
  return true;
}

void C2Component::tick(TimeUs now) {
  now_ = now;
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
}

void C2Component::publishStatus(const std::string& detail) {
  component_status_t status;
  status.utime = now_;
  status.name = name_;
  status.state = static_cast<std::int8_t>(state_);
  status.detail = detail;
  status.sequence = status_sequence_++;
  last_detail_ = detail;
  next_status_ = now_ + kStatusPeriod;
  context_.bus.send(context_.channels.of(channel::kStatusPrefix, name_), status);
}

}  // namespace starfish
