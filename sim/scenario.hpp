#pragma once
#include <optional>
#include <string>
#include <vector>

#include "common/time.hpp"
#include "environment.hpp"

namespace starfish::sim {

// A fault injected at a sim time (docs/simulator.md lists the kinds and how each shows).
struct Fault {
  enum class Kind { Leak, Stuck, Dropout, Noisy, ThrusterFailure, GpsLoss, BatteryDrain, Kill, Hang };
  Kind kind = Kind::Leak;
  std::string target;     // section (leak), sensor name (stuck, dropout, noisy) or component (kill)
  double factor = 1;      // noisy: noise multiplier; battery_drain: consumption multiplier
  TimeUs at = 0;
  TimeUs duration = -1;   // dropout only; < 0 = for the rest of the run
  std::string text;       // as given, for events
};

struct StartPose {
  double x = 0, y = 0, z = 0, heading_deg = 0;
};

// The ranges every scenario number is checked against before it becomes an integer time or a
// position (docs/robustness.md): beyond them a time would overflow TimeUs or a position lose
// the float precision of the chart and sensors.
constexpr double kMaxScenarioTimeS = 1e7;      // the longest --max-time
constexpr double kMaxScenarioReachM = 1e6;     // |X| and |Y| of a start, an obstacle
constexpr double kMaxScenarioDepthM = 11'000;  // the deepest sea; also an obstacle's height
constexpr double kMaxObstacleRadiusM = 10'000;
constexpr double kMaxFaultFactor = 1'000;      // noisy's noise and battery_drain's consumption multiplier

// Each parser returns the value or sets `error` to a one-line reason naming the field.
std::optional<CurrentSettings> parseCurrent(const std::string& text, std::string& error);       // KNOTS@BEARING
std::optional<Obstacle> parseObstacle(const std::string& text, std::string& error);             // X,Y,RADIUS,HEIGHT
std::optional<SeabedTarget> parseTarget(const std::string& text, std::string& error);         // X,Y
std::optional<StartPose> parseStartPose(const std::string& text, std::string& error);           // X,Y,Z,HEADING
std::optional<Fault> parseFault(const std::string& text, std::string& error);                   // KIND[:ARG[,F]]@T[+D]
std::vector<std::string> splitList(const std::string& text, char separator);

constexpr double kKnot = 1852.0 / 3600.0;  // m/s

}  // namespace starfish::sim
