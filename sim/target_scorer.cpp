#include "target_scorer.hpp"

#include <cmath>

#include "common/time.hpp"

namespace starfish::sim {

void TargetScorer::onTargets(const seabed_targets_t& list) {
  detections_.clear();
  for (const seabed_target_t& found : list.targets) {
    Detection d;
    d.t = toSeconds(found.utime);
    d.sequence = found.sequence;
    d.x = found.x_m;
    d.y = found.y_m;
    d.confidence = found.confidence;
    d.ground_range_m = found.ground_range_m;
    for (std::size_t i = 0; i < targets_.size(); ++i) {
      const double error = std::hypot(found.x_m - targets_[i].x, found.y_m - targets_[i].y);
      if (d.target < 0 || error < d.error_m) {
        d.target = static_cast<int>(i);
        d.error_m = error;
      }
    }
    detections_.push_back(d);
  }
}

}  // namespace starfish::sim
