#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/diagnostics.hpp"
#include "common/mission_script.hpp"
#include "distribution.hpp"

namespace starfish::batch {

// Uncharted obstacles the generator places near the mission's legs (docs/batch.md, "Obstacles").
// A cylinder stands on the seabed; a wall is a row of touching cylinders (a breakwater of piles,
// `thickness_m` across); a ring is pillars round a waypoint, evenly spaced.
struct ObstacleGroup {
  enum class Kind { Cylinder, Wall, Ring };
  Kind kind = Kind::Cylinder;
  Distribution count, height_m, radius_m, offset_m, length_m, thickness_m, angle_deg, ring_radius_m, pillars;
  int line = 0;
};

// A fault injected into every case: its kind as `starfish sim --fault` takes it ("thruster",
// "dropout:dvl", ...), the time, and for the kinds that take them a factor and a duration.
struct FaultSpec {
  Distribution kind, at_s, factor, duration_s;
  int line = 0;
};

// A `starfish sim` option VALUE or NAME=VALUE whose value varies: --modem KEY=V, --limit NAME=V.
struct NamedSetting {
  std::string name;
  Distribution value;
};

// A batch of randomised missions, read from its spec file (XML, docs/batch.md). Every path in it
// is relative to the spec's folder.
struct BatchSpec {
  std::string file;
  int runs = 0;
  std::uint64_t seed = 1;
  double case_timeout_s = 600;  // wall seconds: a case still running after it is a HANG
  std::optional<double> max_time_s;  // starfish sim --max-time
  std::string mission_file;
  int mission_number = 1;
  Mission mission;               // the mission itself, for placing obstacles on its legs
  std::string config_file;       // "" = starfish sim's default
  std::string chart_file;        // what the vehicle knows; "" = a flat seabed of seabed_depth_m
  double seabed_depth_m = 50;
  std::string world_chart_file;  // "" = the sea is what the vehicle knows
  std::optional<Distribution> avoidance, navigation;
  Distribution current_speed_kn, current_bearing_deg, current_variation_m_s;
  Distribution start_x, start_y, start_z, start_heading_deg;
  std::vector<ObstacleGroup> obstacles;
  double clear_of_start_m = 30;      // no obstacle nearer the start pose
  std::optional<double> clear_of_waypoints_m;  // nor a waypoint (rings excepted); default WaypointRadius + 5
  std::vector<std::pair<Distribution, Distribution>> targets;  // x, y
  std::vector<FaultSpec> faults;
  std::vector<NamedSetting> modem, limits;
  // Of the spec's text and of every file it names: a batch directory made from another spec, or
  // the same spec over other files, is refused (batch_directory.hpp).
  std::uint64_t hash = 0;
};

// Nullopt, with every problem at FILE:LINE in `out`, when the spec or a file it names is wrong.
std::optional<BatchSpec> loadBatchSpec(const std::string& path, Diagnostics& out);

}  // namespace starfish::batch
