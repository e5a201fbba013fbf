#include "plots_panel.hpp"

#include <QHBoxLayout>
#include <QtCharts/QChartView>

namespace starfish {

PlotSpec depthPlot(const ConsoleHistory& history) {
  PlotSpec spec{"Depth and seabed", "time (s)", "depth (m)", "", true, std::nullopt, std::nullopt, {}};
  PlotSeries depth{"vehicle depth", QColor(255, 120, 0), {}, false, false, false};
  PlotSeries seabed{"seabed (depth + altitude)", QColor(120, 80, 40), {}, false, false, false};
  for (const ConsoleHistory::StatusSample& s : history.samples()) {
    depth.points.emplace_back(s.t_s, s.depth);
    if (s.altitude) seabed.points.emplace_back(s.t_s, s.depth + *s.altitude);
  }
  spec.series = {depth, seabed};
  return spec;
}

PlotSpec bearingPlot(const ConsoleHistory& history) {
  PlotSpec spec{"Bearing and speed", "time (s)", "bearing (°)", "speed (m/s)", false, std::pair{0.0, 360.0}, std::nullopt, {}};
  PlotSeries bearing{"bearing", QColor(30, 90, 200), {}, false, false, false, 360};
  PlotSeries speed{"speed over ground", QColor(20, 160, 60), {}, true, false, false};
  for (const ConsoleHistory::StatusSample& s : history.samples()) {
    bearing.points.emplace_back(s.t_s, s.bearing);
    speed.points.emplace_back(s.t_s, s.speed);
  }
  spec.series = {bearing, speed};
  return spec;
}

PlotsPanel::PlotsPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QHBoxLayout(this);
  for (QtCharts::QChartView** view : {&depth_, &bearing_}) {
    *view = new QtCharts::QChartView(new QtCharts::QChart);
    (*view)->setRenderHint(QPainter::Antialiasing);
    (*view)->setMinimumHeight(300);
    (*view)->chart()->setMargins(QMargins(2, 2, 2, 2));
    layout->addWidget(*view);
  }
  fillChart(*depth_->chart(), depthPlot({}));
  fillChart(*bearing_->chart(), bearingPlot({}));
}

void PlotsPanel::refresh(const ConsoleHistory& history) {
  // Only a received frame can add a sample (the count keeps growing when the samples are full).
  if (static_cast<std::size_t>(history.framesReceived()) == shown_) return;
  shown_ = static_cast<std::size_t>(history.framesReceived());
  fillChart(*depth_->chart(), depthPlot(history));
  fillChart(*bearing_->chart(), bearingPlot(history));
}

}  // namespace starfish
