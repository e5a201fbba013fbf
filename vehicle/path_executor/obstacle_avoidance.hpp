#pragma once
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace starfish {

// An obstacle in the Chart Room, as the Path_Executor hears of it (CHART_ROOM, PATH_OBSTACLES).
struct KnownObstacle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // north, east
  double radius = 0;                                 // in plan, metres
  double top_z = 0;                                  // upper bound of its top, z up
};

// Does the segment a-b come within `radius` of `centre`?
bool segmentMeetsDisc(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& centre, double radius);

struct AvoidanceSettings {
  double react_within_m = 60;     // a threat whose entry is nearer than this is acted on (the sonar's range)
  double margin_m = 3;            // passed this much wider than SafetyDistance: the track's error while going round
  double detour_limit_m = 250;    // a way round longer than this asks the Task_Planner for a new path
  double surface_clearance_m = 1; // going over never brings the vehicle nearer the surface than this
  double decide_within_m = 10;    // going over is given up this near the inflated obstacle if it still cannot clear it
  double lookahead_m = 20;        // the path following's line-of-sight distance
  double climb_pitch_rad = 0.52;  // going over climbs at up to this pitch (30 deg, within the vehicle's limit)
};

// Thesis 3.5.3, ObstacleAvoidance: takes the vehicle past obstacles on its path that the chart did
// not know, round them at the leg's depth (depth mode) or over them on the leg's course (altitude
// mode); asks for a new path when the way round is too long or blocked; and, when no safe
// manoeuvre exists, says so. Knows nothing of the bus.
class ObstacleAvoidance {
 public:
  enum class Mode { Depth, Altitude };
  struct Threat {
    KnownObstacle obstacle;
    double safety_distance = 0;
    Eigen::Vector2d entry = Eigen::Vector2d::Zero();  // where the path enters it, inflated
  };
  struct Situation {
    Mode mode = Mode::Depth;
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    double depth = 0;                   // of the vehicle
    double minimum_altitude = 0;
    Eigen::Vector2d segment_from = Eigen::Vector2d::Zero(), segment_to = Eigen::Vector2d::Zero();
    const std::vector<Threat>* threats = nullptr;        // on the path, nearest first
    const std::vector<KnownObstacle>* known = nullptr;   // the whole Chart Room
  };
  struct Order {
    enum class Kind { FollowPath, SteerTo, HoldAbove, Replan, Blocked };
    Kind kind = Kind::FollowPath;
    Eigen::Vector2d steer_to = Eigen::Vector2d::Zero();  // SteerTo: a point to head straight for
    double depth_ceiling = 0;                            // HoldAbove: hold no deeper than this, climbing at up to climb_pitch_rad
    std::string reason;                                  // Replan and Blocked: why, naming the obstacle
    bool stop_to_rise = false;                           // HoldAbove: the climb does not fit the way left: keep station and rise

    static Order steerTo(const Eigen::Vector2d& point);
    static Order holdAbove(double depth_ceiling, bool stop_to_rise);
    static Order replan(std::string reason);
    static Order blocked(std::string reason);
  };

  explicit ObstacleAvoidance(AvoidanceSettings settings = {}) : settings_(settings) {}
  Order guide(const Situation& s);
  // A new path (a replan) was loaded: what was being avoided is looked at afresh.
  void pathChanged() { active_.reset(); }
  bool avoiding() const { return active_.has_value(); }
  int manoeuvres() const { return manoeuvres_; }
  std::vector<std::string> takeNotes();

 private:
  struct Disc {
    Eigen::Vector2d centre;
    double radius;  // inflated: SafetyDistance and the margin included
    double top_z;
  };
  struct Manoeuvre {
    Mode mode;
    std::vector<Disc> group;  // obstacles too close together to pass between
    int side;                 // +1: pass them to starboard of the vehicle's track, -1: to port
    double safety;
    bool rising = false;        // altitude mode: stopped short of them, rising until above the ceiling
    bool side_changed = false;  // depth mode: the other side is tried once
  };
  std::optional<Order> begin(const Situation& s);
  Order goRound(const Situation& s);
  Order goOver(const Situation& s);
  bool passed(const Situation& s, const Manoeuvre& m) const;
  std::vector<Disc> groupAround(const KnownObstacle& seed, double safety, const Situation& s) const;
  std::optional<double> tangentBearing(const Situation& s, const std::vector<Disc>& group, int side) const;
  double detourLength(const Situation& s, const std::vector<Disc>& group, int side) const;

  AvoidanceSettings settings_;
  std::optional<Manoeuvre> active_;
  int manoeuvres_ = 0;
  std::vector<std::string> notes_;
};

}  // namespace starfish
