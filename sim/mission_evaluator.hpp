#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <starfish/chart_room_t.hpp>
#include <starfish/ground_truth_t.hpp>
#include <starfish/leg_progress_t.hpp>
#include <starfish/mission_path_t.hpp>
#include <starfish/mission_state_t.hpp>
#include <starfish/mission_tasks_t.hpp>
#include <starfish/safety_action_t.hpp>
#include <starfish/sim_event_t.hpp>

#include "common/time.hpp"
#include "target_scorer.hpp"
#include "track_scorer.hpp"

namespace starfish::sim {

// Scores a simulated mission from the ground truth against the planned path: what the thesis's
// figures show, as numbers. Not a C2 component: it is allowed to see the truth.
class MissionEvaluator {
 public:
  struct StationKeeping {
    double duration_s = 0;
    double within_radius_fraction = 0;
    double depth_error_max_m = 0;
  };
  // The true altitude over an altitude leg, from the first sample within kAltitudeSettledM of the
  // ordered one (the dive or climb onto it is not scored) to the leg's end.
  struct AltitudeLeg {
    int leg = 0;
    double ordered_m = 0;
    double min_m = 1e9, max_m = -1e9;
    bool settled = false;
  };
  static constexpr double kAltitudeSettledM = 0.5;
  struct Event {
    double t;
    std::string source, event;
  };

  void onTruth(const ground_truth_t& truth);
  void onPath(const mission_path_t& path);
  void onTasks(const mission_tasks_t& tasks) { tasks_ = tasks; }
  void onProgress(const leg_progress_t& progress);
  void onState(const mission_state_t& state);
  void onEvent(const sim_event_t& event);
  void onChartRoom(const chart_room_t& layer);
  void onSeabedTargets(const seabed_targets_t& list) { targets_.onTargets(list); }
  // Seabed targets in the world and the detections scored against them.
  TargetScorer& targets() { return targets_; }
  const TargetScorer& targets() const { return targets_; }
  void onSafety(const safety_action_t& action) {
    safety_.push_back({toSeconds(action.utime), action.action, action.cause, action.reason});
  }

  double distance() const { return distance_; }
  // Those reached before the last path change and those of the path flown since.
  int waypointsTotal() const { return path_ ? reached_before_path_ + path_->count : 0; }
  int waypointsReached() const { return static_cast<int>(reached_.size()); }
  // Cross-track error, turn overshoot and bearing oscillation against the segment being flown.
  const TrackScorer& track() const { return track_; }
  double bearingErrorMeanDeg() const;
  // Most heading change while steering to any one waypoint: over 360 means a loop around it.
  double maxTurnPerWaypointDeg() const;
  // Obstacle contacts and seabed contacts, each counted once while it lasts (docs/batch.md: a run
  // with either is no success).
  int collisions() const { return last_ ? last_->collisions : 0; }
  int seabedContacts() const { return last_ ? last_->seabed_contacts : 0; }
  double energyUsedWh() const { return last_ ? last_->energy_used_wh : 0; }
  double minClearance() const { return min_clearance_; }
  double maxDepth() const { return max_depth_; }
  double minAltitude() const { return min_altitude_; }
  const std::optional<ground_truth_t>& lastTruth() const { return last_; }
  std::vector<StationKeeping> stationKeeping() const;
  std::vector<AltitudeLeg> altitudeLegs() const;
  const std::vector<Event>& events() const { return events_; }
  // Obstacles the Chart Room held at most, found by the sonar and not on the chart: its discs that
  // touch (within 1 m) count as one, as the Chart Room keeps a long obstacle as a chain of discs.
  int obstaclesDetected() const { return obstacles_marked_; }
  struct Manoeuvres {
    int depth = 0, altitude = 0;  // by avoidance mode
  };
  const Manoeuvres& avoidanceManoeuvres() const { return manoeuvres_; }
  struct SafetyAction {
    double t;
    std::int8_t action;  // safety_action_t::ABORT or EMERGENCY
    std::string cause;   // the device or limit (safety_action_t.cause)
    std::string reason;
  };
  const std::vector<SafetyAction>& safetyActions() const { return safety_; }
  // Replans the Task_Planner answered, with a path or without.
  int replans() const { return replans_; }
  const mission_state_t& state() const { return state_; }
  // Where the vehicle was when the mission was aborted (north, east), if it was.
  const std::optional<std::pair<double, double>>& abortPosition() const { return abort_position_; }

 private:
  struct Episode {
    int leg;  // a keep is one per mission leg, whatever path revision carries it
    double start_s = 0, end_s = 0;
    int samples = 0, inside = 0;
    double depth_error_max = 0;
  };
  double radiusOfLeg(int leg) const;
  void scoreAltitude(double altitude);

  int obstacles_marked_ = 0;
  Manoeuvres manoeuvres_;
  int replans_ = 0;
  std::vector<SafetyAction> safety_;
  std::optional<ground_truth_t> last_;
  std::optional<mission_path_t> path_;
  std::optional<mission_tasks_t> tasks_;
  std::optional<leg_progress_t> progress_;
  mission_state_t state_{};
  std::vector<int> reached_;
  int reached_before_path_ = 0;
  std::vector<Episode> episodes_;
  std::vector<Event> events_;
  TrackScorer track_;
  TargetScorer targets_;
  double distance_ = 0;
  double bearing_error_sum_ = 0;
  long bearing_samples_ = 0;
  double min_clearance_ = 1e9, max_depth_ = 0, min_altitude_ = 1e9;
  std::map<int, double> turn_per_waypoint_;
  std::map<int, AltitudeLeg> altitude_legs_;
  std::optional<double> last_heading_;
  std::optional<std::pair<double, double>> abort_position_;
};

}  // namespace starfish::sim
