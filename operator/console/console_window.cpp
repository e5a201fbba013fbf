#include "console_window.hpp"

#include <QGroupBox>
#include <QLabel>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QVBoxLayout>
#include <cmath>

#include "command_panel.hpp"
#include "common/geodesy.hpp"
#include "link_panel.hpp"
#include "map_widget.hpp"
#include "modify_dialog.hpp"
#include "operator/backend/script_check.hpp"
#include "plots_panel.hpp"
#include "status_panel.hpp"

namespace starfish {
namespace {
QGroupBox* boxed(const QString& title, QWidget* inside) {
  auto* box = new QGroupBox(title);
  auto* layout = new QVBoxLayout(box);
  layout->addWidget(inside);
  return box;
}
}  // namespace

ConsoleWindow::ConsoleWindow(std::unique_ptr<ConsoleSession> session, Settings settings, QWidget* parent)
    : QMainWindow(parent), session_(std::move(session)), settings_(std::move(settings)) {
  setWindowTitle("Starfish C2 console");
  map_ = new MapWidget;
  map_->setObjectName("map");
  map_->setChart(settings_.chart);
  status_ = new StatusPanel(session_->linkSettings().frame_period_s);
  commands_ = new CommandPanel;
  plots_ = new PlotsPanel;
  link_ = new LinkPanel;
  auto* side = new QWidget;
  auto* side_layout = new QVBoxLayout(side);
  side_layout->addWidget(boxed("Vehicle status (from the acoustic link)", status_));
  side_layout->addWidget(boxed("Commands", commands_));
  side_layout->addStretch();
  auto* top = new QSplitter(Qt::Horizontal);
  top->addWidget(map_);
  top->addWidget(side);
  top->setStretchFactor(0, 3);
  auto* tabs = new QTabWidget;
  tabs->setObjectName("tabs");
  tabs->addTab(plots_, "Plots");
  tabs->addTab(link_, "Acoustic link");
  auto* whole = new QSplitter(Qt::Vertical);
  whole->addWidget(top);
  whole->addWidget(tabs);
  whole->setStretchFactor(0, 3);
  whole->setSizes({560, 380});
  setCentralWidget(whole);
  cursor_ = new QLabel;
  clock_ = new QLabel;
  script_ = new QLabel;
  script_->setObjectName("script_check");
  statusBar()->addWidget(cursor_, 1);
  statusBar()->addPermanentWidget(script_);
  statusBar()->addPermanentWidget(clock_);

  if (settings_.script) {
    std::vector<int> numbers;
    for (const Mission& m : settings_.script->missions) numbers.push_back(m.number);
    commands_->setMissionNumbers(numbers);
  }
  connect(session_.get(), &ConsoleSession::changed, this, &ConsoleWindow::refresh);
  connect(commands_, &CommandPanel::commandRequested, this, [this](const ccl::Command& c) {
    session_->send(c);
    refresh();
  });
  connect(commands_, &CommandPanel::modifyRequested, this, [this] { openModify(std::nullopt, 0, 0); });
  connect(map_, &MapWidget::pointDragged, this, [this](int leg, double x, double y) { openModify(leg, x, y); });
  const auto datum = std::make_shared<LocalFrame>(settings_.chart ? settings_.chart->datumLatitude() : session_->linkSettings().datum_lat_deg,
                                                  settings_.chart ? settings_.chart->datumLongitude() : session_->linkSettings().datum_lon_deg);
  connect(map_, &MapWidget::cursorMoved, this, [this, datum](double x, double y) {
    double lat = 0, lon = 0;
    datum->toGeodetic(x, y, lat, lon);
    QString text = QString("cursor x %1 m north, y %2 m east   %3°, %4°").arg(x, 0, 'f', 0).arg(y, 0, 'f', 0).arg(lat, 0, 'f', 6).arg(lon, 0, 'f', 6);
    if (settings_.chart) {
      const double depth = settings_.chart->depthAt(x, y);
      if (std::isfinite(depth)) text += QString("   chart depth %1 m").arg(depth, 0, 'f', 1);
    }
    cursor_->setText(text);
  });
  connect(&ages_, &QTimer::timeout, this, &ConsoleWindow::refresh);
  ages_.start(1000);
  resize(1500, 950);
  refresh();
}

ConsoleWindow::~ConsoleWindow() = default;

const Mission* ConsoleWindow::chosenMission() const {
  return settings_.script ? settings_.script->find(commands_->missionNumber()) : nullptr;
}

std::vector<ccl::Waypoint> ConsoleWindow::missionWaypoints() const {
  std::vector<ccl::Waypoint> points;
  if (const Mission* m = chosenMission())
    for (const Leg& leg : m->legs) points.push_back({leg.x, leg.y, leg.altitude_m ? 0.0 : -leg.z});
  return points;
}

MapContent ConsoleWindow::mapContent() const {
  const OperatorLink& link = session_->link();
  const VehiclePicture& picture = link.picture();
  MapContent c;
  if (const Mission* m = chosenMission()) {
    for (const Leg& leg : m->legs) c.mission.push_back({leg.x, leg.y});
    c.waypoint_radius_m = m->defaults.waypoint_radius_m;
  }
  for (const auto& s : session_->history().samples()) c.track.push_back({s.x, s.y});
  for (const auto& t : session_->history().truth()) c.truth.push_back({t.x, t.y});
  if (picture.x && picture.y) {
    c.vehicle = MapPoint{*picture.x, *picture.y};
    c.vehicle_bearing_deg = picture.status->value.bearing;
  }
  if (picture.path)
    for (const ccl::Waypoint& w : picture.path->value.waypoints) c.path.push_back({w.x, w.y});
  c.mothership = MapPoint{settings_.mothership_x, settings_.mothership_y};
  for (const auto& o : picture.obstacles) c.obstacles.push_back({{o.x, o.y}, o.radius});
  for (const auto& t : picture.targets) c.targets.push_back({t.x, t.y});
  return c;
}

void ConsoleWindow::refresh() {
  const OperatorLink& link = session_->link();
  const VehiclePicture& picture = link.picture();
  const TimeUs now = session_->now();
  status_->refresh(picture, now);
  map_->setContent(mapContent());
  plots_->refresh(session_->history());
  link_->refresh(link, session_->history());
  commands_->refresh([&](ccl::Command::Code code) {
    CommandContext context;
    if (picture.status) context.mode = picture.status->value.mode;
    context.script_loaded = settings_.script.has_value();
    context.mission_in_script = chosenMission() != nullptr;
    context.max_sends = session_->linkSettings().retries.max_sends;
    for (const CommandQueue::Entry& e : link.commands().entries())
      if (e.command.code == code && e.outcome == CommandQueue::Outcome::Pending) context.pending_sends = e.sends;
    return context;
  });
  showScriptCheck();
  clock_->setText(QString("%1 time %2 s").arg(session_->simulatedTime() ? "simulator" : "wall").arg(toSeconds(now), 0, 'f', 0));
}

// Once a START is acknowledged: does the vehicle run the script loaded here? (docs/console.md)
void ConsoleWindow::showScriptCheck() {
  const CommandQueue::Entry* started = nullptr;
  for (const CommandQueue::Entry& e : session_->link().commands().entries())
    if (e.command.code == ccl::Command::Code::Start && e.outcome == CommandQueue::Outcome::Acknowledged) started = &e;
  if (!started) return;
  if (!settings_.script) {
    script_->setText("no script loaded: what the vehicle runs is not checked");
    return;
  }
  const ScriptCheck check = checkScript(session_->link().picture(), settings_.script_crc32, started->command.mission, started->queued);
  const QString text = QString::fromStdString("script check: " + describe(check, settings_.script->file));
  script_->setText(text);
  script_->setToolTip(text);
  const char* styles[] = {"color: #606060", "color: #107010", "background: #d00000; color: white; font-weight: bold"};
  script_->setStyleSheet(styles[static_cast<int>(check.result)]);
}

void ConsoleWindow::openModify(std::optional<int> dragged_leg, double x, double y) {
  const std::vector<ccl::Waypoint> legs = missionWaypoints();
  // From the dragged point, else from the leg the vehicle flies now.
  int first = 0;
  if (dragged_leg) first = *dragged_leg;
  else if (const auto& status = session_->link().picture().status; status && status->value.leg) first = *status->value.leg;
  ModifyDialog dialog(legs, first, this);
  if (dragged_leg) {
    const double depth = static_cast<std::size_t>(*dragged_leg) < legs.size() ? legs[static_cast<std::size_t>(*dragged_leg)].depth : 0;
    dialog.setPoint(0, {x, y, depth});
  }
  if (dialog.exec() == QDialog::Accepted && dialog.command()) session_->send(*dialog.command());
  refresh();
}

}  // namespace starfish
