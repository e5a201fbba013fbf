#include "path_executor.hpp"

#include "no_progress.hpp"
#include "wheel_over.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "common/mission_script.hpp"
#include "common/numbers.hpp"

namespace starfish {
namespace {
constexpr double kHeadwayM = 2.0;
constexpr double kSurfaceDepthM = 0.4;
constexpr double kAbortSpeedM_s = 1.0;
constexpr double kAbortRadiusM = 10;
constexpr double kProgressFloorM_s = 0.3;      // speed over ground along the track below which the reserve is used
constexpr double kReserveHysteresisM_s = 0.1;
constexpr double kBatteryReserveFactor = 1.25; // energy home times this must be left
constexpr double kTurnAtTopSpeedRad = 0.5;     // 30 deg of bearing error: a turn
constexpr double kCornerCutShare = 0.7;        // of WaypointRadius: the closest a turn may pass a mission point
constexpr double kMissedByM = 2.0;             // an early turn that opens the distance this much has missed
constexpr double kHoldGain = 4.0;              // m/s through the water per m/s of drift over the ground
constexpr double kHoldMostPercent = 60;        // of thrust, either way, to hold over the ground
constexpr double kSurfacingRunM = 40;          // an abort surfaces driving ahead this far at most
constexpr double kSurfacingClearM = 5;

Eigen::Vector2d point(const mission_path_t& p, int i) {
  return {p.x_m[static_cast<std::size_t>(i)], p.y_m[static_cast<std::size_t>(i)]};
}
double depthOf(const mission_path_t& p, int i) { return -p.z_m[static_cast<std::size_t>(i)]; }
}  // namespace

PathExecutor::PathExecutor(Settings settings)
    : settings_(settings),
      keeper_(settings.keeping, settings.hull),
      speed_(settings.hull.top_speed_m_s),
      current_(settings.hull.top_speed_m_s),
      avoidance_(settings.avoidance) {}

void PathExecutor::load(const mission_tasks_t& tasks, const mission_path_t& path, const VehicleEstimate& at) {
  tasks_ = tasks;
  path_ = path;
  waypoint_ = 0;
  segment_start_ = at.position;
  home_ = at.position;
  reserve_in_use_ = reserve_refused_ = false;
  floor_noted_waypoint_ = -1;
  keeping_since_ = -1;
  continue_requested_ = false;
  best_distance_ = 1e18;
  best_time_ = 0;
  turn_ = Turn::Approach;
  closest_ = 1e18;
  hold_.reset();
  progress_ = leg_progress_t{};
  progress_.path_revision = path.revision;
  progress_.last_reached_waypoint = -1;
  progress_.path_complete = path.count == 0;
  depth_.reset();
  avoidance_ = ObstacleAvoidance(settings_.avoidance);
  threats_.clear();
  replan_request_.reset();
  replan_since_ = -1;
}

void PathExecutor::replace(const mission_tasks_t& tasks, const mission_path_t& path, const VehicleEstimate& at) {
  const int reached = progress_.waypoints_reached, manoeuvres = avoidance_.manoeuvres();
  const Eigen::Vector2d home = home_;
  ObstacleAvoidance avoidance = std::move(avoidance_);
  const TimeUs keeping_since = keeping_since_;
  const int keeping_leg = keeping_since_ >= 0 ? path_.leg[static_cast<std::size_t>(waypoint_)] : -1;
  load(tasks, path, at);
  home_ = home;
  avoidance_ = std::move(avoidance);
  avoidance_.pathChanged();
  progress_.waypoints_reached = reached;
  progress_.avoidance_manoeuvres = manoeuvres;
  // A new path (a MODIFY_PATH of later legs) that begins with the leg being kept carries the
  // keeping on at its point: its time is not started again.
  for (int w = 0; keeping_leg >= 0 && w < path_.count && path_.leg[static_cast<std::size_t>(w)] == keeping_leg; ++w)
    if (path_.leg_end[static_cast<std::size_t>(w)]) {
      waypoint_ = w;
      keeping_since_ = keeping_since;
      break;
    }
}

PathExecutor::LegTask PathExecutor::legOf(int waypoint) const {
  LegTask leg;
  const int index = path_.leg[static_cast<std::size_t>(waypoint)];
  for (const mission_task_t& t : tasks_.tasks) {
    if (t.leg != index || (t.type != mission_task_t::STEER && t.type != mission_task_t::STATIONKEEPING)) continue;
    leg.type = t.type;
    leg.speed = t.cruising_speed_m_s;
    leg.radius = t.waypoint_radius_m;
    leg.duration = t.duration_s;
    leg.safety_distance = t.safety_distance_m;
    leg.avoidance = settings_.avoidance_mode.value_or(t.avoidance_mode == mission_task_t::AVOID_ALTITUDE
                                                          ? ObstacleAvoidance::Mode::Altitude
                                                          : ObstacleAvoidance::Mode::Depth);
    leg.altitude = t.altitude_m;
    leg.minimum_altitude = t.minimum_altitude_m;
    leg.maximum_depth = t.maximum_depth_m;
  }
  return leg;
}

bool PathExecutor::continueMission() {
  if (keeping_since_ < 0) return false;
  continue_requested_ = true;
  return true;
}

std::optional<int> PathExecutor::takeReachedWaypoint() {
  auto r = reached_;
  reached_.reset();
  return r;
}

// The depth to hold now. An altitude leg holds its altitude over the measured seabed (the path's
// chart-derived depth until the altimeter has had an echo); every leg is then kept MinimumAltitude
// plus the dive margin above it, and within the surface and MaximumDepth less the depth-keeping
// margin (an altitude leg over deep water would otherwise sit on the Safety_Officer's limit).
double PathExecutor::depthSetpoint(const LegTask& leg) {
  const std::optional<double> seabed = seabed_.depth();
  double depth = depthOf(path_, waypoint_);
  if (seabed && leg.altitude > 0) depth = *seabed - leg.altitude;
  if (seabed) depth = floored(depth, *seabed, leg);
  const double deepest = std::min(leg.maximum_depth, settings_.maximum_depth_m) - kDepthKeepingMarginM;
  return std::clamp(depth, 0.0, std::max(deepest, 0.0));
}

// The altitude floor: the chart the planner used is coarser than the relief, and the depth
// controller overshoots a dive, so a depth leg over shallower seabed rides up instead of breaching
// MinimumAltitude.
double PathExecutor::floored(double depth, double seabed, const LegTask& leg) {
  const double minimum_altitude = std::max(leg.minimum_altitude, settings_.minimum_altitude_m);
  const double floor = seabed - minimum_altitude - settings_.dive_margin_m;
  if (depth <= std::max(floor, 0.0)) return depth;
  if (floor_noted_waypoint_ != waypoint_)
    notes_.push_back("depth setpoint " + formatRounded(depth, 1) + " m raised to " +
                     formatRounded(std::max(floor, 0.0), 1) + " m: seabed at " +
                     formatRounded(seabed, 1) + " m, MinimumAltitude " + formatNumber(minimum_altitude) +
                     " m plus a " + formatNumber(settings_.dive_margin_m) + " m dive margin");
  floor_noted_waypoint_ = waypoint_;
  return floor;
}

ActuatorCommand PathExecutor::steer(double dt, const VehicleEstimate& v, const Eigen::Vector2d& from,
                                    const Eigen::Vector2d& to, double depth_setpoint, double speed) {
  ActuatorCommand cmd;
  double bearing = std::atan2(to.y() - v.position.y(), to.x() - v.position.x());
  const Eigen::Vector2d track = to - from;
  const double length = track.norm();
  if (settings_.navigation == Navigation::Path && length > 1e-6) {
    // Line-of-sight path following with the current compensated (eqs 3.5.7-3.5.8).
    const Eigen::Vector2d t = track / length;
    const double along = std::clamp((v.position - from).dot(t), 0.0, length);
    const Eigen::Vector2d aim = from + t * std::min(length, along + settings_.lookahead_m);
    Eigen::Vector2d desired = aim - v.position;
    if (desired.norm() < 1e-6) desired = t;
    speed = withSpeedReserve(speed, desired.normalized(), v);
    const Compensation c = compensateCurrent(desired.normalized(), current_.current(), std::max(speed, 0.1));
    bearing = c.bearing;
    const Eigen::Vector2d n(-t.y(), t.x());
    progress_.cross_track_m = -(v.position - from).dot(n);
  } else if ((to - v.position).norm() > 1e-6) {
    speed = withSpeedReserve(speed, (to - v.position).normalized(), v);
  }
  // A turn is flown at the top speed: its radius is the same at any speed, so it is over sooner
  // and the current carries the hull less far off the track meanwhile.
  if (std::abs(wrapAngle(bearing - v.heading)) > kTurnAtTopSpeedRad) speed = std::max(speed, settings_.hull.top_speed_m_s);
  cmd.thrust_percent = speed_.thrust(speed, waterSpeed(v), v.water_velocity_valid, dt);
  progress_.bearing_setpoint_rad = wrapTwoPi(bearing);
  cmd.rudder_rad = heading_.rudder(bearing, v.heading, v.yaw_rate, waterSpeed(v), dt);
  cmd.elevator_rad = depth_.elevator(depth_setpoint, v.depth, v.pitch, v.pitch_rate, dt);
  return cmd;
}

// Speed reserve: when the estimated current would leave less than kProgressFloorM_s over ground
// along the track at the ordered speed, go at the top speed, as long as the battery can still
// bring the vehicle home at that speed. Lack of progress is then only reported when even the top
// speed cannot make headway.
double PathExecutor::withSpeedReserve(double speed, const Eigen::Vector2d& direction, const VehicleEstimate& v) {
  const Eigen::Vector2d c = current_.current();
  const double along = direction.dot(c);
  const double needed = std::hypot(kProgressFloorM_s - along, (c - along * direction).norm());  // eq. 3.5.8 solved for |V|
  if (needed <= speed) {
    if (reserve_in_use_ && needed < speed - kReserveHysteresisM_s) reserve_in_use_ = false;
    if (!reserve_in_use_) return speed;
  }
  const double raised = std::max(speed, settings_.hull.top_speed_m_s);
  if (!batteryBringsHome(raised, v)) {
    if (!reserve_refused_) notes_.push_back("speed reserve refused: the battery could not bring the vehicle home at " +
                                            formatRounded(raised, 1) + " m/s");
    reserve_refused_ = true;
    return speed;
  }
  if (!reserve_in_use_)
    notes_.push_back("speed raised to " + formatRounded(raised, 1) + " m/s: the current (" +
                     formatRounded(c.norm(), 2) + " m/s) leaves less than " +
                     formatNumber(kProgressFloorM_s) + " m/s over ground at " + formatNumber(speed) + " m/s");
  reserve_in_use_ = true;
  reserve_refused_ = false;
  return raised;
}

// Energy to go home (the path's start) at `speed` against the estimated current, with the draw
// scaled from the present one by the cube of the speed, against the battery's remaining energy.
bool PathExecutor::batteryBringsHome(double speed, const VehicleEstimate& v) const {
  if (!v.battery_valid || !(v.power_w > 0) || !std::isfinite(v.power_w) || !std::isfinite(v.battery_remaining_wh))
    return true;  // no usable gauge: no grounds to refuse
  const Eigen::Vector2d home = home_ - v.position;
  if (home.norm() < kHeadwayM) return true;
  const Compensation back = compensateCurrent(home.normalized(), current_.current(), speed);
  if (!back.feasible) return true;  // no speed brings it home against this current: the floor decides
  const double power_w = v.power_w * std::pow(std::max(speed / std::max(waterSpeed(v), 0.3), 1.0), 3);
  const double hours = home.norm() / back.ground_speed / 3600;
  return power_w * hours * kBatteryReserveFactor < v.battery_remaining_wh;
}

std::vector<std::string> PathExecutor::takeNotes() { return std::exchange(notes_, {}); }

// A station keep at the very point being steered to comes next (a STEER leg, then a keep there).
bool PathExecutor::keepFollowsAt(const Eigen::Vector2d& target) const {
  const int next = waypoint_ + 1;
  return next < path_.count && path_.leg_end[static_cast<std::size_t>(next)] &&
         legOf(next).type == mission_task_t::STATIONKEEPING && (point(path_, next) - target).norm() < kHeadwayM;
}

ActuatorCommand PathExecutor::keepStation(double dt, const VehicleEstimate& v, const Eigen::Vector2d& p, double depth,
                                          const LegTask& leg) {
  const StationKeeper::Steering steering =
      keeper_.steer({v.position - p, current_.current(), v.ground_velocity, v.heading, leg.radius, dt});
  if (auto note = keeper_.takeNote()) notes_.push_back(*note);
  ActuatorCommand cmd;
  cmd.thrust_percent = speed_.thrust(steering.speed, waterSpeed(v), v.water_velocity_valid, dt);
  progress_.bearing_setpoint_rad = wrapTwoPi(steering.bearing);
  cmd.rudder_rad = heading_.rudder(steering.bearing, v.heading, v.yaw_rate, waterSpeed(v), dt);
  cmd.elevator_rad = depth_.elevator(depth, v.depth, v.pitch, v.pitch_rate, dt);
  return cmd;
}

// Distance before a corner to begin the turn, from the turn's kinematics in the estimated current.
// About a mission point, the turn may cut the corner by no more than part of its radius.
double PathExecutor::wheelOverDistance(const Eigen::Vector2d& from, const Eigen::Vector2d& corner,
                                       const Eigen::Vector2d& next, double radius) const {
  const Eigen::Vector2d in = corner - from, out = next - corner;
  if (in.norm() < 1e-6 || out.norm() < 1e-6) return 0;
  TurnGeometry g;
  g.incoming = in.normalized();
  g.outgoing = out.normalized();
  g.water_speed = settings_.hull.top_speed_m_s;  // turns are flown at the top speed (steer)
  g.current = current_.current();
  g.heading_in = compensateCurrent(g.incoming, g.current, g.water_speed).bearing;
  g.heading_out = compensateCurrent(g.outgoing, g.current, g.water_speed).bearing;
  g.turn_rate = std::min(settings_.hull.turn_rate_rad_s, g.water_speed / settings_.hull.turning_radius_m);
  return starfish::wheelOverDistance(g, std::min(in.norm(), 0.5 * out.norm()), radius > 0 ? kCornerCutShare * radius : -1);
}

// Wheel-over: the turn onto the next segment starts before the corner, so the track joins it
// without overshoot. A mission point must still be reached within its radius: if the early turn
// misses it (a current pushing the track away), the vehicle steers straight for the point.
ActuatorCommand PathExecutor::steerAlongPath(double dt, const VehicleEstimate& v, const Eigen::Vector2d& target,
                                             const LegTask& leg, double along, double length, double distance,
                                             double depth, double speed) {
  const bool leg_end = path_.leg_end[static_cast<std::size_t>(waypoint_)];
  const bool keeps_station = leg_end && leg.type == mission_task_t::STATIONKEEPING;
  const bool has_next = settings_.navigation == Navigation::Path && waypoint_ + 1 < path_.count && !keeps_station;
  if (hold_) {
    const Eigen::Vector2d track = (hold_->to - hold_->from).normalized();
    if ((v.position - hold_->from).dot(track) < hold_->until_along) return steer(dt, v, hold_->from, hold_->to, depth, speed);
    hold_.reset();
  }
  if (!has_next) return steer(dt, v, segment_start_, target, depth, speed);
  const Eigen::Vector2d next = point(path_, waypoint_ + 1);
  // The wheel-over distance never exceeds half the next segment: only near the corner is it worth
  // predicting the turn.
  if (turn_ == Turn::Approach && length - along <= 0.5 * (next - target).norm()) {
    const double wheel_over = wheelOverDistance(segment_start_, target, next, leg_end ? leg.radius : -1);
    if (along >= length - wheel_over && distance < wheel_over + leg.radius) turn_ = Turn::Early;
  }
  closest_ = std::min(closest_, distance);
  if (turn_ == Turn::Early && leg_end && distance > leg.radius && distance > closest_ + kMissedByM) turn_ = Turn::Missed;
  if (turn_ == Turn::Early) return steer(dt, v, target, next, depth, speed);
  if (turn_ == Turn::Missed) return steer(dt, v, v.position, target, depth, speed);
  return steer(dt, v, segment_start_, target, depth, speed);
}

// A mission point reached within its radius before the turn about it is due: keep to the segment
// until the wheel-over point, or a large WaypointRadius would cut every corner by its size.
void PathExecutor::holdUntilWheelOver(const Eigen::Vector2d& target, double along, double length) {
  if (settings_.navigation != Navigation::Path || turn_ != Turn::Approach || waypoint_ + 1 >= path_.count) return;
  const double wheel_over = wheelOverDistance(segment_start_, target, point(path_, waypoint_ + 1), -1);
  if (along < length - wheel_over) hold_ = Segment{segment_start_, target, length - wheel_over};
}

void PathExecutor::advance(TimeUs now) {
  reached_ = waypoint_;
  progress_.last_reached_waypoint = waypoint_;
  ++progress_.waypoints_reached;
  segment_start_ = point(path_, waypoint_);
  ++waypoint_;
  turn_ = Turn::Approach;
  closest_ = 1e18;
  keeping_since_ = -1;
  continue_requested_ = false;
  best_distance_ = 1e18;
  best_time_ = now;
  progress_.behaviour = leg_progress_t::STEER;
  if (waypoint_ >= path_.count) {
    progress_.path_complete = true;
    progress_.behaviour = leg_progress_t::IDLE;
  }
}

// ObstacleAvoidance on the segment being flown. A replan stops the vehicle until the new path
// comes; no safe manoeuvre latches `blocked` for the Captain, who aborts.
ObstacleAvoidance::Order PathExecutor::avoid(TimeUs now, const VehicleEstimate& v, const LegTask& leg,
                                             const Eigen::Vector2d& target) {
  using Kind = ObstacleAvoidance::Order::Kind;
  if (progress_.blocked) return ObstacleAvoidance::Order::blocked(progress_.blocked_reason);
  if (replan_since_ >= 0) {
    if (toSeconds(now - replan_since_) <= settings_.replan_wait_s) return ObstacleAvoidance::Order::replan({});
    progress_.blocked = true;
    progress_.blocked_reason = "no new path within " + formatNumber(settings_.replan_wait_s) + " s of asking for one";
    return ObstacleAvoidance::Order::blocked(progress_.blocked_reason);
  }
  ObstacleAvoidance::Situation s;
  s.mode = leg.avoidance;
  s.position = v.position;
  s.depth = v.depth;
  s.minimum_altitude = std::max(leg.minimum_altitude, settings_.minimum_altitude_m);
  s.segment_from = segment_start_;
  s.segment_to = (target - segment_start_).norm() > 1e-6 ? target : target + Eigen::Vector2d(std::cos(v.heading), std::sin(v.heading));
  s.threats = &threats_;
  s.known = &known_;
  ObstacleAvoidance::Order order = avoidance_.guide(s);
  for (std::string& note : avoidance_.takeNotes()) notes_.push_back(std::move(note));
  progress_.avoidance_manoeuvres = avoidance_.manoeuvres();
  if (order.kind == Kind::Replan) {
    notes_.push_back("asking for a new path: " + order.reason);
    replan_request_ = order.reason;
    replan_since_ = now;
  } else if (order.kind == Kind::Blocked) {
    notes_.push_back("no safe manoeuvre, thruster stopped: " + order.reason);
    progress_.blocked = true;
    progress_.blocked_reason = order.reason;
  }
  return order;
}

// Held over the ground; heading and depth held as far as the fins still can at that speed.
ActuatorCommand PathExecutor::hold(double dt, const VehicleEstimate& v, double depth) {
  ActuatorCommand cmd;
  cmd.thrust_percent = holdGround(v);
  cmd.rudder_rad = heading_.rudder(v.heading, v.heading, v.yaw_rate, waterSpeed(v), dt);
  cmd.elevator_rad = depth_.elevator(depth, v.depth, v.pitch, v.pitch_rate, dt);
  return cmd;
}

// The way away from the nearest Chart Room obstacle within the surfacing run ahead
// (kSurfacingRunM, kept kSurfacingClearM off), if there is one.
std::optional<Eigen::Vector2d> PathExecutor::obstacleAhead(const VehicleEstimate& v) const {
  const Eigen::Vector2d ahead(std::cos(v.heading), std::sin(v.heading));
  const KnownObstacle* nearest = nullptr;
  for (const KnownObstacle& o : known_) {
    const bool in_the_way = segmentMeetsDisc(v.position, v.position + kSurfacingRunM * ahead, o.centre, o.radius + kSurfacingClearM);
    if (in_the_way && (!nearest || (o.centre - v.position).norm() < (nearest->centre - v.position).norm())) nearest = &o;
  }
  if (!nearest || (v.position - nearest->centre).norm() < 1e-6) return std::nullopt;
  return (v.position - nearest->centre).normalized();
}

// Holds the vehicle over the ground along its heading, from the ground velocity (DVL bottom track
// or fix): astern against a following current, ahead against a foul one, nothing in still water.
// Without a ground velocity the thruster is stopped. The climb in place of altitude mode, and how
// the fail-safe stops the vehicle: a stopped thruster in a following current drifts onto the obstacle.
double PathExecutor::holdGround(const VehicleEstimate& v) const {
  if (!v.velocity_valid) return 0;
  const Eigen::Vector2d ahead(std::cos(v.heading), std::sin(v.heading));
  const double water_speed = -current_.current().dot(ahead) - kHoldGain * v.ground_velocity.dot(ahead);
  return std::clamp(100 * water_speed / settings_.hull.top_speed_m_s, -kHoldMostPercent, kHoldMostPercent);
}

void PathExecutor::watchProgress(TimeUs now, double distance, const Eigen::Vector2d& target, const VehicleEstimate& v) {
  if (distance < best_distance_ - kHeadwayM) {
    best_distance_ = distance;
    best_time_ = now;
  }
  progress_.no_progress = toSeconds(now - best_time_) > settings_.no_progress_window_s;
  progress_.no_progress_reason.clear();
  if (!progress_.no_progress) return;
  const Eigen::Vector2d to_waypoint = target - v.position;
  progress_.no_progress_reason = noProgressReason(
      {last_thrust_, v.thruster_answers, v.shaft_percent, v.battery_valid, v.battery_remaining_wh, v.velocity_source,
       waterSpeed(v), v.water_velocity_valid, current_.current(),
       to_waypoint.norm() > 0 ? Eigen::Vector2d(to_waypoint.normalized()) : Eigen::Vector2d::UnitX()});
}

// The DVL's water track when it has one, else the thrust model's.
double PathExecutor::waterSpeed(const VehicleEstimate& v) const {
  return v.water_velocity_valid ? v.water_velocity.norm() : current_.waterSpeed();
}

void PathExecutor::updateCurrent(double dt, const VehicleEstimate& v) {
  current_.update(dt, {last_thrust_, v.heading, v.yaw_rate, v.ground_velocity, v.velocity_valid, v.water_velocity,
                       v.water_velocity_valid});
}

ActuatorCommand PathExecutor::step(TimeUs now, double dt, const VehicleEstimate& v) {
  updateCurrent(dt, v);
  seabed_.update(dt, v.depth, v.altitude);
  progress_.utime = now;
  if (progress_.path_complete) {
    progress_.behaviour = leg_progress_t::IDLE;
    last_thrust_ = 0;
    return {};
  }
  const Eigen::Vector2d target = point(path_, waypoint_);
  const LegTask leg = legOf(waypoint_);
  const double depth = depthSetpoint(leg);
  progress_.depth_setpoint_m = depth;
  const double distance = (target - v.position).norm();
  progress_.waypoint = waypoint_;
  progress_.leg = path_.leg[static_cast<std::size_t>(waypoint_)];
  progress_.distance_to_waypoint_m = distance;
  ActuatorCommand cmd;
  const bool leg_end = path_.leg_end[static_cast<std::size_t>(waypoint_)];
  if (keeping_since_ >= 0) {
    progress_.behaviour = leg_progress_t::STATIONKEEPING;
    cmd = keepStation(dt, v, target, depth, leg);
    const bool timed_out = leg.duration >= 0 && toSeconds(now - keeping_since_) >= leg.duration;
    if (timed_out || continue_requested_) advance(now);
  } else {
    progress_.behaviour = leg_progress_t::STEER;
    const Eigen::Vector2d track = target - segment_start_;
    const double length = track.norm();
    const double along = length > 1e-6 ? (v.position - segment_start_).dot(track / length) : length;
    // Each waypoint's depth is ordered from the start of its segment; the planner already spread
    // a leg's depth change over its waypoints.
    // Below the minimum control speed the fins cannot pitch the hull against its positive
    // buoyancy: a slow leg changes depth at that speed, then cruises at its own.
    const ObstacleAvoidance::Order order = avoid(now, v, leg, target);
    const double held = order.kind == ObstacleAvoidance::Order::Kind::HoldAbove ? std::min(depth, order.depth_ceiling) : depth;
    progress_.depth_setpoint_m = held;
    const double depth_error = std::abs(v.depth - held);
    using Kind = ObstacleAvoidance::Order::Kind;
    // Going over climbs at the top speed: the fins' authority pitches the hull up soonest.
    const double change_speed =
        order.kind == Kind::HoldAbove ? settings_.hull.top_speed_m_s : settings_.minimum_control_speed_m_s;
    const double speed = depth_error > 1.0 ? std::max(leg.speed, change_speed) : leg.speed;
    depth_.max_pitch_rad = order.kind == Kind::HoldAbove ? settings_.avoidance.climb_pitch_rad : DepthController{}.max_pitch_rad;
    if (order.kind == Kind::Replan || order.kind == Kind::Blocked) {
      cmd = hold(dt, v, held);
    } else if (order.stop_to_rise) {
      // Short of the obstacle, station kept two WaypointRadius back along the track (in any current,
      // Fig. 3.8; a keep strays about one radius) while climbing to the ceiling.
      if (!rise_point_) {
        rise_point_ = v.position - 2 * leg.radius * (target - segment_start_).normalized();
        keeper_.begin();
      }
      cmd = keepStation(dt, v, *rise_point_, held, leg);
    } else if (order.kind == Kind::SteerTo) {
      cmd = steer(dt, v, v.position, order.steer_to, held, speed);
    } else {
      cmd = steerAlongPath(dt, v, target, leg, along, length, distance, held, speed);
    }
    if (order.kind != Kind::FollowPath) progress_.behaviour = order.kind == Kind::Replan || order.kind == Kind::Blocked
                                                                  ? leg_progress_t::HOLDING
                                                                  : leg_progress_t::AVOIDING;
    // Stopped to rise over an obstacle, or waiting for a new path, the vehicle is not failing to make headway.
    if (!order.stop_to_rise) rise_point_.reset();
    if (order.stop_to_rise || order.kind == Kind::Replan) best_time_ = now;
    watchProgress(now, distance, target, v);
    if (avoidance_.avoiding()) last_avoiding_ = now;
    const bool obstacles_in_the_way = !threats_.empty() || (last_avoiding_ >= 0 &&
                                      toSeconds(now - last_avoiding_) <= settings_.no_progress_window_s);
    if (progress_.no_progress && obstacles_in_the_way) {
      // Blocked by obstacles on the path: a new path, not the Captain's no-progress abort.
      progress_.no_progress = false;
      progress_.no_progress_reason.clear();
      avoidance_.pathChanged();
      notes_.push_back("asking for a new path: no progress past the obstacles on the path");
      replan_request_ = "no progress past the obstacles on the path";
      replan_since_ = now;
    }
    // PointReached(p): within WaypointRadius; a corner of the planned path also counts once the
    // turn onto the next segment is due.
    const bool passed = settings_.navigation == Navigation::Path && !leg_end && (turn_ == Turn::Early || along >= length);
    const bool keeps_station = leg_end && leg.type == mission_task_t::STATIONKEEPING;
    if (distance < leg.radius + (keeps_station || keepFollowsAt(target) ? keeper_.lead(target - v.position, current_.current()) : 0.0) || passed) {
      if (keeps_station) {
        keeping_since_ = now;
        keeper_.begin();
        progress_.behaviour = leg_progress_t::STATIONKEEPING;
      } else {
        holdUntilWheelOver(target, along, length);
        advance(now);
      }
    }
  }
  if (!progress_.path_complete && waypoint_ != progress_.waypoint) {  // moved on: report the new target
    progress_.waypoint = waypoint_;
    progress_.leg = path_.leg[static_cast<std::size_t>(waypoint_)];
    progress_.distance_to_waypoint_m = (point(path_, waypoint_) - v.position).norm();
  }
  last_thrust_ = cmd.thrust_percent;
  return cmd;
}

void PathExecutor::beginAbort(std::optional<Eigen::Vector2d> target) {
  abort_target_ = target;
  progress_.behaviour = leg_progress_t::SURFACING;
  progress_.depth_setpoint_m = 0;
  depth_.reset();
}

ActuatorCommand PathExecutor::stepAbort(TimeUs now, double dt, const VehicleEstimate& v, bool& done) {
  updateCurrent(dt, v);
  progress_.utime = now;
  done = false;
  ActuatorCommand cmd;
  if (v.depth > kSurfaceDepthM) {
    // Surfacing drives ahead, for the fins; away from the nearest Chart Room obstacle when one lies ahead.
    progress_.behaviour = leg_progress_t::SURFACING;
    const Eigen::Vector2d ahead(std::cos(v.heading), std::sin(v.heading));
    const std::optional<Eigen::Vector2d> away = obstacleAhead(v);
    cmd = steer(dt, v, v.position, v.position + 50 * away.value_or(ahead), 0.0, kAbortSpeedM_s);
  } else if (abort_target_ && (*abort_target_ - v.position).norm() > kAbortRadiusM) {
    progress_.behaviour = leg_progress_t::STEER;
    progress_.distance_to_waypoint_m = (*abort_target_ - v.position).norm();
    cmd = steer(dt, v, v.position, *abort_target_, 0.0, kAbortSpeedM_s);
  } else {
    progress_.behaviour = leg_progress_t::IDLE;
    done = true;
  }
  last_thrust_ = cmd.thrust_percent;
  return cmd;
}

}  // namespace starfish
