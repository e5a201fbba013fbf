#pragma once
#include <Eigen/Core>
#include <optional>
#include <random>
#include <vector>

#include "common/chart.hpp"

namespace starfish::sim {

// A vertical cylinder standing on the seabed that the chart does not know.
struct Obstacle {
  double x = 0, y = 0;  // centre, local north/east, metres
  double radius = 1;    // metres
  double height = 1;    // above the seabed at its centre, metres
};

// A small object lying on the seabed that the side-scan sonar can find (`starfish sim --target`).
struct SeabedTarget {
  double x = 0, y = 0;  // local north/east, metres
};

// Uniform sea current, optionally varying slowly as a first-order Gauss-Markov process.
struct CurrentSettings {
  double speed_m_s = 0;
  double bearing_deg = 0;     // direction the water flows towards, clockwise from north
  double variation_m_s = 0;   // standard deviation of the slow variation of each component
  double time_constant_s = 600;
};

class SeaCurrent {
 public:
  SeaCurrent(CurrentSettings settings, std::uint64_t seed);
  void step(double dt);
  Eigen::Vector2d velocity() const;  // north, east, m/s

 private:
  CurrentSettings settings_;
  Eigen::Vector2d mean_, deviation_ = Eigen::Vector2d::Zero();
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

// What a ray hits first: the seabed, an obstacle or the sea surface.
struct RayHit {
  enum class Target { Seabed, Obstacle, Surface };
  double range;
  Target target;
};

// Seabed (from the chart), obstacles and the surface. Frame x north, y east, z up.
class Environment {
 public:
  Environment(Chart chart, std::vector<Obstacle> obstacles, std::vector<SeabedTarget> targets = {});
  std::optional<RayHit> castRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max_range) const;
  // Seabed depth for the simulation: no-data cells are treated as the chart's deepest water.
  double seabedDepth(double x, double y) const;
  // Smallest distance from a point to any obstacle surface (metres; large when there are none).
  double obstacleDistance(const Eigen::Vector3d& point) const;
  double obstacleDistance(const Obstacle& obstacle, const Eigen::Vector3d& point) const;  // to that one
  const Chart& chart() const { return chart_; }
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }
  const std::vector<SeabedTarget>& targets() const { return targets_; }
  double obstacleBase(const Obstacle& o) const { return -seabedDepth(o.x, o.y); }

 private:
  Chart chart_;
  std::vector<Obstacle> obstacles_;
  std::vector<SeabedTarget> targets_;
};

}  // namespace starfish::sim
