#include "operator_clock.hpp"

#include "common/channels.hpp"

namespace starfish {

OperatorClock::OperatorClock(MessageBus& bus) : sim_(bus, kMothershipChannels(channel::kSimClock)) {}

TimeUs OperatorClock::now() {
  const TimeUs sim = sim_.now();
  return sim >= 0 ? sim : wall_.now();
}

}  // namespace starfish
