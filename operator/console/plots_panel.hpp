#pragma once
#include <QWidget>

#include "console_history.hpp"
#include "time_chart.hpp"

namespace QtCharts {
class QChartView;
}

namespace starfish {

// Depth and seabed, bearing and speed over time, from the status frames received.
class PlotsPanel final : public QWidget {
  Q_OBJECT

 public:
  explicit PlotsPanel(QWidget* parent = nullptr);
  void refresh(const ConsoleHistory& history);

 private:
  QtCharts::QChartView *depth_, *bearing_;
  std::size_t shown_ = 0;  // frames received at the last refresh
};

// The plots' contents, from the status samples (also what tests check).
PlotSpec depthPlot(const ConsoleHistory& history);
PlotSpec bearingPlot(const ConsoleHistory& history);

}  // namespace starfish
