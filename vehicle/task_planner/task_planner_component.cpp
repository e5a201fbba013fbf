#include "task_planner_component.hpp"

#include <chrono>
#include <limits>
#include <variant>

#include "common/chart_setting.hpp"
#include "common/file_checksum.hpp"
#include "common/numbers.hpp"
#include "common/xml_input.hpp"
#include "path_modification.hpp"
#include "task_planner.hpp"

namespace starfish {
namespace {

// Wiring only: on START (argument = mission number) loads the script, plans from the last
// NAV_STATE and publishes MISSION_TASKS, MISSION_PATH and PLAN_STATUS; replans on the
// Path_Executor's REPLAN_REQUEST and on the operator's MODIFY_PATH (PATH_MODIFICATION).
class TaskPlannerComponent final : public C2Component {
 public:
  TaskPlannerComponent(const std::string& name, ComponentContext& context, std::string script,
                       std::unique_ptr<TaskPlanner> planner, double vehicle_maximum_depth_m)
      : C2Component(name, context),
        script_(std::move(script)),
        planner_(std::move(planner)),
        vehicle_maximum_depth_m_(vehicle_maximum_depth_m) {
    subscribe(channel::kNavState, [this](const nav_state_t& m) { nav_ = m; });
    subscribe(channel::kLegProgress, [this](const leg_progress_t& m) { leg_ = m.leg; });
    subscribe(channel::kPathModification, [this](const operator_command_t& m) { modification_ = m; });
    subscribe(channel::kChartRoom, [this](const chart_room_t& m) { planner_->setObstacles(m); });
    subscribe(channel::kReplanRequest, [this](const replan_request_t& m) { replan_ = m; });
  }

 protected:
  void entered(State from, Event event) override {
    if (from == State::Standby && event == Event::Start) {
      planned_ = false;
      modified_.reset();
    }
  }
  void run(TimeUs) override {
    if (!planned_) {
      planned_ = true;
      plan(commandArgument(), std::nullopt);
    }
    // A replan answers a request about the path it published last, once.
    if (replan_ && replan_->path_revision == revision_ && replan_->mission == commandArgument()) {
      event("replanning from x=" + formatRounded(replan_->x_m, 0) + " y=" + formatRounded(replan_->y_m, 0) + ": " +
            replan_->reason);
      plan(replan_->mission, *replan_);
    }
    replan_.reset();
    if (modification_ && modification_->mission == commandArgument() && nav_) modify(*modification_);
    modification_.reset();
  }
  // RESET forgets the vehicle's position and any plan in progress; revisions keep counting up
  // so that no two paths ever share one.
  void clear() override {
    nav_.reset();
    replan_.reset();
    modification_.reset();
    modified_.reset();
    planned_ = false;
  }

 private:
  // The mission being flown: as MODIFY_PATH left it, else the script's; or why there is none.
  // Thesis 3.4.1: the script is loaded whenever a mission starts. The CRC-32 of the very bytes
  // parsed goes out in MISSION_TASKS, so the operator can check the vehicle runs the script they
  // loaded (docs/acoustic.md, "Script check"); a MODIFY_PATH keeps the script's.
  std::variant<Mission, std::string> missionNumbered(int number) {
    if (modified_) return *modified_;
    Diagnostics diagnostics;
    const auto text = readInputFile(script_, diagnostics);
    const auto script = text ? parseMissionScript(*text, script_, diagnostics) : std::nullopt;
    if (!script) return diagnostics.all().empty() ? "cannot read the mission script" : diagnostics.all().front().str();
    script_crc32_ = crc32Of(*text);
    if (const Mission* mission = script->find(number)) {
      checkMissionWithin(*mission, planner_->surroundings(), script_, diagnostics);
      if (diagnostics.hasErrors()) return diagnostics.all().front().str();
      return *mission;
    }
    return script_ + ": no mission number " + std::to_string(number);
  }

