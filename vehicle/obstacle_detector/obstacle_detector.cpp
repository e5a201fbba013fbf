#include "obstacle_detector.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <utility>

#include "common/attitude.hpp"

namespace starfish {
namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The sines and cosines of a ray's beam angle and of its elevation above the beam's axis.
struct RayAngles {
  double cos_beam, sin_beam, cos_elevation, sin_elevation;
};

// The local (north, east, down) direction of the ray at those angles.
Eigen::Vector3d rayDirection(const Eigen::Matrix3d& body_to_ned, const RayAngles& a) {
  const Eigen::Vector3d body(a.cos_elevation * a.cos_beam, a.cos_elevation * a.sin_beam, -a.sin_elevation);
  return body_to_ned * body;
}

// What the beams of one scan share: the pose's rotation, the fan's edges and the seabed's rise.
// Working them out once a scan instead of once a beam was most of the detector's time.
struct ScanGeometry {
  Eigen::Matrix3d body_to_ned;
  double cos_top, sin_top, cos_bottom, sin_bottom;  // of the upper and lower edges' elevations
  double rise, cos_rise;                            // atan(seabed slope)
  ScanGeometry(const SonarPose& p, double beam_height_rad, double seabed_slope)
      : body_to_ned(bodyToNed(p.heading_rad, p.pitch_rad, p.roll_rad)),
        cos_top(std::cos(beam_height_rad / 2)),
        sin_top(std::sin(beam_height_rad / 2)),
        cos_bottom(std::cos(-beam_height_rad / 2)),
        sin_bottom(std::sin(-beam_height_rad / 2)),
        rise(std::atan(seabed_slope)),
        cos_rise(std::cos(rise)) {}
  Eigen::Vector3d edge(const BeamAngle& beam, bool top) const {
    return rayDirection(body_to_ned, top ? RayAngles{beam.cos, beam.sin, cos_top, sin_top}
                                         : RayAngles{beam.cos, beam.sin, cos_bottom, sin_bottom});
  }
};

// The angle of a ray above the horizontal.
double elevationOf(const Eigen::Vector3d& ned) { return std::asin(std::clamp(-ned.z(), -1.0, 1.0)); }

// Length along a ray rising (or falling) at `angle` to a boundary `distance` above (or below).
double lengthTo(double distance, double angle) { return angle > 0 ? std::max(distance, 0.0) / std::sin(angle) : kInfinity; }

double horizontalDistance(const LocatedEcho& a, const LocatedEcho& b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }
}  // namespace

SonarPose sonarPose(const nav_state_t& nav, double forward_m) {
  SonarPose p{nav.position_m[0], nav.position_m[1], nav.position_m[2], nav.heading_rad, nav.pitch_rad,
              nav.roll_rad,      nav.depth_m,       nav.altitude_m};
  const Eigen::Vector3d offset = bodyToNed(p.heading_rad, p.pitch_rad, p.roll_rad) * Eigen::Vector3d(forward_m, 0, 0);
  p.x_m += offset.x();
  p.y_m += offset.y();
  p.z_m -= offset.z();
  p.depth_m += offset.z();
  p.altitude_m -= offset.z();
  return p;
}

namespace {
EchoLimits echoLimitsOf(const SonarPose& pose, const ScanGeometry& g, const BeamAngle& beam, double margin_m) {
  // Eqs. 3.5.1 and 3.5.2, s = 17.5 deg + pitch and b = 17.5 deg - pitch on the axis beam at no roll
  // (the thesis's pitch is nose down positive), here for any beam, pitch and roll: the edges' angles.
  const double s = elevationOf(g.edge(beam, true));
  const double b = -elevationOf(g.edge(beam, false));
  // Eq. 3.5.4; eq. 3.5.5 for a seabed that may rise ahead at `seabed_slope` (0 is the thesis's flat
  // seabed): the lower edge meets it where r sin b = altitude - slope r cos b. The altitude is
  // already AUV_Altitude (eq. 3.5.3, in the Navigator).
  return {lengthTo(pose.depth_m - margin_m, s), lengthTo(pose.altitude_m - margin_m, b + g.rise) * g.cos_rise};
}

LocatedEcho locateEchoOf(const SonarPose& pose, const ScanGeometry& g, const BeamAngle& beam, double range_m) {
  const Eigen::Vector3d axis = rayDirection(g.body_to_ned, RayAngles{beam.cos, beam.sin, 1, 0});  // elevation 0
  const double w = std::atan2(axis.y(), axis.x());  // W, the beam's bearing in the local frame
  const double q = std::asin(std::clamp(axis.z(), -1.0, 1.0));  // Q, below the horizontal
  const auto edgeHeight = [&](bool top) {
    return pose.z_m + range_m * std::sin(elevationOf(g.edge(beam, top)));
  };
  // Eq. 3.5.6, with z up: Q below the datum lowers the point.
  return {pose.x_m + range_m * std::cos(w) * std::cos(q),
          pose.y_m + range_m * std::sin(w) * std::cos(q),
          pose.z_m - range_m * std::sin(q),
          edgeHeight(false),
          edgeHeight(true),
          range_m,
          beam.rad};
}
}  // namespace

