#include "batch_spec.hpp"

#include <algorithm>
#include <filesystem>

#include "common/chart.hpp"
#include "common/hash.hpp"
#include "common/numbers.hpp"
#include "common/vehicle_config.hpp"
#include "common/xml_input.hpp"
#include "sim/scenario.hpp"

namespace starfish::batch {
namespace {

// The physical range a numeric attribute's every value must lie in (docs/batch.md).
struct Range {
  double minimum, maximum;
};
constexpr Range kAny{-1e9, 1e9};
constexpr Range kReach{-sim::kMaxScenarioReachM, sim::kMaxScenarioReachM};
constexpr Range kAngle{-3600, 3600};
constexpr std::size_t kMaxSpecBytes = 1u << 20;
constexpr std::size_t kMaxHashedBytes = 256u << 20;  // a chart may be large
constexpr int kMaxRuns = 1'000'000;

class SpecReader {
 public:
  explicit SpecReader(const std::string& file) : file_(file) {}

  // The attribute as a distribution (`fallback` when absent; required when there is none), every
  // numeric value within `range`; words only when `words` lists them.
  std::optional<Distribution> value(XmlElementReader& r, const char* name, const char* fallback, Range range,
                                    const std::vector<std::string>& words = {}) {
    const auto text = r.text(name, fallback == nullptr);
    if (!text && fallback == nullptr) return std::nullopt;
    std::string error;
    auto d = Distribution::parse(text ? *text : fallback, error);
    if (!d) {
      r.error(std::string("attribute '") + name + "': " + error);
      return std::nullopt;
    }
    if (words.empty() && !d->numeric()) {
      r.error(std::string("attribute '") + name + "' takes numbers, got " + quotedValue(d->text()));
      return std::nullopt;
    }
    if (!words.empty()) {
      for (const Distribution::Value& v : d->values()) {
        const auto* word = std::get_if<std::string>(&v);
        if (!word || std::find(words.begin(), words.end(), *word) == words.end()) {
          std::string list;
          for (const std::string& w : words) (list += list.empty() ? "" : ", ") += w;
          r.error(std::string("attribute '") + name + "' takes one of " + list + ", got " + quotedValue(d->text()));
          return std::nullopt;
        }
      }
      if (d->values().empty()) {
        r.error(std::string("attribute '") + name + "' takes a word or choice(...) of words, got " + quotedValue(d->text()));
        return std::nullopt;
      }
      return d;
    }
    if (d->minimum() < range.minimum || d->maximum() > range.maximum) {
      r.error(std::string("attribute '") + name + "' = " + quotedValue(d->text()) + " reaches beyond " + formatNumber(range.minimum) +
              " .. " + formatNumber(range.maximum));
      return std::nullopt;
    }
    return d;
  }

  // A path attribute, relative to the spec's folder; "" when absent and not required.
  std::string path(XmlElementReader& r, const char* name, bool required) {
    const auto text = r.text(name, required);
    if (!text) return "";
    const std::filesystem::path given(*text);
    const std::string resolved =
        std::filesystem::absolute(given.is_absolute() ? given : std::filesystem::path(file_).parent_path() / given).lexically_normal().string();
    if (!namesRegularFile(resolved)) {
      r.error(std::string("attribute '") + name + "': no such file " + resolved);
      return "";
    }
    files_.push_back(resolved);
    return resolved;
  }

  const std::vector<std::string>& files() const { return files_; }

