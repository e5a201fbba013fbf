#pragma once
#include <algorithm>
#include <cmath>

namespace starfish {

// Side-scan geometry shared by the simulated sonar and its Scientist: over a flat seabed a
// contact at slant range s, seen from h above the seabed, lies sqrt(s^2 - h^2) across the track.
inline double groundRange(double slant_range_m, double height_m) {
  return std::sqrt(std::max(0.0, slant_range_m * slant_range_m - height_m * height_m));
}

}  // namespace starfish
