#pragma once
#include <Eigen/Geometry>
#include <numbers>

namespace starfish {

// How well the navigation knows the pitch in steady flight: a degree (compass/IMU, docs/obstacles.md).
inline constexpr double kPitchUncertaintyRad = std::numbers::pi / 180;

// Body (forward, starboard, down) to local (north, east, down): the z-y-x Euler rotation by
// heading (clockwise from north), pitch (nose up) and roll (starboard down), radians.
inline Eigen::Matrix3d bodyToNed(double heading, double pitch, double roll) {
  return (Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace starfish
