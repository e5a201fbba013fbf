#include "json.hpp"

#include <cctype>
#include <cmath>

#include "command.hpp"
#include "reports.hpp"
#include "state.hpp"
#include "status.hpp"
#include "text_and_path.hpp"

namespace starfish::ccl {
namespace {
using nlohmann::json;

// Reading a JSON object's keys: an absent key is zero; a present one must be of its kind.
class Keys {
 public:
  explicit Keys(const json& object) : object_(object) {}
  double number(const char* key, double absent = 0) const {
    if (!object_.contains(key) || object_[key].is_null()) return absent;
    if (!object_[key].is_number()) throw std::invalid_argument(std::string("key '") + key + "': must be a number");
    return object_[key].get<double>();
  }
  int integer(const char* key) const {
    const double v = number(key);
    if (v != std::floor(v) || std::abs(v) > 2147483647.0) throw std::invalid_argument(std::string("key '") + key + "': must be a whole number");
    return static_cast<int>(v);
  }
  std::uint32_t bits(const char* key) const {
    const double v = number(key);
    if (v != std::floor(v) || v < 0 || v > 4294967295.0) throw std::invalid_argument(std::string("key '") + key + "': must be 0..4294967295");
    return static_cast<std::uint32_t>(v);
  }
  std::string text(const char* key) const {
    if (!object_.contains(key)) return "";
    if (!object_[key].is_string()) throw std::invalid_argument(std::string("key '") + key + "': must be a string");
    return object_[key].get<std::string>();
  }
  const json& list(const char* key) const {
    static const json empty = json::array();
    if (!object_.contains(key)) return empty;
    if (!object_[key].is_array()) throw std::invalid_argument(std::string("key '") + key + "': must be a list");
    return object_[key];
  }
  // A list of objects, each read with its own Keys; `shape` says what each must be.
  std::vector<Keys> objects(const char* key, const char* shape) const {
    std::vector<Keys> out;
    for (const json& item : list(key)) {
      if (!item.is_object()) throw std::invalid_argument(std::string("key '") + key + "': each must be an object " + shape);
      out.emplace_back(item);
    }
    return out;
  }
  bool has(const char* key) const { return object_.contains(key) && !object_[key].is_null(); }
  TimeDate time(const char* key) const {
    if (!object_.contains(key)) return {};
    if (!object_[key].is_object()) throw std::invalid_argument(std::string("key '") + key + "': must be an object");
    const Keys t(object_[key]);
    return {t.integer("month"), t.integer("day"), t.integer("hour"), t.integer("minute"), t.integer("second")};
  }

