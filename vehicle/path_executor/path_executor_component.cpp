#include "path_executor_component.hpp"

#include "path_executor.hpp"

#include <numbers>

namespace starfish {
namespace {

// Wiring only: NAV_STATE, IMU, ACTUATORS (the thruster), BATTERY, MISSION_TASKS/PATH and the Captain's MISSION_COMMAND in;
// THRUSTER_CMD, FIN_CMD, LEG_PROGRESS and events out.
class PathExecutorComponent final : public C2Component {
 public:
  PathExecutorComponent(const std::string& name, ComponentContext& context, PathExecutor::Settings settings)
      : C2Component(name, context), settings_(settings), executor_(settings) {
    subscribe(channel::kNavState, [this](const nav_state_t& m) {
      vehicle_.position = {m.position_m[0], m.position_m[1]};
      vehicle_.depth = m.depth_m;
      vehicle_.altitude = m.altitude_m;
      vehicle_.heading = m.heading_rad;
      vehicle_.pitch = m.pitch_rad;
      vehicle_.ground_velocity = {m.velocity_m_s[0], m.velocity_m_s[1]};
      vehicle_.velocity_valid = m.velocity_valid;
      vehicle_.water_velocity = {m.water_velocity_m_s[0], m.water_velocity_m_s[1]};
      vehicle_.water_velocity_valid = m.water_velocity_valid;
      vehicle_.velocity_source = m.velocity_source;
      have_nav_ = true;
    });
    subscribe(channel::kImu, [this](const imu_t& m) {
      if (!m.valid) return;
      vehicle_.pitch_rate = m.rate_rad_s[1];
      vehicle_.yaw_rate = m.rate_rad_s[2];
    });
    subscribe(channel::kActuators, [this](const actuator_status_t& m) {
      if (m.device != "thruster") return;
      vehicle_.thruster_answers = m.valid;
      vehicle_.shaft_percent = m.measured;
    });
    subscribe(channel::kBattery, [this](const battery_t& m) {
      vehicle_.battery_valid = m.valid;
      vehicle_.battery_remaining_wh = m.remaining_wh;
      vehicle_.power_w = m.voltage_v * m.current_a;
    });
    subscribe(channel::kMissionTasks, [this](const mission_tasks_t& m) { tasks_ = m; });
    subscribe(channel::kMissionPath, [this](const mission_path_t& m) { onPath(m); });
    subscribe(channel::kChartRoom, [this](const chart_room_t& m) { onChartRoom(m); });
    subscribe(channel::kPathObstacles, [this](const obstacle_threat_t& m) { onThreats(m); });
    subscribe(channel::kMissionCommand, [this](const mission_command_t& m) { onMissionCommand(m); });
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
      started_at_ = now();
    }
    if (state() == State::Standby || state() == State::Stop || state() == State::Error) command({});
  }
  void run(TimeUs now) override {
    if (!have_nav_) return;
    const ActuatorCommand cmd = executor_.step(now, dt(now), vehicle_);
    command(cmd);
    if (auto reached = executor_.takeReachedWaypoint()) event("waypoint " + std::to_string(*reached) + " reached");
    for (const std::string& note : executor_.takeNotes()) event(note);
    if (auto why = executor_.takeReplanRequest()) askForPath(now, *why);
    if (executor_.complete() && !reported_complete_) {
      reported_complete_ = true;
      event("path complete");
    }
    progress_out_.send(executor_.progress());
  }
  void aborting(TimeUs now) override {
    bool done = false;
    command(executor_.stepAbort(now, dt(now), vehicle_, done));
    for (const std::string& note : executor_.takeNotes()) event(note);
    progress_out_.send(executor_.progress());
    if (done) {
      event("abort manoeuvre finished");
      apply(Event::Complete, "abort manoeuvre finished");
    }
  }
  void suspended(TimeUs) override { command({}); }
  // RESET forgets the mission and the vehicle estimate; the next START needs a new path.
  void clear() override {
    executor_ = PathExecutor(settings_);
    vehicle_ = VehicleEstimate();
    have_nav_ = false;
    reported_complete_ = false;
    tasks_.reset();
    path_.reset();
    last_ = -1;
    started_at_ = 0;
  }

