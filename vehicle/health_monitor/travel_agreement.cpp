#include "travel_agreement.hpp"

#include <cmath>

namespace starfish {

TravelAgreement::Verdict TravelAgreement::add(TimeUs t, double reading, double travel) {
  samples_.push_back({t, reading, travel});
  while (samples_.size() > 1 && t - samples_.front().t > settings_.window) samples_.pop_front();
  const Sample& first = samples_.front();
  Verdict v;
  v.moved = reading - first.reading;
  v.travel = travel - first.travel;
  v.span = t - first.t;
  v.agrees = std::abs(v.moved) >= settings_.agreement * std::abs(v.travel);
  // Nine tenths of the window: the samples' own period leaves the first one a little short of it.
  v.judged = v.span >= settings_.window * 9 / 10 && std::abs(v.travel) >= settings_.least_travel;
  return v;
}

TimeUs FlatLine::repeatedFor(TimeUs t, double reading) {
  if (same_since_ < 0 || reading != last_) same_since_ = t;
  last_ = reading;
  return t - same_since_;
}

}  // namespace starfish