EchoLimits echoLimits(const SonarPose& pose, double beam_angle_rad, double beam_height_rad, double margin_m,
                      double seabed_slope) {
  return echoLimitsOf(pose, ScanGeometry(pose, beam_height_rad, seabed_slope), BeamAngle(beam_angle_rad), margin_m);
}

LocatedEcho locateEcho(const SonarPose& pose, double beam_angle_rad, double beam_height_rad, double range_m) {
  return locateEchoOf(pose, ScanGeometry(pose, beam_height_rad, 0), BeamAngle(beam_angle_rad), range_m);
}

double ObstacleDetector::positionTolerance(double range_m, double beam_width_rad) const {
  return 3 * settings_.range_noise_m + range_m * beam_width_rad;
}

std::optional<std::string> ObstacleDetector::scanBlindness(const sonar_scan_t& scan) const {
  if (!scan.valid) return "sonar invalid";
  if (!nav_ || scan.utime - nav_->utime > settings_.stale_after) return "no navigation";
  if (!std::isfinite(nav_->altitude_m)) return "no altimeter lock";
  if (!std::isfinite(nav_->depth_m)) return "no depth";
  return std::nullopt;
}

ObstacleDetector::ScanReturns ObstacleDetector::nearReturns(const sonar_scan_t& scan, const SonarPose& pose) {
  ScanReturns kept{{}, scan.max_range_m};
  // The pitch is known to a degree, and to less while it changes: the navigation's pitch may lag
  // the scan by up to a scan period. The surface and seabed are taken at the nearer of both tilts.
  const double pitch_uncertainty = kPitchUncertaintyRad + pitch_change_rad_;
  SonarPose up = pose, down = pose;
  up.pitch_rad += pitch_uncertainty;
  down.pitch_rad -= pitch_uncertainty;
  const ScanGeometry geometry(pose, scan.beam_height_rad, settings_.seabed_slope);
  const ScanGeometry tilted_up(up, scan.beam_height_rad, settings_.seabed_slope);
  const ScanGeometry tilted_down(down, scan.beam_height_rad, settings_.seabed_slope);
  beams_.resize(static_cast<std::size_t>(std::max<int>(scan.beam_count, 0)), BeamAngle(kNaN));
  for (int i = 0; i < scan.beam_count; ++i) {
    BeamAngle& beam = beams_[static_cast<std::size_t>(i)];
    if (!(beam.rad == scan.beam_angle_rad[i])) beam = BeamAngle(scan.beam_angle_rad[i]);
    const EchoLimits a = echoLimitsOf(up, tilted_up, beam, settings_.boundary_margin_m);
    const EchoLimits b = echoLimitsOf(down, tilted_down, beam, settings_.boundary_margin_m);
    const double reach = std::min({a.surface_length_m, a.seabed_length_m, b.surface_length_m, b.seabed_length_m});
    kept.reach_m = std::min(kept.reach_m, reach);
    // Thesis 3.5.1: a return shorter than both S_Length and B_Length is an object, not a boundary.
    const double range = scan.range_m[i];
    if (range < scan.max_range_m && range < reach)
      kept.echoes.push_back(locateEchoOf(pose, geometry, beam, range));
  }
  return kept;
}