  // Plans and, when a path is found, publishes it; the status says which.
  TaskPlanner::Plan planAndPublish(const Mission& mission, const double from[3], std::size_t first_leg, plan_status_t& status) {
    const auto start = std::chrono::steady_clock::now();
    TaskPlanner::Plan plan = planner_->plan(mission, from[0], from[1], from[2], revision_ + 1, first_leg);
    status.planning_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    status.ok = plan.ok;
    status.reason = plan.ok ? std::to_string(plan.path.count) + " waypoints, " + formatRounded(plan.length_m, 0) + " m"
                            : plan.reason;
    if (plan.ok) {
      revision_ = plan.path.revision;
      status.path_revision = plan.path.revision;
      status.path_length_m = plan.length_m;
      plan.tasks.script_crc32 = script_crc32_;
      tasks_out_.send(plan.tasks);
      path_out_.send(plan.path);
    }
    return plan;
  }

  // From the vehicle's position through the whole mission after a START; from the request's
  // position through the rest of the mission for a replan.
  void plan(int mission_number, const std::optional<replan_request_t>& replan) {
    plan_status_t status{};
    status.mission = static_cast<std::int16_t>(mission_number);
    status.replan = replan.has_value();
    const auto mission = missionNumbered(mission_number);
    if (const auto* why = std::get_if<std::string>(&mission)) {
      status.reason = *why;
    } else if (!nav_ && !replan) {
      status.reason = "no vehicle position yet";
    } else {
      const double from[3] = {replan ? replan->x_m : nav_->position_m[0], replan ? replan->y_m : nav_->position_m[1],
                              replan ? replan->z_m : nav_->position_m[2]};
      const std::size_t first_leg = replan ? static_cast<std::size_t>(std::max<int>(replan->leg, 0)) : 0;
      planAndPublish(std::get<Mission>(mission), from, first_leg, status);
    }
    plan_out_.send(status);
    const std::string what = replan ? "replanned" : "planned";
    event(status.ok ? "mission " + std::to_string(mission_number) + " " + what + ": " + status.reason
                    : (replan ? "replanning failed: " : "planning failed: ") + status.reason);
  }

  // MODIFY_PATH: the mission with its points replaced, planned from the vehicle's position and
  // flown in flight; refused with the reason, the path flown staying as it was.
  void modify(const operator_command_t& command) {
    PathModification modification;
    modification.first_leg = command.first_index;
    for (int k = 0; k < command.waypoint_count; ++k)
      modification.points.push_back({command.x_m[k], command.y_m[k], -command.z_m[k]});
    plan_status_t status{};
    status.mission = command.mission;
    status.replan = true;
    status.command_id = command.message_id;
    const auto mission = missionNumbered(command.mission);
    const auto changed = std::holds_alternative<Mission>(mission)
                             ? modifyMission(std::get<Mission>(mission), modification, vehicle_maximum_depth_m_)
                             : mission;
    if (const auto* why = std::get_if<std::string>(&changed)) {
      status.reason = *why;
    } else {
      // From the leg being flown, or the first replaced one if the vehicle is already past it.
      const auto first_leg = static_cast<std::size_t>(std::max(0, std::min<int>(leg_, modification.first_leg)));
      if (planAndPublish(std::get<Mission>(changed), nav_->position_m, first_leg, status).ok) modified_ = std::get<Mission>(changed);
    }
    plan_out_.send(status);
    event(status.ok ? "MODIFY_PATH from leg " + std::to_string(command.first_index) + ": mission replanned: " + status.reason
                    : "MODIFY_PATH refused, the path flown stays: " + status.reason);
  }

  std::string script_;
  std::unique_ptr<TaskPlanner> planner_;
  double vehicle_maximum_depth_m_;
  std::optional<operator_command_t> modification_;
  std::optional<Mission> modified_;  // the mission as MODIFY_PATH left it, for later replans
  int leg_ = 0;                      // the leg being flown (LEG_PROGRESS)
  std::optional<nav_state_t> nav_;
  std::optional<replan_request_t> replan_;
  bool planned_ = false;
  int revision_ = 0;
  std::uint32_t script_crc32_ = 0;  // of the script as last read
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
  std::string script = settings.existingFile({"mission_script", "", "mission script; default: the vehicle's mission_script"});
  if (script.empty()) script = config.mission_script;
  return std::make_unique<TaskPlannerComponent>(
      name, context, script,
      std::make_unique<TaskPlanner>(chart, algorithm.value_or(TaskPlanner::Algorithm::ThetaStar), particle, config.limits),
      config.limits.maximum_depth_m);
}

}  // namespace starfish
