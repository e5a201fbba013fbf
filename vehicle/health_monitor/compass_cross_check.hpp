#pragma once
#include <numbers>
#include <string>

#include "common/time.hpp"
#include "travel_agreement.hpp"

namespace starfish {

// Thesis 3.5.5, a stuck compass: it repeats plausible headings with fresh timestamps, so its
// staleness cannot show it. Cross-checked against the IMU's turn rate (its body rates turned to a
// heading rate by the pitch and roll, as the Navigator does): over `window`, a heading that moved
// less than a quarter of at least `least_turn_rad` the IMU turned, on every sample for
// `persistence`, is stuck; a straight leg gives no verdict. And a flat line: the compass's noise never repeats a heading exactly, a stuck one
// repeats it for ever. Knows nothing of the bus.
class CompassCrossCheck {
 public:
  struct Settings {
    TimeUs window = 5 * kMicrosPerSecond;
    double least_turn_rad = 15 * std::numbers::pi / 180;  // the IMU's turn over the window worth judging
    double agreement = 0.25;                              // the heading's change must be at least this share of it
    // A compass's noise (0.5 deg; many times that with a magnetic disturbance) can make one
    // sample's change fall short; a stuck compass falls short on every sample of the turn.
    TimeUs persistence = kMicrosPerSecond;
    TimeUs flat_line = 5 * kMicrosPerSecond;
    TimeUs longest_gyro_gap = kMicrosPerSecond / 2;  // a longer silence is not integrated over
  };
  CompassCrossCheck() : CompassCrossCheck(Settings()) {}
  explicit CompassCrossCheck(Settings settings)
      : settings_(settings),
        imu_turn_(settings.longest_gyro_gap),
        turn_check_({settings.window, settings.least_turn_rad, settings.agreement}) {}
  // The IMU's body pitch and yaw rates q and r, rad/s.
  void onGyro(TimeUs t, double pitch_rate, double yaw_rate);
  // The compass: heading clockwise from north, pitch nose up, roll starboard down, radians.
  void onCompass(TimeUs t, double heading_rad, double pitch_rad, double roll_rad);
  // Why the compass disagrees with the IMU, or empty while they agree.
  std::string disagreement() const { return disagreement_; }

 private:
  Settings settings_;
  double compass_pitch_ = 0, compass_roll_ = 0;
  RateIntegral imu_turn_;  // the IMU's heading change, clockwise positive
  bool heard_compass_ = false;
  double last_heading_ = 0, heading_travel_ = 0;  // heading_travel: the compass's change so far, unwrapped
  TravelAgreement turn_check_;
  TimeUs falling_short_since_ = -1;  // judged and disagreeing on every sample since
  FlatLine flat_line_;
  std::string disagreement_;
};

}  // namespace starfish
