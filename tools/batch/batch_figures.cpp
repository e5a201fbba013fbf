#include "batch_figures.hpp"

#include <QtCharts/QBarCategoryAxis>
#include <QtCharts/QBarSeries>
#include <QtCharts/QBarSet>
#include <QtCharts/QLineSeries>
#include <QtCharts/QPolarChart>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "common/numbers.hpp"
#include "operator/console/time_chart.hpp"

namespace starfish::batch {
namespace {

using namespace QtCharts;
const QSize kFigureSize(1200, 650);
constexpr int kHistogramBins = 20;

// Decimals for a bin's labels: to its width's first digit, so that a row of them fits the axis.
int digitsFor(double width) { return width > 0 ? std::max(0, -static_cast<int>(std::floor(std::log10(width)))) : 2; }

QChart* barChart(const QString& title, const QStringList& categories, const std::vector<double>& values, const QString& y_label) {
  auto* chart = new QChart;
  chart->setTitle(title);
  auto* set = new QBarSet(y_label);
  for (double v : values) *set << v;
  auto* series = new QBarSeries;
  series->append(set);
  series->setLabelsVisible(true);
  series->setLabelsPrecision(3);  // "42.9", not "42.9134"
  chart->addSeries(series);
  auto* x = new QBarCategoryAxis;
  x->append(categories);
  auto* y = new QValueAxis;
  y->setTitleText(y_label);
  y->setRange(0, std::max(1.0, values.empty() ? 0.0 : *std::max_element(values.begin(), values.end()) * 1.15));
  y->applyNiceNumbers();  // ticks at round counts
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  series->attachAxis(x);
  series->attachAxis(y);
  chart->legend()->hide();
  return chart;
}

QChart* histogram(const QString& title, const QString& unit, const std::vector<double>& values) {
  const double low = *std::min_element(values.begin(), values.end()), high = *std::max_element(values.begin(), values.end());
  const double width = high > low ? (high - low) / kHistogramBins : 1;
  std::vector<double> counts(kHistogramBins, 0);
  for (double v : values) counts[std::min<std::size_t>(kHistogramBins - 1, static_cast<std::size_t>((v - low) / width))] += 1;
  QStringList labels;
  for (int b = 0; b < kHistogramBins; ++b) labels << QString::fromStdString(formatRounded(low + (b + 0.5) * width, digitsFor(width)));
  QChart* chart = barChart(title, labels, counts, "cases");
  chart->axes(Qt::Horizontal).front()->setTitleText(unit + " (bin centres)");
  return chart;
}

// Success rate in each group of a parameter, with its 95 % interval as a line above and below.
QChart* successBy(const std::string& name, const nlohmann::json& groups) {
  QStringList labels;
  std::vector<double> rates;
  for (const auto& g : groups) {
    std::string group;
    if (g.contains("value")) {
      group = g["value"].get<std::string>();
    } else {
      const double from = g["from"], to = g["to"];
      group = formatRounded(from, digitsFor(to - from)) + "-" + formatRounded(to, digitsFor(to - from));
    }
    labels << QString::fromStdString(group + " (" + std::to_string(g["cases"].get<int>()) + ")");
    rates.push_back(100 * g["rate"].get<double>());
  }
  QChart* chart = barChart(QString::fromStdString("Success by " + name + ", with its 95 % Wilson interval (cases per group in brackets)"),
                           labels, rates, "success (%)");
  auto* y = static_cast<QValueAxis*>(chart->axes(Qt::Vertical).front());
  y->setRange(0, 100);
  y->setTickCount(6);
  auto* index = new QValueAxis;
  index->setRange(-0.5, static_cast<double>(rates.size()) - 0.5);
  index->hide();
  chart->addAxis(index, Qt::AlignTop);
  // Each group's interval as a bar of its own: a line through the groups would read as a trend.
  int i = 0;
  for (const auto& g : groups) {
    auto* interval = new QLineSeries;
    interval->append(i, 100 * g["low"].get<double>());
    interval->append(i, 100 * g["high"].get<double>());
    interval->setPen(QPen(QColor(200, 40, 40), 4));
    chart->addSeries(interval);
    interval->attachAxis(index);
    interval->attachAxis(y);
    ++i;
  }
  return chart;
}

// Each case at its current's bearing (angle) and speed (radius): green succeeded, red failed.
QChart* currentPolar(const std::vector<nlohmann::json>& records) {
  auto* chart = new QPolarChart;
  chart->setTitle("Outcome by current: bearing (towards, degrees) and speed (knots)");
  auto* ok = new QScatterSeries, *failed = new QScatterSeries;
  ok->setName("success");
  failed->setName("failure");
  ok->setColor(QColor(30, 160, 60));
  failed->setColor(QColor(220, 40, 40));
  ok->setMarkerSize(7);
  failed->setMarkerSize(9);
  double fastest = 0.1;
  for (const auto& r : records) {
    const auto& p = r["parameters"];
    const double speed = p.value("current.speed_kn", 0.0), bearing = p.value("current.bearing_deg", 0.0);
    fastest = std::max(fastest, speed);
    (r.value("class", "") == "SUCCESS" ? ok : failed)->append(bearing, speed);
  }
  auto* angle = new QValueAxis;
  angle->setRange(0, 360);
  angle->setTickCount(9);
  angle->setLabelFormat("%.0f");
  auto* radius = new QValueAxis;
  radius->setRange(0, std::ceil(fastest * 2) / 2);
  radius->setLabelFormat("%.1f kn");
  chart->addAxis(angle, QPolarChart::PolarOrientationAngular);
  chart->addAxis(radius, QPolarChart::PolarOrientationRadial);
  for (QScatterSeries* s : {ok, failed}) {
    chart->addSeries(s);
    s->attachAxis(angle);
    s->attachAxis(radius);
  }
  return chart;
}

std::string fileName(const std::string& parameter) {
  std::string name;
  for (char c : parameter) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
  return "success-by-" + name + ".png";
}

}  // namespace

std::vector<std::string> writeBatchFigures(const std::vector<nlohmann::json>& records, const nlohmann::json& st, const std::string& dir,
                                           std::string& problem) {
  std::vector<std::pair<std::string, QChart*>> charts;
  QStringList classes;
  std::vector<double> counts;
  for (const auto& [name, n] : st["classes"].items()) classes << QString::fromStdString(name), counts.push_back(n.get<int>());
  charts.emplace_back("outcomes.png", barChart("Outcomes by class", classes, counts, "cases"));
  const std::pair<const char*, QString> distributions[] = {{"cross_track_max_m", "cross-track error, largest of each case (m)"},
                                                           {"sim_time_s", "mission time (s)"},
                                                           {"energy_wh", "energy used (Wh)"}};
  for (const auto& [field, title] : distributions) {
    const auto& d = st[field];
    if (d["cases"].get<int>() == 0) continue;
    charts.emplace_back(std::string(field) + ".png", histogram("Distribution of the " + title, title, d["values"].get<std::vector<double>>()));
  }
  for (const auto& [name, groups] : st["by_parameter"].items())
    if (!groups.empty()) charts.emplace_back(fileName(name), successBy(name, groups));
  if (st["by_parameter"].contains("current.speed_kn") && st["by_parameter"].contains("current.bearing_deg"))
    charts.emplace_back("current.png", currentPolar(records));
  std::vector<std::string> written;
  for (auto& [name, chart] : charts) {  // every one rendered, for its view owns and frees it
    const std::string file = (std::filesystem::path(dir) / name).string();
    if (renderChart(chart, kFigureSize).save(QString::fromStdString(file), "PNG")) written.push_back(name);
    else if (problem.empty()) problem = file + ": cannot write the figure";
  }
  return problem.empty() ? written : std::vector<std::string>{};
}

}  // namespace starfish::batch
