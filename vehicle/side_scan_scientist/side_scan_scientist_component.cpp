#include "side_scan_scientist_component.hpp"

#include "side_scan_scientist.hpp"

namespace starfish {
namespace {

constexpr TimeUs kStatePeriod = kMicrosPerSecond;

// Wiring only: PAYLOAD_CMD, SIDE_SCAN pings, NAV_STATE and MISSION_STATE in; PAYLOAD_STATE (on
// each change and at 1 Hz), SEABED_TARGETS (whole, on each new target) and events out. It
// works in STANDBY: the Chief_Scientist, not the lifecycle, switches it on.
class SideScanScientistComponent final : public C2Component {
 public:
  SideScanScientistComponent(const std::string& name, ComponentContext& context, SideScanScientist::Settings settings)
      : C2Component(name, context), settings_(std::move(settings)), scientist_(settings_) {
    subscribe(channel::kPayloadCmd, [this](const payload_cmd_t& m) { scientist_.onCommand(m, now()); });
    subscribe(channel::kSideScan, [this](const side_scan_t& m) { scientist_.onPing(m, now()); });
    subscribe(channel::kNavState, [this](const nav_state_t& m) { scientist_.onNav(m); });
    subscribe(channel::kMissionState, [this](const mission_state_t& m) { scientist_.onMission(m.mission); });
  }

 protected:
  void standby(TimeUs now) override { work(now); }
  void run(TimeUs now) override { work(now); }
  // RESET: off, no pings seen, no targets.
  void clear() override {
    scientist_ = SideScanScientist(settings_);
    last_state_.reset();
  }

 private:
  void work(TimeUs now) {
    SideScanScientist::Orders orders = scientist_.takeOrders();
    for (const std::string& text : orders.events) event(text);
    if (!orders.found.empty()) targets_out_.send(scientist_.targets());
    const payload_state_t state = scientist_.state(now);
    const bool changed = !last_state_ || last_state_->on != state.on || last_state_->health != state.health ||
                         last_state_->detail != state.detail || last_state_->detections != state.detections;
    if (changed || now >= next_state_) {
      next_state_ = now + kStatePeriod;
      last_state_ = state;
      state_out_.send(state);
    }
  }

  SideScanScientist::Settings settings_;
  SideScanScientist scientist_;
  std::optional<payload_state_t> last_state_;
  TimeUs next_state_ = 0;
  Output<payload_state_t> state_out_ = publishes(channel::kPayloadState);
  Output<seabed_targets_t> targets_out_ = publishes(channel::kSeabedTargets);
};

}  // namespace

std::unique_ptr<C2Component> makeSideScanScientistComponent(const std::string& name, ComponentContext& context,
                                                            const ComponentSettings& settings, const VehicleConfig& config) {
  SideScanScientist::Settings s;
  s.name = name;
  s.ping_timeout_s = settings.real({"ping_timeout_s", "s", s.ping_timeout_s, 0.2, 60,
                                    "switched on and no ping for this long: the payload has failed"});
  // Its payload is the side-scan section that names it as its Scientist (thesis 3.5.4: one
  // Scientist per payload section).
  const PayloadConfig* payload = nullptr;
  for (const PayloadConfig& p : config.payloads)
    if (p.type == PayloadConfig::Type::SideScan && p.scientist == name) payload = &p;
  if (payload == nullptr) {
    settings.invalid("no <payload type=\"side_scan\"> names it as its scientist");
  } else {
    s.device = payload->name;
    s.minimum_altitude_m = payload->minimum_altitude_m;
    s.maximum_altitude_m = payload->maximum_altitude_m;
  }
  return std::make_unique<SideScanScientistComponent>(name, context, s);
}

}  // namespace starfish
