#include "report_figures.hpp"

#include <QPainter>
#include <cmath>
#include <numbers>

#include "common/channels.hpp"
#include "common/numbers.hpp"
#include "common/time.hpp"
#include "operator/console/time_chart.hpp"

namespace starfish {
namespace {
constexpr double kSampleS = 1;  // the figures' resolution: one truth sample and set-point a second
double degrees360(double radians) { return wrapTwoPi(radians) * 180 / std::numbers::pi; }
const QSize kPlotSize(1400, 600);
}  // namespace

ReportCollector::ReportCollector(MessageBus& vehicle, const Channels& ch, MessageBus& mothership) : vehicle_(vehicle), mothership_(mothership) {
  vehicle_.on(ch, channel::kGroundTruth, [this](const ground_truth_t& m) {
    const double t = toSeconds(m.utime);
    if (!truth_.empty() && t < truth_.back().t_s + kSampleS) return;
    truth_.push_back({t, m.position_m[0], m.position_m[1], -m.position_m[2], m.seabed_depth_m, degrees360(m.euler_rad[2])});
  });
  vehicle_.on(ch, channel::kLegProgress, [this](const leg_progress_t& m) {
    const double t = toSeconds(m.utime);
    if (!set_points_.empty() && t < set_points_.back().t_s + kSampleS) return;
    set_points_.push_back({t, degrees360(m.bearing_setpoint_rad), m.depth_setpoint_m});
  });
  vehicle_.on(ch, channel::kMissionTasks, [this](const mission_tasks_t& m) {
    mission_.clear();
    for (const mission_task_t& task : m.tasks) {
      if (task.type != mission_task_t::STEER) continue;
      mission_.push_back({task.x_m, task.y_m});
      waypoint_radius_m_ = task.waypoint_radius_m;
    }
  });
  vehicle_.on(ch, channel::kMissionPath, [this](const mission_path_t& m) {
    path_.clear();
    for (int i = 0; i < m.count; ++i) path_.push_back({m.x_m[i], m.y_m[i]});
  });
  vehicle_.on(ch, channel::kChartRoom, [this](const chart_room_t& m) {
    obstacles_.clear();
    for (int i = 0; i < m.count; ++i) obstacles_.push_back({{m.x_m[i], m.y_m[i]}, m.radius_m[i]});
  });
  vehicle_.on(ch, channel::kModemTx, [this](const modem_frame_t& m) { frames_.push_back({toSeconds(m.utime), FrameKind::VehicleSent}); });
  vehicle_.on(ch, channel::kModemRx, [this](const modem_frame_t& m) { frames_.push_back({toSeconds(m.utime), FrameKind::VehicleHeard}); });
  mothership_.on(kMothershipChannels, channel::kModemTx,
                 [this](const modem_frame_t& m) { frames_.push_back({toSeconds(m.utime), FrameKind::MothershipSent}); });
  mothership_.on(kMothershipChannels, channel::kModemRx,
                 [this](const modem_frame_t& m) { frames_.push_back({toSeconds(m.utime), FrameKind::MothershipHeard}); });
  vehicle_.on(ch, channel::kModemStats, [this](const modem_stats_t& m) { addLosses(toSeconds(m.utime), m, false); });
  mothership_.on(kMothershipChannels, channel::kModemStats, [this](const modem_stats_t& m) { addLosses(toSeconds(m.utime), m, true); });
}

void ReportCollector::addLosses(double t_s, const modem_stats_t& m, bool mothership) {
  Losses next = losses_.empty() ? Losses{t_s, 0, 0} : losses_.back();
  next.t_s = t_s;
  (mothership ? next.at_mothership : next.at_vehicle) = m.lost_noise + m.lost_collision + m.lost_half_duplex;
  losses_.push_back(next);
}

void ReportCollector::drain() {
  vehicle_.drain();
  mothership_.drain();
}

namespace {

QImage topView(const ReportCollector& data, const ReportFigures& figures) {
  MapContent c;
  c.chart = figures.chart;
  c.mission = data.missionPoints();
  c.waypoint_radius_m = data.waypointRadius();
  c.planned = data.path();
  for (const auto& s : data.truth()) c.track.push_back({s.x, s.y});
  if (!data.truth().empty()) {
    c.vehicle = MapPoint{data.truth().back().x, data.truth().back().y};
    c.vehicle_bearing_deg = data.truth().back().bearing_deg;
  }
  c.obstacles = data.obstacles();
  c.abort_position = figures.abort_position;
  std::vector<MapPoint> shown = c.track;
  shown.insert(shown.end(), c.mission.begin(), c.mission.end());
  shown.insert(shown.end(), c.planned.begin(), c.planned.end());
  const QSize size(1600, 1200);
  const MapView view = MapView::fitting(shown, size, 80);
  QImage image(size, QImage::Format_RGB32);
  QPainter painter(&image);
  paintMap(painter, view, c, figures.chart ? chartShading(*figures.chart) : QImage());
  painter.setPen(Qt::white);
  painter.setFont(QFont("DejaVu Sans", 14));
  painter.drawText(QRectF(60, 8, size.width() - 120, 24), Qt::AlignCenter, QString::fromStdString(figures.title));
  painter.setFont(QFont("DejaVu Sans", 10));
  painter.drawText(QRectF(60, 34, size.width() - 120, 20), Qt::AlignCenter,
                   "white dashed: mission legs and waypoint radii   grey: planned path   orange: track (simulator truth)   "
                   "red: obstacles the Chart Room marked   X: abort position");
  return image;
}

PlotSpec sideView(const ReportCollector& data) {
  PlotSpec spec{"Side view: depth and seabed along the track", "distance along the track (m)", "depth (m)", "", true, std::nullopt, std::nullopt, {}};
  PlotSeries vehicle{"vehicle depth", QColor(255, 120, 0), {}, false, false, false};
  PlotSeries seabed{"seabed", QColor(120, 80, 40), {}, false, false, false};
  double along = 0;
  for (std::size_t i = 0; i < data.truth().size(); ++i) {
    const auto& s = data.truth()[i];
    if (i > 0) along += std::hypot(s.x - data.truth()[i - 1].x, s.y - data.truth()[i - 1].y);
    vehicle.points.emplace_back(along, s.depth);
    if (std::isfinite(s.seabed)) seabed.points.emplace_back(along, s.seabed);
  }
  spec.series = {vehicle, seabed};
  return spec;
}

PlotSpec bearingOverTime(const ReportCollector& data) {
  PlotSpec spec{"Bearing and its set-point", "time (s)", "bearing (°)", "", false, std::pair{0.0, 360.0}, std::nullopt, {}};
  PlotSeries bearing{"bearing (truth)", QColor(30, 90, 200), {}, false, false, false, 360};
  PlotSeries set_point{"bearing set-point (Path_Executor)", QColor(220, 40, 40), {}, false, true, false, 360};
  for (const auto& s : data.truth()) bearing.points.emplace_back(s.t_s, s.bearing_deg);
  for (const auto& s : data.setPoints()) set_point.points.emplace_back(s.t_s, s.bearing_deg);
  spec.series = {bearing, set_point};
  return spec;
}

PlotSpec depthOverTime(const ReportCollector& data) {
  PlotSpec spec{"Depth over time", "time (s)", "depth (m)", "", true, std::nullopt, std::nullopt, {}};
  PlotSeries depth{"depth (truth)", QColor(255, 120, 0), {}, false, false, false};
  PlotSeries set_point{"depth set-point (Path_Executor)", QColor(220, 40, 40), {}, false, true, false};
  PlotSeries seabed{"seabed under the vehicle", QColor(120, 80, 40), {}, false, false, false};
  for (const auto& s : data.truth()) {
    depth.points.emplace_back(s.t_s, s.depth);
    if (std::isfinite(s.seabed)) seabed.points.emplace_back(s.t_s, s.seabed);
  }
  for (const auto& s : data.setPoints()) set_point.points.emplace_back(s.t_s, s.depth_m);
  spec.series = {depth, set_point, seabed};
  return spec;
}

PlotSpec linkTimeline(const ReportCollector& data) {
  PlotSpec spec{"Acoustic link: frames each way, and losses", "time (s)", "frames", "frames lost (cumulative)", false,
                std::pair{0.5, 4.5}, std::nullopt, {}};
  using Kind = ReportCollector::FrameKind;
  const struct {
    Kind kind;
    const char* name;
    QColor colour;
    double row;
  } kRows[] = {{Kind::VehicleSent, "1: sent by the vehicle", QColor(30, 90, 200), 1}, {Kind::MothershipHeard, "2: heard by the mothership", QColor(90, 160, 255), 2},
               {Kind::MothershipSent, "3: sent by the mothership", QColor(20, 140, 60), 3}, {Kind::VehicleHeard, "4: heard by the vehicle", QColor(120, 220, 120), 4}};
  for (const auto& row : kRows) {
    PlotSeries s{row.name, row.colour, {}, false, false, true};
    for (const auto& f : data.frames())
      if (f.kind == row.kind) s.points.emplace_back(f.t_s, row.row);
    spec.series.push_back(s);
  }
  PlotSeries at_mothership{"lost at the mothership", QColor(220, 40, 40), {}, true, false, false};
  PlotSeries at_vehicle{"lost at the vehicle", QColor(240, 150, 0), {}, true, true, false};
  for (const auto& l : data.losses()) {
    at_mothership.points.emplace_back(l.t_s, l.at_mothership);
    at_vehicle.points.emplace_back(l.t_s, l.at_vehicle);
  }
  spec.series.push_back(at_mothership);
  spec.series.push_back(at_vehicle);
  return spec;
}

}  // namespace

std::vector<std::filesystem::path> writeFigures(const ReportCollector& data, const ReportFigures& figures,
                                                const std::filesystem::path& dir, std::string& problem) {
  const std::pair<const char*, QImage> images[] = {
      {"top-view.png", topView(data, figures)},
      {"side-view.png", renderChart(sideView(data), kPlotSize)},
      {"bearing.png", renderChart(bearingOverTime(data), kPlotSize)},
      {"depth.png", renderChart(depthOverTime(data), kPlotSize)},
      {"link.png", renderChart(linkTimeline(data), kPlotSize)},
  };
  std::vector<std::filesystem::path> written;
  for (const auto& [name, image] : images) {
    const std::filesystem::path file = dir / name;
    if (!image.save(QString::fromStdString(file.string()), "PNG")) {
      problem = file.string() + ": cannot write the figure";
      return {};
    }
    written.push_back(file);
  }
  return written;
}

}  // namespace starfish
