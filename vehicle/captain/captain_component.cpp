#include "captain_component.hpp"

#include <starfish/component_status_t.hpp>
#include <starfish/nav_state_t.hpp>
#include <starfish/sim_event_t.hpp>

#include "captain.hpp"

namespace starfish {
namespace {

constexpr TimeUs kStatePeriod = kMicrosPerSecond;

// Wiring only: statuses, operator commands, plan status, tasks, progress and position in; the
// Captain's orders out as component commands, mission commands, MISSION_STATE and events.
class CaptainComponent final : public C2Component {
 public:
  CaptainComponent(const std::string& name, ComponentContext& context, Captain::Settings settings,
                   const std::vector<std::string>& supervised)
      : C2Component(name, context), captain_(std::move(settings), supervised) {
    for (const std::string& component : supervised)
      context.inbox.on<component_status_t>(context.channels.of(channel::kStatusPrefix, component),
                                           [this](const component_status_t& s) {
                                             if (s.state >= 0 && s.state < kStateCount) captain_.onStatus(s.name, static_cast<State>(s.state));
                                           });
    subscribe<operator_command_t>(channel::kOperatorCommand, [this](const operator_command_t& m) { captain_.onOperator(m, now()); });
    subscribe<plan_status_t>(channel::kPlanStatus, [this](const plan_status_t& m) { captain_.onPlan(m, now()); });
    subscribe<mission_tasks_t>(channel::kMissionTasks, [this](const mission_tasks_t& m) { captain_.onTasks(m); });
    subscribe<leg_progress_t>(channel::kLegProgress, [this](const leg_progress_t& m) { captain_.onProgress(m); });
    subscribe<nav_state_t>(channel::kNavState, [this](const nav_state_t& m) { captain_.onPosition(m.position_m[0], m.position_m[1]); });
  }

 protected:
  void initialise(TimeUs) override { apply(Event::Initialised, "ready"); }
  // The Captain supervises in STANDBY too: that is where it receives START.
  void standby(TimeUs now) override { supervise(now); }
  void run(TimeUs now) override { supervise(now); }

 private:
  void supervise(TimeUs now) {
    const std::int8_t mode_before = captain_.missionState().mode;
    Captain::Orders orders = captain_.tick(now);
    for (const mission_command_t& m : orders.mission) send(channel::kMissionCommand, m);
    for (component_command_t& c : orders.commands) {
      c.utime = now;
      context().bus.send(context().channels.of(channel::kCommandPrefix, c.target), c);
    }
    for (const std::string& text : orders.events) {
      sim_event_t e{};
      e.source = name();
      e.event = text;
      send(channel::kEvents, e);
    }
    if (captain_.missionState().mode != mode_before || now >= next_state_) {
      next_state_ = now + kStatePeriod;
      send(channel::kMissionState, captain_.missionState());
    }
  }

  Captain captain_;
  TimeUs next_state_ = 0;
};

}  // namespace

std::unique_ptr<C2Component> makeCaptainComponent(const std::string& name, ComponentContext& context,
                                                  const ComponentSettings& settings, const VehicleConfig& config) {
  Captain::Settings s;
  s.task_planner = settings.text("task_planner", s.task_planner);
  s.path_executor = settings.text("path_executor", s.path_executor);
  s.start_wait_s = settings.number("start_wait_s", s.start_wait_s);
  std::vector<std::string> supervised;
  for (const auto& container : config.containers)
    for (const auto& component : container.components)
      if (component.name != name && component.type != "Simulator") supervised.push_back(component.name);
  return std::make_unique<CaptainComponent>(name, context, s, supervised);
}

}  // namespace starfish
