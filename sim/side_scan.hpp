#pragma once
#include <optional>

namespace starfish::sim {

// The simulated side-scan sonar payload (docs/payloads.md, The side-scan model). The swath's
// slant range and the altitude band come from the vehicle config's <payload type="side_scan">.
struct SideScanGeometry {
  double range_m = 50;             // slant range of each side's swath
  double minimum_altitude_m = 3;   // below it the swath is too narrow to use
  double maximum_altitude_m = 25;  // above it the grazing angle is too shallow for an echo
  double rate_hz = 10;             // pings per second (a multiple of the physics step)
  double steepest_depression_deg = 60;  // the beam's inner edge; nearer the vehicle is the nadir gap
  double probability_inner = 0.95;      // detection probability at the swath's inner edge
  double probability_outer = 0.5;       // ... falling linearly to this at its outer edge
  double range_noise_m = 0.1;      // 1-sigma on each contact's slant range
  double altitude_noise_m = 0.1;   // 1-sigma on the ping's first bottom return
};

// Ground ranges across the track that one side sees from `height_m` above the seabed.
struct Swath {
  double inner_m = 0, outer_m = 0;
};

// Nullopt outside the altitude band, where the sonar sees nothing.
std::optional<Swath> swathAt(const SideScanGeometry& g, double height_m);
// A target `ground_range_m` across the track, passed abeam once, is detected with this
// probability: linear from probability_inner at the inner edge to probability_outer at the
// outer edge; 0 outside the swath.
double detectionProbability(const SideScanGeometry& g, const Swath& swath, double ground_range_m);

}  // namespace starfish::sim
