// starfish-console: the operator's console on the mothership (thesis 3.6.1, docs/console.md).
#include <CLI/CLI.hpp>
#include <QApplication>
#include <QTabWidget>
#include <QTimer>
#include <cstdlib>
#include <iostream>

#include "common/file_checksum.hpp"
#include "common/operator_config.hpp"
#include "operator/console/console_window.hpp"
#include "tools/starfish/data_dir.hpp"
#include "tools/starfish/finite_range.hpp"

namespace {

constexpr int kExitBadInput = 2;

struct ConsoleOptions {
  std::string config, mission, chart, lcm_url, truth_url, truth_prefix, screenshot, tab = "plots";
  double after_s = 5;
};

template <class T>
std::optional<T> loaded(std::optional<T> value, const starfish::Diagnostics& d) {
  for (const starfish::Diagnostic& e : d.all()) std::cerr << e.str() << "\n";
  return value;
}

int run(int argc, char** argv, const ConsoleOptions& o) {
  using namespace starfish;
  OperatorConfig config;
  if (!o.config.empty()) {
    Diagnostics d;
    const auto c = loaded(loadOperatorConfig(o.config, d), d);
    if (!c) return kExitBadInput;
    config = *c;
  }
  ConsoleWindow::Settings window;
  window.mothership_x = config.x;
  window.mothership_y = config.y;
  if (const std::string chart = o.chart.empty() ? config.chart : o.chart; !chart.empty()) {
    Diagnostics d;
    auto c = loaded(Chart::load(chart, d), d);
    if (!c) return kExitBadInput;
    window.chart = std::make_shared<const Chart>(std::move(*c));
  }
  if (!o.mission.empty()) {
    Diagnostics d;
    auto script = loadMissionScript(o.mission, d);
    const auto crc = loaded(script ? fileCrc32(o.mission, d) : std::nullopt, d);
    if (!crc) return kExitBadInput;
    window.script = std::move(script);
    window.script_crc32 = *crc;
  }
  ConsoleSession::Settings session;
  session.lcm_url = o.lcm_url.empty() ? config.lcm_url : o.lcm_url;
  session.truth_url = o.truth_url;
  session.truth_prefix = o.truth_prefix;
  session.link = OperatorLink::from(config);
  if (window.chart) {
    session.link.datum_lat_deg = window.chart->datumLatitude();
    session.link.datum_lon_deg = window.chart->datumLongitude();
  }
  QApplication app(argc, argv);
  std::unique_ptr<ConsoleSession> link;
  try {
    link = std::make_unique<ConsoleSession>(session);
  } catch (const std::exception& e) {
    std::cerr << "starfish-console: " << e.what() << "\n";
    return kExitBadInput;
  }
  ConsoleWindow console(std::move(link), std::move(window));
  console.findChild<QTabWidget*>("tabs")->setCurrentIndex(o.tab == "link" ? 1 : 0);
  console.show();
  int code = 0;
  if (!o.screenshot.empty())
    QTimer::singleShot(static_cast<int>(o.after_s * 1000), &console, [&] {
      if (!console.grab().save(QString::fromStdString(o.screenshot))) {
        std::cerr << "starfish-console: " << o.screenshot << ": cannot write the screenshot\n";
        code = kExitBadInput;
      }
      QApplication::quit();
    });
  const int qt_code = app.exec();
  return code ? code : qt_code;
}

}  // namespace

int main(int argc, char** argv) {
  ConsoleOptions o;
  CLI::App cli{"starfish-console: the operator's console; sees and commands the vehicle only through the acoustic link"};
  if (const auto data = starfish::cli::dataDir(); !data.empty()) o.config = (data / "operator/config/mothership.xml").string();
  cli.add_option("--config", o.config, "the mothership's configuration (default operator/config/mothership.xml)")->check(CLI::ExistingFile);
  cli.add_option("--mission", o.mission, "the mission script the vehicle was given (its missions can be started)")->check(CLI::ExistingFile);
  cli.add_option("--chart", o.chart, "the chart to draw and whose datum places the vehicle (default: the configuration's)")
      ->check(CLI::ExistingFile);
  cli.add_option("--lcm-url", o.lcm_url, "the mothership's LCM network (default: the configuration's)");
  cli.add_option("--truth-url", o.truth_url, "the SIMULATOR's vehicle network: draw its truth, marked as such (off by default)");
  cli.add_option("--truth-prefix", o.truth_prefix, "the vehicle's channel prefix on --truth-url (default none)");
  cli.add_option("--screenshot", o.screenshot, "write the window to this PNG after --after seconds, then quit");
  cli.add_option("--tab", o.tab, "the tab shown under the map: plots (default) or link")->check(CLI::IsMember({"plots", "link"}));
  cli.add_option("--after", o.after_s, "seconds before the screenshot (default 5)")->check(starfish::cli::FiniteRange(0.0, 86400.0));
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }
  return run(argc, argv, o);
}
