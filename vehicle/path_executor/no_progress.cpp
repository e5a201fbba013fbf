#include "no_progress.hpp"

#include <cmath>
#include <numbers>

#include <starfish/nav_state_t.hpp>

#include "common/numbers.hpp"

namespace starfish {
namespace {

constexpr double kThrustingPercent = 20;  // a thrust command this high should turn the shaft
constexpr double kStalledShaftPercent = 5;
constexpr double kCurrentShare = 0.8;     // a head current this share of the water speed stops headway

std::string speed(double m_s) { return formatRounded(m_s, 2) + " m/s"; }

std::string sourceName(std::int8_t source) {
  switch (source) {
    case nav_state_t::VELOCITY_BOTTOM_TRACK: return "the DVL's bottom track";
    case nav_state_t::VELOCITY_WATER_TRACK: return "the DVL's water track (no bottom lock)";
    case nav_state_t::VELOCITY_THRUST_MODEL: return "the thrust model (DVL lost)";
    default: return "nothing (no DVL, no thruster feedback)";
  }
}

}  // namespace

std::string noProgressReason(const HeadwayEvidence& e) {
  if (e.battery_valid && e.battery_remaining_wh <= 0) return "the battery is empty";
  if (!e.thruster_answers) return "the thruster's driver does not answer";
  if (e.thrust_commanded_percent >= kThrustingPercent && e.shaft_percent < kStalledShaftPercent)
    return "the thruster turns at " + formatRounded(e.shaft_percent, 0) + " % of full shaft speed for " +
           formatRounded(e.thrust_commanded_percent, 0) + " % commanded";
  if (e.velocity_source == nav_state_t::VELOCITY_NONE)
    return "no velocity estimate (no DVL, no thruster feedback): the position moves only with GPS fixes";
  const double head_current = -e.current.dot(e.to_waypoint);
  const std::string through_water =
      speed(e.water_speed_m_s) + " through the water (" + (e.water_speed_measured ? "DVL water track" : "thrust model") + ")";
  if (head_current > 0 && head_current >= kCurrentShare * e.water_speed_m_s) {
    const double from_deg = std::round(wrapTwoPi(std::atan2(-e.current.y(), -e.current.x())) * 180 / std::numbers::pi);
    return "a current of " + speed(e.current.norm()) + " from " + formatNumber(from_deg) + " deg, " + speed(head_current) +
           " of it against " + through_water + "; velocity from " + sourceName(e.velocity_source);
  }
  return "no headway at " + through_water + ", head current " + speed(std::max(head_current, 0.0)) +
         "; velocity from " + sourceName(e.velocity_source);
}

}  // namespace starfish
