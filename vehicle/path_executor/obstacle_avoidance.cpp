#include "obstacle_avoidance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "common/numbers.hpp"

namespace starfish {
namespace {

constexpr double kMostDeviationRad = 0.75 * std::numbers::pi;  // a way round that turns back further is no way round
constexpr double kOtherSideShare = 1.5;  // the side away from the obstacle is kept unless this much longer
constexpr std::size_t kLargestGroup = 32;
constexpr double kRisenM = 0.5;    // within this of the ceiling, a stopped climb goes on ahead
constexpr double kBrakingM = 10.0;  // the hull's way after stopping from the top speed (measured 9-14 m)

double bearingOf(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }
Eigen::Vector2d starboardOf(const Eigen::Vector2d& direction) { return {-direction.y(), direction.x()}; }

std::string where(const Eigen::Vector2d& p) { return "x=" + formatRounded(p.x(), 1) + " y=" + formatRounded(p.y(), 1); }

}  // namespace

bool segmentMeetsDisc(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& centre, double radius) {
  const Eigen::Vector2d d = b - a;
  const double length2 = d.squaredNorm();
  const double t = length2 > 1e-12 ? std::clamp((centre - a).dot(d) / length2, 0.0, 1.0) : 0.0;
  return (a + t * d - centre).norm() < radius;
}

ObstacleAvoidance::Order ObstacleAvoidance::Order::steerTo(const Eigen::Vector2d& point) {
  Order o;
  o.kind = Kind::SteerTo;
  o.steer_to = point;
  return o;
}
ObstacleAvoidance::Order ObstacleAvoidance::Order::holdAbove(double depth_ceiling, bool stop_to_rise) {
  Order o;
  o.kind = Kind::HoldAbove;
  o.depth_ceiling = depth_ceiling;
  o.stop_to_rise = stop_to_rise;
  return o;
}
ObstacleAvoidance::Order ObstacleAvoidance::Order::replan(std::string reason) {
  Order o;
  o.kind = Kind::Replan;
  o.reason = std::move(reason);
  return o;
}
ObstacleAvoidance::Order ObstacleAvoidance::Order::blocked(std::string reason) {
  Order o;
  o.kind = Kind::Blocked;
  o.reason = std::move(reason);
  return o;
}

std::vector<std::string> ObstacleAvoidance::takeNotes() { return std::exchange(notes_, {}); }

ObstacleAvoidance::Order ObstacleAvoidance::guide(const Situation& s) {
  if (active_) {
    const Disc& seed = active_->group.front();
    active_->group = groupAround({seed.centre, seed.radius - active_->safety - settings_.margin_m, seed.top_z},
                                 active_->safety, s);
    if (!passed(s, *active_)) return active_->mode == Mode::Depth ? goRound(s) : goOver(s);
    notes_.push_back("obstacle at " + where(active_->group.front().centre) + " passed; back on the path");
    active_.reset();
  }
  if (auto order = begin(s)) return *order;
  return {};
}

// The nearest threat within reach starts a manoeuvre, with every known obstacle too close to it
// to pass between.
std::optional<ObstacleAvoidance::Order> ObstacleAvoidance::begin(const Situation& s) {
  if (!s.threats) return std::nullopt;
  for (const Threat& threat : *s.threats) {
    if ((threat.entry - s.position).norm() > settings_.react_within_m) continue;
    Manoeuvre m{s.mode, groupAround(threat.obstacle, threat.safety_distance, s), 0, threat.safety_distance};
    // Abeam of it already, inside its SafetyDistance square but clear: nothing to begin.
    if (passed(s, m)) continue;
    const Eigen::Vector2d track = (s.segment_to - s.segment_from).normalized();
    const double offset = (threat.obstacle.centre - s.segment_from).dot(starboardOf(track));
    if (s.mode == Mode::Altitude) {
      ++manoeuvres_;
      active_ = m;
      notes_.push_back("avoiding obstacle at " + where(threat.obstacle.centre) + " (altitude mode): going over its top, " +
                       "at most " + formatRounded(-threat.obstacle.top_z, 1) + " m deep");
      return goOver(s);
    }
    // Thesis 3.5.3: round it on the side away from where it lies, unless that way is far longer.
    const int away = offset > 0 ? -1 : +1;
    const double away_length = detourLength(s, m.group, away), other_length = detourLength(s, m.group, -away);
    m.side = away_length <= kOtherSideShare * other_length ? away : -away;
    const double length = std::min(away_length, other_length);
    if (length > settings_.detour_limit_m)
      return Order::replan("the way round the obstacle at " + where(threat.obstacle.centre) + " is about " +
                           formatRounded(length, 0) + " m, over the " + formatNumber(settings_.detour_limit_m) + " m limit");
    ++manoeuvres_;
    active_ = m;
    notes_.push_back("avoiding obstacle at " + where(threat.obstacle.centre) + " (depth mode): passing it to " +
                     (m.side > 0 ? "starboard" : "port") + ", about " + formatRounded(length, 0) + " m round");
    return goRound(s);
  }
  return std::nullopt;
}

// The seed obstacle (as the Chart Room now has it: the known one whose centre lies within it),
// inflated by SafetyDistance and the margin, with every known obstacle that, inflated alike,
// overlaps it or one already in the group.
std::vector<ObstacleAvoidance::Disc> ObstacleAvoidance::groupAround(const KnownObstacle& seed, double safety,
                                                                    const Situation& s) const {
  const double grow = safety + settings_.margin_m;
  std::vector<Disc> group{{seed.centre, seed.radius + grow, seed.top_z}};
  if (!s.known) return group;
  std::vector<bool> taken(s.known->size(), false);
  double nearest = std::max(seed.radius, 1.0);
  for (std::size_t k = 0; k < s.known->size(); ++k) {
    const KnownObstacle& o = (*s.known)[k];
    if (const double d = (o.centre - seed.centre).norm(); d < nearest) {
      nearest = d;
      group.front() = {o.centre, o.radius + grow, o.top_z};
      std::fill(taken.begin(), taken.end(), false);
      taken[k] = true;
    }
  }
  for (bool added = true; added && group.size() < kLargestGroup;) {
    added = false;
    for (std::size_t k = 0; k < s.known->size(); ++k) {
      if (taken[k]) continue;
      const Disc candidate{(*s.known)[k].centre, (*s.known)[k].radius + grow, (*s.known)[k].top_z};
      if (std::ranges::none_of(group, [&](const Disc& d) {
            return (d.centre - candidate.centre).norm() < d.radius + candidate.radius;
          }))
        continue;
      taken[k] = added = true;
      group.push_back(candidate);
    }
  }
  return group;
}

// The bearing that grazes every disc of the group on `side`, or none when that turns back.
std::optional<double> ObstacleAvoidance::tangentBearing(const Situation& s, const std::vector<Disc>& group,
                                                        int side) const {
  const double track = bearingOf(s.segment_to - s.segment_from);
  double extreme = 0;  // relative to the track, towards `side`
  for (const Disc& d : group) {
    const Eigen::Vector2d to = d.centre - s.position;
    const double distance = to.norm();
    // Inside the disc, head out across it; outside, along the tangent.
    const double off = distance > d.radius
                           ? std::asin(d.radius / distance)
                           : std::numbers::pi / 2 + std::numbers::pi / 4 * (1 - distance / d.radius);
    const double relative = side * wrapAngle(bearingOf(to) + side * off - track);
    if (distance - d.radius < 2 * settings_.lookahead_m || distance <= d.radius) extreme = std::max(extreme, relative);
  }
  if (extreme > kMostDeviationRad) return std::nullopt;
  return track + side * extreme;
}

// Going round on `side`: out to the group's far edge across the track and back, plus its length along it.
double ObstacleAvoidance::detourLength(const Situation& s, const std::vector<Disc>& group, int side) const {
  const Eigen::Vector2d track = (s.segment_to - s.segment_from).normalized(), across = starboardOf(track);
  double out = 0, first = 1e18, last = -1e18;
  for (const Disc& d : group) {
    const Eigen::Vector2d rel = d.centre - s.segment_from;
    out = std::max(out, side * rel.dot(across) + d.radius);
    first = std::min(first, rel.dot(track) - d.radius);
    last = std::max(last, rel.dot(track) + d.radius);
  }
  return 2 * out + (last - first);
}

ObstacleAvoidance::Order ObstacleAvoidance::goRound(const Situation& s) {
  // The group grows as the sonar sees more of it: a way round that has become too long is replanned.
  if (const double length = detourLength(s, active_->group, active_->side); length > settings_.detour_limit_m) {
    const std::string reason = "the way round the obstacles at " + where(active_->group.front().centre) +
                               " has grown to about " + formatRounded(length, 0) + " m, over the " +
                               formatNumber(settings_.detour_limit_m) + " m limit";
    active_.reset();
    return Order::replan(reason);
  }
  std::optional<double> bearing = tangentBearing(s, active_->group, active_->side);
  if (!bearing && !active_->side_changed) {
    active_->side = -active_->side;
    active_->side_changed = true;
    notes_.push_back("no way round to " + std::string(active_->side > 0 ? "port" : "starboard") +
                     " of the obstacle at " + where(active_->group.front().centre) + ": trying " +
                     (active_->side > 0 ? "starboard" : "port"));
    bearing = tangentBearing(s, active_->group, active_->side);
  }
  if (!bearing) {
    const std::string reason = "no way round the obstacle at " + where(active_->group.front().centre) + " on either side";
    active_.reset();
    return Order::replan(reason);
  }
  return Order::steerTo(s.position + 50 * Eigen::Vector2d(std::cos(*bearing), std::sin(*bearing)));
}

// Altitude mode: hold the xy course and keep SafetyDistance (at least MinimumAltitude) above the
// obstacle's top bound; refuse where that would bring the vehicle within 1 m of the surface.
ObstacleAvoidance::Order ObstacleAvoidance::goOver(const Situation& s) {
  double top = -1e18, nearest_edge = 1e18;
  for (const Disc& d : active_->group) {
    top = std::max(top, d.top_z);
    nearest_edge = std::min(nearest_edge, (d.centre - s.position).norm() - (d.radius - settings_.margin_m));
  }
  const double clearance = std::max(active_->safety, s.minimum_altitude);
  const double ceiling = -top - clearance;
  const std::string obstacle = "the obstacle at " + where(active_->group.front().centre);
  // The top bound falls once a fan sweeps over the obstacle: only risen as far as allowed, and still
  // without room over it, is going over given up.
  const bool risen_to_limit = s.depth <= settings_.surface_clearance_m + kRisenM;
  if (ceiling < settings_.surface_clearance_m && nearest_edge < settings_.decide_within_m && risen_to_limit) {
    const std::string reason = "cannot go over " + obstacle + ": its top may be " + formatRounded(std::max(-top, 0.0), 1) +
                               " m deep, and " + formatNumber(clearance) + " m above it is within " +
                               formatNumber(settings_.surface_clearance_m) + " m of the surface";
    return Order::blocked(reason);
  }
  // Inside its SafetyDistance and still too deep: going over has failed.
  const double rise = s.depth - std::max(ceiling, settings_.surface_clearance_m);
  if (nearest_edge <= 0 && rise > 1)
    return Order::blocked("could not climb over " + obstacle + ": " + formatRounded(rise, 1) + " m too deep at its SafetyDistance");
  // Climbing on ahead brings the fans near enough to sweep over the obstacle's top; near it and
  // still too deep, the vehicle stops over the ground and rises on its buoyancy while the fans,
  // rising with it, sweep over the obstacle and lower its top bound.
  if (nearest_edge < settings_.decide_within_m + kBrakingM && rise > kRisenM) active_->rising = true;
  if (rise <= kRisenM) active_->rising = false;
  return Order::holdAbove(std::max(ceiling, settings_.surface_clearance_m), active_->rising);
}

// Depth mode: abeam of every obstacle of the group, with the line to the path's aim point clear
// of them (SafetyDistance, without the margin: the hysteresis that keeps it from swinging back).
// Altitude mode: beyond the far side of every one.
bool ObstacleAvoidance::passed(const Situation& s, const Manoeuvre& m) const {
  const Eigen::Vector2d track = (s.segment_to - s.segment_from).normalized();
  const double length = (s.segment_to - s.segment_from).norm();
  const double along = std::clamp((s.position - s.segment_from).dot(track), 0.0, length);
  const Eigen::Vector2d aim = s.segment_from + track * std::min(length, along + settings_.lookahead_m);
  for (const Disc& d : m.group) {
    const double beyond = (s.position - d.centre).dot(track);
    if (m.mode == Mode::Altitude) {
      if (beyond < d.radius) return false;
    } else if (beyond < 0 || segmentMeetsDisc(s.position, aim, d.centre, d.radius - settings_.margin_m)) {
      return false;
    }
  }
  return true;
}

}  // namespace starfish