 private:
  const json& object_;
};

json timeJson(const TimeDate& t) {
  return {{"month", t.month}, {"day", t.day}, {"hour", t.hour}, {"minute", t.minute}, {"second", t.second}};
}
json waypointsJson(const std::vector<Waypoint>& ws) {
  json list = json::array();
  for (const Waypoint& w : ws) list.push_back({{"x", w.x}, {"y", w.y}, {"depth", w.depth}});
  return list;
}
std::vector<Waypoint> waypointsOf(const Keys& keys) {
  std::vector<Waypoint> out;
  for (const Keys& w : keys.objects("waypoints", "{x, y, depth}")) out.push_back({w.number("x"), w.number("y"), w.number("depth")});
  return out;
}

json stateJson(const State& s) {
  return {{"type", "MDAT_STATE"}, {"latitude", s.latitude}, {"longitude", s.longitude}, {"fix_age", s.fix_age},
          {"time", timeJson(s.time)}, {"heading", s.heading}, {"depth", s.depth}, {"mission_mode", s.mission_mode},
          {"faults", s.faults}, {"faults_2", s.faults_2}, {"mission_leg", s.mission_leg}, {"est_velocity", s.est_velocity},
          {"objective_index", s.objective_index}, {"watts", s.watts}, {"lat_goal", s.lat_goal}, {"lon_goal", s.lon_goal},
          {"battery_percent", s.battery_percent}, {"gfi", s.gfi}, {"oil", s.oil}, {"pitch", s.pitch}};
}
State stateOf(const Keys& k) {
  State s;
  s.latitude = k.number("latitude");
  s.longitude = k.number("longitude");
  s.fix_age = k.number("fix_age");
  s.time = k.time("time");
  s.heading = k.number("heading");
  s.depth = k.number("depth");
  s.mission_mode = k.integer("mission_mode");
  s.faults = k.bits("faults");
  s.faults_2 = k.integer("faults_2");
  s.mission_leg = k.integer("mission_leg");
  s.est_velocity = k.number("est_velocity");
  s.objective_index = k.integer("objective_index");
  s.watts = k.number("watts");
  s.lat_goal = k.number("lat_goal");
  s.lon_goal = k.number("lon_goal");
  s.battery_percent = k.integer("battery_percent");
  s.gfi = k.number("gfi");
  s.oil = k.number("oil");
  s.pitch = k.number("pitch");
  return s;
}

json statusJson(const Status& s) {
  return {{"type", "MDAT_STATUS_STARFISH"}, {"latitude", s.latitude}, {"longitude", s.longitude}, {"depth", s.depth},
          {"vehicle_mode", nameOf(s.mode)}, {"bearing", s.bearing}, {"heading", s.heading}, {"pitch", s.pitch},
          {"roll", s.roll}, {"altitude", s.altitude ? json(*s.altitude) : json(nullptr)}, {"thruster", s.thruster},
          {"speed", s.speed}, {"battery", s.battery}, {"leg", s.leg ? json(*s.leg) : json(nullptr)},
          {"temperature", s.temperature}, {"time", timeJson(s.time)}, {"faults", s.faults}, {"mission", s.mission},
          {"last_command_id", s.last_command_id}, {"abort_mode", nameOf(s.abort_mode)}, {"sequence", s.sequence}};
}
Status statusOf(const Keys& k) {
  Status s;
  s.latitude = k.number("latitude");
  s.longitude = k.number("longitude");
  s.depth = k.number("depth");
  const std::string mode = k.text("vehicle_mode"), abort = k.text("abort_mode");
  const auto parsed_mode = mode.empty() ? std::optional(Status::Mode::Idle) : parseVehicleMode(mode);
  if (!parsed_mode) throw std::invalid_argument("key 'vehicle_mode': '" + mode + "' is not a vehicle mode");
  s.mode = *parsed_mode;
  const auto parsed_abort = abort.empty() ? std::optional(Status::Abort::None) : parseAbortMode(abort);
  if (!parsed_abort) throw std::invalid_argument("key 'abort_mode': '" + abort + "' is not an abort mode");
  s.abort_mode = *parsed_abort;
  s.bearing = k.number("bearing");
  s.heading = k.number("heading");
  s.pitch = k.integer("pitch");
  s.roll = k.integer("roll");
  if (k.has("altitude")) s.altitude = k.number("altitude");
  s.thruster = k.integer("thruster");
  s.speed = k.number("speed");
  s.battery = k.integer("battery");
  if (k.has("leg")) s.leg = k.integer("leg");
  s.temperature = k.integer("temperature");
  s.time = k.time("time");
  s.faults = k.bits("faults");
  s.mission = k.integer("mission");
  s.last_command_id = k.integer("last_command_id");
  s.sequence = k.integer("sequence");
  return s;
}

template <class T>
std::variant<json, DecodeError> decoded(const std::variant<T, DecodeError>& result, json (*show)(const T&)) {
  if (const auto* error = std::get_if<DecodeError>(&result)) return *error;
  return show(std::get<T>(result));
}

json commandJson(const Command& c) {
  return {{"type", "MDAT_COMMAND"}, {"message_id", c.message_id}, {"command", nameOf(c.code)}, {"mission", c.mission},
          {"first_index", c.first_index}, {"waypoints", waypointsJson(c.waypoints)}};
}
json errorJson(const ErrorText& e) { return {{"type", "MDAT_ERROR"}, {"text", e.text}}; }
json pathJson(const CurrentPath& p) { return {{"type", "MDAT_CURRENT_PATH"}, {"leg", p.leg}, {"waypoints", waypointsJson(p.waypoints)}}; }
json obstaclesJson(const Obstacles& r) {
  json list = json::array();
  for (const auto& o : r.obstacles) list.push_back({{"x", o.x}, {"y", o.y}, {"top_depth", o.top_depth}, {"radius", o.radius}});
  return {{"type", "MDAT_OBSTACLES_STARFISH"}, {"obstacles", list}, {"sequence", r.sequence}};
}
json targetsJson(const Targets& r) {
  json list = json::array();
  for (const auto& t : r.targets) list.push_back({{"x", t.x}, {"y", t.y}, {"confidence", t.confidence}});
  return {{"type", "MDAT_TARGETS_STARFISH"}, {"targets", list}, {"time", timeJson(r.time)}, {"sequence", r.sequence}};
}
}  // namespace

std::variant<json, DecodeError> toJson(const Frame& f) {
  switch (f[0]) {
    case kModeState: return decoded(decodeState(f), stateJson);
    case kModeCommand: return decoded(decodeCommand(f), commandJson);
    case kModeError: return decoded(decodeError(f), errorJson);
    case kModeStatus: return decoded(decodeStatus(f), statusJson);
    case kModeCurrentPath: return decoded(decodeCurrentPath(f), pathJson);
    case kModeObstacles: return decoded(decodeObstacles(f), obstaclesJson);
    case kModeTargets: return decoded(decodeTargets(f), targetsJson);
    default: return DecodeError{0, "mode", "unknown message mode " + std::to_string(f[0])};
  }
}

std::variant<Frame, std::string> fromJson(const json& object) {
  if (!object.is_object()) return std::string("a frame is a JSON object with a \"type\"");
  try {
    const Keys k(object);
    const std::string type = k.text("type");
    if (type == "MDAT_STATE") return encode(stateOf(k));
    if (type == "MDAT_STATUS_STARFISH") return encode(statusOf(k));
    if (type == "MDAT_ERROR") return encode(ErrorText{k.text("text")});
    if (type == "MDAT_CURRENT_PATH") return encode(CurrentPath{k.integer("leg"), waypointsOf(k)});
    if (type == "MDAT_COMMAND") {
      Command c;
      c.message_id = k.integer("message_id");
      const auto code = parseCommandCode(k.text("command"));
      if (!code) return "key 'command': '" + k.text("command") + "' is not a command";
      c.code = *code;
      c.mission = k.integer("mission");
      c.first_index = k.integer("first_index");
      c.waypoints = waypointsOf(k);
      return encode(c);
    }
    if (type == "MDAT_OBSTACLES_STARFISH") {
      Obstacles r;
      for (const Keys& o : k.objects("obstacles", "{x, y, top_depth, radius}"))
        r.obstacles.push_back({o.number("x"), o.number("y"), o.number("top_depth"), o.number("radius")});
      r.sequence = k.integer("sequence");
      return encode(r);
    }
    if (type == "MDAT_TARGETS_STARFISH") {
      Targets r;
      for (const Keys& t : k.objects("targets", "{x, y, confidence}"))
        r.targets.push_back({t.number("x"), t.number("y"), t.integer("confidence")});
      r.time = k.time("time");
      r.sequence = k.integer("sequence");
      return encode(r);
    }
    return "key 'type': '" + type + "' is not a message type";
  } catch (const std::invalid_argument& e) {
    return std::string(e.what());
  }
}

std::variant<Frame, std::string> parseHex(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  if (text.size() != 2 * kFrameBytes)
    return "expected 64 hex digits (32 bytes), got " + std::to_string(text.size()) + " characters";
  Frame f{};
  for (std::size_t i = 0; i < text.size(); ++i) {
    const int c = std::tolower(static_cast<unsigned char>(text[i]));
    const int digit = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
    if (digit < 0) return "byte " + std::to_string(i / 2) + ": '" + std::string(1, text[i]) + "' is not a hex digit";
    f[i / 2] = static_cast<std::uint8_t>(f[i / 2] << 4 | digit);
  }
  return f;
}

std::string toHex(const Frame& f) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  for (std::uint8_t b : f) {
    out += kDigits[b >> 4];
    out += kDigits[b & 0xF];
  }
  return out;
}

}  // namespace starfish::ccl
