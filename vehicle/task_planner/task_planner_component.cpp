#include "task_planner_component.hpp"

#include <chrono>
#include <limits>

#include "task_planner.hpp"

namespace starfish {
namespace {

// Wiring only: on START (argument = mission number) loads the script, plans from the last
// NAV_STATE and publishes MISSION_TASKS, MISSION_PATH and PLAN_STATUS.
class TaskPlannerComponent final : public C2Component {
 public:
  TaskPlannerComponent(const std::string& name, ComponentContext& context, std::string script,
                       std::unique_ptr<TaskPlanner> planner)
      : C2Component(name, context), script_(std::move(script)), planner_(std::move(planner)) {
    subscribe(channel::kNavState, [this](const nav_state_t& m) { nav_ = m; });
  }

 protected:
  void entered(State from, Event event) override {
    if (from == State::Standby && event == Event::Start) planned_ = false;
  }
  void run(TimeUs) override {
    if (planned_) return;
    planned_ = true;
    plan(commandArgument());
  }
  // RESET forgets the vehicle's position and any plan in progress; revisions keep counting up
  // so that no two paths ever share one.
  void clear() override {
    nav_.reset();
    planned_ = false;
  }

 private:
  void plan(int mission_number) {
    plan_status_t status{};
    status.mission = static_cast<std::int16_t>(mission_number);
    Diagnostics diagnostics;
    auto script = loadMissionScript(script_, diagnostics);
    const Mission* mission = script ? script->find(mission_number) : nullptr;
    if (!script) {
      status.reason = diagnostics.all().empty() ? "cannot read the mission script" : diagnostics.all().front().str();
    } else if (!mission) {
      status.reason = script_ + ": no mission number " + std::to_string(mission_number);
    } else if (!nav_) {
      status.reason = "no vehicle position yet";
    } else {
      const auto start = std::chrono::steady_clock::now();
      TaskPlanner::Plan plan = planner_->plan(*mission, nav_->position_m[0], nav_->position_m[1], nav_->position_m[2], ++revision_);
      status.planning_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      status.ok = plan.ok;
      status.reason = plan.ok ? std::to_string(plan.path.count) + " waypoints, " +
                                    std::to_string(static_cast<long>(plan.length_m)) + " m"
                              : plan.reason;
      status.path_revision = plan.path.revision;
      status.path_length_m = plan.length_m;
      if (plan.ok) {
        tasks_out_.send(plan.tasks);
        path_out_.send(plan.path);
      }
    }
    plan_out_.send(status);
    event(status.ok ? "mission " + std::to_string(mission_number) + " planned: " + status.reason
                    : "planning failed: " + status.reason);
  }

  std::string script_;
  std::unique_ptr<TaskPlanner> planner_;
  std::optional<nav_state_t> nav_;
  bool planned_ = false;
  int revision_ = 0;
  Output<mission_tasks_t> tasks_out_ = publishes(channel::kMissionTasks);
  Output<mission_path_t> path_out_ = publishes(channel::kMissionPath);
  Output<plan_status_t> plan_out_ = publishes(channel::kPlanStatus);
};

}  // namespace

std::unique_ptr<C2Component> makeTaskPlannerComponent(const std::string& name, ComponentContext& context,
                                                      const ComponentSettings& settings, const VehicleConfig& config) {
  std::shared_ptr<const Chart> chart;
  const double seabed_depth = settings.real(
      {"seabed_depth", "m", 50, 0.5, 11000, "depth of the flat seabed planned over when no chart is given"});
  const std::string chart_path = settings.path({"chart", "", "chart to plan over (docs/charts.md); none: flat seabed"});
  if (!chart_path.empty()) {
    Diagnostics d;
    if (auto loaded = Chart::load(chart_path, d)) chart = std::make_shared<Chart>(std::move(*loaded));
    for (const auto& item : d.all()) settings.invalid("chart: " + item.str());
  }
  if (!chart) chart = std::make_shared<Chart>(Chart::flat(seabed_depth));
  const auto algorithm = parsePlannerAlgorithm(
      settings.choice({"planner", {"theta", "particle"}, "Lazy Theta* or the thesis's particle planner (eqs 3.4.1-3.4.3)"}));
  ParticlePlannerSettings particle;
  particle.seed = static_cast<std::uint64_t>(
      settings.integer({"seed", "", 1, 0, std::numeric_limits<std::int64_t>::max(), "particle planner random seed"}));
  particle.particles = static_cast<int>(
      settings.integer({"particles", "", particle.particles, 4, 4096, "particle planner: particles per step"}));
  std::string script = settings.path({"mission_script", "", "mission script; default: the vehicle's mission_script"});
  if (script.empty()) script = config.mission_script;
  return std::make_unique<TaskPlannerComponent>(
      name, context, script,
      std::make_unique<TaskPlanner>(chart, algorithm.value_or(TaskPlanner::Algorithm::ThetaStar), particle, config.limits));
}

}  // namespace starfish
