#include "task_planner_component.hpp"

#include <chrono>
#include <filesystem>
#include <starfish/nav_state_t.hpp>
#include <starfish/plan_status_t.hpp>
#include <starfish/sim_event_t.hpp>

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
    subscribe<nav_state_t>(channel::kNavState, [this](const nav_state_t& m) { nav_ = m; });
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
        send(channel::kMissionTasks, plan.tasks);
        send(channel::kMissionPath, plan.path);
      }
    }
    send(channel::kPlanStatus, status);
    sim_event_t event{};
    event.source = name();
    event.event = status.ok ? "mission " + std::to_string(mission_number) + " planned: " + status.reason
                            : "planning failed: " + status.reason;
    send(channel::kEvents, event);
  }

  std::string script_;
  std::unique_ptr<TaskPlanner> planner_;
  std::optional<nav_state_t> nav_;
  bool planned_ = false;
  int revision_ = 0;
};

std::string resolve(const std::string& path, const VehicleConfig& config) {
  if (path.empty() || std::filesystem::path(path).is_absolute()) return path;
  return (std::filesystem::path(config.file).parent_path() / path).string();
}

}  // namespace

std::unique_ptr<C2Component> makeTaskPlannerComponent(const std::string& name, ComponentContext& context,
                                                      const ComponentSettings& settings, const VehicleConfig& config) {
  std::shared_ptr<const Chart> chart;
  const double seabed_depth = settings.number("seabed_depth", 50);
  const std::string chart_path = resolve(settings.text("chart", ""), config);
  if (!chart_path.empty()) {
    Diagnostics d;
    if (auto loaded = Chart::load(chart_path, d)) chart = std::make_shared<Chart>(std::move(*loaded));
    for (const auto& item : d.all()) settings.invalid("chart: " + item.str());
  }
  if (!chart) chart = std::make_shared<Chart>(Chart::flat(seabed_depth));
  auto algorithm = parsePlannerAlgorithm(settings.text("planner", "theta"));
  if (!algorithm) settings.invalid("planner must be theta or particle");
  ParticlePlannerSettings particle;
  particle.seed = static_cast<std::uint64_t>(settings.number("seed", 1));
  particle.particles = static_cast<int>(settings.number("particles", particle.particles));
  std::string script = settings.text("mission_script", "");
  script = script.empty() ? config.mission_script : resolve(script, config);
  return std::make_unique<TaskPlannerComponent>(
      name, context, script,
      std::make_unique<TaskPlanner>(chart, algorithm.value_or(TaskPlanner::Algorithm::ThetaStar), particle, config.limits));
}

}  // namespace starfish
