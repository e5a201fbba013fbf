#pragma once
#include <Eigen/Core>

#include "common/numbers.hpp"
#include "common/time.hpp"

namespace starfish {

// Bearing to rudder: PD on the bearing error. The damping acts on the yaw rate relative to the
// setpoint's own rate, so a steady turn (circling, a curving track) is not damped away.
class HeadingController {
 public:
  double kp = 1.5, kd = 3.0, limit_rad = 0.436, max_setpoint_rate = 0.3;
  double rudder(double bearing_setpoint, double heading, double yaw_rate, double dt);

 private:
  double last_setpoint_ = 0;
  bool has_last_ = false;
};

// Depth to pitch setpoint (with a slow integral that trims out the positive buoyancy), then pitch
// to elevator with pitch-rate damping.
class DepthController {
 public:
  double kz = 0.25, ki = 0.004, max_pitch_rad = 0.35, kp = 1.5, kq = 4.0, limit_rad = 0.436;
  double elevator(double depth_setpoint, double depth, double pitch, double pitch_rate, double dt);
  void reset() { integral_ = 0; }

 private:
  double integral_ = 0;
};

// Eq. 3.5.7: V_current = V_heading (DVL over ground) - V_bearing (thrust-based speed along the
// compass bearing), low-pass filtered. The speed through the water follows the thrust command
// with the hull's lag.
class CurrentEstimator {
 public:
  CurrentEstimator(double top_speed_m_s, double speed_lag_s = 5.0, double filter_s = 30.0)
      : top_speed_(top_speed_m_s), speed_lag_(speed_lag_s), filter_(filter_s) {}
  // Samples taken while turning are skipped: the hull then slips sideways, which eq. 3.5.7 would
  // read as current.
  void update(double dt, double thrust_percent, double heading, double yaw_rate, const Eigen::Vector2d& ground_velocity,
              bool velocity_valid);
  Eigen::Vector2d current() const { return current_; }
  double waterSpeed() const { return water_speed_; }

 private:
  double top_speed_, speed_lag_, filter_;
  double water_speed_ = 0;
  double settled_ = 0;  // seconds of valid data, to trust the estimate only after a while
  Eigen::Vector2d current_ = Eigen::Vector2d::Zero();
};

// Eq. 3.5.8: V_bearing_new = V_heading_desired - V_current, at constant speed through the water.
// Returns the bearing to steer, or nothing when the current does not let the vehicle make good
// the desired direction.
struct Compensation {
  double bearing;
  double ground_speed;  // along the desired direction
  bool feasible;
};
Compensation compensateCurrent(const Eigen::Vector2d& desired_direction, const Eigen::Vector2d& current, double water_speed);

}  // namespace starfish
