#pragma once
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <starfish/nav_state_t.hpp>
#include <starfish/obstacle_report_t.hpp>
#include <starfish/sonar_scan_t.hpp>

#include "common/time.hpp"

namespace starfish {

// Where the sonar is and how it points, from NAV_STATE: the angles and lengths of thesis 3.5.1.
struct SonarPose {
  double x_m = 0, y_m = 0, z_m = 0;         // the sonar head, local north, east, up
  double heading_rad = 0, pitch_rad = 0, roll_rad = 0;  // pitch nose up positive
  double depth_m = 0;                       // of the sonar head below the surface
  double altitude_m = 0;                    // AUV_Altitude of the sonar head (eq. 3.5.3, by the Navigator)
};
// The sonar `forward_m` ahead of the vehicle's centre along its tail-nose axis.
SonarPose sonarPose(const nav_state_t& nav, double forward_m);

// The echo lengths at which one beam meets the surface and the seabed (eqs. 3.5.1-3.5.5), both
// taken `margin_m` nearer, the seabed rising ahead at `seabed_slope` (rise over run); infinite
// when the beam's edge points away from them.
struct EchoLimits {
  double surface_length_m;  // S_Length
  double seabed_length_m;   // B_Length
};
EchoLimits echoLimits(const SonarPose& pose, double beam_angle_rad, double beam_height_rad, double margin_m,
                      double seabed_slope);

// One return located by eq. 3.5.6 on its beam's axis, with the beam's vertical extent there.
struct LocatedEcho {
  double x_m, y_m, z_m;
  double z_beam_bottom_m, z_beam_top_m;
  double range_m, beam_angle_rad;
};
LocatedEcho locateEcho(const SonarPose& pose, double beam_angle_rad, double beam_height_rad, double range_m);

// A beam's angle with its cosine and sine.
struct BeamAngle {
  explicit BeamAngle(double angle_rad) : rad(angle_rad), cos(std::cos(angle_rad)), sin(std::sin(angle_rad)) {}
  double rad, cos, sin;
};
// The EVENTS note for a newly confirmed obstacle; the bearing is the beam's, starboard positive.
std::string describeObstacle(const LocatedEcho& obstacle);

struct DetectorSettings {
  int persistence_scans = 3;          // consecutive scans that make a return an obstacle
  double range_noise_m = 0.1;         // 1-sigma range noise of the sonar
  double boundary_margin_m = 0.5;     // the surface and seabed are taken this much nearer than measured
  double seabed_slope = 0.05;         // the seabed ahead may rise this steeply (rise over run) and be seabed
  double sonar_forward_m = 0.8;       // the sonar head ahead of the vehicle's centre
  double same_obstacle_m = 10;        // a newly confirmed point this near a confirmed one is the same obstacle
  TimeUs stale_after = kMicrosPerSecond;  // scans and navigation older than this leave the detector blind
};

// Thesis 3.5.1: filters the surface and the seabed out of each FLS scan, locates what is left and
// confirms a return as an obstacle once it has persisted over `persistence_scans` scans.
class ObstacleDetector {
 public:
  explicit ObstacleDetector(DetectorSettings settings = {}) : settings_(settings) {}
  void onNavState(const nav_state_t& nav) { nav_ = nav; }
  void onScan(const sonar_scan_t& scan);
  // Why the detector cannot see at `now`, or nothing when it sees.
  std::optional<std::string> blindness(TimeUs now) const;
  // The confirmed obstacles of the last scan; blind (and empty) when blindness(now) says so.
  obstacle_report_t report(TimeUs now) const;
  // Points confirmed since the last call that are not part of an already confirmed obstacle.
  std::vector<LocatedEcho> takeNewObstacles();
  // Within this distance a return is the same as last scan's: range noise along the beam, the
  // beam's width across it.
  double positionTolerance(double range_m, double beam_width_rad) const;

 private:
  struct Track {
    LocatedEcho last{};
    int consecutive_scans = 0;  // the scans in a row that had this return
    bool seen_this_scan = false;
  };
  std::optional<std::string> scanBlindness(const sonar_scan_t& scan) const;
  struct ScanReturns {
    std::vector<LocatedEcho> echoes;  // shorter than S_Length and B_Length
    double reach_m;                   // the shortest beam's min(S_Length, B_Length, maximum range)
  };
  ScanReturns nearReturns(const sonar_scan_t& scan, const SonarPose& pose);
  void track(const std::vector<LocatedEcho>& echoes, double beam_width_rad);
  // Near a point confirmed in an earlier scan or announced in this one.
  bool partOfKnownObstacle(const LocatedEcho& echo) const;
  bool confirmed(const Track& t) const { return t.consecutive_scans >= settings_.persistence_scans; }

  DetectorSettings settings_;
  std::optional<nav_state_t> nav_;
  TimeUs last_scan_ = -1;
  std::optional<std::string> scan_blindness_ = "no sonar scan yet";
  double reach_m_ = 0;  // of the last scan that could see
  SonarPose pose_;      // of the last scan that could see
  bool seen_before_ = false;     // a scan could see since the last silence
  double pitch_change_rad_ = 0;  // from the scan before it
  double beam_height_rad_ = 0;
  std::vector<Track> tracks_;
  // The beams of the last scan, kept from scan to scan since the sonar's beams do not move: their
  // sines and cosines are worked out again only for an angle that changed.
  std::vector<BeamAngle> beams_;
  std::vector<LocatedEcho> new_obstacles_;
};

}  // namespace starfish
