#include "common/vehicle_config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "common/channels.hpp"
#include "common/numbers.hpp"
#include "common/xml_input.hpp"

namespace starfish {
namespace {

using tinyxml2::XMLElement;

void readLimits(const XMLElement& element, VehicleLimits& limits, const std::string& file, Diagnostics& out) {
  XmlElementReader reader(element, file, out);
  for (const LimitField& f : limitFields())
    if (auto v = reader.number(f.name, false)) {
      if (*v < f.minimum || *v > f.maximum)
        reader.error(std::string("attribute '") + f.name + "' must be from " + formatNumber(f.minimum) + " to " +
                     formatNumber(f.maximum));
      else limits.*f.field = *v;
    }
  reader.warnUnknownAttributes();
}

std::optional<ContainerConfig> readContainer(const XMLElement& element, const std::string& file, Diagnostics& out) {
  XmlElementReader reader(element, file, out);
  ContainerConfig container;
  container.line = element.GetLineNum();
  auto name = reader.text("name", true);
  auto rate = reader.number("rate_hz", true);
  auto drives = reader.text("drives_clock", false);
  reader.warnUnknownAttributes();
  if (drives && *drives != "true" && *drives != "false") reader.error("attribute 'drives_clock' must be true or false");
  container.drives_clock = drives && *drives == "true";
  if (name && name->empty()) reader.error("attribute 'name' must not be empty");
  const bool rate_ok = rate && *rate >= kMinimumRateHz && *rate <= kMaximumRateHz;
  if (rate && !rate_ok)
    reader.error("attribute 'rate_hz' must be from " + formatNumber(kMinimumRateHz) + " to " + formatNumber(kMaximumRateHz) + " Hz");
  if (!name || name->empty() || !rate_ok) return std::nullopt;
  container.name = *name;
  container.rate_hz = *rate;
  for (const XMLElement* c = element.FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (std::string(c->Name()) != "component") {
      out.warning(file, c->GetLineNum(), std::string("unknown element <") + c->Name() + "> in <container> ignored");
      continue;
    }
    const char* type = c->Attribute("type");
    if (type == nullptr || *type == '\0') {
      out.error(file, c->GetLineNum(), "<component>: missing attribute 'type'");
      continue;
    }
    ComponentConfig component;
    component.type = type;
    component.name = c->Attribute("name") ? c->Attribute("name") : type;
    component.line = c->GetLineNum();
    if (component.name.empty()) {
      out.error(file, component.line, "<component>: attribute 'name' must not be empty");
      continue;
    }
    std::map<std::string, std::string> values;
    for (const tinyxml2::XMLAttribute* a = c->FirstAttribute(); a; a = a->Next()) {
      const std::string key = a->Name();
      if (key != "type" && key != "name") values[key] = a->Value();
    }
    component.settings = ComponentSettings(file, component.line, std::move(values));
    container.components.push_back(std::move(component));
  }
  return container;
}

// A <payload> section; nullopt (with FILE:LINE errors) when it cannot be used.
std::optional<PayloadConfig> readPayload(const XMLElement& element, const std::string& file, Diagnostics& out) {
  XmlElementReader reader(element, file, out);
  PayloadConfig payload;
  payload.line = element.GetLineNum();
  const auto name = reader.text("name", true);
  const auto type = reader.text("type", true);
  bool ok = name && type;
  if (name && name->empty()) {
    reader.error("attribute 'name' must not be empty");
    ok = false;
  }
  if (type && *type == nameOf(PayloadConfig::Type::SideScan)) {
    payload.type = PayloadConfig::Type::SideScan;
    const auto scientist = reader.text("scientist", true);
    ok = ok && scientist;
    payload.scientist = scientist.value_or("");
    const bool has_range = element.Attribute("range_m") != nullptr;
    const auto range = reader.number("range_m", false);
    if (has_range && !range) {
      ok = false;
    } else if (range && (*range <= 0 || *range > 500)) {
      reader.error("attribute 'range_m' must be in (0, 500] metres");
      ok = false;
    }
    const auto low = reader.optionalNonNegative("minimum_altitude_m", "metres", ok);
    const auto high = reader.optionalNonNegative("maximum_altitude_m", "metres", ok);
    payload.range_m = range.value_or(payload.range_m);
    payload.minimum_altitude_m = low.value_or(payload.minimum_altitude_m);
    payload.maximum_altitude_m = high.value_or(payload.maximum_altitude_m);
    // Above range_m no beam reaches the seabed; an empty band would never see anything.
    if (ok && (payload.minimum_altitude_m >= payload.maximum_altitude_m || payload.maximum_altitude_m >= payload.range_m)) {
      reader.error("the altitude band must rise from minimum_altitude_m to maximum_altitude_m below range_m");
      ok = false;
    }
  } else if (type && *type != nameOf(PayloadConfig::Type::AdvancedNavigation)) {
    reader.error("attribute 'type' must be advanced_navigation or side_scan, not '" + *type + "'");
    ok = false;
  }
  reader.warnUnknownAttributes();
  if (!ok) return std::nullopt;
  payload.name = *name;
  return payload;
}

// Every payload's Scientist must be one of the vehicle's components.
void checkScientists(const VehicleConfig& config, Diagnostics& out) {
  for (const PayloadConfig& payload : config.payloads) {
    if (payload.scientist.empty()) continue;
    const bool found = std::ranges::any_of(config.containers, [&](const ContainerConfig& c) {
      return std::ranges::any_of(c.components, [&](const ComponentConfig& k) { return k.name == payload.scientist; });
    });
    if (!found)
      out.error(config.file, payload.line,
                "<payload>: scientist '" + payload.scientist + "' is not a component of this vehicle");
  }
}

}  // namespace

std::span<const LimitField> limitFields() {
  static constexpr LimitField kFields[] = {
      {"maximum_depth_m", &VehicleLimits::maximum_depth_m, 1, 11000},
      {"minimum_altitude_m", &VehicleLimits::minimum_altitude_m, 0, 1000},
      {"maximum_pitch_deg", &VehicleLimits::maximum_pitch_deg, 1, 90},
      {"maximum_roll_deg", &VehicleLimits::maximum_roll_deg, 1, 180},
      {"maximum_speed_m_s", &VehicleLimits::maximum_speed_m_s, 0.1, 20},
      {"maximum_turn_rate_deg_s", &VehicleLimits::maximum_turn_rate_deg_s, 0.1, 180},
      {"maximum_fin_deg", &VehicleLimits::maximum_fin_deg, 1, 60},
      {"maximum_temperature_c", &VehicleLimits::maximum_temperature_c, 0, 150},
      {"minimum_battery_fraction", &VehicleLimits::minimum_battery_fraction, 0, 1},
  };
  return kFields;
}

const char* nameOf(PayloadConfig::Type type) {
  return type == PayloadConfig::Type::SideScan ? "side_scan" : "advanced_navigation";
}

const PayloadConfig* VehicleConfig::findPayload(const std::string& payload_name) const {
  for (const auto& p : payloads)
    if (p.name == payload_name) return &p;
  return nullptr;
}

bool VehicleConfig::carriesDvl() const {
  return std::ranges::any_of(payloads, [](const PayloadConfig& p) { return p.type == PayloadConfig::Type::AdvancedNavigation; });
}

ComponentSettings::ComponentSettings(std::string file, int line, std::map<std::string, std::string> values)
    : file_(std::move(file)), line_(line), values_(std::move(values)) {}

const std::string* ComponentSettings::lookup(const ParameterSpec& spec) const {
  read_.insert(spec.name);
  const bool known = std::any_of(declared_.begin(), declared_.end(),
                                 [&](const ParameterSpec& d) { return d.name == spec.name; });
  if (!known) declared_.push_back(spec);
  auto it = values_.find(spec.name);
  return it == values_.end() ? nullptr : &it->second;
}

namespace {
std::string rangeText(double minimum, double maximum, std::string_view unit) {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "[" + std::string&&.
  std::string text("[");
  text.append(formatNumber(minimum)).append(", ").append(formatNumber(maximum)).append("]");
  if (!unit.empty()) text.append(" ").append(unit);
  return text;
}
}  // namespace

double ComponentSettings::real(const RealParameter& p) const {
  ParameterSpec spec{std::string(p.name), ParameterSpec::Kind::Real, std::string(p.unit), formatNumber(p.fallback),
                     p.minimum, p.maximum, {}, std::string(p.description)};
  const std::string* value = lookup(spec);
  if (value == nullptr) return p.fallback;
  const auto parsed = parseReal(*value);
  if (!parsed) invalid(spec.name + "='" + *value + "' is not a finite number");
  else if (*parsed < p.minimum || *parsed > p.maximum)
    invalid(spec.name + "=" + *value + " is out of range " + rangeText(p.minimum, p.maximum, p.unit));
  else return *parsed;
  return p.fallback;
}

std::int64_t ComponentSettings::integer(const IntegerParameter& p) const {
  ParameterSpec spec{std::string(p.name), ParameterSpec::Kind::Integer, std::string(p.unit), std::to_string(p.fallback),
                     static_cast<double>(p.minimum), static_cast<double>(p.maximum), {}, std::string(p.description)};
  const std::string* value = lookup(spec);
  if (value == nullptr) return p.fallback;
  const auto parsed = parseInteger(*value);
  if (!parsed) invalid(spec.name + "='" + *value + "' is not an integer");
  else if (*parsed < p.minimum || *parsed > p.maximum)
    invalid(spec.name + "=" + *value + " is out of range " +
            rangeText(static_cast<double>(p.minimum), static_cast<double>(p.maximum), p.unit));
  else return *parsed;
  return p.fallback;
}

std::string ComponentSettings::choice(const ChoiceParameter& p) const {
  ParameterSpec spec{std::string(p.name), ParameterSpec::Kind::Choice, "", std::string(p.choices.front()), 0, 0, {},
                     std::string(p.description)};
  std::string options;
  for (std::string_view c : p.choices) {
    spec.choices.emplace_back(c);
    options += (options.empty() ? "" : ", ") + std::string(c);
  }
  const std::string* value = lookup(spec);
  if (value == nullptr) return spec.default_text;
  if (std::find(spec.choices.begin(), spec.choices.end(), *value) != spec.choices.end()) return *value;
  invalid(spec.name + "='" + *value + "' is not one of " + options);
  return spec.default_text;
}

std::string ComponentSettings::path(const PathParameter& p) const {
  ParameterSpec spec{std::string(p.name), ParameterSpec::Kind::Path, "", std::string(p.fallback), 0, 0, {},
                     std::string(p.description)};
  const std::string* value = lookup(spec);
  return resolveFrom(file_, value ? *value : spec.default_text);
}

std::string ComponentSettings::existingFile(const PathParameter& p) const {
  const std::string resolved = path(p);
  if (!resolved.empty() && !namesRegularFile(resolved)) {
    const std::string key(p.name);
    invalid(key + "='" + (has(key) ? values_.at(key) : std::string(p.fallback)) + "' names no file");
    return "";
  }
  return resolved;
}

std::string ComponentSettings::text(const TextParameter& p) const {
  ParameterSpec spec{std::string(p.name), ParameterSpec::Kind::Text, "", std::string(p.fallback), 0, 0, {},
                     std::string(p.description)};
  const std::string* value = lookup(spec);
  return value ? *value : spec.default_text;
}

std::string resolveFrom(const std::string& file, const std::string& path) {
  if (path.empty() || std::filesystem::path(path).is_absolute() || file.empty()) return path;
  return (std::filesystem::path(file).parent_path() / path).string();
}

void ComponentSettings::report(const std::string& component, Diagnostics& out) const {
  for (const auto& [key, value] : values_)
    if (!read_.contains(key)) out.warning(file_, line_, component + ": unknown setting '" + key + "' ignored");
  for (const std::string& bad : bad_) out.error(file_, line_, component + ": " + bad);
}

const ContainerConfig* VehicleConfig::findContainer(const std::string& container_name) const {
  for (const auto& c : containers)
    if (c.name == container_name) return &c;
  return nullptr;
}

ComponentConfig* VehicleConfig::findComponentOfType(const std::string& type) {
  for (auto& c : containers)
    for (auto& component : c.components)
      if (component.type == type) return &component;
  return nullptr;
}

bool VehicleConfig::hasClockDriver() const {
  for (const auto& c : containers)
    if (c.drives_clock) return true;
  return false;
}

double VehicleConfig::fastestClockFollowerHz() const {
  double fastest = 0;
  for (const auto& c : containers)
    if (!c.drives_clock) fastest = std::max(fastest, c.rate_hz);
  return fastest;
}

std::optional<VehicleConfig> parseVehicleConfig(const std::string& text, const std::string& file, Diagnostics& out) {
  tinyxml2::XMLDocument doc;
  if (!parseXml(doc, text, file, out)) return std::nullopt;
  const XMLElement* root = doc.RootElement();
  if (root == nullptr || std::string(root->Name()) != "vehicle") {
    out.error(file, root ? root->GetLineNum() : 1, "root element must be <vehicle>");
    return std::nullopt;
  }
  const std::size_t errors_before = out.size();
  VehicleConfig config;
  config.file = file;
  XmlElementReader reader(*root, file, out);
  config.name = reader.text("name", false).value_or(config.name);
  config.lcm_url = reader.text("lcm_url", false).value_or(config.lcm_url);
  config.channel_prefix = reader.text("channel_prefix", false).value_or("");
  config.mission_script = reader.text("mission_script", false).value_or("");
  if (auto address = reader.integer("modem_address", false)) {
    if (*address < 0 || *address > 254) reader.error("attribute 'modem_address' must be 0..254");
    else config.modem_address = static_cast<int>(*address);
  }
  reader.warnUnknownAttributes();
  if (!config.channel_prefix.empty() && !isValidChannelName(config.channel_prefix))
    reader.error("attribute 'channel_prefix' must use only A-Z, 0-9 and _");
  config.mission_script = resolveFrom(file, config.mission_script);
  // Read at each START; a name that is wrong now would only fail at sea.
  if (!config.mission_script.empty() && !namesRegularFile(config.mission_script))
    reader.error("attribute 'mission_script' names no file: '" + config.mission_script + "'");
  for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string name = e->Name();
    if (name == "limits") {
      readLimits(*e, config.limits, file, out);
    } else if (name == "container") {
      if (auto container = readContainer(*e, file, out)) {
        const auto driver = std::ranges::find_if(config.containers, &ContainerConfig::drives_clock);
        if (config.findContainer(container->name))
          out.error(file, container->line, "<container>: duplicate container name '" + container->name + "'");
        else if (container->drives_clock && driver != config.containers.end())
          out.error(file, container->line, "<container>: '" + container->name + "' drives the clock, but '" + driver->name +
                                               "' already does: one clock source per vehicle");
        else
          config.containers.push_back(std::move(*container));
      }
    } else if (name == "payload") {
      if (auto payload = readPayload(*e, file, out)) {
        if (config.findPayload(payload->name))
          out.error(file, payload->line, "<payload>: duplicate payload name '" + payload->name + "'");
        else
          config.payloads.push_back(std::move(*payload));
      }
    } else {
      out.warning(file, e->GetLineNum(), "unknown element <" + name + "> in <vehicle> ignored");
    }
  }
  std::set<std::string> names;
  for (const auto& c : config.containers)
    for (const auto& component : c.components)
      if (!names.insert(component.name).second)
        out.error(file, component.line, "<component>: duplicate component name '" + component.name + "'");
  checkScientists(config, out);
  if (config.containers.empty()) out.error(file, root->GetLineNum(), "<vehicle>: no <container>");
  if (out.hasErrorsSince(errors_before)) return std::nullopt;
  return config;
}

std::optional<VehicleConfig> loadVehicleConfig(const std::string& path, Diagnostics& out) {
  auto text = readInputFile(path, out);
  if (!text) return std::nullopt;
  return parseVehicleConfig(*text, path, out);
}

}  // namespace starfish
