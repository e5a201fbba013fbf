#include "scenario.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "common/numbers.hpp"
#include "sensors.hpp"

namespace starfish::sim {
namespace {

std::optional<std::vector<double>> numbers(const std::string& text, std::size_t count, const char* what,
                                           const char* form, std::string& error) {
  const auto parts = splitList(text, ',');
  std::vector<double> values;
  for (const auto& part : parts) {
    double v = 0;
    if (!parseReal(part, v)) {
      error = std::string(what) + " '" + text + "': '" + part + "' is not a finite number (expected " + form + ")";
      return std::nullopt;
    }
    values.push_back(v);
  }
  if (values.size() != count) {
    error = std::string(what) + " '" + text + "': expected " + form;
    return std::nullopt;
  }
  return values;
}

}  // namespace

std::vector<std::string> splitList(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

std::optional<CurrentSettings> parseCurrent(const std::string& text, std::string& error) {
  const auto at = text.find('@');
  double knots = 0, bearing = 0;
  if (at == std::string::npos || !parseReal(text.substr(0, at), knots) || !parseReal(text.substr(at + 1), bearing)) {
    error = "current '" + text + "': expected KNOTS@BEARING, e.g. 2@90";
    return std::nullopt;
  }
  if (knots < 0 || knots > 10 || bearing < 0 || bearing >= 360) {
    error = "current '" + text + "': speed must be 0..10 knots and bearing 0..360 degrees";
    return std::nullopt;
  }
  CurrentSettings c;
  c.speed_m_s = knots * kKnot;
  c.bearing_deg = bearing;
  return c;
}

std::optional<Obstacle> parseObstacle(const std::string& text, std::string& error) {
  auto v = numbers(text, 4, "obstacle", "X,Y,RADIUS,HEIGHT", error);
  if (!v) return std::nullopt;
  if ((*v)[2] <= 0 || (*v)[3] <= 0) {
    error = "obstacle '" + text + "': RADIUS and HEIGHT must be positive";
    return std::nullopt;
  }
  if (std::abs((*v)[0]) > kMaxScenarioReachM || std::abs((*v)[1]) > kMaxScenarioReachM ||
      (*v)[2] > kMaxObstacleRadiusM || (*v)[3] > kMaxScenarioDepthM) {
    error = "obstacle '" + text + "': X and Y must be within " + formatNumber(kMaxScenarioReachM) +
            " m of the origin, RADIUS at most " + formatNumber(kMaxObstacleRadiusM) + " m and HEIGHT at most " +
            formatNumber(kMaxScenarioDepthM) + " m";
    return std::nullopt;
  }
  return Obstacle{(*v)[0], (*v)[1], (*v)[2], (*v)[3]};
}

std::optional<SeabedTarget> parseTarget(const std::string& text, std::string& error) {
  auto v = numbers(text, 2, "target", "X,Y", error);
  if (!v) return std::nullopt;
  constexpr double kReach = 100'000;  // m: far beyond any chart, near enough for float precision
  if (std::abs((*v)[0]) > kReach || std::abs((*v)[1]) > kReach) {
    error = "target '" + text + "': X and Y must be within 100000 m of the origin";
    return std::nullopt;
  }
  return SeabedTarget{(*v)[0], (*v)[1]};
}

std::optional<StartPose> parseStartPose(const std::string& text, std::string& error) {
  auto v = numbers(text, 4, "start", "X,Y,Z,HEADING", error);
  if (!v) return std::nullopt;
  if ((*v)[2] > 0) {
    error = "start '" + text + "': Z must be <= 0 (z is up)";
    return std::nullopt;
  }
  if (std::abs((*v)[0]) > kMaxScenarioReachM || std::abs((*v)[1]) > kMaxScenarioReachM ||
      -(*v)[2] > kMaxScenarioDepthM || std::abs((*v)[3]) > 360) {
    error = "start '" + text + "': X and Y must be within " + formatNumber(kMaxScenarioReachM) +
            " m of the origin, Z at least -" + formatNumber(kMaxScenarioDepthM) + " m and HEADING -360..360 degrees";
    return std::nullopt;
  }
  return StartPose{(*v)[0], (*v)[1], (*v)[2], std::fmod((*v)[3] + 360.0, 360.0)};
}

std::optional<Fault> parseFault(const std::string& text, std::string& error) {
  const auto at = text.find('@');
  const std::string usage = "fault '" + text + "': expected KIND[:ARG[,FACTOR]]@TIME[+DURATION] with KIND one of "
                            "leak, stuck, dropout, noisy, thruster, gps_loss, battery_drain, kill, hang";
  if (at == std::string::npos) {
    error = usage;
    return std::nullopt;
  }
  Fault f;
  f.text = text;
  std::string head = text.substr(0, at), when = text.substr(at + 1);
  double t = 0, duration = -1;
  const auto plus = when.find('+');
  if (!parseReal(when.substr(0, plus), t) || t < 0 || t > kMaxScenarioTimeS ||
      (plus != std::string::npos &&
       (!parseReal(when.substr(plus + 1), duration) || duration <= 0 || duration > kMaxScenarioTimeS))) {
    error = "fault '" + text + "': TIME must be 0 to " + formatNumber(kMaxScenarioTimeS) + " seconds and DURATION more than 0 to " +
            formatNumber(kMaxScenarioTimeS);
    return std::nullopt;
  }
  f.at = fromSeconds(t);
  f.duration = duration > 0 ? fromSeconds(duration) : -1;
  const auto colon = head.find(':');
  const std::string kind = head.substr(0, colon);
  std::string arg = colon == std::string::npos ? "" : head.substr(colon + 1);
  const auto comma = arg.find(',');
  if (comma != std::string::npos) {
    if (!parseReal(arg.substr(comma + 1), f.factor) || f.factor <= 0 || f.factor > kMaxFaultFactor) {
      error = "fault '" + text + "': FACTOR must be a positive number up to " + formatNumber(kMaxFaultFactor);
      return std::nullopt;
    }
    arg = arg.substr(0, comma);
  }
  f.target = arg;
  const bool sensor_fault = kind == "stuck" || kind == "dropout" || kind == "noisy";
  if (kind == "leak") f.kind = Fault::Kind::Leak;
  else if (kind == "stuck") f.kind = Fault::Kind::Stuck;
  else if (kind == "dropout") f.kind = Fault::Kind::Dropout;
  else if (kind == "noisy") f.kind = Fault::Kind::Noisy;
  else if (kind == "thruster") f.kind = Fault::Kind::ThrusterFailure;
  else if (kind == "gps_loss") f.kind = Fault::Kind::GpsLoss;
  else if (kind == "battery_drain") f.kind = Fault::Kind::BatteryDrain;
  else if (kind == "kill") f.kind = Fault::Kind::Kill;
  else if (kind == "hang") f.kind = Fault::Kind::Hang;
  else {
    error = usage;
    return std::nullopt;
  }
  if (f.kind == Fault::Kind::BatteryDrain && !arg.empty() && comma == std::string::npos) {
    if (!parseReal(arg, f.factor) || f.factor <= 0 || f.factor > kMaxFaultFactor) {
      error = "fault '" + text + "': battery_drain takes a positive FACTOR up to " + formatNumber(kMaxFaultFactor) +
              ", e.g. battery_drain:20@60";
      return std::nullopt;
    }
    f.target.clear();
  }
  if ((f.kind == Fault::Kind::Kill || f.kind == Fault::Kind::Hang) && f.target.empty()) {
    error = "fault '" + text + "': " + kind + " names a component, e.g. " + kind + ":Captain@100";
    return std::nullopt;
  }
  if ((f.kind == Fault::Kind::Kill || f.kind == Fault::Kind::Hang) && (comma != std::string::npos || f.duration > 0)) {
    error = "fault '" + text + "': " + kind + " takes no FACTOR or DURATION";
    return std::nullopt;
  }
  if (f.kind == Fault::Kind::Leak && f.target.empty()) f.target = "c3";
  if (f.kind == Fault::Kind::Leak && f.target != "nose" && f.target != "c3" && f.target != "tail" && f.target != "payload") {
    error = "fault '" + text + "': leak section must be nose, c3, tail or payload";
    return std::nullopt;
  }
  if (sensor_fault) {
    bool known = false;
    for (const auto& name : SensorSuite::names()) known = known || name == f.target;
    if (!known) {
      std::string list;
      for (const auto& name : SensorSuite::names()) list += (list.empty() ? "" : ", ") + name;
      error = "fault '" + text + "': unknown sensor '" + f.target + "' (one of " + list + ")";
      return std::nullopt;
    }
  }
  return f;
}

}  // namespace starfish::sim
