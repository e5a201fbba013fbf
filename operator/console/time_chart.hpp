#pragma once
#include <QColor>
#include <QImage>
#include <QPointF>
#include <QString>
#include <QtCharts/QChart>
#include <optional>
#include <utility>
#include <vector>

namespace starfish {

// One plot over time (or distance): the console's live plots and `starfish report`'s figures are
// drawn by the same code.
struct PlotSeries {
  QString name;
  QColor colour;
  std::vector<QPointF> points;
  bool right_axis = false;  // on the second y axis
  bool dashed = false;
  bool scatter = false;     // points, not a line (a link timeline's frames)
  double wrap = 0;          // > 0: an angle modulo this; the line breaks where it wraps, not crosses the plot
};
struct PlotSpec {
  QString title, x_label, left_label, right_label;  // no right axis when right_label is empty
  bool left_reversed = false;  // depth grows downwards
  std::optional<std::pair<double, double>> left_range, right_range;
  std::vector<PlotSeries> series;
};

// Replaces the chart's series and axes with the spec's.
void fillChart(QtCharts::QChart& chart, const PlotSpec& spec);
// The chart alone, drawn into an image of `size` (needs a QApplication; offscreen will do).
QImage renderChart(const PlotSpec& spec, QSize size);
// Any chart, drawn the same way; the chart is freed with the view that draws it.
QImage renderChart(QtCharts::QChart* chart, QSize size);

}  // namespace starfish
