#include "control.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace starfish {

double HeadingController::rudder(double bearing_setpoint, double heading, double yaw_rate, double dt) {
  double setpoint_rate = 0;
  if (has_last_ && dt > 0)
    setpoint_rate = std::clamp(wrapAngle(bearing_setpoint - last_setpoint_) / dt, -max_setpoint_rate, max_setpoint_rate);
  last_setpoint_ = bearing_setpoint;
  has_last_ = true;
  return std::clamp(kp * wrapAngle(bearing_setpoint - heading) - kd * (yaw_rate - setpoint_rate), -limit_rad, limit_rad);
}

double DepthController::elevator(double depth_setpoint, double depth, double pitch, double pitch_rate, double dt) {
  const double error = depth - depth_setpoint;  // too deep: pitch up
  // Integrate only near a submerged setpoint: at the surface the hull cannot rise further, and
  // far from the setpoint the proportional term does the work (no wind-up either way).
  if (depth_setpoint > 0.5 && std::abs(error) < 2.0) integral_ = std::clamp(integral_ + error * dt, -0.1 / ki, 0.1 / ki);
  const double pitch_setpoint = std::clamp(kz * error + ki * integral_, -max_pitch_rad, max_pitch_rad);
  return std::clamp(kp * (pitch_setpoint - pitch) - kq * pitch_rate, -limit_rad, limit_rad);
}

void CurrentEstimator::update(double dt, double thrust_percent, double heading, double yaw_rate,
                              const Eigen::Vector2d& ground, bool velocity_valid) {
  constexpr double kTurning = 0.05;  // rad/s
  const double commanded = top_speed_ * std::clamp(thrust_percent, 0.0, 100.0) / 100.0;
  water_speed_ += (commanded - water_speed_) * std::min(1.0, dt / speed_lag_);
  if (!velocity_valid || std::abs(yaw_rate) > kTurning) return;
  const Eigen::Vector2d bearing_velocity = water_speed_ * Eigen::Vector2d(std::cos(heading), std::sin(heading));
  const Eigen::Vector2d sample = ground - bearing_velocity;  // eq. 3.5.7
  settled_ += dt;
  const double gain = std::min(1.0, dt / std::min(filter_, std::max(settled_, dt)));
  current_ += gain * (sample - current_);
}

Compensation compensateCurrent(const Eigen::Vector2d& d, const Eigen::Vector2d& c, double u) {
  // Find ground speed g along d with |g d - c| = u (eq. 3.5.8 at constant thrust).
  const double along = d.dot(c);
  const double disc = u * u - c.squaredNorm() + along * along;
  if (disc < 0) return {std::atan2(d.y(), d.x()), 0.0, false};
  const double g = along + std::sqrt(disc);
  const Eigen::Vector2d water = g * d - c;
  return {std::atan2(water.y(), water.x()), g, g > 0.05};
}

}  // namespace starfish