void ObstacleDetector::onScan(const sonar_scan_t& scan) {
  const bool after_silence = last_scan_ >= 0 && scan.utime - last_scan_ > settings_.stale_after;
  last_scan_ = scan.utime;
  scan_blindness_ = scanBlindness(scan);
  if (scan_blindness_ || after_silence) tracks_.clear();  // either breaks every run of consecutive scans
  if (scan_blindness_) return;
  const std::optional<double> previous_pitch = after_silence || !seen_before_ ? std::nullopt : std::optional(pose_.pitch_rad);
  pose_ = sonarPose(*nav_, settings_.sonar_forward_m);
  seen_before_ = true;
  pitch_change_rad_ = previous_pitch ? std::abs(pose_.pitch_rad - *previous_pitch) : 0.0;
  beam_height_rad_ = scan.beam_height_rad;
  const ScanReturns kept = nearReturns(scan, pose_);
  reach_m_ = kept.reach_m;
  track(kept.echoes, scan.beam_width_rad);
}

void ObstacleDetector::track(const std::vector<LocatedEcho>& echoes, double beam_width_rad) {
  for (Track& t : tracks_) t.seen_this_scan = false;
  for (const LocatedEcho& echo : echoes) {
    const double tolerance = positionTolerance(echo.range_m, beam_width_rad);
    Track* nearest = nullptr;
    for (Track& t : tracks_) {
      const double d = horizontalDistance(t.last, echo);
      if (!t.seen_this_scan && d <= tolerance && (!nearest || d < horizontalDistance(nearest->last, echo))) nearest = &t;
    }
    Track& t = nearest ? *nearest : tracks_.emplace_back();
    t.last = echo;
    t.seen_this_scan = true;
    ++t.consecutive_scans;
    if (t.consecutive_scans == settings_.persistence_scans && !partOfKnownObstacle(echo)) new_obstacles_.push_back(echo);
  }
  // A return missing from one scan is no longer persistent: its run starts again.
  std::erase_if(tracks_, [](const Track& t) { return !t.seen_this_scan; });
}

bool ObstacleDetector::partOfKnownObstacle(const LocatedEcho& echo) const {
  const auto near = [&](const LocatedEcho& other) { return horizontalDistance(other, echo) <= settings_.same_obstacle_m; };
  const auto confirmedEarlier = [&](const Track& t) {
    return t.consecutive_scans - (t.seen_this_scan ? 1 : 0) >= settings_.persistence_scans && near(t.last);
  };
  return std::ranges::any_of(new_obstacles_, near) || std::ranges::any_of(tracks_, confirmedEarlier);
}

std::optional<std::string> ObstacleDetector::blindness(TimeUs now) const {
  if (last_scan_ >= 0 && now - last_scan_ > settings_.stale_after) {
    // The bound, not the running time: the reason changes only when the blindness does.
    char text[64];
    std::snprintf(text, sizeof text, "no sonar scan for over %.1f s", toSeconds(settings_.stale_after));
    return text;
  }
  return scan_blindness_;
}

obstacle_report_t ObstacleDetector::report(TimeUs now) const {
  obstacle_report_t r{};
  r.utime = last_scan_ >= 0 ? last_scan_ : now;
  if (const auto why = blindness(now)) {
    r.blind = true;
    r.blind_reason = *why;
    return r;
  }
  r.reach_m = reach_m_;
  r.sonar_x_m = pose_.x_m;
  r.sonar_y_m = pose_.y_m;
  r.sonar_z_m = pose_.z_m;
  r.sonar_heading_rad = pose_.heading_rad;
  r.sonar_pitch_rad = pose_.pitch_rad;
  r.beam_height_rad = beam_height_rad_;
  for (const Track& t : tracks_) {
    if (!confirmed(t)) continue;
    r.x_m.push_back(t.last.x_m);
    r.y_m.push_back(t.last.y_m);
    r.z_m.push_back(t.last.z_m);
    r.z_beam_bottom_m.push_back(t.last.z_beam_bottom_m);
    r.z_beam_top_m.push_back(t.last.z_beam_top_m);
    r.range_m.push_back(t.last.range_m);
    r.beam_angle_rad.push_back(t.last.beam_angle_rad);
  }
  r.count = static_cast<std::int16_t>(r.x_m.size());
  return r;
}

std::string describeObstacle(const LocatedEcho& o) {
  char text[128];
  std::snprintf(text, sizeof text, "obstacle at x=%.1f y=%.1f (range %.1f m, bearing %.0f deg off the bow)", o.x_m,
                o.y_m, o.range_m, o.beam_angle_rad * 180 / std::numbers::pi);
  return text;
}

std::vector<LocatedEcho> ObstacleDetector::takeNewObstacles() { return std::exchange(new_obstacles_, {}); }

}  // namespace starfish
