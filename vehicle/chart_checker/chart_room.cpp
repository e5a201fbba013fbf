#include "chart_room.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace starfish {
namespace {
constexpr int kRaysPerFan = 15;  // rays across the beam's height, as the sonar model samples it
constexpr double kMergeGapM = 1.0;  // marks closer than this are one obstacle
// A ray grazing the seabed flatter than this is taken at this angle: the tolerance stays finite.
constexpr double kShallowestGrazingRad = 10 * std::numbers::pi / 180;
constexpr double kBoundStepM = 0.05;     // a top bound lowered by less is not news for the bus
constexpr double kMostAreaGrowth = 1.5;  // a merge may cover at most this much more area than the two
constexpr double kLargestMergeM = 10;    // no merge grows a disc past this radius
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

bool ChartRoom::explainedByChart(const BeamReturn& r, double max_range, double range_noise,
                                 double pitch_uncertainty_rad) const {
  const auto hit = chartedHit(r, max_range);
  if (!hit) return false;
  const double grazing = std::max(hit->grazing, kShallowestGrazingRad);
  const double tolerance = 3 * range_noise + reliefAround(hit->point.x(), hit->point.y()) / std::sin(grazing) +
                           hit->range * pitch_uncertainty_rad / std::tan(grazing);
  return r.range >= hit->range - tolerance;
}

namespace {
void settleTop(MarkedObstacle& o, double echo_top_z) { o.top_z = std::max(o.seen_top_z, std::min(echo_top_z, o.swept_top_z)); }
}  // namespace

bool ChartRoom::mark(const MarkedObstacle& o) {
  for (std::size_t k = 0; k < obstacles_.size(); ++k) {
    MarkedObstacle& known = obstacles_[k];
    const double distance = (o.centre - known.centre).norm();
    if (distance - known.radius - o.radius > kMergeGapM) continue;
    // The smallest circle round both, unless it is much larger than the two or grows past
    // kLargestMergeM: then they stay two (an extended or curved obstacle is a chain of discs, not
    // one circle over its whole span).
    const double merged = std::max({known.radius, o.radius, (distance + known.radius + o.radius) / 2});
    if (merged * merged > kMostAreaGrowth * (known.radius * known.radius + o.radius * o.radius) ||
        (merged > kLargestMergeM && merged > std::max(known.radius, o.radius)))
      continue;
    const MarkedObstacle before = known;
    if (distance + known.radius <= o.radius) {
      known.centre = o.centre;
      known.radius = o.radius;
    } else if (distance + o.radius > known.radius) {
      const double radius = (distance + known.radius + o.radius) / 2;
      known.centre += (o.centre - known.centre) / distance * (radius - known.radius);
      known.radius = radius;
    }
    // An echo from above the bound proves the obstacle taller: the bound goes up to that beam's
    // upper edge, and a sweep that said otherwise is forgotten. Echoes within it change nothing:
    // a beam's upper edge rises with the vehicle, and chasing it would climb to the surface.
    if (o.seen_top_z > known.top_z) {
      echo_top_z_[k] = std::max(echo_top_z_[k], o.top_z);
      known.swept_top_z = std::numeric_limits<double>::infinity();
    }
    known.swept_top_z = std::min(known.swept_top_z, o.swept_top_z);
    known.seen_top_z = std::max(known.seen_top_z, o.seen_top_z);
    known.bottom_z = std::min(known.bottom_z, o.bottom_z);
    settleTop(known, echo_top_z_[k]);
    return known.radius != before.radius || known.top_z != before.top_z || known.bottom_z != before.bottom_z;
  }
  obstacles_.push_back(o);
  echo_top_z_.push_back(o.top_z);
  settleTop(obstacles_.back(), o.top_z);
  return true;
}

bool ChartRoom::lowerTop(std::size_t index, double bound) {
  MarkedObstacle& o = obstacles_.at(index);
  if (bound > o.swept_top_z - kBoundStepM) return false;
  const double before = o.top_z;
  o.swept_top_z = bound;
  settleTop(o, echo_top_z_[index]);
  return o.top_z < before;
}

}  // namespace starfish
