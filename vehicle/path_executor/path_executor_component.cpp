#include "path_executor_component.hpp"

#include <starfish/fin_cmd_t.hpp>
#include <starfish/imu_t.hpp>
#include <starfish/mission_command_t.hpp>
#include <starfish/mission_state_t.hpp>
#include <starfish/nav_state_t.hpp>
#include <starfish/sim_event_t.hpp>
#include <starfish/thruster_cmd_t.hpp>

#include "path_executor.hpp"

namespace starfish {
namespace {

// Wiring only: NAV_STATE, IMU, MISSION_TASKS/PATH and the Captain's MISSION_COMMAND in;
// THRUSTER_CMD, FIN_CMD, LEG_PROGRESS and events out.
class PathExecutorComponent final : public C2Component {
 public:
  PathExecutorComponent(const std::string& name, ComponentContext& context, PathExecutor::Settings settings)
      : C2Component(name, context), executor_(settings) {
    subscribe<nav_state_t>(channel::kNavState, [this](const nav_state_t& m) {
      vehicle_.position = {m.position_m[0], m.position_m[1]};
      vehicle_.depth = m.depth_m;
      vehicle_.heading = m.heading_rad;
      vehicle_.pitch = m.pitch_rad;
      vehicle_.ground_velocity = {m.velocity_m_s[0], m.velocity_m_s[1]};
      vehicle_.velocity_valid = m.velocity_valid;
      have_nav_ = true;
    });
    subscribe<imu_t>(channel::kImu, [this](const imu_t& m) {
      if (!m.valid) return;
      vehicle_.pitch_rate = m.rate_rad_s[1];
      vehicle_.yaw_rate = m.rate_rad_s[2];
    });
    subscribe<mission_tasks_t>(channel::kMissionTasks, [this](const mission_tasks_t& m) { tasks_ = m; });
    subscribe<mission_path_t>(channel::kMissionPath, [this](const mission_path_t& m) { path_ = m; });
    subscribe<mission_command_t>(channel::kMissionCommand, [this](const mission_command_t& m) {
      if (m.command == mission_command_t::CONTINUE && !executor_.continueMission())
        event("CONTINUE ignored: not keeping station");
      if (m.command == mission_command_t::ABORT) {
        abort_target_.reset();
        if (m.abort_mode != mission_state_t::ABORT_IMMEDIATE && m.abort_mode != mission_state_t::ABORT_NONE)
          abort_target_ = Eigen::Vector2d(m.target_x_m, m.target_y_m);
      }
    });
  }

 protected:
  void entered(State from, Event event) override {
    last_ = now();
    if (from == State::Standby && event == Event::Start) {
      if (!tasks_ || !path_) {
        apply(Event::Fail, "started without a mission path");
        return;
      }
      executor_.load(*tasks_, *path_, vehicle_);
      reported_complete_ = false;
    }
    if (state() == State::Abort) executor_.beginAbort(abort_target_);
    if (state() == State::Standby || state() == State::Stop || state() == State::Error) command({});
  }
  void run(TimeUs now) override {
    if (!have_nav_) return;
    const ActuatorCommand cmd = executor_.step(now, dt(now), vehicle_);
    command(cmd);
    if (auto reached = executor_.takeReachedWaypoint()) event("waypoint " + std::to_string(*reached) + " reached");
    if (executor_.complete() && !reported_complete_) {
      reported_complete_ = true;
      event("path complete");
    }
    send(channel::kLegProgress, executor_.progress());
  }
  void aborting(TimeUs now) override {
    bool done = false;
    command(executor_.stepAbort(now, dt(now), vehicle_, done));
    send(channel::kLegProgress, executor_.progress());
    if (done) {
      event("abort manoeuvre finished");
      apply(Event::Complete, "abort manoeuvre finished");
    }
  }
  void suspended(TimeUs) override { command({}); }

 private:
  double dt(TimeUs now) {
    const double seconds = last_ >= 0 ? toSeconds(now - last_) : 0.0;
    last_ = now;
    return std::max(seconds, 1e-3);
  }
  void command(const ActuatorCommand& cmd) {
    thruster_cmd_t thrust{};
    thrust.percent = cmd.thrust_percent;
    thrust.source = name();
    send(channel::kThrusterCmd, thrust);
    fin_cmd_t fins{};
    fins.rudder_rad = cmd.rudder_rad;
    fins.elevator_rad = cmd.elevator_rad;
    fins.source = name();
    send(channel::kFinCmd, fins);
  }
  void event(const std::string& text) {
    sim_event_t e{};
    e.source = name();
    e.event = text;
    send(channel::kEvents, e);
  }

  PathExecutor executor_;
  VehicleEstimate vehicle_;
  bool have_nav_ = false;
  bool reported_complete_ = false;
  std::optional<mission_tasks_t> tasks_;
  std::optional<mission_path_t> path_;
  std::optional<Eigen::Vector2d> abort_target_;
  TimeUs last_ = -1;
};

}  // namespace

std::unique_ptr<C2Component> makePathExecutorComponent(const std::string& name, ComponentContext& context,
                                                       const ComponentSettings& settings, const VehicleConfig& config) {
  PathExecutor::Settings s;
  const std::string navigation = settings.text("navigation", "path");
  if (navigation == "waypoint") s.navigation = PathExecutor::Navigation::Waypoint;
  else if (navigation != "path") settings.invalid("navigation must be path or waypoint");
  s.top_speed_m_s = config.limits.maximum_speed_m_s;
  s.lookahead_m = settings.number("lookahead_m", s.lookahead_m);
  s.no_progress_window_s = settings.number("no_progress_window_s", s.no_progress_window_s);
  return std::make_unique<PathExecutorComponent>(name, context, s);
}

}  // namespace starfish
