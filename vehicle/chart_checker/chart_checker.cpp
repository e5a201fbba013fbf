#include "chart_checker.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/attitude.hpp"
#include "common/numbers.hpp"

namespace starfish {
namespace {

constexpr std::size_t kMostThreats = 16;  // more than a path can sensibly be flown round at once
constexpr double kSoftEdgeRad = 3 * std::numbers::pi / 180;  // a fan's lower edge is trusted this far inside it
constexpr double kSoftEdgeM = 0.5;
constexpr double kBeyondCentreM = 1.0;  // a sweep must be clear this far past the obstacle's centre
constexpr double kMiddleShare = 0.5;     // of an obstacle's angular width, the part a sweep must cover
constexpr double kWidestMarkM = 10;      // across one report's returns, one mark at most

struct Echo {
  Eigen::Vector2d xy;
  double range, beam_angle, z_bottom, z_top;
};

// The disc round `points`: about the two farthest apart, grown until it holds every one.
std::pair<Eigen::Vector2d, double> enclosingDisc(const std::vector<Echo>& points) {
  std::size_t a = 0, b = 0;
  double widest = -1;
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i; j < points.size(); ++j)
      if (const double d = (points[i].xy - points[j].xy).norm(); d > widest) widest = d, a = i, b = j;
  const Eigen::Vector2d centre = (points[a].xy + points[b].xy) / 2;
  double radius = 0;
  for (const Echo& p : points) radius = std::max(radius, (p.xy - centre).norm());
  return {centre, radius};
}

}  // namespace

InflatedObstacle inflateMarked(const MarkedObstacle& o, double safety_distance, const Eigen::Vector2d& axis) {
  const Eigen::Vector2d along = axis.norm() > 1e-9 ? axis.normalized() : Eigen::Vector2d(1, 0);
  const Eigen::Vector2d across(-along.y(), along.x());
  const double half = o.radius + safety_distance;
  const Eigen::Vector2d a = o.centre - half * along, b = o.centre + half * along;
  // Listed round the square, as inflate() lists a face's rectangle.
  return {{a - half * across, b - half * across, b + half * across, a + half * across},
          o.top_z + safety_distance,
          o.bottom_z};
}

// A degree in steady flight; while the pitch changes, the navigation's may lag the scan by up to a
// scan period.
double ChartChecker::pitchUncertainty(const obstacle_report_t& r) const {
  return kPitchUncertaintyRad + std::abs(r.sonar_pitch_rad - last_pitch_rad_);
}

void ChartChecker::onScan(const sonar_scan_t& scan) {
  scans_.push_back(scan);
  while (scans_.size() > static_cast<std::size_t>(settings_.scans_kept)) scans_.pop_front();
}

bool ChartChecker::onReport(const obstacle_report_t& report) {
  if (report.blind) return false;
  const auto scan = std::ranges::find(scans_, report.utime, &sonar_scan_t::utime);
  if (scan == scans_.end() || !scan->valid) return false;
  bool changed = lowerBoundsSweptOver(report, *scan);
  for (const MarkedObstacle& o : unexplainedClusters(report, *scan)) changed = room_.mark(o) || changed;
  last_pitch_rad_ = report.sonar_pitch_rad;
  return changed;
}

