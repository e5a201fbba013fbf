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
  water_velocity_ = local.head<2>();
  last_water_velocity_ = t;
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

bool Navigator::propagate(TimeUs now) {
  if (last_propagated_ >= 0 && have_position_) {
    const double dt = toSeconds(now - last_propagated_);
    if (velocity_valid_ && now - last_velocity_ <= kStaleAfter) {
      x_ += vx_ * dt;
      y_ += vy_ * dt;
      error_m_ += kDriftPerMetre * std::hypot(vx_, vy_) * dt;
    } else {
      velocity_valid_ = false;
      error_m_ += 0.5 * dt;  // no velocity: the error grows with the vehicle's possible drift
    }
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
  return s;
}

}  // namespace starfish
