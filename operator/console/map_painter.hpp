#pragma once
#include <QImage>
#include <QPainter>
#include <optional>
#include <string>
#include <vector>

#include "common/chart.hpp"

namespace starfish {

struct MapPoint {
  double x = 0, y = 0;  // local metres: x north, y east
};

// Everything the map shows; the console fills it from the link, `starfish report` from a log.
struct MapContent {
  const Chart* chart = nullptr;             // bathymetry and forbidden zones; none: open water
  std::vector<MapPoint> mission;            // the mission's points in leg order, the start first
  double waypoint_radius_m = 0;             // drawn round each mission point when > 0
  std::vector<MapPoint> planned;            // the planner's path (report), or none
  std::vector<MapPoint> path;               // the vehicle's next waypoints (MDAT_CURRENT_PATH)
  std::vector<MapPoint> track;              // where the vehicle said it was
  std::vector<MapPoint> truth;              // the simulator's truth: drawn, and labelled, as such
  std::optional<MapPoint> vehicle;          // the last reported position
  double vehicle_bearing_deg = 0;
  std::optional<MapPoint> mothership;
  struct Obstacle {
    MapPoint at;
    double radius_m = 0;
  };
  std::vector<Obstacle> obstacles;
  std::vector<MapPoint> targets;
  std::optional<MapPoint> abort_position;
  std::optional<int> dragged_point;         // the mission point being dragged, highlighted
};

// The map's projection: north up, east right, a uniform scale.
class MapView {
 public:
  MapView() = default;
  MapView(QSizeF size, MapPoint centre, double metres_per_pixel) : size_(size), centre_(centre), mpp_(metres_per_pixel) {}
  // The smallest view of `size` that shows every point with a margin of `margin` pixels.
  static MapView fitting(const std::vector<MapPoint>& points, QSizeF size, double margin = 40);
  QPointF toScreen(MapPoint p) const;
  MapPoint toLocal(QPointF pixel) const;
  MapView zoomed(double factor, QPointF about) const;  // factor > 1 zooms in, keeping `about` still
  MapView panned(QPointF by_pixels) const;
  MapView resized(QSizeF size) const { return MapView(size, centre_, mpp_); }
  double metresPerPixel() const { return mpp_; }
  QSizeF size() const { return size_; }

 private:
  QSizeF size_{800, 600};
  MapPoint centre_;
  double mpp_ = 1;
};

// The chart's depths as an image, one pixel per cell (every k-th cell on a grid larger than
// kMaxPixels a side), coloured by depth and hill-shaded, land tan and unknown water grey.
QImage chartShading(const Chart& chart);
inline constexpr int kMaxShadingPixels = 2048;

// Draws the map: bathymetry with its depth legend and scale bar, forbidden zones, the mission,
// the path, the track, the vehicle, the mothership, obstacles and targets.
void paintMap(QPainter& painter, const MapView& view, const MapContent& content, const QImage& shading);

}  // namespace starfish
