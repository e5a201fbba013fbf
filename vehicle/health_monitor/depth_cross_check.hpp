#pragma once
#include <cmath>
#include <deque>
#include <string>

#include "common/time.hpp"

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
  explicit DepthCrossCheck(Settings settings) : settings_(settings) {}
  void onAttitude(double pitch_rad, double roll_rad);
  // A DVL sample: body-frame velocity (x forward, y starboard, z down) over ground or through the water.
  void onDvl(TimeUs t, const double velocity_body[3]);
  void onDepth(TimeUs t, double depth_m);
  // Why the depth reading disagrees with the measured travel, or empty while they agree.
  std::string disagreement() const { return disagreement_; }

 private:
  struct Sample {
    TimeUs t;
    double depth, travel;  // travel: the DVL's vertical travel so far, down positive
  };
  Settings settings_;
  double pitch_ = 0, roll_ = 0;
  TimeUs last_dvl_ = -1;
  double travel_ = 0, down_speed_ = 0;
  std::deque<Sample> samples_;
  double last_depth_ = std::nan("");
  TimeUs same_since_ = -1;  // when the reading last changed
  std::string disagreement_;
};

}  // namespace starfish