 private:
  const std::string& file_;
  std::vector<std::string> files_;  // named by the spec, for its hash
};

Distribution fixed(const char* text) {
  std::string ignored;
  return *Distribution::parse(text, ignored);
}

// Each word a fault's kind can be is a fault `starfish sim --fault` takes.
bool checkFaultKinds(const FaultSpec& f, XmlElementReader& r) {
  for (const Distribution::Value& v : f.kind.values()) {
    const auto* word = std::get_if<std::string>(&v);
    if (word == nullptr) {
      r.error("attribute 'kind' takes fault kinds, not numbers: " + quotedValue(f.kind.text()));
      return false;
    }
    // Written as batch_case.cpp's faultText writes each kind.
    std::string text = *word;
    const std::string& kind = *word;
    if (kind == "battery_drain") text += ":2";
    else if (kind.starts_with("noisy")) text += ",2";
    text += "@1";
    std::string error;
    if (!sim::parseFault(text, error)) {
      r.error("attribute 'kind': " + quotedValue(kind) + " is no fault starfish sim takes: " + error);
      return false;
    }
  }
  return true;
}

void readObstacles(SpecReader& s, XmlElementReader& r, BatchSpec& spec) {
  ObstacleGroup g;
  g.line = r.line();
  const auto kind = r.text("kind", true);
  if (!kind) return;
  if (*kind == "cylinder") g.kind = ObstacleGroup::Kind::Cylinder;
  else if (*kind == "wall") g.kind = ObstacleGroup::Kind::Wall;
  else if (*kind == "ring") g.kind = ObstacleGroup::Kind::Ring;
  else {
    r.error("attribute 'kind' is cylinder, wall or ring, got " + quotedValue(*kind));
    return;
  }
  const auto take = [&](Distribution& into, const char* name, const char* fallback, Range range) {
    if (auto d = s.value(r, name, fallback, range)) into = *d;
  };
  // Each kind reads its own attributes only: any other is refused as unknown.
  g.radius_m = g.offset_m = g.length_m = g.angle_deg = g.ring_radius_m = g.pillars = fixed("0");
  g.thickness_m = fixed("2");
  take(g.count, "count", "1", {0, 1000});
  take(g.height_m, "height_m", nullptr, {0.1, sim::kMaxScenarioDepthM});
  if (g.kind != ObstacleGroup::Kind::Wall) take(g.radius_m, "radius_m", nullptr, {0.1, 1000});
  if (g.kind == ObstacleGroup::Kind::Ring) {
    take(g.ring_radius_m, "ring_radius_m", nullptr, {0, 10'000});
    take(g.pillars, "pillars", nullptr, {1, 1000});
  } else {
    take(g.offset_m, "offset_m", "0", kAny);
  }
  if (g.kind == ObstacleGroup::Kind::Wall) {
    take(g.length_m, "length_m", nullptr, {0, 10'000});
    take(g.thickness_m, "thickness_m", "2", {0.2, 100});
    take(g.angle_deg, "angle_deg", "90", kAngle);
  }
  spec.obstacles.push_back(g);
}

void readElement(SpecReader& s, const tinyxml2::XMLElement& element, const std::string& file, BatchSpec& spec, Diagnostics& out) {
  XmlElementReader r(element, file, out);
  const std::string name = element.Name();
  const auto take = [&](Distribution& into, const char* attribute, const char* fallback, Range range,
                        const std::vector<std::string>& words = {}) {
    if (auto d = s.value(r, attribute, fallback, range, words)) into = *d;
  };
  if (name == "mission") {
    spec.mission_file = s.path(r, "file", true);
    if (const auto number = r.integer("number", false); number && (*number < 1 || *number > 255))
      r.error("attribute 'number' is 1..255, got " + std::to_string(*number));
    else if (number)
      spec.mission_number = static_cast<int>(*number);
  } else if (name == "vehicle") {
    spec.config_file = s.path(r, "config", true);
  } else if (name == "chart") {
    if (element.Attribute("seabed_depth")) {
      if (const auto depth = r.number("seabed_depth", true); depth && (*depth < 1 || *depth > 11'000))
        r.error("attribute 'seabed_depth' is 1..11000 m, got " + formatNumber(*depth));
      else if (depth)
        spec.seabed_depth_m = *depth;
    } else {
      spec.chart_file = s.path(r, "file", true);
    }
  } else if (name == "world") {
    spec.world_chart_file = s.path(r, "chart", true);
  } else if (name == "avoidance") {
    Distribution d = fixed("depth");
    take(d, "mode", nullptr, kAny, {"depth", "altitude"});
    spec.avoidance = d;
  } else if (name == "navigation") {
    Distribution d = fixed("path");
    take(d, "mode", nullptr, kAny, {"path", "waypoint"});
    spec.navigation = d;
  } else if (name == "current") {
    take(spec.current_speed_kn, "speed_kn", "0", {0, 10});
    take(spec.current_bearing_deg, "bearing_deg", "0", kAngle);
    take(spec.current_variation_m_s, "variation_m_s", "0", {0, 5});
  } else if (name == "start") {
    take(spec.start_x, "x", "0", kReach);
    take(spec.start_y, "y", "0", kReach);
    take(spec.start_z, "z", "0", {-sim::kMaxScenarioDepthM, 0});
    take(spec.start_heading_deg, "heading_deg", "0", kAngle);
  } else if (name == "obstacles") {
    readObstacles(s, r, spec);
  } else if (name == "placement") {
    const auto clearance = [&](const char* attribute) -> std::optional<double> {
      const auto v = r.number(attribute, false);
      if (v && (*v < 0 || *v > 10'000)) {
        r.error(std::string("attribute '") + attribute + "' is 0..10000 m, got " + formatNumber(*v));
        return std::nullopt;
      }
      return v;
    };
    if (const auto start = clearance("clear_of_start_m")) spec.clear_of_start_m = *start;
    if (const auto waypoints = clearance("clear_of_waypoints_m")) spec.clear_of_waypoints_m = *waypoints;
  } else if (name == "target") {
    std::pair<Distribution, Distribution> t{fixed("0"), fixed("0")};
    take(t.first, "x", nullptr, kReach);
    take(t.second, "y", nullptr, kReach);
    spec.targets.push_back(t);
  } else if (name == "fault") {
    const std::size_t mark = out.size();
    FaultSpec f{fixed("thruster"), fixed("0"), fixed("1"), fixed("0"), r.line()};
    if (const auto kind = r.text("kind", true)) {
      std::string error;
      if (auto d = Distribution::parse(*kind, error); d && !d->values().empty() && !d->numeric()) f.kind = *d;
      else r.error("attribute 'kind' takes a fault kind or choice(...) of them, got " + quotedValue(*kind));
    }
    take(f.at_s, "at_s", nullptr, {0, sim::kMaxScenarioTimeS});
    take(f.factor, "factor", "1", {0.001, sim::kMaxFaultFactor});
    take(f.duration_s, "duration_s", "0", {0, sim::kMaxScenarioTimeS});
    if (!out.hasErrorsSince(mark) && checkFaultKinds(f, r)) spec.faults.push_back(f);
  } else if (name == "modem" || name == "limit") {
    // A limit's name is checked here; a modem setting's by starfish sim, whose refusal makes a
    // case INVALID (docs/batch.md).
    const auto key = r.text(name == "modem" ? "setting" : "name", true);
    NamedSetting setting{key.value_or(""), fixed("0")};
    take(setting.value, "value", nullptr, kAny);
    if (name == "limit" && key && std::ranges::none_of(limitFields(), [&](const LimitField& f) { return *key == f.name; })) {
      std::string names;
      for (const LimitField& f : limitFields()) (names += names.empty() ? "" : ", ") += f.name;
      r.error("attribute 'name': no vehicle limit " + quotedValue(*key) + " (one of " + names + ")");
    }
    (name == "modem" ? spec.modem : spec.limits).push_back(setting);
  } else {
    out.error(file, element.GetLineNum(), "unknown element <" + name + "> (see docs/batch.md)");
    return;
  }
  r.refuseUnknownAttributes();
}

std::uint64_t hashOf(const std::string& spec_text, const std::vector<std::string>& files, Diagnostics& out) {
  Fnv1a hash;
  hash.add(spec_text.data(), spec_text.size());
  for (const std::string& f : files) {
    Diagnostics ignored;
    const auto text = readInputFile(f, ignored, kMaxHashedBytes);
    if (!text) out.error(f, 0, "cannot be read to hash it");
    else hash.add(text->data(), text->size());
  }
  return hash.value();
}

}  // namespace

std::optional<BatchSpec> loadBatchSpec(const std::string& path, Diagnostics& out) {
  const auto text = readInputFile(path, out, kMaxSpecBytes);
  if (!text) return std::nullopt;
  tinyxml2::XMLDocument doc;
  if (!parseXml(doc, *text, path, out)) return std::nullopt;
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (root == nullptr || std::string(root->Name()) != "batch") {
    out.error(path, root ? root->GetLineNum() : 1, "the root element must be <batch>");
    return std::nullopt;
  }
  const std::size_t mark = out.size();
  BatchSpec spec;
  spec.file = path;
  spec.current_speed_kn = spec.current_bearing_deg = spec.current_variation_m_s = fixed("0");
  spec.start_x = spec.start_y = spec.start_z = spec.start_heading_deg = fixed("0");
  SpecReader s(path);
  {
    XmlElementReader r(*root, path, out);
    const auto runs = r.integer("runs", true);
    if (runs && (*runs < 1 || *runs > kMaxRuns)) r.error("attribute 'runs' is 1.." + std::to_string(kMaxRuns) + ", got " + std::to_string(*runs));
    else if (runs) spec.runs = static_cast<int>(*runs);
    const auto seed = r.integer("seed", false);
    if (seed && *seed < 0) r.error("attribute 'seed' is 0..2^63-1, got " + std::to_string(*seed));
    else if (seed) spec.seed = static_cast<std::uint64_t>(*seed);
    const auto timeout = r.number("case_timeout_s", false);
    if (timeout && (*timeout < 1 || *timeout > 86'400)) r.error("attribute 'case_timeout_s' is 1..86400 s, got " + formatNumber(*timeout));
    else if (timeout) spec.case_timeout_s = *timeout;
    const auto max_time = r.number("max_time_s", false);
    if (max_time && (*max_time < 1 || *max_time > sim::kMaxScenarioTimeS)) r.error("attribute 'max_time_s' is 1..1e7 s");
    else spec.max_time_s = max_time;
    r.refuseUnknownAttributes();
  }
  for (const tinyxml2::XMLElement* e = root->FirstChildElement(); e != nullptr; e = e->NextSiblingElement())
    readElement(s, *e, path, spec, out);
  if (spec.mission_file.empty() && !out.hasErrorsSince(mark)) out.error(path, root->GetLineNum(), "<batch> needs a <mission file=...>");
  if (out.hasErrorsSince(mark)) return std::nullopt;
  const auto script = loadMissionScript(spec.mission_file, out);
  if (!script) return std::nullopt;
  const Mission* mission = script->find(spec.mission_number);
  if (!mission) {
    out.error(spec.mission_file, 0, "no mission number " + std::to_string(spec.mission_number) + " in the script (named by " + path + ")");
    return std::nullopt;
  }
  spec.mission = *mission;
  for (const std::string& chart : {spec.chart_file, spec.world_chart_file})
    if (!chart.empty() && !Chart::load(chart, out)) return std::nullopt;
  spec.hash = hashOf(*text, s.files(), out);
  if (out.hasErrorsSince(mark)) return std::nullopt;
  return spec;
}

}  // namespace starfish::batch
