#include "mission_evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/numbers.hpp"

namespace starfish::sim {

void MissionEvaluator::onState(const mission_state_t& state) {
  if (state.mode == mission_state_t::ABORTING && state_.mode != mission_state_t::ABORTING && last_)
    abort_position_ = std::pair{last_->position_m[0], last_->position_m[1]};
  state_ = state;
}

void MissionEvaluator::onPath(const mission_path_t& path) {
  if (path.count == 0) return;
  // A replanned or modified path takes over from the waypoints already reached, which the
  // Path_Executor keeps counting; a new mission counts from none.
  if (path_ && path.revision != path_->revision)
    reached_before_path_ = path.mission == path_->mission && progress_ ? progress_->waypoints_reached : 0;
  path_ = path;
  // Without a truth yet the vehicle is taken to start at waypoint 0.
  const Eigen::Vector2d start = last_ ? Eigen::Vector2d(last_->position_m[0], last_->position_m[1])
                                      : Eigen::Vector2d(path.x_m[0], path.y_m[0]);
  // The executor moves on WaypointRadius before a mission point, and a turn at the hull's radius
  // (under 6 m) is complete within another WaypointRadius. The planner sends a path's tasks first.
  std::vector<double> turn_zone_m;
  for (const std::int16_t leg : path.leg) turn_zone_m.push_back(2 * radiusOfLeg(leg));
  track_.setPath(path, start, std::move(turn_zone_m));
}

// The WaypointRadius of the leg's own STEER or STATIONKEEPING task, as the Path_Executor reads it.
double MissionEvaluator::radiusOfLeg(int leg) const {
  std::optional<double> radius;
  if (tasks_)
    for (const auto& t : tasks_->tasks)
      if (t.leg == leg && (t.type == mission_task_t::STEER || t.type == mission_task_t::STATIONKEEPING))
        radius = t.waypoint_radius_m;
  return radius.value_or(10);
}

void MissionEvaluator::onProgress(const leg_progress_t& p) {
  const double t = toSeconds(p.utime);
  const bool keeping = p.behaviour == leg_progress_t::STATIONKEEPING;
  const bool was_keeping = progress_ && progress_->behaviour == leg_progress_t::STATIONKEEPING;
  if (keeping && (!was_keeping || episodes_.empty() || episodes_.back().leg != p.leg)) episodes_.push_back({p.leg, t, t});
  if (keeping) episodes_.back().end_s = t;
  // Waypoints are reached in order, so this path's first waypoints_reached ones are behind it.
  for (int w = 0; w < p.waypoints_reached; ++w)
    if (std::find(reached_.begin(), reached_.end(), w) == reached_.end()) reached_.push_back(w);
  progress_ = p;
}

// Manoeuvres and replans are counted from the events that announce them (Path_Executor, Task_Planner).
void MissionEvaluator::onEvent(const sim_event_t& e) {
  events_.push_back({toSeconds(e.utime), e.source, e.event});
  if (e.event.starts_with("avoiding obstacle at")) {
    if (e.event.find("(altitude mode)") != std::string::npos) ++manoeuvres_.altitude;
    else ++manoeuvres_.depth;
  }
  if ((e.event.starts_with("mission ") && e.event.find(" replanned: ") != std::string::npos) ||
      e.event.starts_with("replanning failed: "))
    ++replans_;
}

void MissionEvaluator::onChartRoom(const chart_room_t& layer) {
  constexpr double kTouchingM = 1.0;
  std::vector<int> group(static_cast<std::size_t>(layer.count));
  for (int i = 0; i < layer.count; ++i) group[i] = i;
  const auto root = [&](int i) {
    while (group[i] != i) i = group[i] = group[group[i]];
    return i;
  };
  for (int i = 0; i < layer.count; ++i)
    for (int j = i + 1; j < layer.count; ++j)
      if (std::hypot(layer.x_m[i] - layer.x_m[j], layer.y_m[i] - layer.y_m[j]) <=
          layer.radius_m[i] + layer.radius_m[j] + kTouchingM)
        group[root(j)] = root(i);
  int groups = 0;
  for (int i = 0; i < layer.count; ++i) groups += root(i) == i;
  obstacles_marked_ = std::max(obstacles_marked_, groups);
}

void MissionEvaluator::onTruth(const ground_truth_t& truth) {
  if (last_) distance_ += std::hypot(truth.position_m[0] - last_->position_m[0], truth.position_m[1] - last_->position_m[1]);
  last_ = truth;
  const double depth = -truth.position_m[2];
  max_depth_ = std::max(max_depth_, depth);
  min_clearance_ = std::min(min_clearance_, truth.clearance_m);
  if (std::isfinite(truth.seabed_depth_m)) min_altitude_ = std::min(min_altitude_, truth.seabed_depth_m - depth);
  const bool running = state_.mode == mission_state_t::RUNNING || state_.mode == mission_state_t::STATION_KEEPING;
  if (running && progress_ && std::isfinite(truth.seabed_depth_m)) scoreAltitude(truth.seabed_depth_m - depth);
  if (!running || !path_ || !progress_) {
    track_.onNotSteering();
    return;
  }
  if (progress_->behaviour == leg_progress_t::STEER) {
    // A progress sent before the latest path arrived counts the previous path's waypoints.
    if (progress_->path_revision == path_->revision)
      track_.onSteer(toSeconds(truth.utime), {truth.position_m[0], truth.position_m[1]}, truth.euler_rad[2],
                     progress_->waypoint);
    bearing_error_sum_ += std::abs(wrapAngle(progress_->bearing_setpoint_rad - truth.euler_rad[2]));
    if (last_heading_) turn_per_waypoint_[progress_->waypoint] += std::abs(wrapAngle(truth.euler_rad[2] - *last_heading_));
    last_heading_ = truth.euler_rad[2];
    ++bearing_samples_;
    return;
  }
  track_.onNotSteering();
  last_heading_.reset();
  if (progress_->behaviour == leg_progress_t::STATIONKEEPING && !episodes_.empty() &&
      progress_->path_revision == path_->revision && progress_->waypoint >= 0 && progress_->waypoint < path_->count) {
    Episode& e = episodes_.back();
    const auto w = static_cast<std::size_t>(progress_->waypoint);  // the point kept, on the path flown now
    const double r = std::hypot(truth.position_m[0] - path_->x_m[w], truth.position_m[1] - path_->y_m[w]);
    ++e.samples;
    e.inside += r <= radiusOfLeg(e.leg);
    e.depth_error_max = std::max(e.depth_error_max, std::abs(truth.position_m[2] - path_->z_m[w]));
  }
}

void MissionEvaluator::scoreAltitude(double altitude) {
  if (!tasks_ || progress_->behaviour == leg_progress_t::IDLE) return;
  for (const auto& t : tasks_->tasks) {
    if (t.leg != progress_->leg || t.altitude_m <= 0 || (t.type != mission_task_t::STEER && t.type != mission_task_t::STATIONKEEPING))
      continue;
    AltitudeLeg& a = altitude_legs_[t.leg];
    a.leg = t.leg;
    a.ordered_m = t.altitude_m;
    a.settled = a.settled || std::abs(altitude - t.altitude_m) < kAltitudeSettledM;
    if (!a.settled) return;
    a.min_m = std::min(a.min_m, altitude);
    a.max_m = std::max(a.max_m, altitude);
  }
}

std::vector<MissionEvaluator::AltitudeLeg> MissionEvaluator::altitudeLegs() const {
  std::vector<AltitudeLeg> out;
  for (const auto& [leg, a] : altitude_legs_) out.push_back(a);
  return out;
}

double MissionEvaluator::bearingErrorMeanDeg() const {
  return bearing_samples_ ? bearing_error_sum_ / static_cast<double>(bearing_samples_) * 180 / std::numbers::pi : 0.0;
}

double MissionEvaluator::maxTurnPerWaypointDeg() const {
  double most = 0;
  for (const auto& [waypoint, turn] : turn_per_waypoint_) most = std::max(most, turn);
  return most * 180 / std::numbers::pi;
}

std::vector<MissionEvaluator::StationKeeping> MissionEvaluator::stationKeeping() const {
  std::vector<StationKeeping> out;
  for (const Episode& e : episodes_)
    out.push_back({e.end_s - e.start_s, e.samples ? static_cast<double>(e.inside) / e.samples : 0.0, e.depth_error_max});
  return out;
}

}  // namespace starfish::sim
