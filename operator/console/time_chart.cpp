#include "time_chart.hpp"

#include <QApplication>
#include <QPainter>
#include <QtCharts/QChartView>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>
#include <algorithm>
#include <cmath>

namespace starfish {
namespace {
using namespace QtCharts;

// The data's span, widened a little (and to 1 when flat) so a line is never on the frame.
std::pair<double, double> spanOf(const PlotSpec& spec, bool right, bool vertical) {
  double lo = INFINITY, hi = -INFINITY;
  for (const PlotSeries& s : spec.series) {
    if (vertical && s.right_axis != right) continue;
    for (const QPointF& p : s.points) {
      const double v = vertical ? p.y() : p.x();
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    }
  }
  if (!std::isfinite(lo)) return {0, 1};
  if (hi <= lo) return {lo - 0.5, hi + 0.5};
  const double pad = vertical ? (hi - lo) * 0.05 : 0;
  return {lo - pad, hi + pad};
}

QValueAxis* axis(const QString& title, std::pair<double, double> range, bool reversed) {
  auto* a = new QValueAxis;
  a->setTitleText(title);
  a->setRange(range.first, range.second);
  a->setReverse(reversed);
  a->setLabelFormat("%.4g");
  // Round ticks (0, 500, 1000 s rather than 616.8) on the data's own range: at most six of them,
  // 1, 2 or 5 times a power of ten apart.
  const double span = std::max(range.second - range.first, 1e-9);
  const double power = std::pow(10.0, std::floor(std::log10(span / 6)));
  double step = power;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (span / (m * power) <= 6) {
      step = m * power;
      break;
    }
  a->setTickType(QValueAxis::TicksDynamic);
  a->setTickAnchor(0);
  a->setTickInterval(step);
  return a;
}
}  // namespace

void fillChart(QChart& chart, const PlotSpec& spec) {
  chart.removeAllSeries();
  for (QAbstractAxis* a : chart.axes()) {
    chart.removeAxis(a);
    delete a;
  }
  chart.setTitle(spec.title);
  chart.legend()->setAlignment(Qt::AlignBottom);
  QValueAxis* x = axis(spec.x_label, spanOf(spec, false, false), false);
  QValueAxis* left = axis(spec.left_label, spec.left_range.value_or(spanOf(spec, false, true)), spec.left_reversed);
  chart.addAxis(x, Qt::AlignBottom);
  chart.addAxis(left, Qt::AlignLeft);
  QValueAxis* right = nullptr;
  if (!spec.right_label.isEmpty()) {
    right = axis(spec.right_label, spec.right_range.value_or(spanOf(spec, true, true)), false);
    chart.addAxis(right, Qt::AlignRight);
  }
  for (const PlotSeries& s : spec.series) {
    // One QXYSeries per unbroken run of points; only the first has a legend entry.
    std::vector<QVector<QPointF>> runs(1);
    for (const QPointF& p : s.points) {
      if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
      if (s.wrap > 0 && !runs.back().isEmpty() && std::abs(p.y() - runs.back().back().y()) > s.wrap / 2) runs.emplace_back();
      runs.back() << p;
    }
    for (std::size_t k = 0; k < runs.size(); ++k) {
      QXYSeries* series = nullptr;
      if (s.scatter) {
        auto* scatter = new QScatterSeries;
        scatter->setMarkerSize(7);
        scatter->setBorderColor(s.colour);
        series = scatter;
      } else {
        series = new QLineSeries;
      }
      series->setName(s.name);
      series->setPen(QPen(s.colour, 2, s.dashed ? Qt::DashLine : Qt::SolidLine));
      series->setColor(s.colour);
      series->replace(runs[k]);
      chart.addSeries(series);
      series->attachAxis(x);
      series->attachAxis(s.right_axis && right ? right : left);
      if (k > 0)
        for (QLegendMarker* marker : chart.legend()->markers(series)) marker->setVisible(false);
    }
  }
}

QImage renderChart(const PlotSpec& spec, QSize size) {
  auto* chart = new QChart;
  fillChart(*chart, spec);
  return renderChart(chart, size);
}

QImage renderChart(QChart* chart, QSize size) {
  // Through a view, as in the console: a chart alone in a scene is never laid out.
  QChartView view(chart);
  view.setAttribute(Qt::WA_DontShowOnScreen);
  view.setRenderHint(QPainter::Antialiasing);
  view.resize(size);
  // The offscreen platform warns on every shown window that it cannot pass on size hints: noise
  // in a report's output, and nothing a figure needs.
  const QtMessageHandler previous = qInstallMessageHandler([](QtMsgType type, const QMessageLogContext& context, const QString& text) {
    if (!text.contains(QLatin1String("propagateSizeHints"))) qt_message_output(type, context, text);
  });
  view.show();
  QApplication::processEvents();
  qInstallMessageHandler(previous);
  return view.grab().toImage();
}

}  // namespace starfish
