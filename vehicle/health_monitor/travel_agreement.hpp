#pragma once
#include <deque>

#include "common/rate_integral.hpp"
#include "common/time.hpp"

namespace starfish {

// Thesis 3.5.5, the cross-check behind a stuck sensor: over a sliding window, did a reading move
// with the travel an independent sensor measured? Both are running totals (the reading unwrapped
// where it is an angle), so only their changes over the window count. Shared by the depth and
// the compass checks. Knows nothing of the bus.
class TravelAgreement {
 public:
  struct Settings {
    TimeUs window = 5 * kMicrosPerSecond;
    double least_travel = 1.0;  // the measured travel over the window that makes the test worth making
    double agreement = 0.25;    // the reading's change must be at least this share of it
  };
  struct Verdict {
    bool judged = false;  // a full window with enough travel to tell
    bool agrees = true;   // the reading moved at least its share of the travel (judged or not)
    double moved = 0, travel = 0;
    TimeUs span = 0;
  };
  explicit TravelAgreement(Settings settings) : settings_(settings) {}
  Verdict add(TimeUs t, double reading, double travel);
  void clear() { samples_.clear(); }

 private:
  struct Sample {
    TimeUs t;
    double reading, travel;
  };
  Settings settings_;
  std::deque<Sample> samples_;
};

// The QARTOD flat-line test: a sensor's noise never repeats a reading exactly, a stuck sensor
// repeats it for ever (its electronics send the last value with a fresh timestamp).
class FlatLine {
 public:
  // How long, at t, the reading has been exactly the same.
  TimeUs repeatedFor(TimeUs t, double reading);

 private:
  double last_ = 0;
  TimeUs same_since_ = -1;
};

}  // namespace starfish
