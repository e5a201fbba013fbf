#pragma once
#include <deque>
#include <vector>

#include <starfish/chart_room_t.hpp>
#include <starfish/mission_path_t.hpp>
#include <starfish/mission_tasks_t.hpp>
#include <starfish/obstacle_report_t.hpp>
#include <starfish/obstacle_threat_t.hpp>
#include <starfish/sonar_scan_t.hpp>

#include "chart_room.hpp"
#include "common/time.hpp"
#include "collision_check.hpp"

namespace starfish {

struct CheckerSettings {
  double range_noise_m = 0.1;  // 1-sigma range noise of the sonar
  double cluster_gap_m = 3;    // returns on neighbouring beams nearer than this (plus the beams' width there) are one obstacle
  int scans_kept = 8;          // scans waiting for the Obstacle_Detector's report on them
};

// Thesis 3.5.2: marks the Obstacle_Detector's returns that the chart does not explain in the Chart
// Room, brackets each obstacle's top with the scans that see it or sweep over it, and checks the
// path being flown against every marked obstacle (Algorithm 2, done robustly). Knows nothing of the bus.
class ChartChecker {
 public:
  ChartChecker(Chart chart, CheckerSettings settings) : room_(std::move(chart)), settings_(settings) {}
  void onScan(const sonar_scan_t& scan);
  // Marks the report's unexplained returns and lowers the bounds its scan proves; true when the
  // Chart Room changed.
  bool onReport(const obstacle_report_t& report);
  const ChartRoom& room() const { return room_; }
  chart_room_t layer(TimeUs now, int revision) const;
  // The marked obstacles that `path` (from the vehicle, then its remaining waypoints) enters,
  // each inflated by the SafetyDistance of the leg of the segment that enters it; nearest first.
  // `first_waypoint` is the index in the mission path of path[1].
  obstacle_threat_t threats(const PathPoints& path, int first_waypoint, const mission_path_t& mission_path,
                            const mission_tasks_t& tasks) const;
  void forgetObstacles() { room_.forgetObstacles(); }

 private:
  std::vector<MarkedObstacle> unexplainedClusters(const obstacle_report_t& report, const sonar_scan_t& scan) const;
  bool lowerBoundsSweptOver(const obstacle_report_t& report, const sonar_scan_t& scan);
  double pitchUncertainty(const obstacle_report_t& report) const;

  ChartRoom room_;
  CheckerSettings settings_;
  std::deque<sonar_scan_t> scans_;
  double last_pitch_rad_ = 0;  // of the last report that could see
};

// The inflated obstacle of Algorithm 2 for a marked one: the square round its disc grown by
// `safety_distance`, sides along and across `axis` (the path's direction), its top raised by it.
InflatedObstacle inflateMarked(const MarkedObstacle& obstacle, double safety_distance, const Eigen::Vector2d& axis);

}  // namespace starfish
