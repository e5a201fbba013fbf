#include "chart_checker_component.hpp"

#include <cstdio>

#include "chart_checker.hpp"
#include "common/chart_setting.hpp"

namespace starfish {
namespace {

std::string describeMark(const MarkedObstacle& o) {
  char text[160];
  std::snprintf(text, sizeof text, "Chart Room: obstacle marked at x=%.1f y=%.1f, radius %.1f m, top at most %.1f m deep",
                o.centre.x(), o.centre.y(), o.radius, -o.top_z);
  return text;
}

// Wiring only: FLS scans, the Obstacle_Detector's OBSTACLES, the path and the vehicle's progress
// along it in; the Chart Room's layer on CHART_ROOM (on each change) and the threats to the path
// on PATH_OBSTACLES (every tick) out.
class ChartCheckerComponent final : public C2Component {
 public:
  ChartCheckerComponent(const std::string& name, ComponentContext& context, const Chart& chart, CheckerSettings settings)
      : C2Component(name, context), checker_(chart, settings) {
    subscribe(channel::kSonar, [this](const sonar_scan_t& m) { checker_.onScan(m); });
    subscribe(channel::kObstacles, [this](const obstacle_report_t& m) { onReport(m); });
    subscribe(channel::kNavState, [this](const nav_state_t& m) { nav_ = m; });
    subscribe(channel::kMissionTasks, [this](const mission_tasks_t& m) { tasks_ = m; });
    subscribe(channel::kMissionPath, [this](const mission_path_t& m) { path_ = m; });
    subscribe(channel::kLegProgress, [this](const leg_progress_t& m) { progress_ = m; });
  }

 protected:
  void entered(State from, Event event) override {
    // A new mission starts with the mission chart as it is: last mission's marks may be gone.
    if (from == State::Standby && event == Event::Start) forget();
  }
  void standby(TimeUs now) override { publishThreats(now); }
  void run(TimeUs now) override { publishThreats(now); }
  void suspended(TimeUs now) override { publishThreats(now); }
  void clear() override {
    forget();
    nav_.reset();
    tasks_.reset();
    path_.reset();
    progress_.reset();
  }

 private:
  void forget() {
    checker_.forgetObstacles();
    marked_ = 0;
    room_out_.send(checker_.layer(now(), ++revision_));
  }
  void onReport(const obstacle_report_t& report) {
    if (!checker_.onReport(report)) return;
    const auto& marks = checker_.room().obstacles();
    for (; marked_ < marks.size(); ++marked_) event(describeMark(marks[marked_]));
    room_out_.send(checker_.layer(report.utime, ++revision_));
  }
  // The path from the vehicle through the waypoints still ahead of it.
  void publishThreats(TimeUs now) {
    if (!nav_ || !path_ || !tasks_ || path_->count == 0) return;
    int next = 0;
    if (progress_ && progress_->path_revision == path_->revision) next = std::clamp(progress_->waypoint, 0, path_->count - 1);
    PathPoints ahead{{nav_->position_m[0], nav_->position_m[1], nav_->position_m[2]}};
    for (int i = next; i < path_->count; ++i) ahead.emplace_back(path_->x_m[i], path_->y_m[i], path_->z_m[i]);
    obstacle_threat_t threats = checker_.threats(ahead, next, *path_, *tasks_);
    threats.utime = now;
    threats.chart_revision = revision_;
    threats_out_.send(threats);
  }

  ChartChecker checker_;
  std::size_t marked_ = 0;  // marks already announced on EVENTS
  int revision_ = 0;
  std::optional<nav_state_t> nav_;
  std::optional<mission_tasks_t> tasks_;
  std::optional<mission_path_t> path_;
  std::optional<leg_progress_t> progress_;
  Output<chart_room_t> room_out_ = publishes(channel::kChartRoom);
  Output<obstacle_threat_t> threats_out_ = publishes(channel::kPathObstacles);
};

}  // namespace

std::unique_ptr<C2Component> makeChartCheckerComponent(const std::string& name, ComponentContext& context,
                                                       const ComponentSettings& settings, const VehicleConfig&) {
  CheckerSettings s;
  s.range_noise_m = settings.real({"range_noise_m", "m", s.range_noise_m, 0, 5,
                                   "1-sigma range noise of the sonar, in the tolerance of a return to the charted seabed"});
  s.cluster_gap_m = settings.real({"cluster_gap_m", "m", s.cluster_gap_m, 0, 50,
                                   "returns on neighbouring beams nearer than this (plus the beams' width) are one obstacle"});
  return std::make_unique<ChartCheckerComponent>(name, context, *knownChart(settings), s);
}

}  // namespace starfish