 private:
  // The abort and its target travel in one message: MISSION_COMMAND ABORT moves the
  // Path_Executor into ABORT itself, so no second message can arrive first.
  void onMissionCommand(const mission_command_t& m) {
    // MISSION_COMMAND is latched: a repeat of an order from before this mission started (the
    // last mission's ABORT) is not for this one.
    if (m.utime < started_at_) return;
    if (m.command == mission_command_t::CONTINUE && !executor_.continueMission())
      event("CONTINUE ignored: not keeping station");
    if (m.command != mission_command_t::ABORT) return;
    std::optional<Eigen::Vector2d> target;
    if (m.abort_mode != mission_state_t::ABORT_IMMEDIATE && m.abort_mode != mission_state_t::ABORT_NONE)
      target = Eigen::Vector2d(m.target_x_m, m.target_y_m);
    if (state() == State::Abort) {  // an abort in progress changed (e.g. to immediate by the Safety_Officer)
      executor_.beginAbort(target);
      event("abort changed: " + m.reason);
    } else if (apply(Event::Abort, m.reason)) {
      executor_.beginAbort(target);
    }
  }
  // A replan of the mission being flown replaces the path in flight; anything else waits for START.
  void onPath(const mission_path_t& m) {
    const bool replanned = state() == State::Run && path_ && m.mission == path_->mission && m.revision > executor_.pathRevision();
    path_ = m;
    if (replanned && tasks_) {
      executor_.replace(*tasks_, m, vehicle_);
      event("following the replanned path (revision " + std::to_string(m.revision) + ", " + std::to_string(m.count) +
            " waypoints)");
    }
  }
  void onChartRoom(const chart_room_t& m) {
    std::vector<KnownObstacle> known;
    for (int i = 0; i < m.count; ++i) known.push_back({{m.x_m[i], m.y_m[i]}, m.radius_m[i], m.top_z_m[i]});
    executor_.setKnownObstacles(std::move(known));
  }
  void onThreats(const obstacle_threat_t& m) {
    if (m.path_revision != executor_.pathRevision()) return;
    std::vector<ObstacleAvoidance::Threat> threats;
    for (int i = 0; i < m.count; ++i)
      threats.push_back({{{m.x_m[i], m.y_m[i]}, m.radius_m[i], m.top_z_m[i]}, m.safety_distance_m[i], {m.entry_x_m[i], m.entry_y_m[i]}});
    executor_.setThreats(std::move(threats));
  }
  void askForPath(TimeUs now, const std::string& why) {
    replan_request_t r{};
    r.utime = now;
    r.mission = static_cast<std::int16_t>(path_ ? path_->mission : 0);
    r.path_revision = executor_.pathRevision();
    r.leg = executor_.progress().leg;
    r.x_m = vehicle_.position.x();
    r.y_m = vehicle_.position.y();
    r.z_m = -vehicle_.depth;
    r.reason = why;
    replan_out_.send(r);
  }
  double dt(TimeUs now) {
    const double seconds = last_ >= 0 ? toSeconds(now - last_) : 0.0;
    last_ = now;
    return std::max(seconds, 1e-3);
  }
  void command(const ActuatorCommand& cmd) {
    thruster_cmd_t thrust{};
    thrust.percent = cmd.thrust_percent;
    thrust.source = name();
    thruster_out_.send(thrust);
    fin_cmd_t fins{};
    fins.rudder_rad = cmd.rudder_rad;
    fins.elevator_rad = cmd.elevator_rad;
    fins.source = name();
    fins_out_.send(fins);
  }

  PathExecutor::Settings settings_;
  PathExecutor executor_;
  VehicleEstimate vehicle_;
  bool have_nav_ = false;
  bool reported_complete_ = false;
  std::optional<mission_tasks_t> tasks_;
  std::optional<mission_path_t> path_;
  TimeUs last_ = -1;
  TimeUs started_at_ = 0;
  Output<thruster_cmd_t> thruster_out_ = publishes(channel::kThrusterCmd);
  Output<fin_cmd_t> fins_out_ = publishes(channel::kFinCmd);
  Output<leg_progress_t> progress_out_ = publishes(channel::kLegProgress);
  Output<replan_request_t> replan_out_ = publishes(channel::kReplanRequest);
};

}  // namespace

std::unique_ptr<C2Component> makePathExecutorComponent(const std::string& name, ComponentContext& context,
                                                       const ComponentSettings& settings, const VehicleConfig& config) {
  PathExecutor::Settings s;
  const std::string navigation = settings.choice(
      {"navigation", {"path", "waypoint"}, "path following (eqs 3.5.7-3.5.8) or steering straight at each waypoint"});
  if (navigation == "waypoint") s.navigation = PathExecutor::Navigation::Waypoint;
  s.hull.top_speed_m_s = config.limits.maximum_speed_m_s;
  s.hull.turn_rate_rad_s = config.limits.maximum_turn_rate_deg_s * std::numbers::pi / 180;
  s.maximum_depth_m = config.limits.maximum_depth_m;
  s.minimum_altitude_m = config.limits.minimum_altitude_m;
  s.dive_margin_m = settings.real({"dive_margin_m", "m", s.dive_margin_m, 0, 5,
                                   "kept above the seabed less MinimumAltitude, for the depth controller's dive overshoot"});
  s.lookahead_m = settings.real({"lookahead_m", "m", s.lookahead_m, 1, 500, "line-of-sight distance along the track"});
  const std::string avoidance = settings.choice({"avoidance", {"script", "depth", "altitude"},
                                                "ObstacleAvoidance mode: each leg's AvoidanceMode, or this one on every leg"});
  if (avoidance == "depth") s.avoidance_mode = ObstacleAvoidance::Mode::Depth;
  if (avoidance == "altitude") s.avoidance_mode = ObstacleAvoidance::Mode::Altitude;
  s.avoidance.detour_limit_m = settings.real({"detour_limit_m", "m", s.avoidance.detour_limit_m, 10, 10000,
                                              "a way round an obstacle longer than this asks the Task_Planner for a new path"});
  s.avoidance.margin_m = settings.real({"avoidance_margin_m", "m", s.avoidance.margin_m, 0, 50,
                                        "obstacles are passed this much wider than SafetyDistance"});
  s.no_progress_window_s = settings.real({"no_progress_window_s", "s", s.no_progress_window_s, 10, 3600,
                                          "no 2 m of headway for this long reports lack of progress"});
  return std::make_unique<PathExecutorComponent>(name, context, s);
}

}  // namespace starfish
