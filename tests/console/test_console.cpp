// The console under the offscreen platform (QTest): what it draws where, which commands it lets
// through, and a whole mission flown from it against `starfish sim`.
#include <QDialog>
#include <QDialogButtonBox>
#include <QLabel>
#include <QProcess>
#include <QPushButton>
#include <QtTest/QtTest>
#include <cmath>
#include <cstdlib>

#include "ccl/status.hpp"
#include "common/file_checksum.hpp"
#include "common/lcm_bus.hpp"
#include "common/log_set.hpp"
#include "common/modem_frame.hpp"
#include "operator/console/command_panel.hpp"
#include "operator/console/console_window.hpp"
#include "operator/console/map_widget.hpp"
#include "operator/console/status_panel.hpp"

using namespace starfish;
using Code = ccl::Command::Code;

namespace {
// Ports of this suite's own, at the build's offsets 141-143 (tests/CMakeLists.txt, test::lcmUrl).
std::string urlAt(int offset) {
  const char* chosen = std::getenv("STARFISH_TEST_PORT_BASE");
  const int base = chosen && *chosen ? std::atoi(chosen) : STARFISH_TEST_PORT_BASE;
  return "udpm://239.255.76.67:" + std::to_string(base + offset) + "?ttl=0";
}
const std::string kFakeVehicleUrl = urlAt(141);
const std::string kLiveUrl = urlAt(142), kReplayUrl = urlAt(143);
// A cap on waits that end when their event comes: a busy machine only makes them longer.
constexpr int kEventCapMs = 120'000;

// The frames the mothership's modem passed up in a recording: what a console on it hears.
int modemFramesIn(const QString& log) {
  std::string error;
  const auto set = LogSet::open(log.toStdString(), error);
  int frames = 0;
  for (RecordedEvent e; set && set->next(e);) frames += e.channel == kMothershipChannels(channel::kModemRx);
  return frames;
}
const QString kSource = STARFISH_SOURCE_DIR;

std::optional<MissionScript> defaultScript() {
  Diagnostics d;
  return loadMissionScript(std::string(STARFISH_SOURCE_DIR) + "/missions/default.xml", d);
}

bool near(QRgb pixel, QColor expected, int tolerance = 40) {
  return std::abs(qRed(pixel) - expected.red()) <= tolerance && std::abs(qGreen(pixel) - expected.green()) <= tolerance &&
         std::abs(qBlue(pixel) - expected.blue()) <= tolerance;
}
}  // namespace

class ConsoleTest : public QObject {
  Q_OBJECT

 private slots:
  void mapDrawsTheLegsAndTheVehicleAtTheirProjectedPixels();
  void aCommandThatMakesNoSenseCannotBeSent();
  void aMissionStartedAndAbortedFromTheConsoleThenReplayed();
};

void ConsoleTest::mapDrawsTheLegsAndTheVehicleAtTheirProjectedPixels() {
  MapWidget map;
  map.resize(800, 600);
  MapContent content;
  content.mission = {{0, 0}, {400, 0}, {400, 600}};
  content.vehicle = MapPoint{200, 300};
  content.vehicle_bearing_deg = 90;
  map.setContent(content);
  map.fit();
  const QImage image = map.render();
  const MapView& view = map.view();
  // Each mission point: a white disc centred on its pixel.
  for (const MapPoint& p : content.mission) {
    const QPoint at = view.toScreen(p).toPoint();
    QVERIFY2(near(image.pixel(at), Qt::white), qPrintable(QString("mission point at %1,%2").arg(at.x()).arg(at.y())));
  }
  // Each leg: dashes of white along the line between its points' pixels, and not beside it.
  for (std::size_t leg = 1; leg < content.mission.size(); ++leg) {
    const QPointF a = view.toScreen(content.mission[leg - 1]), b = view.toScreen(content.mission[leg]);
    const QPointF normal = QPointF(-(b - a).y(), (b - a).x()) / std::hypot((b - a).x(), (b - a).y());
    int on = 0, beside = 0, samples = 0;
    for (double f = 0.1; f <= 0.9; f += 0.01, ++samples) {
      const QPointF p = a + f * (b - a);
      on += near(image.pixel(p.toPoint()), Qt::white, 60);
      beside += near(image.pixel((p + 12 * normal).toPoint()), Qt::white, 60);
    }
    QVERIFY2(on > samples / 4, qPrintable(QString("leg %1: %2 of %3 samples white").arg(leg).arg(on).arg(samples)));
    QCOMPARE(beside, 0);
  }
  // The vehicle: its orange-red symbol on its pixel, and nowhere 40 px away.
  const QPoint vehicle = view.toScreen(*content.vehicle).toPoint();
  QVERIFY(near(image.pixel(vehicle), QColor(255, 80, 30)));
  QVERIFY(!near(image.pixel(vehicle + QPoint(40, 40)), QColor(255, 80, 30)));
  // North up, east right: the point 400 m north is above the start, the one 600 m east right of it.
  QVERIFY(view.toScreen({400, 0}).y() < view.toScreen({0, 0}).y());
  QVERIFY(view.toScreen({400, 600}).x() > view.toScreen({400, 0}).x());
}

