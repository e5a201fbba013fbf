#pragma once
#include <limits>

#include "common/time.hpp"

namespace starfish {

// The running integral of a sampled rate (the DVL's vertical speed, the IMU's heading rate): each
// sample's rate holds until the next; across a gap longer than `longest_gap` nothing is added.
class RateIntegral {
 public:
  explicit RateIntegral(TimeUs longest_gap = std::numeric_limits<TimeUs>::max()) : longest_gap_(longest_gap) {}
  void add(TimeUs t, double rate);  // a rate that is not finite counts as 0
  double total() const { return total_; }

 private:
  TimeUs longest_gap_;
  TimeUs last_ = -1;
  double rate_ = 0, total_ = 0;
};

}  // namespace starfish
