#pragma once
#include <string>

#include "common/time.hpp"
#include "travel_agreement.hpp"

namespace starfish {

// Thesis 3.5.5, a stuck depth sensor: it repeats plausible readings with fresh timestamps, so its
// staleness cannot show it. Cross-checked against the vertical travel the DVL measures (its body
// velocities turned to the vertical by the attitude): over `window`, a depth that moved less than a
// quarter of at least `least_travel_m` of measured travel is stuck. Never against the chart, which
// may be wrong. And a flat line (the QARTOD flat-line test): a pressure sensor's noise never repeats
// a reading exactly for `flat_line` below the surface, where a stuck one repeats it for ever. Knows
// nothing of the bus.
class DepthCrossCheck {
 public:
  struct Settings {
    TimeUs window = 5 * kMicrosPerSecond;
    double least_travel_m = 1.0;  // the DVL's travel over the window that makes the test worth making
    double agreement = 0.25;      // the depth's change must be at least this share of it
    TimeUs flat_line = 5 * kMicrosPerSecond;
    double flat_below_m = 0.5;  // at the surface a clamped reading of 0 repeats itself honestly
  };
  DepthCrossCheck() : DepthCrossCheck(Settings()) {}
  explicit DepthCrossCheck(Settings settings)
      : settings_(settings), travel_check_({settings.window, settings.least_travel_m, settings.agreement}) {}
  void onAttitude(double pitch_rad, double roll_rad);
  // A DVL sample: body-frame velocity (x forward, y starboard, z down) over ground or through the water.
  void onDvl(TimeUs t, const double velocity_body[3]);
  void onDepth(TimeUs t, double depth_m);
  // Why the depth reading disagrees with the measured travel, or empty while they agree.
  std::string disagreement() const { return disagreement_; }

 private:
  Settings settings_;
  double pitch_ = 0, roll_ = 0;
  RateIntegral vertical_travel_;  // the DVL's, down positive
  TravelAgreement travel_check_;
  FlatLine flat_line_;
  std::string disagreement_;
};

}  // namespace starfish
