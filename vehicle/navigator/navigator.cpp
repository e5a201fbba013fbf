#include "navigator.hpp"

#include <algorithm>
#include <cmath>

#include "common/attitude.hpp"
#include "common/numbers.hpp"

namespace starfish {
namespace {
constexpr double kGpsWeight = 0.3;          // each fix pulls the estimate this far towards itself
constexpr double kDriftPerMetre = 0.01;     // dead-reckoning error growth, 1 % of distance
constexpr TimeUs kStaleAfter = 2 * kMicrosPerSecond;  // a sensor silent for longer gives no value
constexpr double kCompassFilterS = 5.0;     // the compass's weight against the gyro
// Without bottom lock (docs/navigation.md, "DVL loss"): the error grows with the distance run, as
// with bottom track but faster, plus with time, since the current measured last may have changed.
constexpr double kWaterTrackDriftPerMetre = 0.03, kWaterTrackDriftM_s = 0.02;
constexpr double kThrustModelDriftPerMetre = 0.10, kThrustModelDriftM_s = 0.05;
constexpr double kCurrentFilterS = 30.0;    // the current as eq. 3.5.7 measures it, low-passed
constexpr double kHullSpeedLagS = 5.0;      // the hull's speed follows the shaft with this lag
constexpr double kCalibrationFilterS = 60.0;  // the thrust model's gain, learnt from the water track
constexpr double kCalibrationMinPercent = 20; // below this shaft speed the ratio is mostly noise
// A corrupt sample (NaN or infinity in any axis) is no sample: it would poison the estimate for good.
bool allFinite(const double v[3]) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }
}  // namespace

void Navigator::onAttitude(TimeUs t, double heading, double pitch, double roll) {
  if (!std::isfinite(heading) || !std::isfinite(pitch) || !std::isfinite(roll)) return;
  // Complementary filter: the gyro carries the heading between compass samples, and the compass
  // pulls it back over kCompassFilterS, so the compass noise does not reach the rudder.
  if (last_compass_ < 0) heading_ = heading;
  else heading_ = wrapTwoPi(heading_ + std::min(1.0, toSeconds(t - last_compass_) / kCompassFilterS) * wrapAngle(heading - heading_));
  last_compass_ = t;
  pitch_ = pitch;
  roll_ = roll;
}

void Navigator::onGyro(TimeUs t, double q, double r) {
  if (!std::isfinite(q) || !std::isfinite(r)) return;
  if (last_gyro_ >= 0 && last_compass_ >= 0) {
    const double heading_rate = (q * std::sin(roll_) + r * std::cos(roll_)) / std::max(std::cos(pitch_), 0.1);
    heading_ = wrapTwoPi(heading_ + heading_rate * std::min(toSeconds(t - last_gyro_), 0.5));
  }
  last_gyro_ = t;
}

void Navigator::onDepth(double depth_m) {
  depth_ = depth_m;
  depth_fallback_.onDepth(depth_m);
}

void Navigator::onAltimeter(TimeUs t, double range_m, bool echo) {
  altitude_ = echo && std::isfinite(range_m) ? range_m * std::cos(pitch_) : std::nan("");  // eq. 3.5.3
  last_altimeter_ = t;
}

Eigen::Vector3d Navigator::bodyToLocal(const double v[3]) const {
  const Eigen::Vector3d ned = bodyToNed(heading_, pitch_, roll_) * Eigen::Vector3d(v[0], v[1], v[2]);
  return {ned.x(), ned.y(), -ned.z()};
}

void Navigator::onDvl(TimeUs t, bool bottom_lock, const double v[3]) {
  if (!bottom_lock || !allFinite(v)) return;
  const Eigen::Vector3d local = bodyToLocal(v);
  depth_fallback_.onDownSpeed(t, -local.z());
  vx_ = local.x();
  vy_ = local.y();
  vz_ = local.z();
  velocity_valid_ = true;
  last_velocity_ = t;
}

void Navigator::onWaterTrack(TimeUs t, const double v[3]) {
  if (!allFinite(v)) return;
  const Eigen::Vector3d local = bodyToLocal(v);
  if (last_velocity_ != t) depth_fallback_.onDownSpeed(t, -local.z());  // no bottom lock in this sample
  const TimeUs previous = last_water_velocity_;
  water_velocity_ = local.head<2>();
  last_water_velocity_ = t;
  if (last_velocity_ == t) learnCurrentAndSpeed(t, previous);
}

// Bottom and water track in one sample: the current is their difference (eq. 3.5.7), and the water
// speed along the heading calibrates the thrust model, once the hull's speed has settled.
void Navigator::learnCurrentAndSpeed(TimeUs t, TimeUs previous) {
  const double dt = previous >= 0 ? toSeconds(t - previous) : 0;
  const Eigen::Vector2d sample = Eigen::Vector2d(vx_, vy_) - water_velocity_;
  current_ = have_current_ ? Eigen::Vector2d(current_ + std::min(1.0, dt / kCurrentFilterS) * (sample - current_)) : sample;
  have_current_ = true;
  if (!fresh(last_shaft_, t) || shaft_percent_ < kCalibrationMinPercent) return;
  const double settled_speed = speed_at_full_shaft_ * shaft_percent_ / 100;
  if (std::abs(model_speed_ - settled_speed) > 0.05 * settled_speed) return;
  const double along = water_velocity_.dot(Eigen::Vector2d(std::cos(heading_), std::sin(heading_)));
  speed_at_full_shaft_ += std::min(1.0, dt / kCalibrationFilterS) * (along * 100 / shaft_percent_ - speed_at_full_shaft_);
}

