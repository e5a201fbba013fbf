#pragma once
#include <vector>

#include <starfish/seabed_targets_t.hpp>

#include "environment.hpp"

namespace starfish::sim {

// Scores the Scientists' seabed target detections against the targets the world holds: each
// detection is matched to the nearest true target, and its position error is the distance.
class TargetScorer {
 public:
  struct Detection {
    double t = 0;
    int sequence = 0;
    double x = 0, y = 0, confidence = 0, ground_range_m = 0;
    int target = -1;      // index of the nearest true target (in --target order); -1 if none
    double error_m = 0;   // distance to it, metres
  };
  void setTargets(std::vector<SeabedTarget> targets) { targets_ = std::move(targets); }
  // The whole list as SEABED_TARGETS sends it: it replaces what was seen before.
  void onTargets(const seabed_targets_t& list);
  const std::vector<Detection>& detections() const { return detections_; }
  const std::vector<SeabedTarget>& targets() const { return targets_; }

 private:
  std::vector<SeabedTarget> targets_;
  std::vector<Detection> detections_;
};

}  // namespace starfish::sim
