#include "depth_fallback.hpp"

#include <algorithm>
#include <cmath>

namespace starfish {
namespace {
// A DVL silent for longer than this carries no travel across the gap: its last speed is not known to hold.
constexpr TimeUs kLongestStep = kMicrosPerSecond;
}  // namespace

void DepthFallback::onDepth(double depth_m) {
  if (!std::isfinite(depth_m)) return;
  if (last_reading_ != depth_m) {
    anchor_depth_ = depth_m;
    anchor_travel_ = travel_;
  }
  last_reading_ = depth_m;
}

void DepthFallback::onDownSpeed(TimeUs t, double down_m_s) {
  if (!std::isfinite(down_m_s)) return;
  if (last_sample_ >= 0 && t > last_sample_ && t - last_sample_ <= kLongestStep)
    travel_ += down_speed_ * toSeconds(t - last_sample_);
  last_sample_ = t;
  down_speed_ = down_m_s;
}

void DepthFallback::onSurfaceFix() {
  anchor_depth_ = 0;
  anchor_travel_ = travel_;
}

double DepthFallback::depth() const { return std::max(0.0, anchor_depth_ + travel_ - anchor_travel_); }

}  // namespace starfish