void Navigator::onShaftSpeed(TimeUs t, double percent) {
  if (!std::isfinite(percent)) return;
  shaft_percent_ = std::clamp(percent, -100.0, 100.0);
  const double dt = last_shaft_ >= 0 ? toSeconds(t - last_shaft_) : 0;
  model_speed_ += std::min(1.0, dt / kHullSpeedLagS) * (speed_at_full_shaft_ * shaft_percent_ / 100 - model_speed_);
  last_shaft_ = t;
}

void Navigator::onGpsFix(double x_m, double y_m) {
  depth_fallback_.onSurfaceFix();
  if (!have_position_) {
    x_ = x_m;
    y_ = y_m;
    have_position_ = true;
  } else {
    x_ += kGpsWeight * (x_m - x_);
    y_ += kGpsWeight * (y_m - y_);
  }
  error_m_ = std::min(error_m_, 3.0);
}

void Navigator::setInitialPosition(double x_m, double y_m, double error_m) {
  x_ = x_m;
  y_ = y_m;
  error_m_ = error_m;
  have_position_ = true;
}

bool Navigator::fresh(TimeUs last, TimeUs now) const { return last >= 0 && now - last <= kStaleAfter; }

std::int8_t Navigator::chooseVelocity(TimeUs now, Eigen::Vector2d& velocity, double& drift_per_metre, double& drift_m_s) const {
  if (velocity_valid_ && fresh(last_velocity_, now)) {
    velocity = {vx_, vy_};
    drift_per_metre = kDriftPerMetre;
    drift_m_s = 0;
    return nav_state_t::VELOCITY_BOTTOM_TRACK;
  }
  if (fresh(last_water_velocity_, now)) {
    velocity = water_velocity_ + current_;
    drift_per_metre = kWaterTrackDriftPerMetre;
    drift_m_s = kWaterTrackDriftM_s;
    return nav_state_t::VELOCITY_WATER_TRACK;
  }
  if (fresh(last_shaft_, now) && fresh(last_compass_, now)) {
    velocity = model_speed_ * Eigen::Vector2d(std::cos(heading_), std::sin(heading_)) + current_;
    drift_per_metre = kThrustModelDriftPerMetre;
    drift_m_s = kThrustModelDriftM_s;
    return nav_state_t::VELOCITY_THRUST_MODEL;
  }
  velocity = Eigen::Vector2d::Zero();
  drift_per_metre = 0;
  drift_m_s = 0.5;  // no velocity: the error grows with the vehicle's possible drift
  return nav_state_t::VELOCITY_NONE;
}

bool Navigator::propagate(TimeUs now) {
  Eigen::Vector2d velocity;
  double drift_per_metre = 0, drift_m_s = 0;
  source_ = chooseVelocity(now, velocity, drift_per_metre, drift_m_s);
  if (source_ != nav_state_t::VELOCITY_BOTTOM_TRACK) {
    velocity_valid_ = false;
    vx_ = velocity.x();
    vy_ = velocity.y();
  }
  if (last_propagated_ >= 0 && have_position_) {
    const double dt = toSeconds(now - last_propagated_);
    x_ += velocity.x() * dt;
    y_ += velocity.y() * dt;
    error_m_ += (drift_per_metre * velocity.norm() + drift_m_s) * dt;
  }
  last_propagated_ = now;
  return have_position_;
}

nav_state_t Navigator::state(TimeUs now) const {
  nav_state_t s{};
  s.utime = now;
  s.position_m[0] = x_;
  s.position_m[1] = y_;
  const double depth = depth_trusted_ ? depth_ : depth_fallback_.depth();
  s.position_m[2] = -depth;
  s.velocity_m_s[0] = vx_;
  s.velocity_m_s[1] = vy_;
  s.velocity_m_s[2] = vz_;
  s.water_velocity_valid = last_water_velocity_ >= 0 && now - last_water_velocity_ <= kStaleAfter;
  s.water_velocity_m_s[0] = water_velocity_.x();
  s.water_velocity_m_s[1] = water_velocity_.y();
  s.heading_rad = heading_;
  s.pitch_rad = pitch_;
  s.roll_rad = roll_;
  // A silent altimeter is no altitude: a held value would let the vehicle fly on an old one.
  s.altitude_m = last_altimeter_ >= 0 && now - last_altimeter_ <= kStaleAfter ? altitude_ : std::nan("");
  s.depth_m = depth;
  s.velocity_valid = velocity_valid_;
  s.position_error_m = error_m_;
  s.velocity_source = source_;
  return s;
}

}  // namespace starfish
