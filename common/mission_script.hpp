#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "common/diagnostics.hpp"
#include "common/polygon.hpp"

namespace starfish {

// Mission script model (thesis 3.4.1, Tables 3.1-3.2). Frame: x north, y east, z up, metres.

// How the vehicle gets past an obstacle the chart did not know (thesis 3.5.3): round it at the
// leg's depth, or over it on the leg's course.
enum class AvoidanceMode { Depth, Altitude };
const char* nameOf(AvoidanceMode mode);  // "depth", "altitude"
std::optional<AvoidanceMode> parseAvoidanceMode(const std::string& name);

// How far a leg must keep from MaximumDepth and MinimumAltitude: the depth loop overshoots a dive
// by up to 0.7 m (docs/navigation.md), and the altimeter reads 0.05 m noise over relief.
inline constexpr double kDepthKeepingMarginM = 1.0;

// The physical range of every number in a mission script (docs/robustness.md). Beyond them a
// number is an input error at its FILE:LINE: no mission needs more, and larger ones would
// overflow a time in microseconds or make the planner's work unbounded.
struct MissionRanges {
  static constexpr double kMaxCruisingSpeedMS = 10;    // m/s; a vehicle's own maximum is checked too
  static constexpr double kMaxSafetyDistanceM = 1'000;
  static constexpr double kMaxWaypointRadiusM = 1'000;
  static constexpr double kMaxDepthM = 11'000;         // MaximumDepth, a leg's depth and altitude
  static constexpr double kMaxMinimumAltitudeM = 1'000;
  static constexpr double kMaxTimeOutMin = 100'000;    // about 69 days: far beyond any battery
  static constexpr double kMaxDurationS = 1'000'000;   // a leg's or a payload's duration
  static constexpr double kMaxReachM = 1'000'000;      // |x| and |y| of a leg or an OperatingArea vertex
  static constexpr std::size_t kMaxLegs = 256;         // legs of a mission: MODIFY_PATH's leg index is one byte
};

struct MissionParameters {
  double cruising_speed_m_s = 0;
  double safety_distance_m = 0;
  double waypoint_radius_m = 0;
  double maximum_depth_m = 0;
  double minimum_altitude_m = 0;
  AvoidanceMode avoidance = AvoidanceMode::Depth;  // AvoidanceMode, optional everywhere
};

struct Payload {
  std::string device;
  std::optional<double> duration_s;  // absent: on for the whole leg
  int line = 0;
};

enum class LegType { Steer, StationKeeping };

struct Leg {
  LegType type = LegType::Steer;
  double x = 0, y = 0, z = 0;        // z = -depth; 0 on an altitude leg
  std::optional<double> altitude_m;  // given instead of z: hold this height above the seabed
  std::optional<double> duration_s;  // STATIONKEEPING only; absent: keep until CONTINUE
  MissionParameters parameters;      // effective: mission defaults with this leg's overrides
  std::vector<Payload> payloads;
  int line = 0;
};

// LostLink, a mission parameter: what the vehicle does when the acoustic link has been silent for
// the Signalling_Officer's lost_link_s (docs/acoustic.md).
enum class LostLinkRule { Continue, AbortToStart };
const char* nameOf(LostLinkRule rule);  // "continue", "abort_to_start"

struct Mission {
  int number = 0;
  double timeout_min = 0;
  MissionParameters defaults;
  std::vector<Point2> operating_area;  // OperatingArea, a mission parameter; empty: the chart's extent
  LostLinkRule lost_link = LostLinkRule::Continue;  // LostLink, a mission parameter
  std::vector<Leg> legs;
  int line = 0;
};

struct MissionScript {
  std::string file;
  std::vector<Mission> missions;
  const Mission* find(int number) const;
};

std::optional<MissionScript> parseMissionScript(const std::string& text, const std::string& file, Diagnostics& out);
std::optional<MissionScript> loadMissionScript(const std::string& path, Diagnostics& out);

// One step of the translated task sequence (thesis Fig. 3.2).
struct MissionTask {
  enum class Type { Steer, StationKeeping, PayloadOn, PayloadOff };
  Type type = Type::Steer;
  int leg = 0;
  double x = 0, y = 0, z = 0;
  std::optional<double> altitude_m;  // as Leg::altitude_m
  double duration_s = -1;  // STATIONKEEPING/PAYLOAD_ON duration; < 0 open-ended
  std::string device;
  MissionParameters parameters;
};

// What a mission is checked against beyond its own ranges, where the caller knows it: the
// vehicle's limits (its maximum speed and depth) and the chart's extent. Every problem is an
// error at the leg's (or the mission's) line in `file`.
struct MissionSurroundings {
  std::optional<double> maximum_speed_m_s, maximum_depth_m;
  struct Extent {
    double min_x, max_x, min_y, max_y;
    std::string chart;  // named in the message
  };
  std::optional<Extent> chart;
};
void checkMissionWithin(const Mission& mission, const MissionSurroundings& surroundings, const std::string& file,
                        Diagnostics& out);

std::vector<MissionTask> toTaskSequence(const Mission& mission);
const char* nameOf(MissionTask::Type type);

}  // namespace starfish