// Returns on neighbouring beams that lie together, less those the charted seabed explains.
std::vector<MarkedObstacle> ChartChecker::unexplainedClusters(const obstacle_report_t& r, const sonar_scan_t& scan) const {
  const Eigen::Vector3d origin(r.sonar_x_m, r.sonar_y_m, r.sonar_z_m);
  const double unexplained_beyond = 3 * settings_.range_noise_m + room_.chart().cell() + 1;
  const double pitch_uncertainty = pitchUncertainty(r);
  std::vector<Echo> echoes;
  for (int i = 0; i < r.count; ++i) {
    const Eigen::Vector3d to = Eigen::Vector3d(r.x_m[i], r.y_m[i], r.z_m[i]) - origin;
    BeamReturn beam{origin, std::atan2(to.y(), to.x()), std::atan2(to.z(), to.head<2>().norm()), r.beam_height_rad,
                    r.range_m[i]};
    if (room_.explainedByChart(beam, r.range_m[i] + unexplained_beyond, settings_.range_noise_m, pitch_uncertainty)) continue;
    echoes.push_back({{r.x_m[i], r.y_m[i]}, r.range_m[i], r.beam_angle_rad[i], r.z_beam_bottom_m[i], r.z_beam_top_m[i]});
  }
  std::ranges::sort(echoes, {}, &Echo::beam_angle);
  std::vector<MarkedObstacle> marks;
  std::vector<Echo> cluster;
  const auto close = [&] {
    if (cluster.empty()) return;
    auto [centre, radius] = enclosingDisc(cluster);
    MarkedObstacle o{centre, 0, -1e9, 0, -1e9};
    double blur = 0;
    for (const Echo& e : cluster) {
      o.top_z = std::max(o.top_z, e.z_top);
      o.seen_top_z = std::max(o.seen_top_z, e.z_bottom);
      blur = std::max(blur, e.range * scan.beam_width_rad / 2 + 3 * settings_.range_noise_m);
    }
    o.radius = radius + blur;  // an echo is anywhere across its beam's width
    const double seabed = room_.chart().depthAt(centre.x(), centre.y());
    o.bottom_z = std::isfinite(seabed) ? std::min(-seabed, o.seen_top_z) : o.seen_top_z - o.radius;
    marks.push_back(o);
    cluster.clear();
  };
  for (const Echo& e : echoes) {
    if (!cluster.empty()) {
      const Echo& last = cluster.back();
      const double gap = settings_.cluster_gap_m + std::max(e.range, last.range) * scan.beam_width_rad;
      // A wall is a chain of discs no wider than kWidestMarkM, not one circle over its span.
      if ((e.xy - last.xy).norm() > gap || (e.xy - cluster.front().xy).norm() > kWidestMarkM) close();
    }
    cluster.push_back(e);
  }
  close();
  return marks;
}

// A marked obstacle whose middle (the central half of its width as the sonar sees it) is inside the
// sonar's sector, with every beam across that middle clear over its whole height to beyond its
// centre (an echo further on comes from its top, seen from above, or from beyond it; an echo from its
// face would be nearer), stood lower than those beams' lower edges: its top is below the highest of
// them over its near side (docs/obstacles.md, The top of an obstacle). Its flanks are not asked for:
// the disc is grown by each echo's beam width, and a vehicle stopped to rise drifts in heading.
bool ChartChecker::lowerBoundsSweptOver(const obstacle_report_t& r, const sonar_scan_t& scan) {
  if (scan.beam_count == 0) return false;
  const Eigen::Vector2d sonar(r.sonar_x_m, r.sonar_y_m);
  const double half_width = scan.beam_width_rad / 2, half_height = scan.beam_height_rad / 2;
  const double pitch_uncertainty = pitchUncertainty(r);
  const double sector_lo = scan.beam_angle_rad.front() - half_width, sector_hi = scan.beam_angle_rad.back() + half_width;
  bool changed = false;
  for (std::size_t k = 0; k < room_.obstacles().size(); ++k) {
    const MarkedObstacle& o = room_.obstacles()[k];
    const Eigen::Vector2d to = o.centre - sonar;
    const double distance = to.norm();
    if (distance <= o.radius) continue;
    const double bearing = wrapAngle(std::atan2(to.y(), to.x()) - r.sonar_heading_rad);
    const double half_extent = kMiddleShare * std::asin(o.radius / distance);
    if (bearing - half_extent < sector_lo || bearing + half_extent > sector_hi) continue;
    bool swept_clear = true;
    double highest_edge = -1e9;
    for (int b = 0; b < scan.beam_count && swept_clear; ++b) {
      const double angle = scan.beam_angle_rad[b];
      if (angle + half_width < bearing - half_extent || angle - half_width > bearing + half_extent) continue;
      // The lower edge is taken as high as the pitch's uncertainty allows, and softened (a real
      // fan's edge is its -3 dB contour, not a line; the simulator samples the fan every 5 deg).
      const double axis_elevation = std::asin(std::sin(r.sonar_pitch_rad + pitch_uncertainty) * std::cos(angle));
      const double near_side = distance - o.radius;
      swept_clear = scan.range_m[b] > distance / std::cos(std::abs(axis_elevation) + half_height) + kBeyondCentreM;
      highest_edge = std::max(highest_edge, r.sonar_z_m + near_side * std::tan(axis_elevation - half_height + kSoftEdgeRad) +
                                                kSoftEdgeM);
    }
    if (swept_clear && highest_edge > -1e9) changed = room_.lowerTop(k, highest_edge) || changed;
  }
  return changed;
}

