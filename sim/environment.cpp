#include "environment.hpp"

#include <cmath>
#include <numbers>

namespace starfish::sim {
namespace {

// Ray against a vertical cylinder from z_base to z_top: side wall and top cap.
std::optional<double> rayCylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Obstacle& c, double z_base,
                                  double max_range) {
  const double z_top = z_base + c.height;
  std::optional<double> best;
  const double ox = o.x() - c.x, oy = o.y() - c.y;
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > 1e-12) {
    const double b = 2 * (ox * d.x() + oy * d.y());
    const double k = ox * ox + oy * oy - c.radius * c.radius;
    const double disc = b * b - 4 * a * k;
    if (disc >= 0) {
      const double s = (-b - std::sqrt(disc)) / (2 * a);
      const double z = o.z() + d.z() * s;
      if (s >= 0 && s <= max_range && z >= z_base && z <= z_top) best = s;
      if (k < 0 && o.z() >= z_base && o.z() <= z_top) best = 0.0;  // origin inside the cylinder
    }
  }
  if (std::abs(d.z()) > 1e-12) {
    const double s = (z_top - o.z()) / d.z();
    if (s >= 0 && s <= max_range) {
      const double px = ox + d.x() * s, py = oy + d.y() * s;
      if (px * px + py * py <= c.radius * c.radius && (!best || s < *best)) best = s;
    }
  }
  return best;
}

}  // namespace

SeaCurrent::SeaCurrent(CurrentSettings settings, std::uint64_t seed) : settings_(settings), rng_(seed) {
  const double bearing = settings.bearing_deg * std::numbers::pi / 180;
  mean_ = {settings.speed_m_s * std::cos(bearing), settings.speed_m_s * std::sin(bearing)};
}

void SeaCurrent::step(double dt) {
  if (settings_.variation_m_s <= 0) return;
  const double decay = std::exp(-dt / settings_.time_constant_s);
  const double drive = settings_.variation_m_s * std::sqrt(1 - decay * decay);
  for (int i = 0; i < 2; ++i) deviation_[i] = decay * deviation_[i] + drive * normal_(rng_);
}

Eigen::Vector2d SeaCurrent::velocity() const { return mean_ + deviation_; }

Environment::Environment(Chart chart, std::vector<Obstacle> obstacles, std::vector<SeabedTarget> targets)
    : chart_(std::move(chart)), obstacles_(std::move(obstacles)), targets_(std::move(targets)) {}

double Environment::seabedDepth(double x, double y) const {
  const double d = chart_.depthAt(x, y);
  return std::isfinite(d) ? d : chart_.deepest();
}

std::optional<RayHit> Environment::castRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                           double max_range) const {
  std::optional<RayHit> best;
  auto consider = [&](std::optional<double> range, RayHit::Target target) {
    if (range && (!best || *range < best->range)) best = RayHit{*range, target};
  };
  const double o[3] = {origin.x(), origin.y(), origin.z()};
  const double d[3] = {direction.x(), direction.y(), direction.z()};
  consider(chart_.raySeabed(o, d, max_range), RayHit::Target::Seabed);
  if (direction.z() > 1e-9 && origin.z() < 0) {
    const double s = -origin.z() / direction.z();
    if (s <= max_range) consider(s, RayHit::Target::Surface);
  }
  for (const Obstacle& obstacle : obstacles_)
    consider(rayCylinder(origin, direction, obstacle, obstacleBase(obstacle), best ? best->range : max_range),
             RayHit::Target::Obstacle);
  return best;
}

double Environment::obstacleDistance(const Eigen::Vector3d& p) const {
  double best = 1e9;
  for (const Obstacle& o : obstacles_) best = std::min(best, obstacleDistance(o, p));
  return best;
}

double Environment::obstacleDistance(const Obstacle& o, const Eigen::Vector3d& p) const {
  const double radial = std::hypot(p.x() - o.x, p.y() - o.y) - o.radius;
  const double z_top = obstacleBase(o) + o.height;
  const double above = p.z() - z_top;
  return above > 0 ? (radial > 0 ? std::hypot(radial, above) : above) : std::max(radial, 0.0);
}

}  // namespace starfish::sim
