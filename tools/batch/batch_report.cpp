#include "batch_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <ostream>
#include <set>
#include <sstream>

#include "batch_figures.hpp"
#include "batch_statistics.hpp"
#include "case_outcome.hpp"
#include "common/numbers.hpp"

namespace starfish::batch {
namespace {

constexpr int kBins = 8;         // per numeric parameter
constexpr int kWorstCases = 10;

bool succeeded(const nlohmann::json& r) { return r.value("class", "") == nameOf(CaseClass::Success); }

nlohmann::json rate(int successes, int trials) {
  const auto [low, high] = wilsonInterval(successes, trials);
  return {{"successes", successes}, {"cases", trials}, {"rate", trials > 0 ? double(successes) / trials : 0.0}, {"low", low}, {"high", high}};
}

std::string percent(double fraction) { return formatRounded(100 * fraction, 1) + " %"; }

std::string rateText(const nlohmann::json& r) {
  return std::to_string(r["successes"].get<int>()) + "/" + std::to_string(r["cases"].get<int>()) + " = " + percent(r["rate"]) + " [" +
         percent(r["low"]) + " - " + percent(r["high"]) + "]";
}

// min, quartiles, 95th percentile and max of a summary figure over the cases that have one.
nlohmann::json distribution(const std::vector<nlohmann::json>& records, const char* field) {
  std::vector<double> values;
  for (const auto& r : records)
    if (r["summary"].is_object() && r["summary"].contains(field) && r["summary"][field].is_number()) values.push_back(r["summary"][field]);
  if (values.empty()) return {{"cases", 0}};
  return {{"cases", values.size()}, {"min", quantile(values, 0)}, {"median", quantile(values, 0.5)}, {"p95", quantile(values, 0.95)},
          {"max", quantile(values, 1)}, {"values", values}};
}

// Success against one parameter: words and whole numbers of at most kBins values by value; other
// numbers in kBins equal bins over the values seen, the empty ones left out.
nlohmann::json byParameter(const std::vector<nlohmann::json>& records, const std::string& name) {
  std::vector<std::pair<nlohmann::json, bool>> seen;
  for (const auto& r : records)
    if (r["parameters"].contains(name)) seen.emplace_back(r["parameters"][name], succeeded(r));
  nlohmann::json groups = nlohmann::json::array();
  if (seen.empty()) return groups;
  std::set<double> distinct;
  bool whole = seen.front().first.is_number();
  for (const auto& [v, ok] : seen)
    if (v.is_number()) distinct.insert(v.get<double>()), whole = whole && v.get<double>() == std::floor(v.get<double>());
  const bool by_value = !seen.front().first.is_number() || (whole && distinct.size() <= kBins);
  if (by_value) {
    // Numbers in their order, words in theirs; the value as text either way.
    std::map<std::pair<double, std::string>, std::pair<int, int>> counts;
    for (const auto& [v, success] : seen) {
      auto& [n, ok] = counts[v.is_number() ? std::pair{v.get<double>(), formatNumber(v.get<double>())} : std::pair{0.0, v.get<std::string>()}];
      ++n, ok += success;
    }
    for (const auto& [key, count] : counts) {
      nlohmann::json g = rate(count.second, count.first);
      g["value"] = key.second;
      groups.push_back(g);
    }
    return groups;
  }
  const double low = *distinct.begin(), high = *distinct.rbegin(), width = (high - low) / kBins;
  for (int b = 0; b < kBins; ++b) {
    const double from = low + b * width, to = b + 1 == kBins ? high : from + width;
    int n = 0, ok = 0;
    for (const auto& [v, success] : seen)
      if (std::min(kBins - 1, static_cast<int>((v.get<double>() - low) / width)) == b) ++n, ok += success;
    if (n == 0) continue;
    nlohmann::json g = rate(ok, n);
    g["from"] = from;
    g["to"] = to;
    groups.push_back(g);
  }
  return groups;
}

// Failures first, the gravest class first; then the successes that strayed furthest from the track.
std::vector<const nlohmann::json*> worstCases(const std::vector<nlohmann::json>& records) {
  std::vector<const nlohmann::json*> list;
  for (const auto& r : records) list.push_back(&r);
  const auto gravity = [](const nlohmann::json& r) {
    const auto c = parseCaseClass(r.value("class", ""));
    return c ? static_cast<int>(*c) == 0 ? 100 : static_cast<int>(*c) : 99;  // the enum lists the gravest first
  };
  const auto strayed = [](const nlohmann::json& r) {
    return r["summary"].is_object() ? r["summary"].value("cross_track_max_m", 0.0) : 0.0;
  };
  std::stable_sort(list.begin(), list.end(), [&](const nlohmann::json* a, const nlohmann::json* b) {
    if (gravity(*a) != gravity(*b)) return gravity(*a) < gravity(*b);
    return strayed(*a) > strayed(*b);
  });
  if (list.size() > kWorstCases) list.resize(kWorstCases);
  return list;
}

std::string whyOf(const nlohmann::json& r) {
  const nlohmann::json& s = r["summary"];
  if (!s.is_object()) return r["exit"].dump();
  std::string why = s.value("outcome", "?");
  if (const std::string reason = s.value("abort_reason", ""); !reason.empty()) why += " (" + s.value("abort_cause", "") + ": " + reason + ")";
  if (s.value("collisions", 0) > 0) why += ", " + std::to_string(s.value("collisions", 0)) + " collision(s)";
  if (s.value("seabed_contacts", 0) > 0) why += ", " + std::to_string(s.value("seabed_contacts", 0)) + " seabed contact(s)";
  why += ", cross-track max " + formatRounded(s.value("cross_track_max_m", 0.0), 1) + " m";
  return why;
}

}  // namespace

nlohmann::json batchStatistics(const std::vector<nlohmann::json>& records) {
  int successes = 0;
  std::map<std::string, int> classes, causes;
  std::set<std::string> parameters;
  for (const auto& r : records) {
    successes += succeeded(r);
    ++classes[r.value("class", "?")];
    if (!succeeded(r) && r["summary"].is_object()) ++causes[r["summary"].value("abort_cause", "none")];
    for (const auto& [name, value] : r["parameters"].items()) parameters.insert(name);
  }
  nlohmann::json by_parameter = nlohmann::json::object();
  for (const std::string& name : parameters) by_parameter[name] = byParameter(records, name);
  nlohmann::json worst = nlohmann::json::array();
  for (const nlohmann::json* r : worstCases(records))
    worst.push_back({{"id", (*r)["id"]}, {"class", (*r)["class"]}, {"why", whyOf(*r)}, {"command", (*r)["command"]}});
  return {{"cases", records.size()},
          {"success", rate(successes, static_cast<int>(records.size()))},
          {"classes", classes},
          {"abort_causes", causes},
          {"cross_track_max_m", distribution(records, "cross_track_max_m")},
          {"sim_time_s", distribution(records, "sim_time_s")},
          {"energy_wh", distribution(records, "energy_wh")},
          {"wall_time_s", [&] {
             std::vector<double> walls;
             for (const auto& r : records) walls.push_back(r.value("wall_time_s", 0.0));
             return nlohmann::json{{"total", std::accumulate(walls.begin(), walls.end(), 0.0)}, {"median", quantile(walls, 0.5)}};
           }()},
          {"by_parameter", by_parameter},
          {"worst", worst}};
}

void printStatistics(const nlohmann::json& st, std::ostream& out) {
  out << "cases: " << st["cases"].get<int>() << "\n";
  out << "success (COMPLETED, no collision, no seabed contact): " << rateText(st["success"]) << " (95 % Wilson interval)\n";
  out << "outcomes by class:\n";
  for (const auto& [name, n] : st["classes"].items()) out << "  " << name << " " << n.get<int>() << "\n";
  if (!st["abort_causes"].empty()) {
    out << "failures by abort_cause:\n";
    for (const auto& [name, n] : st["abort_causes"].items()) out << "  " << name << " " << n.get<int>() << "\n";
  }
  for (const char* field : {"cross_track_max_m", "sim_time_s", "energy_wh"}) {
    const auto& d = st[field];
    if (d["cases"].get<int>() == 0) continue;
    out << field << ": median " << formatRounded(d["median"], 2) << ", p95 " << formatRounded(d["p95"], 2) << ", range "
        << formatRounded(d["min"], 2) << " - " << formatRounded(d["max"], 2) << " over " << d["cases"].get<int>() << " cases\n";
  }
  out << "success by parameter:\n";
  for (const auto& [name, groups] : st["by_parameter"].items()) {
    out << "  " << name << ":\n";
    for (const auto& g : groups)
      out << "    " << (g.contains("value") ? g["value"].get<std::string>() : formatRounded(g["from"], 2) + " .. " + formatRounded(g["to"], 2))
          << ": " << rateText(g) << "\n";
  }
  out << "worst cases:\n";
  for (const auto& w : st["worst"]) out << "  " << w["id"].get<std::string>() << " " << w["class"].get<std::string>() << ": " << w["why"].get<std::string>()
                                        << "\n    " << w["command"].get<std::string>() << "\n";
}

bool writeReport(const std::vector<nlohmann::json>& records, const std::string& dir, std::ostream& out, std::ostream& err) {
  std::error_code e;
  std::filesystem::create_directories(dir, e);
  const nlohmann::json st = batchStatistics(records);
  std::ostringstream text;
  printStatistics(st, text);
  std::ofstream txt(std::filesystem::path(dir) / "report.txt"), json(std::filesystem::path(dir) / "report.json");
  txt << text.str();
  json << st.dump(2) << "\n";
  if (!txt.flush() || !json.flush()) {
    err << "starfish batch report: " << dir << ": cannot write report.txt and report.json\n";
    return false;
  }
  std::string problem;
  const auto figures = writeBatchFigures(records, st, dir, problem);
  if (!problem.empty()) {
    err << "starfish batch report: " << problem << "\n";
    return false;
  }
  out << text.str() << "written: " << dir << "/report.txt, report.json";
  for (const auto& f : figures) out << ", " << f;
  out << "\n";
  return true;
}

bool writeComparison(const std::vector<nlohmann::json>& a, const std::vector<nlohmann::json>& b, const std::string& name_a,
                     const std::string& name_b, std::ostream& out, std::ostream& err) {
  std::map<int, const nlohmann::json*> by_index;
  for (const auto& r : b) by_index[r["index"].get<int>()] = &r;
  int pairs = 0, a_ok = 0, b_ok = 0, only_a = 0, only_b = 0, seeds_differ = 0;
  std::vector<std::string> changed;
  for (const auto& r : a) {
    const auto found = by_index.find(r["index"].get<int>());
    if (found == by_index.end()) continue;
    const nlohmann::json& other = *found->second;
    ++pairs;
    const bool x = succeeded(r), y = succeeded(other);
    a_ok += x, b_ok += y, only_a += x && !y, only_b += !x && y;
    seeds_differ += r["seed"] != other["seed"];
    if (r["class"] != other["class"])
      changed.push_back(r["id"].get<std::string>() + ": " + r["class"].get<std::string>() + " -> " + other["class"].get<std::string>() + ": " +
                        whyOf(other) + "\n    " + other["command"].get<std::string>());
  }
  if (pairs == 0) {
    err << "starfish batch compare: no case of " << name_a << " has a case of the same index in " << name_b << "\n";
    return false;
  }
  out << "paired cases: " << pairs << (seeds_differ > 0 ? " (" + std::to_string(seeds_differ) + " with different seeds: not the same spec's seed)" : "")
      << "\n";
  out << "A " << name_a << ": success " << rateText(rate(a_ok, pairs)) << "\n";
  out << "B " << name_b << ": success " << rateText(rate(b_ok, pairs)) << "\n";
  out << "succeeded in A only: " << only_a << ", in B only: " << only_b << "; McNemar's exact test p = "
      << formatRounded(mcnemarExactP(only_a, only_b), 4) << "\n";
  out << "cases that changed class: " << changed.size() << "\n";
  for (const std::string& line : changed) out << "  " << line << "\n";
  return true;
}

}  // namespace starfish::batch
