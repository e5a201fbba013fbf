#include "navigator.hpp"

#include <algorithm>

namespace starfish {
namespace {
constexpr double kGpsWeight = 0.3;          // each fix pulls the estimate this far towards itself
constexpr double kDriftPerMetre = 0.01;     // dead-reckoning error growth, 1 % of distance
constexpr TimeUs kVelocityStale = 2 * kMicrosPerSecond;
}  // namespace

void Navigator::onAttitude(double heading, double pitch, double roll) {
  heading_ = heading;
  pitch_ = pitch;
  roll_ = roll;
}

void Navigator::onDepth(double depth_m) { depth_ = depth_m; }

void Navigator::onAltimeter(double range_m, bool echo) {
  altitude_ = echo ? range_m * std::cos(pitch_) : std::nan("");  // eq. 3.5.3
}

void Navigator::onDvl(TimeUs t, bool bottom_lock, const double v[3]) {
  if (!bottom_lock) return;
  // Body (forward, starboard, down) to (north, east, down) by heading, pitch and roll.
  const double ch = std::cos(heading_), sh = std::sin(heading_), cp = std::cos(pitch_), sp = std::sin(pitch_);
  const double cr = std::cos(roll_), sr = std::sin(roll_);
  const double north = ch * cp * v[0] + (ch * sp * sr - sh * cr) * v[1] + (ch * sp * cr + sh * sr) * v[2];
  const double east = sh * cp * v[0] + (sh * sp * sr + ch * cr) * v[1] + (sh * sp * cr - ch * sr) * v[2];
  const double down = -sp * v[0] + cp * sr * v[1] + cp * cr * v[2];
  vx_ = north;
  vy_ = east;
  vz_ = -down;
  velocity_valid_ = true;
  last_velocity_ = t;
}

void Navigator::onGpsFix(double x_m, double y_m) {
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
    if (velocity_valid_ && now - last_velocity_ <= kVelocityStale) {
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
  s.position_m[2] = -depth_;
  s.velocity_m_s[0] = vx_;
  s.velocity_m_s[1] = vy_;
  s.velocity_m_s[2] = vz_;
  s.heading_rad = heading_;
  s.pitch_rad = pitch_;
  s.roll_rad = roll_;
  s.altitude_m = altitude_;
  s.depth_m = depth_;
  s.velocity_valid = velocity_valid_;
  s.position_error_m = error_m_;
  return s;
}

}  // namespace starfish
