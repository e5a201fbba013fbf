#pragma once
#include <Eigen/Core>
#include <limits>
#include <optional>
#include <vector>

#include "common/attitude.hpp"
#include "common/chart.hpp"

namespace starfish {

// One forward-looking-sonar beam's return as the Chart_Checker receives it: where the beam
// started, where its axis pointed, how tall its fan is, and the range it measured.
struct BeamReturn {
  Eigen::Vector3d origin;      // transducer, local frame (x north, y east, z up), metres
  double azimuth = 0;          // beam axis, radians clockwise from north
  double elevation = 0;        // beam axis above the horizontal, radians
  double beam_height = 0.61;   // the fan's vertical extent, radians (35 deg)
  double range = 0;            // metres
};

// An obstacle the chart did not know, kept for the rest of the mission.
// Its top is bracketed, never measured (the FLS gives no elevation): an echo says something stood
// above its beam's lower edge; a fan that sweeps over the obstacle without an echo says nothing of
// it stood above that fan's lower edge. Until a fan has swept over it, its top is taken at the
// upper edge of the beam that first saw it, raised only by an echo from above that (docs/
// obstacles.md, The top of an obstacle). `top_z` is max(seen_top_z, min(that, swept_top_z)).
struct MarkedObstacle {
  Eigen::Vector2d centre;  // north, east
  double radius = 0;       // metres, in plan
  double top_z = 0;        // upper bound of its top, z up
  double bottom_z = 0;     // its foot, z up
  double seen_top_z = -std::numeric_limits<double>::infinity();  // the highest lower beam edge that had an echo
  double swept_top_z = std::numeric_limits<double>::infinity();  // the lowest lower fan edge that swept over it
};

// The Chart Room (thesis 3.5.2): the mission chart's depth grid and forbidden zones, plus the
// obstacles found since. Knows nothing of the bus.
class ChartRoom {
 public:
  explicit ChartRoom(Chart chart) : chart_(std::move(chart)) {}

  // The range at which the charted seabed would return this beam: the nearest over its fan.
  std::optional<double> chartedRange(const BeamReturn& r, double max_range) const;
  // Known terrain: the charted seabed explains the return to within three sigma of range noise,
  // the relief the chart's cells can hide about where the fan meets it, and the range the pitch's
  // uncertainty moves that point by, both seen at the ray's grazing angle. A charted up-slope is
  // not an obstacle.
  bool explainedByChart(const BeamReturn& r, double max_range, double range_noise,
                        double pitch_uncertainty_rad = kPitchUncertaintyRad) const;
  // Adds an obstacle, merged with any it overlaps; true when it is new or grew.
  bool mark(const MarkedObstacle& obstacle);
  // A fan passed over obstacle `index` without an echo: its top is below `bound`. True when that
  // lowered the top bound (never below the highest echo seen on it).
  bool lowerTop(std::size_t index, double bound);
  const std::vector<MarkedObstacle>& obstacles() const { return obstacles_; }
  const Chart& chart() const { return chart_; }
  void forgetObstacles() {
    obstacles_.clear();
    echo_top_z_.clear();
  }

 private:
  struct ChartedHit {
    double range;
    Eigen::Vector3d point;
    double grazing;  // radians below the horizontal
  };
  std::optional<ChartedHit> chartedHit(const BeamReturn& r, double max_range) const;
  double reliefAround(double x, double y) const;

  Chart chart_;
  std::vector<MarkedObstacle> obstacles_;
  std::vector<double> echo_top_z_;  // per obstacle: the top bound from its echoes
};

}  // namespace starfish
