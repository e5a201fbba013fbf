#pragma once
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <optional>

#include <starfish/nav_state_t.hpp>

#include "common/time.hpp"
#include "depth_fallback.hpp"

namespace starfish {

// Dead reckoning: DVL velocity over ground rotated by the compass attitude, reset towards GPS
// fixes at the surface. Without bottom lock (too high over the seabed, or the DVL lost) the velocity
// falls back to the DVL's water track, then to a thrust model, each plus the current last measured
// (docs/navigation.md, "DVL loss"), with a faster-growing position error. Passes on the DVL's
// water-track velocity, rotated the same way. Depth from the pressure sensor, or, once the
// Health_Monitor has found it failed, from its DepthFallback; altitude by eq. 3.5.3.
class Navigator {
 public:
  // The thrust model's speed through the water at full shaft speed, until the water track calibrates it.
  explicit Navigator(double top_speed_m_s = 2.0) : speed_at_full_shaft_(top_speed_m_s) {}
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
  // The thruster's measured shaft speed, percent of full ahead (the thrust model's input).
  void onShaftSpeed(TimeUs t, double percent);
  // The Health_Monitor's verdict on the pressure sensor: false while it is failed or silent.
  void onDepthTrusted(bool trusted) { depth_trusted_ = trusted; }
  bool depthTrusted() const { return depth_trusted_; }
  // Where the vehicle was put in the water, as the operator entered it (no fix needed to start).
  void setInitialPosition(double x_m, double y_m, double error_m);
  // Advances the position to `now` on the last velocity; false until a first position is known.
  bool propagate(TimeUs now);
  nav_state_t state(TimeUs now) const;
  // What moved the position at the last propagate: a nav_state_t::VELOCITY_* constant.
  std::int8_t velocitySource() const { return source_; }
  // The current last measured (bottom track minus water track, eq. 3.5.7), north and east, m/s;
  // zero until both have been seen together.
  Eigen::Vector2d current() const { return current_; }
  bool currentMeasured() const { return have_current_; }
  // The thrust model's speed through the water at full shaft speed, m/s.
  double speedAtFullShaft() const { return speed_at_full_shaft_; }

 private:
  Eigen::Vector3d bodyToLocal(const double v[3]) const;  // to north, east, up
  bool fresh(TimeUs last, TimeUs now) const;
  // The velocity over ground and its error growth per metre, from the best source there is now.
  std::int8_t chooseVelocity(TimeUs now, Eigen::Vector2d& velocity, double& drift_per_metre, double& drift_m_s) const;
  void learnCurrentAndSpeed(TimeUs t, TimeUs previous_water_track);

  bool have_position_ = false;
  double x_ = 0, y_ = 0;
  double vx_ = 0, vy_ = 0, vz_ = 0;
  bool velocity_valid_ = false;
  TimeUs last_velocity_ = -1;
  Eigen::Vector2d water_velocity_ = Eigen::Vector2d::Zero();
  TimeUs last_water_velocity_ = -1;
  TimeUs last_propagated_ = -1;
  Eigen::Vector2d current_ = Eigen::Vector2d::Zero();
  bool have_current_ = false;
  double shaft_percent_ = 0, model_speed_ = 0;  // the model's speed follows the shaft with the hull's lag
  TimeUs last_shaft_ = -1;
  double speed_at_full_shaft_;
  std::int8_t source_ = 0;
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
