#pragma once
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <starfish/leg_progress_t.hpp>
#include <starfish/mission_path_t.hpp>
#include <starfish/mission_tasks_t.hpp>

#include "control.hpp"
#include "obstacle_avoidance.hpp"
#include "station_keeping.hpp"

namespace starfish {

// What the Path_Executor knows of the vehicle (from NAV_STATE and IMU).
struct VehicleEstimate {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // north, east, metres
  double depth = 0;
  double altitude = std::nan("");  // above the seabed (eq. 3.5.3); NaN without an altimeter echo
  double heading = 0, pitch = 0;
  double pitch_rate = 0, yaw_rate = 0;
  Eigen::Vector2d ground_velocity = Eigen::Vector2d::Zero();
  bool velocity_valid = false;
  Eigen::Vector2d water_velocity = Eigen::Vector2d::Zero();  // DVL water track, north and east
  bool water_velocity_valid = false;
  double battery_remaining_wh = 0, power_w = 0;  // from the battery gauge
  bool battery_valid = false;
  std::int8_t velocity_source = 0;  // nav_state_t::VELOCITY_*: what moves the position
  double shaft_percent = 0;         // the thruster's measured shaft speed (ACTUATORS)
  bool thruster_answers = true;     // false while its driver reports no power
};

struct ActuatorCommand {
  double thrust_percent = 0;
  double rudder_rad = 0;
  double elevator_rad = 0;
};

// Thesis 3.5.3: turns the mission path and tasks into thruster and fin commands with the basic
// functions SteerToXY (waypoint or path following, eqs 3.5.7-3.5.8) and MaintainPosition (with and
// without current, Fig. 3.8). Knows nothing of the bus.
class PathExecutor {
 public:
  enum class Navigation { Waypoint, Path };
  struct Settings {
    Navigation navigation = Navigation::Path;
    double maximum_depth_m = 50;       // the vehicle's limits (vehicle config); a leg's own may be tighter
    double minimum_altitude_m = 1;
    double dive_margin_m = 0.8;        // kept above seabed less MinimumAltitude: the depth loop's dive overshoot (0.7 m)
    HullLimits hull;
    double lookahead_m = 20;           // line-of-sight guidance distance along the track
    double minimum_control_speed_m_s = 1.0;  // speed through the water while changing depth
    double no_progress_window_s = 150; // no 2 m of headway for this long: report lack of progress
    KeepingSettings keeping;
    AvoidanceSettings avoidance;
    std::optional<ObstacleAvoidance::Mode> avoidance_mode;  // overrides every leg's AvoidanceMode
    double replan_wait_s = 30;  // a replan not answered within this is no way past
  };

  explicit PathExecutor(Settings settings);
  void load(const mission_tasks_t& tasks, const mission_path_t& path, const VehicleEstimate& at);
  // A replanned path mid-mission: followed from where the vehicle is, the estimates kept.
  void replace(const mission_tasks_t& tasks, const mission_path_t& path, const VehicleEstimate& at);
  // The Chart Room's obstacles (CHART_ROOM), and those the Chart_Checker finds on this path (PATH_OBSTACLES).
  void setKnownObstacles(std::vector<KnownObstacle> known) { known_ = std::move(known); }
  void setThreats(std::vector<ObstacleAvoidance::Threat> threats) { threats_ = std::move(threats); }
  int pathRevision() const { return path_.revision; }
  // Why a new path is wanted, once per request (the component sends it to the Task_Planner).
  std::optional<std::string> takeReplanRequest() { return std::exchange(replan_request_, std::nullopt); }
  // One control step of the mission; `dt` since the last step.
  ActuatorCommand step(TimeUs now, double dt, const VehicleEstimate& v);
  // Surface where it is, then (if a target is given) go there on the surface and stop.
  void beginAbort(std::optional<Eigen::Vector2d> target);
  ActuatorCommand stepAbort(TimeUs now, double dt, const VehicleEstimate& v, bool& done);
  // Ends an open-ended (or timed) station keeping; false, and nothing changes, when not keeping.
  bool continueMission();

  leg_progress_t progress() const { return progress_; }
  bool complete() const { return progress_.path_complete; }
  bool noProgress() const { return progress_.no_progress; }
  // Waypoint index just reached, once per waypoint (for events).
  std::optional<int> takeReachedWaypoint();
  // What the executor decided on its own since the last call (for events), e.g. using the speed reserve.
  std::vector<std::string> takeNotes();

