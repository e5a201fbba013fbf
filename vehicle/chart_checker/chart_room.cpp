#include "chart_room.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace starfish {
namespace {
constexpr int kRaysPerFan = 15;  // rays across the beam's height, as the sonar model samples it
constexpr double kMergeGapM = 1.0;  // marks closer than this are one obstacle
constexpr double kPitchUncertaintyRad = 1 * std::numbers::pi / 180;  // of the navigation's pitch
// A ray grazing the seabed flatter than this is taken at this angle: the tolerance stays finite.
constexpr double kShallowestGrazingRad = 10 * std::numbers::pi / 180;
constexpr double kBoundStepM = 0.05;  // a top bound lowered by less is not news for the bus
}  // namespace

std::optional<ChartRoom::ChartedHit> ChartRoom::chartedHit(const BeamReturn& r, double max_range) const {
  std::optional<ChartedHit> nearest;
  const double origin[3] = {r.origin.x(), r.origin.y(), r.origin.z()};
  for (int k = 0; k < kRaysPerFan; ++k) {
    const double elevation = r.elevation + r.beam_height * (static_cast<double>(k) / (kRaysPerFan - 1) - 0.5);
    const double direction[3] = {std::cos(elevation) * std::cos(r.azimuth), std::cos(elevation) * std::sin(r.azimuth),
                                 std::sin(elevation)};
    const auto hit = chart_.raySeabed(origin, direction, max_range);
    if (!hit || (nearest && *hit >= nearest->range)) continue;
    nearest = ChartedHit{*hit, r.origin + *hit * Eigen::Vector3d(direction[0], direction[1], direction[2]), -elevation};
  }
  return nearest;
}

std::optional<double> ChartRoom::chartedRange(const BeamReturn& r, double max_range) const {
  const auto hit = chartedHit(r, max_range);
  return hit ? std::optional(hit->range) : std::nullopt;
}

// The spread of charted depths over the cells round (x, y): what the grid may hide there.
double ChartRoom::reliefAround(double x, double y) const {
  const int row = static_cast<int>(std::lround((x - chart_.originX()) / chart_.cell()));
  const int col = static_cast<int>(std::lround((y - chart_.originY()) / chart_.cell()));
  double shallowest = 1e18, deepest = -1e18;
  for (int r = std::max(row - 1, 0); r <= std::min(row + 1, chart_.rows() - 1); ++r)
    for (int c = std::max(col - 1, 0); c <= std::min(col + 1, chart_.cols() - 1); ++c) {
      const double depth = chart_.cellDepth(r, c);
      if (std::isnan(depth)) continue;
      shallowest = std::min(shallowest, depth);
      deepest = std::max(deepest, depth);
    }
  return deepest >= shallowest ? deepest - shallowest : 0.0;
}

bool ChartRoom::explainedByChart(const BeamReturn& r, double max_range, double range_noise) const {
  const auto hit = chartedHit(r, max_range);
  if (!hit) return false;
  const double grazing = std::max(hit->grazing, kShallowestGrazingRad);
  const double tolerance = 3 * range_noise + reliefAround(hit->point.x(), hit->point.y()) / std::sin(grazing) +
                           hit->range * kPitchUncertaintyRad / std::tan(grazing);
  return r.range >= hit->range - tolerance;
}

bool ChartRoom::mark(const MarkedObstacle& o) {
  for (MarkedObstacle& known : obstacles_) {
    const double distance = (o.centre - known.centre).norm();
    if (distance - known.radius - o.radius > kMergeGapM) continue;
    const MarkedObstacle before = known;
    // The smallest circle round both, and the larger vertical extent.
    if (distance + known.radius <= o.radius) {
      known.centre = o.centre;
      known.radius = o.radius;
    } else if (distance + o.radius > known.radius) {
      const double radius = (distance + known.radius + o.radius) / 2;
      known.centre += (o.centre - known.centre) / distance * (radius - known.radius);
      known.radius = radius;
    }
    // Its top is taken to lie within every fan that had an echo from it (a seabed obstacle, thesis
    // 3.5.3): the nearest fan's upper edge bounds it, unless an echo came from above the bound,
    // which proves it taller (docs/obstacles.md, The top of an obstacle).
    known.top_z = o.seen_top_z > known.top_z ? std::max(known.top_z, o.top_z) : std::min(known.top_z, o.top_z);
    known.seen_top_z = std::max(known.seen_top_z, o.seen_top_z);
    known.bottom_z = std::min(known.bottom_z, o.bottom_z);
    return known.radius != before.radius || known.top_z != before.top_z || known.bottom_z != before.bottom_z;
  }
  obstacles_.push_back(o);
  return true;
}

bool ChartRoom::lowerTop(std::size_t index, double bound) {
  MarkedObstacle& o = obstacles_.at(index);
  const double lowered = std::max(std::min(o.top_z, bound), o.seen_top_z);
  if (lowered > o.top_z - kBoundStepM) return false;
  o.top_z = lowered;
  return true;
}

}  // namespace starfish
