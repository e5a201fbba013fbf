#include "batch_case.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "common/numbers.hpp"
#include "obstacle_field.hpp"

namespace starfish::batch {
namespace {

// An angle in degrees as 0 <= a < 360.
double wrapDegrees(double a) { return std::fmod(std::fmod(a, 360) + 360, 360); }

// Draws the case's values, each parameter from a stream of its own (distribution.hpp), and
// records each as the case will use it: rounded as its argument is written.
class CaseDraws {
 public:
  CaseDraws(const BatchSpec& spec, BatchCase& c) : spec_(spec), case_(c) {}

  // `angle`: a bearing or heading, wrapped to 0..360 before it is rounded and recorded.
  double number(const std::string& name, const Distribution& d, int decimals, bool angle = false) {
    Stream stream(spec_.seed, static_cast<std::uint64_t>(case_.index), name);
    const std::uint64_t a = stream.next(), b = stream.next();
    const double drawn = std::get<double>(d.sample(a, b));
    const auto rounded = [decimals](double x) { return *parseReal(formatRounded(x, decimals)); };
    // Wrapped again after rounding: 359.96 rounds to 360, which `--current` refuses (case c000150 of faults.xml).
    const double value = angle ? rounded(wrapDegrees(rounded(wrapDegrees(drawn)))) : rounded(drawn);
    if (d.varies()) case_.parameters[name] = value;
    return value;
  }
  std::string word(const std::string& name, const Distribution& d) {
    Stream stream(spec_.seed, static_cast<std::uint64_t>(case_.index), name);
    const std::uint64_t a = stream.next(), b = stream.next();
    const Distribution::Value v = d.sample(a, b);
    std::string text = std::holds_alternative<std::string>(v) ? std::get<std::string>(v) : formatNumber(std::get<double>(v));
    if (d.varies()) case_.parameters[name] = text;
    return text;
  }

 private:
  const BatchSpec& spec_;
  BatchCase& case_;
};

// As `starfish sim --fault` takes it: a factor for the kinds that take one, a duration for dropouts.
std::string faultText(const std::string& kind, double factor, double at_s, double duration_s) {
  std::string text = kind;
  if (kind == "battery_drain") (text += ':') += formatNumber(factor);
  else if (kind.starts_with("noisy")) (text += ',') += formatNumber(factor);
  (text += '@') += formatNumber(at_s);
  if (kind.starts_with("dropout") && duration_s > 0) (text += '+') += formatNumber(duration_s);
  return text;
}


bool needsQuotes(const std::string& word) {
  if (word.empty()) return true;
  for (char c : word)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || std::string_view("-_./:,@=+").find(c) != std::string_view::npos)) return true;
  return false;
}

}  // namespace

std::string caseId(int index) {
  char id[16];
  std::snprintf(id, sizeof id, "c%06d", index);
  return id;
}

BatchCase makeCase(const BatchSpec& spec, int index) {
  BatchCase c;
  c.index = index;
  c.id = caseId(index);
  c.seed = caseSeed(spec.seed, static_cast<std::uint64_t>(index));
  CaseDraws draw(spec, c);
  std::vector<std::string>& a = c.sim_arguments;
  a = {spec.mission_file, "--mission", std::to_string(spec.mission_number)};
  if (!spec.config_file.empty()) a.insert(a.end(), {"--config", spec.config_file});
  if (!spec.chart_file.empty()) a.insert(a.end(), {"--chart", spec.chart_file});
  else a.insert(a.end(), {"--seabed-depth", formatNumber(spec.seabed_depth_m)});
  if (!spec.world_chart_file.empty()) a.insert(a.end(), {"--world-chart", spec.world_chart_file});
  if (spec.avoidance) a.insert(a.end(), {"--avoidance", draw.word("avoidance", *spec.avoidance)});
  if (spec.navigation) a.insert(a.end(), {"--nav", draw.word("navigation", *spec.navigation)});
  const double speed = draw.number("current.speed_kn", spec.current_speed_kn, 3);
  const double bearing = draw.number("current.bearing_deg", spec.current_bearing_deg, 1, true);
  a.insert(a.end(), {"--current", formatNumber(speed) + "@" + formatNumber(bearing)});
  if (const double variation = draw.number("current.variation_m_s", spec.current_variation_m_s, 3); variation > 0)
    a.insert(a.end(), {"--current-variation", formatNumber(variation)});
  const sim::StartPose start{draw.number("start.x", spec.start_x, 2), draw.number("start.y", spec.start_y, 2),
                             draw.number("start.z", spec.start_z, 2),
                             draw.number("start.heading_deg", spec.start_heading_deg, 1, true)};
  a.insert(a.end(), {"--start", formatNumber(start.x) + "," + formatNumber(start.y) + "," + formatNumber(start.z) + "," +
                                    formatNumber(start.heading_deg)});
  const ObstacleField field = placeObstacles(spec, start, c.index);
  for (std::size_t g = 0; g < spec.obstacles.size(); ++g)
    if (spec.obstacles[g].count.varies()) c.parameters["obstacles[" + std::to_string(g) + "].count"] = field.counts[g];
  if (!spec.obstacles.empty()) {
    c.parameters["obstacles.placed"] = field.obstacles.size();
    c.parameters["obstacles.near_legs"] = field.within_safety_distance;
  }
  for (const sim::Obstacle& o : field.obstacles)
    a.insert(a.end(), {"--obstacle", formatNumber(o.x) + "," + formatNumber(o.y) + "," + formatNumber(o.radius) + "," + formatNumber(o.height)});
  c.notes = field.notes;
  for (std::size_t t = 0; t < spec.targets.size(); ++t) {
    const std::string at = "targets[" + std::to_string(t) + "].";
    a.insert(a.end(), {"--target", formatNumber(draw.number(at + "x", spec.targets[t].first, 2)) + "," +
                                       formatNumber(draw.number(at + "y", spec.targets[t].second, 2))});
  }
  for (std::size_t f = 0; f < spec.faults.size(); ++f) {
    const FaultSpec& fault = spec.faults[f];
    const std::string at = "faults[" + std::to_string(f) + "].";
    const std::string kind = draw.word(at + "kind", fault.kind);
    const double when = draw.number(at + "at_s", fault.at_s, 1);
    const double factor = draw.number(at + "factor", fault.factor, 2);
    const double duration = draw.number(at + "duration_s", fault.duration_s, 1);
    a.insert(a.end(), {"--fault", faultText(kind, factor, when, duration)});
  }
  for (const NamedSetting& m : spec.modem) a.insert(a.end(), {"--modem", m.name + "=" + formatNumber(draw.number("modem." + m.name, m.value, 4))});
  for (const NamedSetting& l : spec.limits) a.insert(a.end(), {"--limit", l.name + "=" + formatNumber(draw.number("limit." + l.name, l.value, 3))});
  if (spec.max_time_s) a.insert(a.end(), {"--max-time", formatNumber(*spec.max_time_s)});
  a.insert(a.end(), {"--seed", std::to_string(c.seed), "--json"});
  return c;
}

std::string commandLine(const std::string& binary, const std::vector<std::string>& sim_arguments) {
  std::string line;
  for (const std::string& word : [&] {
         std::vector<std::string> all{binary, "sim"};
         all.insert(all.end(), sim_arguments.begin(), sim_arguments.end());
         return all;
       }()) {
    if (!line.empty()) line += ' ';
    if (!needsQuotes(word)) {
      line += word;
      continue;
    }
    line += '\'';
    for (char ch : word) line += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    line += '\'';
  }
  return line;
}

}  // namespace starfish::batch
