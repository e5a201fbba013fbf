#include "depth_cross_check.hpp"

#include <cmath>

#include "common/numbers.hpp"

namespace starfish {

void DepthCrossCheck::onAttitude(double pitch_rad, double roll_rad) {
  pitch_ = pitch_rad;
  roll_ = roll_rad;
}

void DepthCrossCheck::onDvl(TimeUs t, const double v[3]) {
  // The body velocity's downward part: the last row of the body-to-NED rotation (pitch nose up).
  vertical_travel_.add(t, -std::sin(pitch_) * v[0] + std::cos(pitch_) * std::sin(roll_) * v[1] +
                              std::cos(pitch_) * std::cos(roll_) * v[2]);
}

void DepthCrossCheck::onDepth(TimeUs t, double depth_m) {
  if (!std::isfinite(depth_m)) return;
  const TimeUs flat = flat_line_.repeatedFor(t, depth_m);
  if (depth_m > settings_.flat_below_m && flat >= settings_.flat_line) {
    disagreement_ = "stuck: the same reading of " + formatRounded(depth_m, 2) + " m for " + formatRounded(toSeconds(flat), 0) + " s";
    travel_check_.clear();  // the travel test starts afresh once the reading moves again
    return;
  }
  const TravelAgreement::Verdict v = travel_check_.add(t, depth_m, vertical_travel_.total());
  if (v.agrees) disagreement_.clear();
  else if (v.judged)
    disagreement_ = "stuck: moved " + formatRounded(v.moved, 2) + " m in " + formatRounded(toSeconds(v.span), 0) +
                    " s while the DVL measured " + formatRounded(v.travel, 1) + " m";
}

}  // namespace starfish
