#include "depth_fallback.hpp"

#include <algorithm>
#include <cmath>

namespace starfish {

void DepthFallback::onDepth(double depth_m) {
  if (!std::isfinite(depth_m)) return;
  if (last_reading_ != depth_m) {
    anchor_depth_ = depth_m;
    anchor_travel_ = travel_.total();
  }
  last_reading_ = depth_m;
}

void DepthFallback::onDownSpeed(TimeUs t, double down_m_s) {
  if (std::isfinite(down_m_s)) travel_.add(t, down_m_s);
}

void DepthFallback::onSurfaceFix() {
  anchor_depth_ = 0;
  anchor_travel_ = travel_.total();
}

double DepthFallback::depth() const { return std::max(0.0, anchor_depth_ + travel_.total() - anchor_travel_); }

}  // namespace starfish
