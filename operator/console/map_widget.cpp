#include "map_widget.hpp"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <cmath>

namespace starfish {

MapWidget::MapWidget(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
  setMinimumSize(400, 300);
  setFocusPolicy(Qt::StrongFocus);
}

void MapWidget::setChart(std::shared_ptr<const Chart> chart) {
  chart_ = std::move(chart);
  shading_ = chart_ ? chartShading(*chart_) : QImage();
  content_.chart = chart_.get();
  update();
}

void MapWidget::setContent(MapContent content) {
  content.chart = chart_.get();
  content.dragged_point = dragging_;
  if (dragging_ && *dragging_ < static_cast<int>(content.mission.size())) {
    const MapPoint at = view_.toLocal(drag_at_);
    content.mission[static_cast<std::size_t>(*dragging_)] = at;
  }
  content_ = std::move(content);
  if (!fitted_ && (!content_.mission.empty() || content_.vehicle)) fit();
  update();
}

void MapWidget::fit() {
  std::vector<MapPoint> shown = content_.mission;
  for (const auto& p : {content_.vehicle, content_.mothership})
    if (p) shown.push_back(*p);
  if (shown.size() < 2 && chart_) shown = {{chart_->originX(), chart_->originY()}, {chart_->maxX(), chart_->maxY()}};
  if (shown.size() == 1) shown.push_back({shown[0].x + 100, shown[0].y + 100});
  view_ = MapView::fitting(shown, size());
  fitted_ = !content_.mission.empty() || content_.vehicle.has_value();
  update();
}

QImage MapWidget::render() const {
  QImage image(size(), QImage::Format_RGB32);
  QPainter painter(&image);
  paintMap(painter, view_, content_, shading_);
  return image;
}

void MapWidget::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  paintMap(painter, view_, content_, shading_);
}

void MapWidget::resizeEvent(QResizeEvent*) {
  view_ = view_.resized(size());
  if (!fitted_) fit();
}

void MapWidget::wheelEvent(QWheelEvent* event) {
  view_ = view_.zoomed(std::pow(1.0015, event->angleDelta().y()), event->position());
  update();
}

std::optional<int> MapWidget::pointNear(QPointF pixel) const {
  for (std::size_t i = 0; i < content_.mission.size(); ++i) {
    const QPointF d = view_.toScreen(content_.mission[i]) - pixel;
    if (std::hypot(d.x(), d.y()) <= 8) return static_cast<int>(i);
  }
  return std::nullopt;
}

void MapWidget::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  dragging_ = pointNear(event->pos());
  drag_at_ = press_at_ = event->pos();
  if (!dragging_) pan_from_ = event->pos();
}

void MapWidget::mouseMoveEvent(QMouseEvent* event) {
  const MapPoint at = view_.toLocal(event->pos());
  emit cursorMoved(at.x, at.y);
  if (pan_from_) {
    view_ = view_.panned(*pan_from_ - QPointF(event->pos()));
    pan_from_ = event->pos();
    update();
  } else if (dragging_) {
    content_.mission[static_cast<std::size_t>(*dragging_)] = at;
    content_.dragged_point = dragging_;
    drag_at_ = event->pos();
    update();
  }
}

void MapWidget::mouseReleaseEvent(QMouseEvent* event) {
  if (dragging_) {
    const MapPoint at = view_.toLocal(event->pos());
    const int leg = *dragging_;
    dragging_.reset();
    content_.dragged_point.reset();
    // A click on a point is not a move: only a drag of a few pixels asks for a new path.
    const QPointF moved = QPointF(event->pos()) - press_at_;
    if (std::hypot(moved.x(), moved.y()) > 3) emit pointDragged(leg, at.x, at.y);
    update();
  }
  pan_from_.reset();
}

}  // namespace starfish
