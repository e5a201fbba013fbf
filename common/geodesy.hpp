#pragma once
#include <memory>

namespace GeographicLib {
class LocalCartesian;
}

namespace starfish {

// Local tangent plane at a datum (shared/ccl/CCL.md): x north, y east, z up, metres.
class LocalFrame {
 public:
  LocalFrame(double datum_lat_deg, double datum_lon_deg);
  ~LocalFrame();
  LocalFrame(const LocalFrame&) = delete;
  LocalFrame& operator=(const LocalFrame&) = delete;
  void toGeodetic(double x, double y, double& lat_deg, double& lon_deg) const;
  void toLocal(double lat_deg, double lon_deg, double& x, double& y) const;

 private:
  std::unique_ptr<GeographicLib::LocalCartesian> tangent_plane_;
};

}  // namespace starfish
