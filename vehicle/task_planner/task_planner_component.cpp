#include "task_planner_component.hpp"

#include <chrono>
#include <limits>

#include "common/chart_setting.hpp"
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
    subscribe(channel::kChartRoom, [this](const chart_room_t& m) { planner_->setObstacles(m); });
    subscribe(channel::kReplanRequest, [this](const replan_request_t& m) { replan_ = m; });
  }

 protected:
  void entered(State from, Event event) override {
    if (from == State::Standby && event == Event::Start) planned_ = false;
  }
  void run(TimeUs) override {
    if (!planned_) {
      planned_ = true;
      plan(commandArgument(), std::nullopt);
    }
    // A replan answers a request about the path it published last, once.
    if (replan_ && replan_->path_revision == revision_ && replan_->mission == commandArgument()) {
      event("replanning from x=" + std::to_string(static_cast<long>(replan_->x_m)) + " y=" +
            std::to_string(static_cast<long>(replan_->y_m)) + ": " + replan_->reason);
      plan(replan_->mission, *replan_);
    }
    replan_.reset();
  }
  // RESET forgets the vehicle's position and any plan in progress; revisions keep counting up
  // so that no two paths ever share one.
  void clear() override {
    nav_.reset();
    replan_.reset();
    planned_ = false;
  }

 private:
  // From the vehicle's position through the whole mission after a START; from the request's
  // position through the rest of the mission for a replan.
  void plan(int mission_number, const std::optional<replan_request_t>& replan) {
    plan_status_t status{};
    status.mission = static_cast<std::int16_t>(mission_number);
    status.replan = replan.has_value();
    Diagnostics diagnostics;
    auto script = loadMissionScript(script_, diagnostics);
    const Mission* mission = script ? script->find(mission_number) : nullptr;
    if (!script) {
      status.reason = diagnostics.all().empty() ? "cannot read the mission script" : diagnostics.all().front().str();
    } else if (!mission) {
      status.reason = script_ + ": no mission number " + std::to_string(mission_number);
    } else if (!nav_ && !replan) {
      status.reason = "no vehicle position yet";
    } else {
      const auto start = std::chrono::steady_clock::now();
      const double from[3] = {replan ? replan->x_m : nav_->position_m[0], replan ? replan->y_m : nav_->position_m[1],
                              replan ? replan->z_m : nav_->position_m[2]};
      const std::size_t first_leg = replan ? static_cast<std::size_t>(std::max<int>(replan->leg, 0)) : 0;
      TaskPlanner::Plan plan = planner_->plan(*mission, from[0], from[1], from[2], ++revision_, first_leg);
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
    const std::string what = replan ? "replanned" : "planned";
    event(status.ok ? "mission " + std::to_string(mission_number) + " " + what + ": " + status.reason
                    : (replan ? "replanning failed: " : "planning failed: ") + status.reason);
  }

  std::string script_;
  std::unique_ptr<TaskPlanner> planner_;
  std::optional<nav_state_t> nav_;
  std::optional<replan_request_t> replan_;
  bool planned_ = false;
  int revision_ = 0;
  Output<mission_tasks_t> tasks_out_ = publishes(channel::kMissionTasks);
  Output<mission_path_t> path_out_ = publishes(channel::kMissionPath);
  Output<plan_status_t> plan_out_ = publishes(channel::kPlanStatus);
};

}  // namespace

std::unique_ptr<C2Component> makeTaskPlannerComponent(const std::string& name, ComponentContext& context,
                                                      const ComponentSettings& settings, const VehicleConfig& config) {
  const std::shared_ptr<const Chart> chart = knownChart(settings);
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
