#pragma once
#include <optional>

#include "common/rate_integral.hpp"
#include "common/time.hpp"

namespace starfish {

// The depth when the pressure sensor has failed (thesis 3.5.5; docs/navigation.md): the last reading
// it changed on, carried on by the vertical travel the DVL measures since, and put at the surface by
// a GPS fix. A stuck sensor repeats its last reading, so the reading it stuck on is the last it
// changed on; a silent one stops at its last. Knows nothing of the bus.
class DepthFallback {
 public:
  void onDepth(double depth_m);
  // The DVL's vertical velocity, down positive, over ground or through the water.
  void onDownSpeed(TimeUs t, double down_m_s);
  // A GPS fix: the antenna is out of the water, so the vehicle is at the surface.
  void onSurfaceFix();
  double depth() const;

 private:
  std::optional<double> last_reading_;
  double anchor_depth_ = 0, anchor_travel_ = 0;  // the depth at the anchor, and the travel then
  // The DVL's vertical travel so far, down positive; a DVL silent for over a second carries no
  // travel across the gap: its last speed is not known to hold.
  RateIntegral travel_{kMicrosPerSecond};
};

}  // namespace starfish
