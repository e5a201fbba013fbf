#pragma once
#include <string>

#include "common/bus.hpp"
#include "common/container.hpp"

namespace starfish::sim {

// The simulator's time on the mothership's network: MOTHERSHIP_SIM_CLOCK at 10 Hz. An operator
// follows it (OperatorClock, operator/backend/operator_clock.hpp), so its slots and retries keep
// sim time however fast the run goes. `starfish modem` passes the vehicle's SIM_CLOCK on this way,
// and the headless run publishes its own, so an outside operator or a replayed log runs on it too.
class MothershipClock final : public Tickable {
 public:
  static constexpr TimeUs kPeriod = 100'000;
  explicit MothershipClock(MessageBus& mothership) : mothership_(mothership) {}
  // Publishes `now` once a period has passed since the last one: callers may tick it faster.
  void tick(TimeUs now) override;
  TimeUs period() const override { return kPeriod; }
  const std::string& name() const override { return name_; }

 private:
  MessageBus& mothership_;
  TimeUs last_ = -1;
  std::string name_ = "mothership_clock";
};

}  // namespace starfish::sim