void ConsoleTest::aCommandThatMakesNoSenseCannotBeSent() {
  ConsoleSession::Settings settings;
  settings.lcm_url = kFakeVehicleUrl;
  ConsoleWindow::Settings window;
  window.script = defaultScript();
  QVERIFY(window.script.has_value());
  ConsoleWindow console(std::make_unique<ConsoleSession>(settings), std::move(window));
  console.show();
  QPushButton* start = console.commands().button(Code::Start);
  QPushButton* keep_going = console.commands().button(Code::Continue);
  // Before any status frame: nothing can be numbered after the vehicle's last command.
  QVERIFY(!start->isEnabled());
  QCOMPARE(start->toolTip(), QString("no status frame from the vehicle yet"));
  QTest::mouseClick(start, Qt::LeftButton);
  QVERIFY(console.session().link().commands().entries().empty());

  // A vehicle at rest reports in, through the mothership's modem.
  LcmBus vehicle(kFakeVehicleUrl);
  ccl::Status idle;
  idle.latitude = 1.3171;
  idle.longitude = 103.7482;
  const auto frame = std::get<ccl::Frame>(ccl::encode(idle));
  FrameBytes bytes;
  std::copy(frame.begin(), frame.end(), bytes.begin());
  vehicle.send(kMothershipChannels(channel::kModemRx), modemFrame(bytes, 1'000'000, 1, 2));
  QTRY_COMPARE_WITH_TIMEOUT(console.status().valueOf("mode"), QString("IDLE"), kEventCapMs);
  QVERIFY(start->isEnabled());
  QVERIFY(!keep_going->isEnabled());
  QCOMPARE(keep_going->toolTip(), QString("the vehicle is idle: continue only while keeping station"));
  QTest::mouseClick(keep_going, Qt::LeftButton);
  QVERIFY(console.session().link().commands().entries().empty());
  QTest::mouseClick(start, Qt::LeftButton);
  QCOMPARE(console.session().link().commands().entries().size(), std::size_t{1});
  QCOMPARE(console.session().link().commands().entries().front().command.code, Code::Start);
  // Now pending: a second START is refused by the button, not queued.
  QVERIFY(!start->isEnabled());
  QVERIFY(start->toolTip().startsWith("START is already on its way"));
}

namespace {
// Every status field as the panel shows it, but the age, which depends on when one looks.
std::map<std::string, QString> statusFields(ConsoleWindow& console) {
  std::map<std::string, QString> fields;
  for (const char* f : {"mode", "mission", "leg", "abort", "depth", "altitude", "bearing", "heading", "pitch", "roll", "speed",
                        "thruster", "battery", "temperature", "faults", "position", "time", "command", "sequence"})
    fields[f] = console.status().valueOf(f);
  return fields;
}

std::unique_ptr<ConsoleWindow> consoleOn(const std::string& url) {
  ConsoleSession::Settings settings;
  settings.lcm_url = url;
  ConsoleWindow::Settings window;
  window.script = defaultScript();
  const std::string file = window.script->file;
  Diagnostics d;
  window.script_crc32 = fileCrc32(file, d).value_or(0);
  auto console = std::make_unique<ConsoleWindow>(std::make_unique<ConsoleSession>(settings), std::move(window));
  console->show();
  return console;
}
}  // namespace

