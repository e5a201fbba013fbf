#pragma once
#include <map>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "common/diagnostics.hpp"
#include "common/parameters.hpp"

namespace starfish {

// Vehicle limits the Safety_Officer and the planners enforce (thesis 3.3.3).
struct VehicleLimits {
  double maximum_depth_m = 50;
  double minimum_altitude_m = 1;
  double maximum_pitch_deg = 40;
  double maximum_roll_deg = 35;
  double maximum_speed_m_s = 2;
  double maximum_turn_rate_deg_s = 12;
  double maximum_fin_deg = 25;
  double maximum_temperature_c = 60;
  double minimum_battery_fraction = 0.1;
};

// The limits by their attribute names in <limits>, for reading them and for `starfish sim --limit`.
struct LimitField {
  const char* name;
  double VehicleLimits::*field;
  double minimum, maximum;  // the physical range a limit can have
};
std::span<const LimitField> limitFields();

// A payload section (thesis 3.3.2, 3.5.4, docs/payloads.md): `name` is the device a mission
// leg's <payload device="..."/> names. The Advanced Navigation payload carries the DVL; a side
// scan is processed by its Scientist component.
struct PayloadConfig {
  enum class Type { AdvancedNavigation, SideScan };
  std::string name;
  Type type = Type::AdvancedNavigation;
  std::string scientist;  // the component that processes it; "" for the Advanced Navigation payload
  // Side scan only: the slant range of each side's swath, and the altitude band it works in.
  double range_m = 50;
  double minimum_altitude_m = 3;
  double maximum_altitude_m = 25;
  int line = 0;
};
const char* nameOf(PayloadConfig::Type type);  // "advanced_navigation", "side_scan"

// A component's own settings: XML attributes read through declarations (common/parameters.hpp),
// so every value is checked against its kind and range, unread keys can be reported, and
// `starfish describe` can list what a component accepts.
class ComponentSettings {
 public:
  ComponentSettings() = default;
  ComponentSettings(std::string file, int line, std::map<std::string, std::string> values);
  double real(const RealParameter& parameter) const;
  std::int64_t integer(const IntegerParameter& parameter) const;
  std::string choice(const ChoiceParameter& parameter) const;
  // "" stays ""; a relative path is taken from the configuration file's folder.
  std::string path(const PathParameter& parameter) const;
  // A path() to an input read later (a mission script at START): one that names no file is
  // invalid now, not at sea.
  std::string existingFile(const PathParameter& parameter) const;
  std::string text(const TextParameter& parameter) const;
  bool has(const std::string& key) const { return values_.contains(key); }
  void set(const std::string& key, const std::string& value) { values_[key] = value; }
  // A value that parsed but makes no sense; reported as an error at the component's line.
  void invalid(const std::string& message) const { bad_.push_back(message); }
  // FILE:LINE warnings for keys nobody read, errors for values that failed their declaration.
  void report(const std::string& component, Diagnostics& out) const;
  const std::vector<ParameterSpec>& declared() const { return declared_; }
  const std::string& file() const { return file_; }

 private:
  const std::string* lookup(const ParameterSpec& spec) const;

  std::string file_;
  int line_ = 0;
  std::map<std::string, std::string> values_;
  mutable std::set<std::string> read_;
  mutable std::vector<std::string> bad_;
  mutable std::vector<ParameterSpec> declared_;
};

// A path named in `file` (a configuration or script), taken from the file's folder when relative.
std::string resolveFrom(const std::string& file, const std::string& path);

struct ComponentConfig {
  std::string type;
  std::string name;
  ComponentSettings settings;
  int line = 0;
};

// A container's rate: from a tick every 100 s to a thousand a second (docs/robustness.md).
inline constexpr double kMinimumRateHz = 0.01, kMaximumRateHz = 1000;

struct ContainerConfig {
  std::string name;
  double rate_hz = 0;
  bool drives_clock = false;  // ticks on wall time and publishes SIM_CLOCK (the simulator)
  std::vector<ComponentConfig> components;
  int line = 0;
};

// The thesis's loadMissionCTN input: which containers hold which components, at what rate.
struct VehicleConfig {
  std::string file;
  std::string name = "STARFISH";
  std::string lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  std::string channel_prefix;
  std::string mission_script;  // default mission script path, relative to the config file
  int modem_address = 1;
  VehicleLimits limits;
  std::vector<ContainerConfig> containers;
  std::vector<PayloadConfig> payloads;
  const PayloadConfig* findPayload(const std::string& name) const;
  // The DVL is the Advanced Navigation payload's: without that section the vehicle has none.
  bool carriesDvl() const;
  const ContainerConfig* findContainer(const std::string& name) const;
  // The first component of this type, to adjust its settings before building (nullptr if none).
  ComponentConfig* findComponentOfType(const std::string& type);
  bool hasClockDriver() const;
  // The rate of the fastest container that follows the simulator's clock (0: none does).
  double fastestClockFollowerHz() const;
};

std::optional<VehicleConfig> parseVehicleConfig(const std::string& text, const std::string& file, Diagnostics& out);
std::optional<VehicleConfig> loadVehicleConfig(const std::string& path, Diagnostics& out);

}  // namespace starfish
