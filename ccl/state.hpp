#pragma once
#include <string>
#include <variant>
#include <vector>

#include "fields.hpp"
#include "frame.hpp"

namespace starfish::ccl {

// MDAT_STATE, mode 14: the standard CCL vehicle state, as real CCL equipment sends it; the emergency
// beacon's frame.
struct State {
  double latitude = 0, longitude = 0;  // degrees
  double fix_age = 0;                  // seconds, in steps of 4, saturating at 1020
  TimeDate time;
  double heading = 0;                  // degrees
  double depth = 0;                    // metres
  int mission_mode = 0;                // 0 completed, 1 manual, 2 test, 3 fault, 5 redirect, 6 normal (3 bits)
  std::uint32_t faults = 0;
  int faults_2 = 0;
  int mission_leg = 0;
  double est_velocity = 0;             // m/s
  int objective_index = 0;
  double watts = 0;
  double lat_goal = 0, lon_goal = 0;   // degrees
  int battery_percent = 0;
  double gfi = 0, oil = 0;             // percent, in steps of 100/31
  double pitch = 0;                    // degrees, in steps of 180/63, clamped to +-90
};
inline constexpr std::uint8_t kModeState = 0x0E;
std::variant<Frame, std::string> encode(const State& state);
std::variant<State, DecodeError> decodeState(const Frame& frame);

// The names of the set fault bits (shared CCL.md, MDAT_STATE bytes 14-17), lowest bit first:
// "voltage", "current", "ground fault", ..., and "bit 0x10000" for a bit CCL does not name.
std::vector<std::string> faultNames(std::uint32_t faults);

}  // namespace starfish::ccl
