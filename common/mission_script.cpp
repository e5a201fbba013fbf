#include "common/mission_script.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "common/numbers.hpp"
#include "common/xml_input.hpp"

namespace starfish {
const char* nameOf(AvoidanceMode mode) { return mode == AvoidanceMode::Altitude ? "altitude" : "depth"; }
const char* nameOf(LostLinkRule rule) { return rule == LostLinkRule::AbortToStart ? "abort_to_start" : "continue"; }

std::optional<AvoidanceMode> parseAvoidanceMode(const std::string& name) {
  if (name == "depth") return AvoidanceMode::Depth;
  if (name == "altitude") return AvoidanceMode::Altitude;
  return std::nullopt;
}
namespace {

using tinyxml2::XMLElement;

constexpr long kMaxMissionNumber = 255;  // carried in one CCL byte

// "attribute 'SafetyDistance' must be at most 1000 m, got 1e5" (the value as written, cut when long).
std::string atMost(const char* name, double maximum, const char* unit, const char* written) {
  std::string value = written ? written : "";
  if (value.size() > 32) value = value.substr(0, 32) + "...";
  return std::string("attribute '") + name + "' must be at most " + formatNumber(maximum) + " " + unit + ", got " + value;
}

// An optional duration in seconds, at most MissionRanges::kMaxDurationS; clears `ok` when bad.
std::optional<double> readDuration(XmlElementReader& reader, const XMLElement& element, bool& ok) {
  auto duration = reader.optionalNonNegative("duration", "seconds", ok);
  if (duration && *duration > MissionRanges::kMaxDurationS) {
    reader.error(atMost("duration", MissionRanges::kMaxDurationS, "s", element.Attribute("duration")));
    ok = false;
    duration.reset();
  }
  return duration;
}

void warnUnknownChildren(const XMLElement& parent, std::initializer_list<std::string_view> known,
                         const std::string& file, Diagnostics& out) {
  for (const XMLElement* child = parent.FirstChildElement(); child; child = child->NextSiblingElement()) {
    bool is_known = false;
    for (auto name : known) is_known = is_known || name == child->Name();
    if (!is_known)
      out.warning(file, child->GetLineNum(),
                  std::string("unknown element <") + child->Name() + "> in <" + parent.Name() + "> ignored");
  }
}

// Reads the parameters; `base` given means overrides (all optional), else the five of Table 3.2 are
// required (AvoidanceMode never is).
std::optional<MissionParameters> readParameters(const XMLElement& element, const MissionParameters* base,
                                                const std::string& file, Diagnostics& out,
                                                Mission* mission = nullptr) {
  XmlElementReader reader(element, file, out);
  MissionParameters p = base ? *base : MissionParameters{};
  bool ok = true;
  auto read = [&](const char* name, double& field, bool allow_zero, double maximum, const char* unit) {
    auto value = reader.number(name, base == nullptr);
    if (!value) {
      ok = ok && (base != nullptr && element.Attribute(name) == nullptr);
      return;
    }
    if (*value < 0 || (!allow_zero && *value == 0)) {
      reader.error(std::string("attribute '") + name + "' must be " + (allow_zero ? "non-negative" : "positive") +
                   ", got " + element.Attribute(name));
      ok = false;
      return;
    }
    if (*value > maximum) {
      reader.error(atMost(name, maximum, unit, element.Attribute(name)));
      ok = false;
      return;
    }
    field = *value;
  };
  read("CruisingSpeed", p.cruising_speed_m_s, false, MissionRanges::kMaxCruisingSpeedMS, "m/s");
  read("SafetyDistance", p.safety_distance_m, true, MissionRanges::kMaxSafetyDistanceM, "m");
  read("WaypointRadius", p.waypoint_radius_m, false, MissionRanges::kMaxWaypointRadiusM, "m");
  read("MaximumDepth", p.maximum_depth_m, false, MissionRanges::kMaxDepthM, "m");
  read("MinimumAltitude", p.minimum_altitude_m, true, MissionRanges::kMaxMinimumAltitudeM, "m");
  if (auto mode = reader.text("AvoidanceMode", false)) {
    if (auto parsed = parseAvoidanceMode(*mode)) {
      p.avoidance = *parsed;
    } else {
      reader.error("attribute 'AvoidanceMode' must be depth or altitude, got " + *mode);
      ok = false;
    }
  }
  if (auto area = reader.text("OperatingArea", false)) {
    std::string error;
    auto polygon = parsePolygon(*area, error);
    if (!mission) {
      reader.error("attribute 'OperatingArea' is the mission's, not a leg's");
      ok = false;
    } else if (!polygon) {
      reader.error("attribute 'OperatingArea' " + error);
      ok = false;
    } else if (const std::string defect = polygonDefect(*polygon); !defect.empty()) {
      reader.error("attribute 'OperatingArea' " + defect);
      ok = false;
    } else if (std::ranges::any_of(*polygon, [](const Point2& v) {
                 return std::abs(v.x) > MissionRanges::kMaxReachM || std::abs(v.y) > MissionRanges::kMaxReachM;
               })) {
      reader.error("attribute 'OperatingArea' has a vertex farther than " + formatNumber(MissionRanges::kMaxReachM) +
                   " m from the origin in x or y");
      ok = false;
    } else {
      mission->operating_area = std::move(*polygon);
    }
  }
  if (auto rule = reader.text("LostLink", false)) {
    if (!mission) {
      reader.error("attribute 'LostLink' is the mission's, not a leg's");
      ok = false;
    } else if (*rule == nameOf(LostLinkRule::Continue) || *rule == nameOf(LostLinkRule::AbortToStart)) {
      mission->lost_link = *rule == nameOf(LostLinkRule::Continue) ? LostLinkRule::Continue : LostLinkRule::AbortToStart;
    } else {
      reader.error("attribute 'LostLink' must be continue or abort_to_start, got " + *rule);
      ok = false;
    }
  }
  reader.warnUnknownAttributes();
  if (!ok) return std::nullopt;
  return p;
}

std::optional<Payload> readPayload(const XMLElement& element, const std::string& file, Diagnostics& out) {
  XmlElementReader reader(element, file, out);
  Payload payload;
  payload.line = element.GetLineNum();
  auto device = reader.text("device", true);
  bool ok = device.has_value();
  auto duration = readDuration(reader, element, ok);
  if (device && device->empty()) {
    reader.error("attribute 'device' is empty");
    ok = false;
  }
  reader.warnUnknownAttributes();
  if (!ok) return std::nullopt;
  payload.device = *device;
  payload.duration_s = duration;
  return payload;
}

struct VerticalTarget {
  double z = 0;
  std::optional<double> altitude_m;
};

// A leg's vertical target is a depth (`z`) or a height above the seabed (`altitude`), never both.
std::optional<VerticalTarget> readVerticalTarget(const XMLElement& element, XmlElementReader& reader) {
  const bool has_z = element.Attribute("z") != nullptr, has_altitude = element.Attribute("altitude") != nullptr;
  auto z = reader.number("z", false);
  auto altitude = reader.number("altitude", false);
  if (has_z && has_altitude) {
    reader.error("give either 'z' or 'altitude', not both");
    return std::nullopt;
  }
  if (!has_z && !has_altitude) {
    reader.error("missing attribute 'z' or 'altitude'");
    return std::nullopt;
  }
  if (has_z) return z ? std::optional<VerticalTarget>({*z, std::nullopt}) : std::nullopt;
  if (!altitude) return std::nullopt;
  if (*altitude <= 0) {
    reader.error(std::string("attribute 'altitude' must be positive, got ") + element.Attribute("altitude"));
    return std::nullopt;
  }
  if (*altitude > MissionRanges::kMaxDepthM) {
    reader.error(atMost("altitude", MissionRanges::kMaxDepthM, "m", element.Attribute("altitude")));
    return std::nullopt;
  }
  return VerticalTarget{0, altitude};
}

std::optional<Leg> readLeg(const XMLElement& element, const MissionParameters& defaults, const std::string& file,
                           Diagnostics& out) {
  XmlElementReader reader(element, file, out);
  Leg leg;
  leg.line = element.GetLineNum();
  bool ok = true;
  auto type = reader.text("type", true);
  if (!type) {
    ok = false;
  } else if (*type == "STEER") {
    leg.type = LegType::Steer;
  } else if (*type == "STATIONKEEPING") {
    leg.type = LegType::StationKeeping;
  } else {
    reader.error("unknown leg type '" + *type + "' (expected STEER or STATIONKEEPING)");
    ok = false;
  }
  auto x = reader.number("x", true), y = reader.number("y", true);
  for (const auto& [name, value] : {std::pair{"x", &x}, std::pair{"y", &y}})
    if (*value && std::abs(**value) > MissionRanges::kMaxReachM) {
      reader.error(std::string("attribute '") + name + "' must be within " + formatNumber(MissionRanges::kMaxReachM) +
                   " m of the origin, got " + element.Attribute(name));
      value->reset();
    }
  auto vertical = readVerticalTarget(element, reader);
  ok = ok && x && y && vertical;
  auto duration = readDuration(reader, element, ok);
  if (duration && type && *type == "STEER") {
    reader.error("attribute 'duration' only applies to STATIONKEEPING legs");
    ok = false;
  }
  reader.warnUnknownAttributes();

  leg.parameters = defaults;
  int overrides = 0;
  for (const XMLElement* child = element.FirstChildElement(); child; child = child->NextSiblingElement()) {
    const std::string name = child->Name();
    if (name == "parameter") {
      if (++overrides > 1) out.error(file, child->GetLineNum(), "<leg>: more than one <parameter> override");
      auto p = readParameters(*child, &defaults, file, out);
      if (p) leg.parameters = *p;
      ok = ok && p && overrides == 1;
    } else if (name == "payload") {
      auto payload = readPayload(*child, file, out);
      if (payload) leg.payloads.push_back(*payload);
      ok = ok && payload;
    }
  }
  warnUnknownChildren(element, {"parameter", "payload"}, file, out);
  if (!ok) return std::nullopt;
  leg.x = *x;
  leg.y = *y;
  leg.z = vertical->z;
  leg.altitude_m = vertical->altitude_m;
  leg.duration_s = duration;
  if (leg.altitude_m && *leg.altitude_m < leg.parameters.minimum_altitude_m) {
    reader.error("altitude " + formatNumber(*leg.altitude_m) + " m is below MinimumAltitude " +
                 formatNumber(leg.parameters.minimum_altitude_m) + " m");
    return std::nullopt;
  }
  // A legal mission must not trip its own limit: the Safety_Officer aborts beyond it (docs/safety.md).
  if (leg.altitude_m && *leg.altitude_m < leg.parameters.minimum_altitude_m + kDepthKeepingMarginM) {
    reader.error("altitude " + formatNumber(*leg.altitude_m) + " m is within the " + formatNumber(kDepthKeepingMarginM) +
                 " m depth-keeping margin of MinimumAltitude " + formatNumber(leg.parameters.minimum_altitude_m) + " m");
    return std::nullopt;
  }
  if (leg.z > 0) {
    reader.error("z = " + formatNumber(leg.z) + " is above the surface (z is up, z = -depth)");
    return std::nullopt;
  }
  if (-leg.z > leg.parameters.maximum_depth_m) {
    reader.error("leg depth " + formatNumber(-leg.z) + " m is deeper than MaximumDepth " +
                 formatNumber(leg.parameters.maximum_depth_m) + " m");
    return std::nullopt;
  }
  if (-leg.z > leg.parameters.maximum_depth_m - kDepthKeepingMarginM) {
    reader.error("leg depth " + formatNumber(-leg.z) + " m is within the " + formatNumber(kDepthKeepingMarginM) +
                 " m depth-keeping margin of MaximumDepth " + formatNumber(leg.parameters.maximum_depth_m) + " m");
    return std::nullopt;
  }
  return leg;
}

std::optional<Mission> readMission(const XMLElement& element, const std::string& file, Diagnostics& out) {
  XmlElementReader reader(element, file, out);
  Mission mission;
  mission.line = element.GetLineNum();
  auto number = reader.integer("no", true);
  auto timeout = reader.number("TimeOut", true);
  reader.warnUnknownAttributes();
  bool ok = number && timeout;
  if (number && (*number < 1 || *number > kMaxMissionNumber)) {
    reader.error("attribute 'no' must be 1.." + std::to_string(kMaxMissionNumber) + ", got " + std::to_string(*number));
    ok = false;
  }
  if (timeout && *timeout <= 0) {
    reader.error("attribute 'TimeOut' must be positive minutes");
    ok = false;
  } else if (timeout && *timeout > MissionRanges::kMaxTimeOutMin) {
    reader.error(atMost("TimeOut", MissionRanges::kMaxTimeOutMin, "minutes", element.Attribute("TimeOut")));
    ok = false;
  }
  const XMLElement* parameters = element.FirstChildElement("parameters");
  if (parameters == nullptr) {
    reader.error("missing <parameters>");
    return std::nullopt;
  }
  if (parameters->NextSiblingElement("parameters") != nullptr)
    out.error(file, parameters->NextSiblingElement("parameters")->GetLineNum(), "<mission>: more than one <parameters>");
  auto defaults = readParameters(*parameters, nullptr, file, out, &mission);
  if (!defaults) return std::nullopt;
  mission.defaults = *defaults;
  std::size_t leg_count = 0;
  for (const XMLElement* leg = element.FirstChildElement("leg"); leg; leg = leg->NextSiblingElement("leg")) {
    if (++leg_count > MissionRanges::kMaxLegs) {
      out.error(file, leg->GetLineNum(), "<mission>: more than " + std::to_string(MissionRanges::kMaxLegs) +
                                             " legs (the operator's MODIFY_PATH names a leg in one CCL byte)");
      return std::nullopt;
    }
    auto parsed = readLeg(*leg, mission.defaults, file, out);
    if (parsed && !mission.operating_area.empty() && !polygonContains(mission.operating_area, parsed->x, parsed->y)) {
      out.error(file, leg->GetLineNum(), "leg at x=" + formatNumber(parsed->x) + " y=" + formatNumber(parsed->y) +
                                             " is outside the mission's OperatingArea");
      parsed.reset();
    }
    if (parsed) mission.legs.push_back(*parsed);
    ok = ok && parsed;
  }
  warnUnknownChildren(element, {"parameters", "leg"}, file, out);
  if (element.FirstChildElement("leg") == nullptr) {
    reader.error("mission has no <leg>");
    ok = false;
  }
  if (!ok) return std::nullopt;
  mission.number = static_cast<int>(*number);
  mission.timeout_min = *timeout;
  return mission;
}

}  // namespace

const Mission* MissionScript::find(int number) const {
  for (const Mission& m : missions)
    if (m.number == number) return &m;
  return nullptr;
}

std::optional<MissionScript> parseMissionScript(const std::string& text, const std::string& file, Diagnostics& out) {
  tinyxml2::XMLDocument doc;
  if (!parseXml(doc, text, file, out)) return std::nullopt;
  const XMLElement* root = doc.RootElement();
  if (root == nullptr || std::string(root->Name()) != "missions") {
    out.error(file, root ? root->GetLineNum() : 1, "root element must be <missions>");
    return std::nullopt;
  }
  MissionScript script;
  script.file = file;
  std::map<int, int> first_line;
  const std::size_t errors_before = out.size();
  for (const XMLElement* m = root->FirstChildElement("mission"); m; m = m->NextSiblingElement("mission")) {
    auto mission = readMission(*m, file, out);
    if (!mission) continue;
    if (auto [it, inserted] = first_line.emplace(mission->number, mission->line); !inserted) {
      out.error(file, mission->line,
                "<mission>: duplicate mission number " + std::to_string(mission->number) + " (first on line " +
                    std::to_string(it->second) + ")");
      continue;
    }
    script.missions.push_back(std::move(*mission));
  }
  warnUnknownChildren(*root, {"mission"}, file, out);
  if (root->FirstChildElement("mission") == nullptr) out.error(file, root->GetLineNum(), "<missions>: no <mission>");
  if (out.hasErrorsSince(errors_before)) return std::nullopt;
  return script;
}

std::optional<MissionScript> loadMissionScript(const std::string& path, Diagnostics& out) {
  auto text = readInputFile(path, out);
  if (!text) return std::nullopt;
  return parseMissionScript(*text, path, out);
}

void checkMissionWithin(const Mission& mission, const MissionSurroundings& around, const std::string& file, Diagnostics& out) {
  const std::string mission_name = "mission " + std::to_string(mission.number);
  for (std::size_t i = 0; i < mission.legs.size(); ++i) {
    const Leg& leg = mission.legs[i];
    const std::string where = mission_name + " leg " + std::to_string(i) + ": ";
    if (around.maximum_speed_m_s && leg.parameters.cruising_speed_m_s > *around.maximum_speed_m_s)
      out.error(file, leg.line, where + "CruisingSpeed " + formatNumber(leg.parameters.cruising_speed_m_s) +
                                    " m/s is more than the vehicle's maximum speed " + formatNumber(*around.maximum_speed_m_s) + " m/s");
    if (around.maximum_depth_m && !leg.altitude_m && -leg.z > *around.maximum_depth_m - kDepthKeepingMarginM)
      out.error(file, leg.line, where + "depth " + formatNumber(-leg.z) + " m is " +
                                    (-leg.z > *around.maximum_depth_m ? std::string("deeper than")
                                                                      : "within the " + formatNumber(kDepthKeepingMarginM) +
                                                                            " m depth-keeping margin of") +
                                    " the vehicle's maximum depth " + formatNumber(*around.maximum_depth_m) + " m");
    if (const auto& e = around.chart; e && (leg.x < e->min_x || leg.x > e->max_x || leg.y < e->min_y || leg.y > e->max_y))
      out.error(file, leg.line, where + "x=" + formatNumber(leg.x) + " y=" + formatNumber(leg.y) + " is off " +
                                    e->chart + " (x " + formatNumber(e->min_x) + ".." + formatNumber(e->max_x) + ", y " +
                                    formatNumber(e->min_y) + ".." + formatNumber(e->max_y) + ")");
  }
}

std::vector<MissionTask> toTaskSequence(const Mission& mission) {
  std::vector<MissionTask> tasks;
  for (std::size_t i = 0; i < mission.legs.size(); ++i) {
    const Leg& leg = mission.legs[i];
    MissionTask base;
    base.leg = static_cast<int>(i);
    base.x = leg.x;
    base.y = leg.y;
    base.z = leg.z;
    base.altitude_m = leg.altitude_m;
    base.parameters = leg.parameters;
    for (const Payload& payload : leg.payloads) {
      MissionTask on = base;
      on.type = MissionTask::Type::PayloadOn;
      on.device = payload.device;
      on.duration_s = payload.duration_s.value_or(-1);
      tasks.push_back(on);
    }
    MissionTask nav = base;
    nav.type = leg.type == LegType::Steer ? MissionTask::Type::Steer : MissionTask::Type::StationKeeping;
    nav.duration_s = leg.duration_s.value_or(-1);
    tasks.push_back(nav);
    for (const Payload& payload : leg.payloads) {
      MissionTask off = base;
      off.type = MissionTask::Type::PayloadOff;
      off.device = payload.device;
      tasks.push_back(off);
    }
  }
  return tasks;
}

const char* nameOf(MissionTask::Type type) {
  switch (type) {
    case MissionTask::Type::Steer: return "STEER";
    case MissionTask::Type::StationKeeping: return "STATIONKEEPING";
    case MissionTask::Type::PayloadOn: return "PAYLOAD_ON";
    case MissionTask::Type::PayloadOff: return "PAYLOAD_OFF";
  }
  return "?";
}

}  // namespace starfish
