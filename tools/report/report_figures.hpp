#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/chart.hpp"
#include "common/inbox.hpp"
#include "operator/console/map_painter.hpp"

namespace starfish {

// What `starfish report` draws, gathered from a run's messages as its log replays them: the
// truth track with the seabed under it, the mission and its path, the Chart Room's obstacles, the
// Path_Executor's set-points, and every frame the modems carried.
class ReportCollector {
 public:
  ReportCollector(MessageBus& vehicle, const Channels& channels, MessageBus& mothership);
  void drain();

  struct TruthSample {
    double t_s, x, y, depth, seabed, bearing_deg;
  };
  struct SetPoint {
    double t_s, bearing_deg, depth_m;
  };
  // A frame on the link: the vehicle's sent or the mothership's heard, and the other way round.
  enum class FrameKind { VehicleSent, MothershipHeard, MothershipSent, VehicleHeard };
  struct LinkFrame {
    double t_s;
    FrameKind kind;
  };
  struct Losses {
    double t_s;
    int at_mothership, at_vehicle;  // cumulative frames lost at each receiver
  };
  const std::vector<TruthSample>& truth() const { return truth_; }
  const std::vector<SetPoint>& setPoints() const { return set_points_; }
  const std::vector<MapPoint>& missionPoints() const { return mission_; }
  double waypointRadius() const { return waypoint_radius_m_; }
  const std::vector<MapPoint>& path() const { return path_; }
  const std::vector<MapContent::Obstacle>& obstacles() const { return obstacles_; }
  const std::vector<LinkFrame>& frames() const { return frames_; }
  const std::vector<Losses>& losses() const { return losses_; }

 private:
  void addLosses(double t_s, const modem_stats_t& stats, bool mothership);

  Inbox vehicle_, mothership_;
  std::vector<TruthSample> truth_;
  std::vector<SetPoint> set_points_;
  std::vector<MapPoint> mission_, path_;
  double waypoint_radius_m_ = 0;
  std::vector<MapContent::Obstacle> obstacles_;
  std::vector<LinkFrame> frames_;
  std::vector<Losses> losses_;
};

struct ReportFigures {
  const Chart* chart = nullptr;  // the bathymetry under the top view; none: open water
  std::optional<MapPoint> abort_position;
  std::string title;             // on the top view: the log and the outcome
};

// Writes top-view.png, side-view.png, bearing.png, depth.png and link.png into `dir`; the files
// written, or an empty list and `problem` saying which could not be.
std::vector<std::filesystem::path> writeFigures(const ReportCollector& data, const ReportFigures& figures,
                                                const std::filesystem::path& dir, std::string& problem);

}  // namespace starfish
