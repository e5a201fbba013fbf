#include "common/geodesy.hpp"

#include <GeographicLib/LocalCartesian.hpp>

namespace starfish {

LocalFrame::LocalFrame(double datum_lat_deg, double datum_lon_deg)
    : tangent_plane_(std::make_unique<GeographicLib::LocalCartesian>(datum_lat_deg, datum_lon_deg, 0.0)) {}

LocalFrame::~LocalFrame() = default;

void LocalFrame::toGeodetic(double x, double y, double& lat_deg, double& lon_deg) const {
  double height = 0;
  tangent_plane_->Reverse(y, x, 0.0, lat_deg, lon_deg, height);  // GeographicLib is east, north, up
}

void LocalFrame::toLocal(double lat_deg, double lon_deg, double& x, double& y) const {
  double up = 0;
  tangent_plane_->Forward(lat_deg, lon_deg, 0.0, y, x, up);
}

}  // namespace starfish
