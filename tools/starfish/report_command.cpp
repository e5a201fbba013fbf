// `starfish report LOG --out DIR`: a recorded run's figures and summary, from its log alone.
#include <QApplication>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include "commands.hpp"
#include "common/log_set.hpp"
#include "common/message.hpp"
#include "common/message_set.hpp"
#include "summary_json.hpp"
#include "tools/report/report_figures.hpp"

namespace starfish::cli {
namespace {

struct ReportOptions {
  std::string log, out, chart;
};

// The vehicle's channel prefix, from the first MISSION_STATE of the vehicle's network in the log;
// "" with `error` set when the log cannot be read.
std::optional<std::string> vehiclePrefix(const std::string& path, std::string& error) {
  const auto log = LogSet::open(path, error);
  if (!log) return std::nullopt;
  const std::string suffix(channel::kMissionState.name);
  for (RecordedEvent e; log->next(e);)
    if (e.channel.ends_with(suffix) && !e.channel.starts_with(kMothershipChannels.prefix()))
      return e.channel.substr(0, e.channel.size() - suffix.size());
  error = log->error().empty() ? path + ": no " + suffix + " message: not the log of a vehicle's run" : log->error();
  return std::nullopt;
}

// LCM's own datagram, which lcm-logger records from every udpm network: not a Starfish message.
constexpr std::string_view kLcmSelfTest = "LCM_SELF_TEST";

int runReport(const ReportOptions& o) {
  std::string error;
  const auto prefix = vehiclePrefix(o.log, error);
  if (!prefix) {
    std::cerr << error << "\n";
    return kExitBadInput;
  }
  std::optional<Chart> chart;
  if (!o.chart.empty()) {
    Diagnostics d;
    chart = Chart::load(o.chart, d);
    for (const Diagnostic& e : d.all()) std::cerr << e.str() << "\n";
    if (!chart) return kExitBadInput;
  }
  std::error_code made;
  std::filesystem::create_directories(o.out, made);
  if (made || !std::filesystem::is_directory(o.out)) {
    std::cerr << o.out << ": cannot create the output directory\n";
    return kExitBadInput;
  }

  // The log replays onto two buses, the vehicle's network and the mothership's, as they ran.
  InMemoryBus vehicle, mothership;
  const Channels channels(*prefix);
  RunObserver observer(vehicle, channels, mothership);
  ReportCollector collector(vehicle, channels, mothership);
  const auto log = LogSet::open(o.log, error);
  std::int64_t events = 0;
  std::map<std::string, int> unknown;
  for (RecordedEvent e; log && log->next(e); ++events) {
    if (e.channel == kLogHeaderChannel || e.channel == kLcmSelfTest) continue;
    if (!findMessageType(fingerprintOf(e.data.data(), e.data.size()))) {
      ++unknown[e.channel];
      continue;
    }
    MessageBus& network = e.channel.starts_with(kMothershipChannels.prefix()) ? static_cast<MessageBus&>(mothership) : vehicle;
    network.publish(e.channel, AnyMessage::fromBytes(e.data.data(), e.data.size(), e.utime));
    observer.drain();
    collector.drain();
  }
  if (!log || !log->error().empty()) {
    std::cerr << (log ? log->error() : error) << "\n";
    return kExitBadInput;
  }
  if (!unknown.empty()) {
    std::cerr << o.log << ": messages this starfish cannot read (message set version " << kMessageSetVersion << ") on "
              << unknown.begin()->first;
    if (unknown.size() > 1) std::cerr << " and " << unknown.size() - 1 << " other channel" << (unknown.size() > 2 ? "s" : "");
    std::cerr << "\n";
    return kExitBadInput;
  }
  HeadlessResult result;
  decideOutcome(observer, result);
  result.evaluation = observer.evaluation();
  result.link = observer.link();
  result.log_file = o.log;
  result.log_events = events;

  const std::filesystem::path summary_file = std::filesystem::path(o.out) / "summary.json";
  std::ofstream summary(summary_file);
  summary << toJson(result).dump(2) << "\n";
  if (!summary.flush()) {
    std::cerr << summary_file.string() << ": cannot write the summary\n";
    return kExitBadInput;
  }
  // The figures are drawn by the console's own code, offscreen: no display is needed.
  qputenv("QT_QPA_PLATFORM", "offscreen");
  int argc = 1;
  char name[] = "starfish";
  char* argv[] = {name, nullptr};
  QApplication app(argc, argv);
  ReportFigures figures;
  figures.chart = chart ? &*chart : nullptr;
  if (const auto& abort = result.evaluation.abortPosition()) figures.abort_position = MapPoint{abort->first, abort->second};
  figures.title = std::filesystem::path(o.log).filename().string() + ": " + result.outcome +
                  (result.abort_reason.empty() ? "" : " (" + result.abort_reason + ")");
  std::string problem;
  const auto written = writeFigures(collector, figures, o.out, problem);
  if (written.empty()) {
    std::cerr << problem << "\n";
    return kExitBadInput;
  }
  std::cout << o.log << ": " << events << " events, outcome " << result.outcome << "\n  " << summary_file.string() << "\n";
  for (const auto& file : written) std::cout << "  " << file.string() << "\n";
  return 0;
}

}  // namespace

void addReportCommand(CLI::App& app, Runner& run) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* report = app.add_subcommand("report", "figures and the summary of a recorded run, from its LCM log alone");
  report->add_option("LOG", o->log, "the run's LCM log: one file (starfish sim --log), or the stem or either file of a launch/modem pair")
      ->required();
  report->add_option("--out", o->out, "the directory for summary.json and the PNG figures")->required();
  report->add_option("--chart", o->chart, "the chart to draw under the top view")->check(CLI::ExistingFile);
  report->callback([&run, o] { run = [o] { return runReport(*o); }; });
}

}  // namespace starfish::cli
