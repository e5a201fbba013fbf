#pragma once
#include "common/clock.hpp"

namespace starfish {

// The mothership's time: the modem's MOTHERSHIP_SIM_CLOCK when it passes the simulator's on (a
// simulated mission, live or replayed), else the wall clock.
class OperatorClock {
 public:
  explicit OperatorClock(MessageBus& bus);
  TimeUs now();
  // Whether the time comes from a simulator's clock.
  bool simulated() { return sim_.now() >= 0; }

 private:
  SimClockFollower sim_;
  WallClock wall_;
};

}  // namespace starfish
