#include "compass_cross_check.hpp"

#include <algorithm>
#include <cmath>

#include "common/numbers.hpp"

namespace starfish {
namespace {
std::string degrees(double radians) { return formatRounded(std::abs(radians) * 180 / std::numbers::pi, 0); }
}  // namespace

void CompassCrossCheck::onGyro(TimeUs t, double q, double r) {
  // Body rates to the heading rate: the yaw row of the Euler kinematics, as the Navigator's onGyro.
  imu_turn_.add(t, (q * std::sin(compass_roll_) + r * std::cos(compass_roll_)) / std::max(std::cos(compass_pitch_), 0.1));
}

void CompassCrossCheck::onCompass(TimeUs t, double heading, double pitch, double roll) {
  if (!std::isfinite(heading) || !std::isfinite(pitch) || !std::isfinite(roll)) return;
  compass_pitch_ = pitch;
  compass_roll_ = roll;
  // Unwrapped, so that a turn through north is a change of a few degrees, not of 360.
  if (heard_compass_) heading_travel_ += wrapAngle(heading - last_heading_);
  heard_compass_ = true;
  last_heading_ = heading;
  const TimeUs flat = flat_line_.repeatedFor(t, heading);
  if (flat >= settings_.flat_line) {
    disagreement_ = "stuck: the same heading of " + degrees(heading) + " deg for " + formatRounded(toSeconds(flat), 0) + " s";
    turn_check_.clear();  // the turn test starts afresh once the heading moves again
    return;
  }
  const TravelAgreement::Verdict v = turn_check_.add(t, heading_travel_, imu_turn_.total());
  if (v.agrees) disagreement_.clear();
  if (v.agrees || !v.judged) {
    falling_short_since_ = -1;
    return;
  }
  if (falling_short_since_ < 0) falling_short_since_ = t;
  if (t - falling_short_since_ >= settings_.persistence)
    disagreement_ = "stuck: heading moved " + degrees(v.moved) + " deg in " + formatRounded(toSeconds(v.span), 0) +
                    " s while the IMU turned " + degrees(v.travel) + " deg";
}

}  // namespace starfish