 private:
  struct LegTask {
    std::int8_t type = mission_task_t::STEER;
    double speed = 1, radius = 10, duration = -1;
    double safety_distance = 0;
    ObstacleAvoidance::Mode avoidance = ObstacleAvoidance::Mode::Depth;
    double altitude = 0;  // > 0: hold this altitude above the seabed instead of the path's depth
    double minimum_altitude = 0, maximum_depth = 1e9;
  };
  LegTask legOf(int waypoint) const;
  double depthSetpoint(const LegTask& leg);
  double floored(double depth, double seabed, const LegTask& leg);
  ActuatorCommand steer(double dt, const VehicleEstimate& v, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                        double depth_setpoint, double speed);
  bool keepFollowsAt(const Eigen::Vector2d& target) const;
  ActuatorCommand keepStation(double dt, const VehicleEstimate& v, const Eigen::Vector2d& point, double depth,
                              const LegTask& leg);
  void updateCurrent(double dt, const VehicleEstimate& v);
  double wheelOverDistance(const Eigen::Vector2d& from, const Eigen::Vector2d& corner, const Eigen::Vector2d& next,
                           double radius) const;
  void holdUntilWheelOver(const Eigen::Vector2d& target, double along, double length);
  ActuatorCommand steerAlongPath(double dt, const VehicleEstimate& v, const Eigen::Vector2d& target, const LegTask& leg,
                                 double along, double length, double distance, double depth, double speed);
  double waterSpeed(const VehicleEstimate& v) const;
  double withSpeedReserve(double speed, const Eigen::Vector2d& direction, const VehicleEstimate& v);
  bool batteryBringsHome(double speed, const VehicleEstimate& v) const;
  ObstacleAvoidance::Order avoid(TimeUs now, const VehicleEstimate& v, const LegTask& leg, const Eigen::Vector2d& target);
  ActuatorCommand hold(double dt, const VehicleEstimate& v, double depth);
  double holdGround(const VehicleEstimate& v) const;
  std::optional<Eigen::Vector2d> obstacleAhead(const VehicleEstimate& v) const;
  void advance(TimeUs now);
  void watchProgress(TimeUs now, double distance, const Eigen::Vector2d& target, const VehicleEstimate& v);

  Settings settings_;
  HeadingController heading_;
  DepthController depth_;
  StationKeeper keeper_;
  SpeedController speed_;
  CurrentEstimator current_;
  SeabedEstimator seabed_;
  int floor_noted_waypoint_ = -1;  // the altitude floor's event is given once per waypoint
  mission_tasks_t tasks_{};
  mission_path_t path_{};
  int waypoint_ = 0;
  Eigen::Vector2d segment_start_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d home_ = Eigen::Vector2d::Zero();  // where the path started
  bool reserve_in_use_ = false, reserve_refused_ = false;
  std::vector<std::string> notes_;
  TimeUs keeping_since_ = -1;
  bool continue_requested_ = false;
  enum class Turn { Approach, Early, Missed };  // about the waypoint being steered to
  Turn turn_ = Turn::Approach;
  double closest_ = 1e18;  // metres: closest approach so far to the waypoint being steered to
  struct Segment {
    Eigen::Vector2d from, to;
    double until_along;  // metres along it
  };
  std::optional<Segment> hold_;  // the segment just finished, followed on to its wheel-over point
  double best_distance_ = 1e18;
  TimeUs best_time_ = 0;
  std::optional<int> reached_;
  std::optional<Eigen::Vector2d> abort_target_;
  double last_thrust_ = 0;
  ObstacleAvoidance avoidance_;
  std::vector<KnownObstacle> known_;
  std::vector<ObstacleAvoidance::Threat> threats_;
  std::optional<std::string> replan_request_;
  TimeUs replan_since_ = -1;  // waiting for a new path since
  std::optional<Eigen::Vector2d> rise_point_;  // altitude mode: where station is kept while climbing
  TimeUs last_avoiding_ = -1;                  // the last tick a manoeuvre was under way
  leg_progress_t progress_{};
};

}  // namespace starfish