chart_room_t ChartChecker::layer(TimeUs now, int revision) const {
  chart_room_t m{};
  m.utime = now;
  m.revision = revision;
  for (const MarkedObstacle& o : room_.obstacles()) {
    m.x_m.push_back(o.centre.x());
    m.y_m.push_back(o.centre.y());
    m.radius_m.push_back(o.radius);
    m.top_z_m.push_back(o.top_z);
    m.bottom_z_m.push_back(o.bottom_z);
  }
  m.count = static_cast<std::int16_t>(m.x_m.size());
  return m;
}

obstacle_threat_t ChartChecker::threats(const PathPoints& path, int first_waypoint, const mission_path_t& mission_path,
                                        const mission_tasks_t& tasks) const {
  const auto safetyOn = [&](std::size_t segment) {
    const int waypoint = std::clamp(first_waypoint + static_cast<int>(segment), 0, mission_path.count - 1);
    const int leg = mission_path.count > 0 ? mission_path.leg[waypoint] : 0;
    for (const mission_task_t& t : tasks.tasks)
      if (t.leg == leg) return t.safety_distance_m;
    return 0.0;
  };
  struct Found {
    double along;
    const MarkedObstacle* obstacle;
    Collision hit;
    double safety;
  };
  std::vector<Found> found;
  for (const MarkedObstacle& o : room_.obstacles()) {
    double along = 0;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      const PathPoints segment{path[i], path[i + 1]};
      const double safety = safetyOn(i);
      const Eigen::Vector2d axis = (path[i + 1] - path[i]).head<2>();
      if (auto hit = firstCollision(segment, inflateMarked(o, safety, axis))) {
        found.push_back({along + (hit->entry - path[i]).head<2>().norm(), &o, Collision{i, hit->entry}, safety});
        break;
      }
      along += axis.norm();
    }
  }
  std::ranges::sort(found, {}, &Found::along);
  if (found.size() > kMostThreats) found.resize(kMostThreats);
  obstacle_threat_t m{};
  for (const Found& f : found) {
    m.x_m.push_back(f.obstacle->centre.x());
    m.y_m.push_back(f.obstacle->centre.y());
    m.radius_m.push_back(f.obstacle->radius);
    m.top_z_m.push_back(f.obstacle->top_z);
    m.bottom_z_m.push_back(f.obstacle->bottom_z);
    m.safety_distance_m.push_back(f.safety);
    m.segment.push_back(first_waypoint + static_cast<int>(f.hit.segment));
    m.entry_x_m.push_back(f.hit.entry.x());
    m.entry_y_m.push_back(f.hit.entry.y());
    m.entry_z_m.push_back(f.hit.entry.z());
  }
  m.count = static_cast<std::int16_t>(m.x_m.size());
  m.path_revision = mission_path.revision;
  return m;
}

}  // namespace starfish
