#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <string>

namespace starfish {

// What the Path_Executor measured while the vehicle made no headway towards its waypoint.
struct HeadwayEvidence {
  double thrust_commanded_percent = 0;
  bool thruster_answers = false;     // its driver reports (ACTUATORS); false without power
  double shaft_percent = 0;          // measured shaft speed, percent of full ahead
  bool battery_valid = false;
  double battery_remaining_wh = 0;
  std::int8_t velocity_source = 0;   // nav_state_t::VELOCITY_*
  double water_speed_m_s = 0;        // through the water: water track, else the thrust model
  bool water_speed_measured = false; // from the DVL's water track, not the thrust model
  Eigen::Vector2d current = Eigen::Vector2d::Zero();  // eq. 3.5.7's estimate, north and east, m/s
  Eigen::Vector2d to_waypoint = Eigen::Vector2d::UnitX();  // unit vector
};

// Why there was no headway, named from the evidence, first cause first: the power and thruster,
// then the navigation, then a current measured against the speed through the water. What none of
// them explains is said as the numbers themselves, never guessed (docs/captain.md).
std::string noProgressReason(const HeadwayEvidence& e);

}  // namespace starfish
