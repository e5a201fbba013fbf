#include "sim/mothership_clock.hpp"

#include <starfish/sim_clock_t.hpp>

#include "common/channels.hpp"

namespace starfish::sim {

void MothershipClock::tick(TimeUs now) {
  if (last_ >= 0 && now - last_ < kPeriod) return;
  last_ = now;
  sim_clock_t clock{};
  clock.utime = now;
  clock.period_us = kPeriod;
  mothership_.send(kMothershipChannels(channel::kSimClock), clock);
}

}  // namespace starfish::sim
