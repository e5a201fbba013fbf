#include "map_painter.hpp"

#include <QPainterPath>
#include <QPolygonF>
#include <algorithm>
#include <cmath>

namespace starfish {
namespace {

constexpr double kPi = 3.14159265358979323846;
const QColor kShallow(198, 236, 255), kDeep(8, 48, 107), kLand(216, 200, 160), kUnknown(150, 150, 150);
const QColor kMission(255, 255, 255), kPath(230, 60, 220), kTrack(255, 190, 40), kVehicle(255, 80, 30);
const QColor kTruth(40, 255, 120), kObstacle(230, 30, 30), kTarget(0, 230, 230), kZone(255, 60, 60);

QColor depthColour(double depth, double deepest) {
  const double f = std::clamp(depth / std::max(deepest, 1.0), 0.0, 1.0);
  const auto mix = [f](int a, int b) { return static_cast<int>(std::lround(a + (b - a) * f)); };
  return QColor(mix(kShallow.red(), kDeep.red()), mix(kShallow.green(), kDeep.green()), mix(kShallow.blue(), kDeep.blue()));
}

// A step of 1, 2 or 5 times a power of ten, near `metres`.
double niceLength(double metres) {
  const double power = std::pow(10.0, std::floor(std::log10(std::max(metres, 1e-3))));
  for (double m : {5.0, 2.0, 1.0})
    if (m * power <= metres) return m * power;
  return power;
}

QString metresText(double m) { return m >= 1000 ? QString("%1 km").arg(m / 1000) : QString("%1 m").arg(m); }

void drawScaleBar(QPainter& p, const MapView& view) {
  const double metres = niceLength(view.size().width() / 5 * view.metresPerPixel());
  const double pixels = metres / view.metresPerPixel();
  const QPointF left(16, view.size().height() - 20);
  p.setPen(QPen(Qt::black, 5));
  p.drawLine(left, left + QPointF(pixels, 0));
  p.setPen(QPen(Qt::white, 3));
  p.drawLine(left, left + QPointF(pixels, 0));
  p.setPen(Qt::white);
  p.drawText(QRectF(left.x(), left.y() - 22, pixels, 18), Qt::AlignCenter, metresText(metres));
  // North is up.
  const QPointF n(24, 28);
  p.setBrush(Qt::white);
  p.drawPolygon(QPolygonF({n + QPointF(0, -14), n + QPointF(-6, 4), n + QPointF(6, 4)}));
  p.drawText(QRectF(n.x() - 10, n.y() + 4, 20, 16), Qt::AlignCenter, "N");
}

void drawDepthLegend(QPainter& p, const MapView& view, double deepest) {
  const QRectF bar(view.size().width() - 40, 60, 14, std::min(200.0, view.size().height() - 120));
  QLinearGradient gradient(bar.topLeft(), bar.bottomLeft());
  gradient.setColorAt(0, kShallow);
  gradient.setColorAt(1, kDeep);
  p.setPen(Qt::black);
  p.setBrush(gradient);
  p.drawRect(bar);
  p.setPen(Qt::white);
  for (double f : {0.0, 0.5, 1.0}) {
    const double y = bar.top() + f * bar.height();
    p.drawText(QRectF(bar.left() - 64, y - 8, 60, 16), Qt::AlignRight | Qt::AlignVCenter, QString("%1 m").arg(std::round(deepest * f)));
  }
  p.drawText(QRectF(bar.left() - 40, bar.top() - 22, 60, 16), Qt::AlignCenter, "depth");
}

QPolygonF screenLine(const MapView& view, const std::vector<MapPoint>& points) {
  QPolygonF line;
  for (const MapPoint& m : points) line << view.toScreen(m);
  return line;
}

void drawVehicle(QPainter& p, QPointF at, double bearing_deg, const QColor& colour) {
  // Bearing clockwise from north; the screen's y grows down.
  const double a = bearing_deg * kPi / 180;
  const QPointF nose(std::sin(a), -std::cos(a)), side(std::cos(a), std::sin(a));
  p.setPen(QPen(Qt::black, 1.5));
  p.setBrush(colour);
  p.drawPolygon(QPolygonF({at + 14 * nose, at - 8 * nose + 7 * side, at - 4 * nose, at - 8 * nose - 7 * side}));
}

}  // namespace

MapView MapView::fitting(const std::vector<MapPoint>& points, QSizeF size, double margin) {
  if (points.empty()) return MapView(size, {}, 1);
  double min_x = points[0].x, max_x = min_x, min_y = points[0].y, max_y = min_y;
  for (const MapPoint& p : points) {
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
  }
  const double width = std::max(size.width() - 2 * margin, 10.0), height = std::max(size.height() - 2 * margin, 10.0);
  const double mpp = std::max({(max_y - min_y) / width, (max_x - min_x) / height, 0.05});
  return MapView(size, {(min_x + max_x) / 2, (min_y + max_y) / 2}, mpp);
}

QPointF MapView::toScreen(MapPoint p) const {
  return {size_.width() / 2 + (p.y - centre_.y) / mpp_, size_.height() / 2 - (p.x - centre_.x) / mpp_};
}

MapPoint MapView::toLocal(QPointF pixel) const {
  return {centre_.x - (pixel.y() - size_.height() / 2) * mpp_, centre_.y + (pixel.x() - size_.width() / 2) * mpp_};
}

MapView MapView::zoomed(double factor, QPointF about) const {
  const MapPoint fixed = toLocal(about);
  MapView v(size_, centre_, std::clamp(mpp_ / factor, 0.01, 1e4));
  const MapPoint moved = v.toLocal(about);
  v.centre_ = {centre_.x + fixed.x - moved.x, centre_.y + fixed.y - moved.y};
  return v;
}

MapView MapView::panned(QPointF by) const {
  return MapView(size_, {centre_.x + by.y() * mpp_, centre_.y - by.x() * mpp_}, mpp_);
}

QImage chartShading(const Chart& chart) {
  const int step = std::max(1, (std::max(chart.rows(), chart.cols()) + kMaxShadingPixels - 1) / kMaxShadingPixels);
  const int rows = (chart.rows() + step - 1) / step, cols = (chart.cols() + step - 1) / step;
  QImage image(cols, rows, QImage::Format_RGB32);
  const auto depth = [&](int r, int c) {
    return static_cast<double>(chart.cellDepth(std::clamp(r, 0, chart.rows() - 1), std::clamp(c, 0, chart.cols() - 1)));
  };
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      const int r = i * step, c = j * step;
      const double d = depth(r, c);
      QColor colour = !std::isfinite(d) ? kUnknown : d <= 0 ? kLand : depthColour(d, chart.deepest());
      // Hill shading, light from the north-west: the slope towards the light brightens.
      const double dn = depth(r + step, c) - depth(r - step, c), de = depth(r, c + step) - depth(r, c - step);
      if (std::isfinite(d) && std::isfinite(dn) && std::isfinite(de)) {
        const double toward_light = (dn - de) / (2 * step * chart.cell());
        colour = colour.lighter(static_cast<int>(std::clamp(100 + 60 * toward_light, 70.0, 140.0)));
      }
      image.setPixel(j, rows - 1 - i, colour.rgb());  // row 0 of the image is the chart's north edge
    }
  return image;
}

