#include "common/rate_integral.hpp"

#include <cmath>

namespace starfish {

void RateIntegral::add(TimeUs t, double rate) {
  if (last_ >= 0 && t > last_ && t - last_ <= longest_gap_) total_ += rate_ * toSeconds(t - last_);
  last_ = t;
  rate_ = std::isfinite(rate) ? rate : 0;
}

}  // namespace starfish
