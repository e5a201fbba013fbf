#pragma once
#include <QImage>
#include <QWidget>
#include <memory>
#include <optional>

#include "map_painter.hpp"

namespace starfish {

// The console's map: zoom with the wheel, pan by dragging the sea, drag a mission point to move
// it (a MODIFY_PATH the console asks to confirm), and the cursor's position for the status bar.
class MapWidget final : public QWidget {
  Q_OBJECT

 public:
  explicit MapWidget(QWidget* parent = nullptr);
  void setChart(std::shared_ptr<const Chart> chart);
  // The content without its chart, which setChart gives.
  void setContent(MapContent content);
  // Shows the mission, the vehicle and the mothership (the chart when there are none).
  void fit();
  const MapView& view() const { return view_; }
  // The map drawn into an image of the widget's size.
  QImage render() const;

 signals:
  void cursorMoved(double x, double y);                  // local metres
  void pointDragged(int leg, double x, double y);        // a mission point dropped elsewhere

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

 private:
  std::optional<int> pointNear(QPointF pixel) const;

  std::shared_ptr<const Chart> chart_;
  QImage shading_;
  MapContent content_;
  MapView view_;
  bool fitted_ = false;  // fit() has run once there was something to show
  std::optional<QPointF> pan_from_;
  std::optional<int> dragging_;
  QPointF drag_at_, press_at_;
};

}  // namespace starfish