void paintMap(QPainter& p, const MapView& view, const MapContent& content, const QImage& shading) {
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(QRectF(QPointF(0, 0), view.size()), content.chart ? kUnknown.darker(150) : depthColour(0.3, 1));
  if (content.chart && !shading.isNull()) {
    const Chart& c = *content.chart;
    const double half = c.cell() / 2;
    const QRectF target(view.toScreen({c.maxX() + half, c.originY() - half}), view.toScreen({c.originX() - half, c.maxY() + half}));
    p.drawImage(target, shading);
    for (const ForbiddenZone& zone : c.forbiddenZones()) {
      QPolygonF polygon;
      for (const Point2& q : zone.polygon) polygon << view.toScreen({q.x, q.y});
      p.setPen(QPen(kZone, 2, Qt::DashLine));
      p.setBrush(QColor(kZone.red(), kZone.green(), kZone.blue(), 60));
      p.drawPolygon(polygon);
      p.drawText(polygon.boundingRect(), Qt::AlignCenter, QString::fromStdString(zone.name));
    }
  }
  p.setBrush(Qt::NoBrush);
  // The mission: legs dashed, each point numbered (0 is the start), its waypoint radius round it.
  p.setPen(QPen(kMission, 1.5, Qt::DashLine));
  p.drawPolyline(screenLine(view, content.mission));
  for (std::size_t i = 0; i < content.mission.size(); ++i) {
    const QPointF at = view.toScreen(content.mission[i]);
    const bool dragged = content.dragged_point && *content.dragged_point == static_cast<int>(i);
    if (content.waypoint_radius_m > 0) {
      const double r = content.waypoint_radius_m / view.metresPerPixel();
      p.setPen(QPen(kMission, 1, Qt::DotLine));
      p.drawEllipse(at, r, r);
    }
    p.setPen(QPen(Qt::black, 1));
    p.setBrush(dragged ? kPath : kMission);
    p.drawEllipse(at, 5, 5);
    p.setPen(kMission);
    p.drawText(at + QPointF(7, -7), QString::number(i));
    p.setBrush(Qt::NoBrush);
  }
  p.setPen(QPen(kMission.darker(130), 2));
  p.drawPolyline(screenLine(view, content.planned));
  if (!content.truth.empty()) {
    p.setPen(QPen(kTruth, 1.5, Qt::DotLine));
    p.drawPolyline(screenLine(view, content.truth));
    p.drawText(view.toScreen(content.truth.back()) + QPointF(8, 16), "TRUTH (simulator)");
  }
  p.setPen(QPen(kTrack, 2.5));
  p.drawPolyline(screenLine(view, content.track));
  if (content.vehicle && !content.path.empty()) {
    std::vector<MapPoint> ahead{*content.vehicle};
    ahead.insert(ahead.end(), content.path.begin(), content.path.end());
    p.setPen(QPen(kPath, 2, Qt::DashDotLine));
    p.drawPolyline(screenLine(view, ahead));
    p.setBrush(kPath);
    for (const MapPoint& w : content.path) p.drawRect(QRectF(view.toScreen(w) - QPointF(3, 3), QSizeF(6, 6)));
    p.setBrush(Qt::NoBrush);
  }
  for (const MapContent::Obstacle& o : content.obstacles) {
    const double r = std::max(o.radius_m / view.metresPerPixel(), 3.0);
    p.setPen(QPen(kObstacle, 2));
    p.setBrush(QColor(kObstacle.red(), kObstacle.green(), kObstacle.blue(), 90));
    p.drawEllipse(view.toScreen(o.at), r, r);
  }
  p.setPen(QPen(Qt::black, 1));
  p.setBrush(kTarget);
  for (const MapPoint& t : content.targets) {
    const QPointF at = view.toScreen(t);
    p.drawPolygon(QPolygonF({at + QPointF(0, -6), at + QPointF(6, 0), at + QPointF(0, 6), at + QPointF(-6, 0)}));
  }
  if (content.abort_position) {
    const QPointF at = view.toScreen(*content.abort_position);
    p.setPen(QPen(kObstacle, 3));
    p.drawLine(at + QPointF(-8, -8), at + QPointF(8, 8));
    p.drawLine(at + QPointF(-8, 8), at + QPointF(8, -8));
    p.drawText(at + QPointF(10, -10), "abort");
  }
  if (content.mothership) {
    const QPointF at = view.toScreen(*content.mothership);
    p.setPen(QPen(Qt::black, 1.5));
    p.setBrush(QColor(60, 200, 60));
    p.drawPolygon(QPolygonF({at + QPointF(-12, -4), at + QPointF(8, -4), at + QPointF(14, 0), at + QPointF(8, 4), at + QPointF(-12, 4)}));
    p.setPen(Qt::white);
    p.drawText(at + QPointF(-14, -8), "mothership");
  }
  if (content.vehicle) drawVehicle(p, view.toScreen(*content.vehicle), content.vehicle_bearing_deg, kVehicle);
  if (content.chart) drawDepthLegend(p, view, content.chart->deepest());
  drawScaleBar(p, view);
}

}  // namespace starfish
