#include "task_planner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/numbers.hpp"
#include "theta_star.hpp"

namespace starfish {
namespace {

mission_task_t toMessage(const MissionTask& t) {
  mission_task_t m{};
  m.leg = static_cast<std::int16_t>(t.leg);
  switch (t.type) {
    case MissionTask::Type::Steer: m.type = mission_task_t::STEER; break;
    case MissionTask::Type::StationKeeping: m.type = mission_task_t::STATIONKEEPING; break;
    case MissionTask::Type::PayloadOn: m.type = mission_task_t::PAYLOAD_ON; break;
    case MissionTask::Type::PayloadOff: m.type = mission_task_t::PAYLOAD_OFF; break;
  }
  m.x_m = t.x;
  m.y_m = t.y;
  m.z_m = t.z;
  m.altitude_m = t.altitude_m.value_or(0);
  m.duration_s = t.duration_s;
  m.device = t.device;
  m.cruising_speed_m_s = t.parameters.cruising_speed_m_s;
  m.safety_distance_m = t.parameters.safety_distance_m;
  m.avoidance_mode = t.parameters.avoidance == AvoidanceMode::Altitude ? mission_task_t::AVOID_ALTITUDE
                                                                       : mission_task_t::AVOID_DEPTH;
  m.waypoint_radius_m = t.parameters.waypoint_radius_m;
  m.maximum_depth_m = t.parameters.maximum_depth_m;
  m.minimum_altitude_m = t.parameters.minimum_altitude_m;
  return m;
}

void addWaypoint(mission_path_t& path, double x, double y, double z, int leg, bool leg_end) {
  path.x_m.push_back(x);
  path.y_m.push_back(y);
  path.z_m.push_back(z);
  path.leg.push_back(static_cast<std::int16_t>(leg));
  path.leg_end.push_back(leg_end);
  ++path.count;
}

}  // namespace

std::optional<TaskPlanner::Algorithm> parsePlannerAlgorithm(const std::string& name) {
  if (name == "theta" || name == "thetastar") return TaskPlanner::Algorithm::ThetaStar;
  if (name == "particle") return TaskPlanner::Algorithm::Particle;
  return std::nullopt;
}

TaskPlanner::TaskPlanner(std::shared_ptr<const Chart> chart, Algorithm algorithm, ParticlePlannerSettings particle,
                         VehicleLimits limits)
    : known_chart_(chart), mission_chart_(chart), chart_(std::move(chart)), algorithm_(algorithm), particle_(particle), limits_(limits) {}

void TaskPlanner::restrictTo(const std::vector<Point2>& area) {
  const auto same = [](const Point2& a, const Point2& b) { return a.x == b.x && a.y == b.y; };
  if (std::ranges::equal(area, area_, same)) return;
  area_ = area;
  mission_chart_ = area.empty() ? known_chart_ : std::make_shared<Chart>(withinArea(*known_chart_, area));
  charted_raise_m_.reset();
}

// Kept until the next plan: the layer changes at the sonar's rate while the vehicle closes in,
// and charting it copies the whole grid.
void TaskPlanner::setObstacles(const chart_room_t& layer) {
  obstacles_.clear();
  for (int i = 0; i < layer.count; ++i)
    obstacles_.push_back({layer.x_m[i], layer.y_m[i], layer.radius_m[i], -layer.top_z_m[i]});
  charted_raise_m_.reset();
}

// Each obstacle as a shoal at its top bound, raised by what SafetyDistance asks above MinimumAltitude
// (the grid keeps MinimumAltitude over a shoal; the Chart_Checker keeps SafetyDistance over an
// obstacle): a path the planner lays over an obstacle is one the Chart_Checker lets pass.
void TaskPlanner::chartObstacles(double raise_m) {
  if (charted_raise_m_ == raise_m) return;
  charted_raise_m_ = raise_m;
  grids_.clear();
  std::vector<ChartedObstacle> raised = obstacles_;
  for (ChartedObstacle& o : raised) o.top_depth_m -= raise_m;
  chart_ = raised.empty() ? mission_chart_ : std::make_shared<Chart>(withObstacles(*mission_chart_, raised));
}

std::string TaskPlanner::whyBlocked(Point2 p, const PlanningGrid::Constraints& k) const {
  if (!area_.empty() && !polygonContains(area_, p.x, p.y)) return "target is outside the mission's OperatingArea";
  for (const ForbiddenZone& zone : chart_->forbiddenZones())
    if (zone.contains(p.x, p.y)) return "target is in the forbidden zone '" + zone.name + "'";
  const double depth = chart_->depthAt(p.x, p.y);
  if (!std::isfinite(depth)) return "target is in unknown water (no chart data)";
  if (depth <= 0) return "target is on land (the chart's " + formatRounded(-depth, 1) + " m above the water)";
  if (depth < k.depth_m + k.minimum_altitude_m)
    return "target is too shallow: " + std::to_string(depth).substr(0, 5) + " m of water for " +
           std::to_string(k.depth_m).substr(0, 5) + " m depth plus " + std::to_string(k.minimum_altitude_m).substr(0, 4) +
           " m MinimumAltitude";
  return "target is within SafetyDistance of an obstacle, a shoal or a forbidden zone";
}

// Where an altitude leg would put the vehicle over the chart: the seabed less the altitude,
// between the surface and the leg's (and the vehicle's) maximum depth; the surface where the
// chart has no depth (a waypoint next to unknown water).
double TaskPlanner::chartZ(Point2 p, double altitude_m, double maximum_depth_m) const {
  const double depth = chart_->depthAt(p.x, p.y) - altitude_m;
  if (!std::isfinite(depth)) return 0;
  return -std::clamp(depth, 0.0, std::max(std::min(maximum_depth_m, limits_.maximum_depth_m) - kDepthKeepingMarginM, 0.0));
}

MissionSurroundings TaskPlanner::surroundings() const {
  MissionSurroundings around;
  around.maximum_speed_m_s = limits_.maximum_speed_m_s;
  around.chart = MissionSurroundings::Extent{known_chart_->originX(), known_chart_->maxX(), known_chart_->originY(),
                                             known_chart_->maxY(), "the vehicle's chart"};
  return around;
}

const PlanningGrid& TaskPlanner::gridFor(const PlanningGrid::Constraints& k) {
  auto& grid = grids_[{k.depth_m, k.minimum_altitude_m, k.safety_distance_m}];
  if (!grid) grid = std::make_unique<PlanningGrid>(*chart_, k);
  return *grid;
}

TaskPlanner::Plan TaskPlanner::plan(const Mission& mission, double x, double y, double z, int revision,
                                    std::size_t first_leg) {
  double raise = 0;
  for (std::size_t i = first_leg; i < mission.legs.size(); ++i) {
    const MissionParameters& p = mission.legs[i].parameters;
    raise = std::max(raise, p.safety_distance_m - std::max(p.minimum_altitude_m, limits_.minimum_altitude_m));
  }
  restrictTo(mission.operating_area);
  chartObstacles(raise);
  Plan result;
  result.tasks.mission = static_cast<std::int16_t>(mission.number);
  result.tasks.timeout_s = mission.timeout_min * 60;
  for (const MissionTask& t : toTaskSequence(mission)) result.tasks.tasks.push_back(toMessage(t));
  result.tasks.task_count = static_cast<std::int16_t>(result.tasks.tasks.size());
  for (const Point2& p : mission.operating_area) {  // for the Safety_Officer's operating-area limit
    result.tasks.area_x_m.push_back(p.x);
    result.tasks.area_y_m.push_back(p.y);
  }
  result.tasks.area_count = static_cast<std::int16_t>(mission.operating_area.size());
  result.tasks.lost_link = mission.lost_link == LostLinkRule::AbortToStart ? mission_tasks_t::ABORT_TO_START : mission_tasks_t::CONTINUE;
  result.path.mission = static_cast<std::int16_t>(mission.number);
  result.path.revision = revision;

  Point2 from{x, y};
  double from_z = std::min(z, 0.0);
  for (std::size_t i = first_leg; i < mission.legs.size(); ++i) {
    const Leg& leg = mission.legs[i];
    const std::string where = "leg " + std::to_string(i) + " (x=" + formatRounded(leg.x, 0) + " y=" + formatRounded(leg.y, 0) + ")";
    // An altitude leg may run anywhere from the surface down: only its MinimumAltitude limits it.
    const double depth = leg.altitude_m ? 0.0 : std::max(-leg.z, -from_z);
    if (depth > limits_.maximum_depth_m - kDepthKeepingMarginM) {
      result.reason = where + ": depth " + formatNumber(depth) + " m is within the " + formatNumber(kDepthKeepingMarginM) +
                      " m depth-keeping margin of the vehicle's maximum depth " + formatNumber(limits_.maximum_depth_m) + " m";
      return result;
    }
    PlanningGrid::Constraints constraints{depth, std::max(leg.parameters.minimum_altitude_m, limits_.minimum_altitude_m),
                                          leg.parameters.safety_distance_m};
    const PlanningGrid& grid = gridFor(constraints);
    const Point2 to{leg.x, leg.y};
    PlanResult planned;
    if (std::hypot(to.x - from.x, to.y - from.y) < 1e-6) {
      planned.ok = !grid.blocked(to);
      planned.points = {from, to};
      if (!planned.ok) planned.reason = "target is not navigable (too shallow, unknown, forbidden or within the safety distance)";
    } else if (algorithm_ == Algorithm::Particle) {
      ParticlePlannerSettings settings = particle_;
      settings.seed = particle_.seed + i;
      // Principle 3: between samples the vehicle can turn no more than its turn rate allows
      // over the time one planning step takes at the leg's cruising speed.
      const double step = settings.step_m > 0 ? settings.step_m : 3 * grid.cell();
      const double seconds = step / std::max(leg.parameters.cruising_speed_m_s, 0.1);
      settings.turn_limit_rad = std::clamp(limits_.maximum_turn_rate_deg_s * std::numbers::pi / 180 * seconds, 0.2, std::numbers::pi / 2);
      planned = planParticles(grid, from, to, settings);
    } else {
      planned = planThetaStar(grid, from, to);
    }
    if (!planned.ok) {
      result.reason = where + ": " + (grid.blocked(to) ? whyBlocked(to, constraints) : planned.reason);
      if (!obstacles_.empty())
        result.reason += " (the chart with the Chart Room's " + std::to_string(obstacles_.size()) + " obstacles)";
      return result;
    }
    // Depth changes linearly with distance along the leg (the vehicle's pitch limits the rate).
    // An altitude leg's z is the chart's depth less the altitude, for display: the Path_Executor
    // holds the altitude it measures.
    const double total = pathLength(planned.points);
    double run = 0, z = from_z;
    for (std::size_t k = 1; k < planned.points.size(); ++k) {
      run += std::hypot(planned.points[k].x - planned.points[k - 1].x, planned.points[k].y - planned.points[k - 1].y);
      const double fraction = total > 0 ? run / total : 1.0;
      const bool end = k + 1 == planned.points.size();
      z = leg.altitude_m ? chartZ(planned.points[k], *leg.altitude_m, leg.parameters.maximum_depth_m)
                         : (end ? leg.z : from_z + (leg.z - from_z) * fraction);
      addWaypoint(result.path, planned.points[k].x, planned.points[k].y, z, static_cast<int>(i), end);
    }
    result.length_m += total;
    from = to;
    from_z = z;
  }
  result.ok = true;
  return result;
}

}  // namespace starfish
