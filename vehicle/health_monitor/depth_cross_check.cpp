#include "depth_cross_check.hpp"

#include <cmath>

#include "common/numbers.hpp"

namespace starfish {

void DepthCrossCheck::onAttitude(double pitch_rad, double roll_rad) {
  pitch_ = pitch_rad;
  roll_ = roll_rad;
}

void DepthCrossCheck::onDvl(TimeUs t, const double v[3]) {
  if (last_dvl_ >= 0 && t > last_dvl_) travel_ += down_speed_ * toSeconds(t - last_dvl_);
  last_dvl_ = t;
  // The body velocity's downward part: the last row of the body-to-NED rotation (pitch nose up).
  down_speed_ = -std::sin(pitch_) * v[0] + std::cos(pitch_) * std::sin(roll_) * v[1] +
                std::cos(pitch_) * std::cos(roll_) * v[2];
  if (!std::isfinite(down_speed_)) down_speed_ = 0;
}

void DepthCrossCheck::onDepth(TimeUs t, double depth_m) {
  if (!std::isfinite(depth_m)) return;
  if (depth_m != last_depth_) same_since_ = t;
  last_depth_ = depth_m;
  if (depth_m > settings_.flat_below_m && t - same_since_ >= settings_.flat_line) {
    disagreement_ = "stuck: the same reading of " + formatRounded(depth_m, 2) + " m for " +
                    formatRounded(toSeconds(t - same_since_), 0) + " s";
    samples_.clear();  // the travel test starts afresh once the reading moves again
    return;
  }
  samples_.push_back({t, depth_m, travel_});
  while (samples_.size() > 1 && t - samples_.front().t > settings_.window) samples_.pop_front();
  const Sample& first = samples_.front();
  const double travel = travel_ - first.travel, moved = depth_m - first.depth;
  if (t - first.t < settings_.window * 9 / 10 || std::abs(travel) < settings_.least_travel_m) {
    if (std::abs(moved) >= settings_.agreement * std::abs(travel)) disagreement_.clear();
    return;
  }
  disagreement_ = std::abs(moved) < settings_.agreement * std::abs(travel)
                      ? "stuck: moved " + formatRounded(moved, 2) + " m in " + formatRounded(toSeconds(t - first.t), 0) +
                            " s while the DVL measured " + formatRounded(travel, 1) + " m"
                      : "";
}

}  // namespace starfish