// Issue 12's flight: against a warp-mode sim publishing its mothership network, start mission 1,
// see the status frames arrive, abort to the start, see the vehicle abort and surface; then replay
// the run's log with stock lcm-logplayer into a second console, which ends where the live one did.
void ConsoleTest::aMissionStartedAndAbortedFromTheConsoleThenReplayed() {
  QTemporaryDir folder;
  QVERIFY(folder.isValid());
  const QString log = folder.filePath("console-test.lcm");
  QProcess sim;
  sim.setProcessChannelMode(QProcess::ForwardedErrorChannel);
  sim.start(STARFISH_BINARY, {"sim", kSource + "/missions/default.xml", "--mission", "1", "--chart", kSource + "/missions/charts/terrain-15m.grid",
                              "--warp", "40", "--mothership-url", QString::fromStdString(kLiveUrl), "--log", log, "--max-time", "3000"});
  QVERIFY(sim.waitForStarted());
  auto live = consoleOn(kLiveUrl);
  QPushButton* start = live->commands().button(Code::Start);
  QPushButton* abort = live->commands().button(Code::AbortToStart);
  QTRY_VERIFY_WITH_TIMEOUT(start->isEnabled(), kEventCapMs);  // the vehicle's first status: idle
  QVERIFY(!abort->isEnabled());
  QTest::mouseClick(start, Qt::LeftButton);
  QTRY_COMPARE_WITH_TIMEOUT(live->status().valueOf("mode"), QString("RUNNING"), kEventCapMs);
  QTRY_VERIFY_WITH_TIMEOUT(live->findChild<QLabel*>("script_check")->text().startsWith("script check: the vehicle runs mission 1 of"), kEventCapMs);
  QTRY_VERIFY_WITH_TIMEOUT(live->status().valueOf("depth") != "0.0 m", kEventCapMs);  // it dived: the frames keep coming
  // Drag mission point 2 on the map 40 px east; the path editor opens with it moved; send it.
  live->map().fit();
  const QPoint point = live->map().view().toScreen(live->mapContent().mission.at(2)).toPoint();
  QTimer::singleShot(300, [] {
    auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
    QVERIFY(dialog);
    dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
  });
  QTest::mousePress(&live->map(), Qt::LeftButton, {}, point);
  QTest::mouseMove(&live->map(), point + QPoint(20, 0));
  QTest::mouseRelease(&live->map(), Qt::LeftButton, {}, point + QPoint(40, 0));
  const auto modify = [&]() -> const CommandQueue::Entry* {
    for (const auto& e : live->session().link().commands().entries())
      if (e.command.code == Code::ModifyPath) return &e;
    return nullptr;
  };
  QVERIFY(modify());
  QCOMPARE(modify()->command.first_index, 2);
  QVERIFY(modify()->command.waypoints.at(0).y > live->mapContent().mission.at(2).y + 20 * live->map().view().metresPerPixel());
  QTRY_COMPARE_WITH_TIMEOUT(modify()->outcome, CommandQueue::Outcome::Acknowledged, kEventCapMs);
  QTest::mouseClick(abort, Qt::LeftButton);
  QTRY_COMPARE_WITH_TIMEOUT(live->status().valueOf("mode"), QString("ABORTING"), kEventCapMs);
  QCOMPARE(live->status().valueOf("abort"), QString("start"));
  QTRY_COMPARE_WITH_TIMEOUT(live->status().valueOf("mode"), QString("SURFACED"), kEventCapMs);
  // The run ends a few seconds after the surfacing; the live console has heard its last frame.
  // (waitForFinished is false for a process already finished, which the event loop may have seen.)
  QVERIFY(sim.state() == QProcess::NotRunning || sim.waitForFinished(kEventCapMs));
  const int frames = modemFramesIn(log);
  QVERIFY(frames > 3);
  QTRY_COMPARE_WITH_TIMEOUT(live->session().history().framesReceived(), frames, kEventCapMs);
  const auto final_live = statusFields(*live);
  const auto track_live = live->mapContent().track.size();
  QVERIFY(track_live > 3);

  auto replayed = consoleOn(kReplayUrl);
  QProcess player;
  // The mothership network alone: what the console hears at sea.
  player.start("lcm-logplayer", {"-s", "50", "-e", "MOTHERSHIP_.*", "--lcm-url", QString::fromStdString(kReplayUrl), log});
  QVERIFY(player.waitForStarted());
  QVERIFY(player.state() == QProcess::NotRunning || player.waitForFinished(kEventCapMs));
  QTRY_COMPARE_WITH_TIMEOUT(replayed->session().history().framesReceived(), frames, kEventCapMs);
  QCOMPARE(statusFields(*replayed), final_live);
  QCOMPARE(replayed->mapContent().track.size(), track_live);
}

QTEST_MAIN(ConsoleTest)
#include "test_console.moc"
