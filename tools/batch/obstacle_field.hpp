#pragma once
#include <string>
#include <vector>

#include "batch_spec.hpp"
#include "sim/environment.hpp"
#include "sim/scenario.hpp"

namespace starfish::batch {

// The uncharted obstacles of one case (docs/batch.md, "Obstacles"): each group's count drawn,
// each obstacle placed at a random point of the mission's track (the start, then each leg's
// point in turn) and offset across it; walls and rings as rows and circles of cylinders.
struct ObstacleField {
  std::vector<sim::Obstacle> obstacles;
  std::vector<int> counts;          // per group, as drawn
  int within_safety_distance = 0;   // obstacles whose side is within SafetyDistance of the track
  std::vector<std::string> notes;   // cylinders left out, and why
};

ObstacleField placeObstacles(const BatchSpec& spec, const sim::StartPose& start, int case_index);

}  // namespace starfish::batch
