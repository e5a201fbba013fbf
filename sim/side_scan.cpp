#include "side_scan.hpp"

#include <cmath>
#include <numbers>

#include "common/side_scan_geometry.hpp"

namespace starfish::sim {

std::optional<Swath> swathAt(const SideScanGeometry& g, double height_m) {
  if (!(height_m >= g.minimum_altitude_m && height_m <= g.maximum_altitude_m)) return std::nullopt;
  const double inner = height_m / std::tan(g.steepest_depression_deg * std::numbers::pi / 180);
  const double outer = groundRange(g.range_m, height_m);
  if (outer <= inner) return std::nullopt;
  return Swath{inner, outer};
}

double detectionProbability(const SideScanGeometry& g, const Swath& swath, double ground_range_m) {
  if (!(ground_range_m >= swath.inner_m && ground_range_m <= swath.outer_m)) return 0;
  const double across = (ground_range_m - swath.inner_m) / (swath.outer_m - swath.inner_m);
  return g.probability_inner + (g.probability_outer - g.probability_inner) * across;
}

}  // namespace starfish::sim
