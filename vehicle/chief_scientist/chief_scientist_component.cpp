#include "chief_scientist_component.hpp"

#include "chief_scientist.hpp"

namespace starfish {
namespace {

// Wiring only: the mission's tasks and state, the leg in progress, each Scientist's status and
// PAYLOAD_STATE in; PAYLOAD_CMD, PAYLOAD_FAULT and events out. It works in STANDBY too, since
// the Captain starts only the Task_Planner and the Path_Executor.
class ChiefScientistComponent final : public C2Component {
 public:
  ChiefScientistComponent(const std::string& name, ComponentContext& context, ChiefScientist::Settings settings,
                          std::vector<ChiefScientist::Payload> payloads)
      : C2Component(name, context), settings_(settings), payloads_(std::move(payloads)), chief_(settings_, payloads_) {
    subscribe(channel::kMissionTasks, [this](const mission_tasks_t& m) { chief_.onTasks(m); });
    subscribe(channel::kMissionState, [this](const mission_state_t& m) { chief_.onMissionState(m); });
    subscribe(channel::kLegProgress, [this](const leg_progress_t& m) { chief_.onLeg(m.leg); });
    subscribe(channel::kPayloadState, [this](const payload_state_t& m) { chief_.onPayloadState(m, now()); });
    for (const ChiefScientist::Payload& p : payloads_)
      if (!p.scientist.empty())
        subscribe(channel::kStatus, p.scientist, [this](const component_status_t& s) {
          if (s.state >= 0 && s.state < kStateCount) chief_.onScientistStatus(s.name, static_cast<State>(s.state));
        });
  }

 protected:
  void standby(TimeUs now) override { supervise(now); }
  void run(TimeUs now) override { supervise(now); }
  // RESET forgets the mission and every report: each payload back to OFF.
  void clear() override { chief_ = ChiefScientist(settings_, payloads_); }

 private:
  void supervise(TimeUs now) {
    ChiefScientist::Orders orders = chief_.tick(now);
    for (const payload_cmd_t& c : orders.commands) command_out_.send(c);
    for (const payload_fault_t& f : orders.faults) fault_out_.send(f);
    for (const std::string& text : orders.events) event(text);
  }

  ChiefScientist::Settings settings_;
  std::vector<ChiefScientist::Payload> payloads_;
  ChiefScientist chief_;
  Output<payload_cmd_t> command_out_ = publishes(channel::kPayloadCmd);
  Output<payload_fault_t> fault_out_ = publishes(channel::kPayloadFault);
};

}  // namespace

std::unique_ptr<C2Component> makeChiefScientistComponent(const std::string& name, ComponentContext& context,
                                                         const ComponentSettings& settings, const VehicleConfig& config) {
  ChiefScientist::Settings s;
  s.silence_timeout_s = settings.real({"silence_timeout_s", "s", s.silence_timeout_s, 0.5, 60,
                                       "a Scientist whose PAYLOAD_STATE stops this long has failed"});
  // Thesis 3.3.2: the payload sections attached are the vehicle configuration's.
  std::vector<ChiefScientist::Payload> payloads;
  for (const PayloadConfig& p : config.payloads) payloads.push_back({p.name, p.scientist});
  return std::make_unique<ChiefScientistComponent>(name, context, s, std::move(payloads));
}

}  // namespace starfish
