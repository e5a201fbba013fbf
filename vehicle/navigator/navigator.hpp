#pragma once
#include <Eigen/Core>
#include <cmath>
#include <optional>

#include <starfish/nav_state_t.hpp>

#include "common/time.hpp"
#include "depth_fallback.hpp"

namespace starfish {

// Dead reckoning: DVL velocity over ground rotated by the compass attitude, reset towards GPS
// fixes at the surface. Passes on the DVL's water-track velocity, rotated the same way. Depth from the
// pressure sensor, or, once the Health_Monitor has found it failed, from its DepthFallback; altitude by eq. 3.5.3.
class Navigator {
 public:
  void onAttitude(TimeUs t, double heading, double pitch, double roll);
  // Body pitch and yaw rates from the IMU, rad/s: they carry the heading between compass samples.
  void onGyro(TimeUs t, double q, double r);
  void onDepth(double depth_m);
  void onAltimeter(TimeUs t, double range_m, bool echo);
  // Body-frame velocity over ground (forward, starboard, down).
  void onDvl(TimeUs t, bool bottom_lock, const double velocity_body[3]);
  // Body-frame velocity through the water (DVL water track).
  void onWaterTrack(TimeUs t, const double velocity_body[3]);
  void onGpsFix(double x_m, double y_m);
  // The Health_Monitor's verdict on the pressure sensor: false while it is failed or silent.
  void onDepthTrusted(bool trusted) { depth_trusted_ = trusted; }
  bool depthTrusted() const { return depth_trusted_; }
  // Where the vehicle was put in the water, as the operator entered it (no fix needed to start).
  void setInitialPosition(double x_m, double y_m, double error_m);
  // Advances the position to `now` on the last velocity; false until a first position is known.
  bool propagate(TimeUs now);
  nav_state_t state(TimeUs now) const;

 private:
  Eigen::Vector3d bodyToLocal(const double v[3]) const;  // to north, east, up

  bool have_position_ = false;
  double x_ = 0, y_ = 0;
  double vx_ = 0, vy_ = 0, vz_ = 0;
  bool velocity_valid_ = false;
  TimeUs last_velocity_ = -1;
  Eigen::Vector2d water_velocity_ = Eigen::Vector2d::Zero();
  TimeUs last_water_velocity_ = -1;
  TimeUs last_propagated_ = -1;
  double heading_ = 0, pitch_ = 0, roll_ = 0;
  TimeUs last_compass_ = -1, last_gyro_ = -1;
  double depth_ = 0;
  bool depth_trusted_ = true;
  DepthFallback depth_fallback_;
  double altitude_ = std::nan("");
  TimeUs last_altimeter_ = -1;
  double error_m_ = 100;
};

}  // namespace starfish
