#pragma once
#include <map>
#include <optional>
#include <memory>
#include <string>

#include <starfish/chart_room_t.hpp>
#include <starfish/mission_path_t.hpp>
#include <starfish/mission_tasks_t.hpp>

#include "common/chart.hpp"
#include "common/mission_script.hpp"
#include "common/vehicle_config.hpp"
#include "charted_obstacles.hpp"
#include "particle_planner.hpp"

namespace starfish {

// Thesis 3.4.1: translates mission N into its task sequence and plans the mission path from the
// vehicle's position through every mission point over the chart. Knows nothing of the bus.
class TaskPlanner {
 public:
  enum class Algorithm { ThetaStar, Particle };
  struct Plan {
    bool ok = false;
    std::string reason;
    mission_tasks_t tasks{};
    mission_path_t path{};
    double length_m = 0;
  };

  TaskPlanner(std::shared_ptr<const Chart> chart, Algorithm algorithm, ParticlePlannerSettings particle,
              VehicleLimits limits);
  // Plans from (x, y, z) through legs `first_leg` onwards; the result's path has revision `revision`.
  Plan plan(const Mission& mission, double x, double y, double z, int revision, std::size_t first_leg = 0);
  // The Chart Room's obstacle layer: every later plan goes round (or, where a leg is deep enough,
  // over) them, as shoals of their top-bound depth on the chart.
  void setObstacles(const chart_room_t& layer);
  // What a mission must fit besides its own ranges: the vehicle's speed and the chart's extent
  // (the depth is plan()'s to check, from wherever the vehicle is).
  MissionSurroundings surroundings() const;

 private:
  const PlanningGrid& gridFor(const PlanningGrid::Constraints& constraints);
  void chartObstacles(double raise_m);
  // The chart planned on is the known one within the mission's OperatingArea (all of it if none).
  void restrictTo(const std::vector<Point2>& area);
  double chartZ(Point2 p, double altitude_m, double maximum_depth_m) const;
  std::string whyBlocked(Point2 target, const PlanningGrid::Constraints& constraints) const;

  std::shared_ptr<const Chart> known_chart_;    // as loaded
  std::vector<Point2> area_;                    // the OperatingArea mission_chart_ is cut to
  std::shared_ptr<const Chart> mission_chart_;  // within the OperatingArea
  std::shared_ptr<const Chart> chart_;          // with the Chart Room's obstacles
  std::vector<ChartedObstacle> obstacles_;      // the Chart Room's, as last heard
  std::optional<double> charted_raise_m_ = 0.0; // chart_ has them, raised by this
  Algorithm algorithm_;
  ParticlePlannerSettings particle_;
  VehicleLimits limits_;
  std::map<std::tuple<double, double, double>, std::unique_ptr<PlanningGrid>> grids_;
};

std::optional<TaskPlanner::Algorithm> parsePlannerAlgorithm(const std::string& name);

}  // namespace starfish
