#pragma once
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/component.hpp"
#include "common/container.hpp"
#include "common/vehicle_config.hpp"

namespace starfish {

// Everything `starfish describe` says about a component type.
struct ComponentDescription {
  std::string type;
  std::string summary;
  ComponentInterface interface;
  std::vector<ParameterSpec> parameters;
};

// Builds components by the type named in the vehicle configuration.
class ComponentRegistry {
 public:
  using Factory = std::function<std::unique_ptr<C2Component>(const std::string& name, ComponentContext&,
                                                             const ComponentSettings&, const VehicleConfig&)>;
  void add(const std::string& type, std::string summary, Factory factory);
  std::vector<std::string> types() const;
  // Builds the named containers (all when `only` is empty); errors name FILE:LINE.
  std::vector<std::unique_ptr<Container>> build(const VehicleConfig& config, MessageBus& bus, Diagnostics& out,
                                                const std::string& only = "") const;
  // Builds one component of the type with default settings, off any network, to read its
  // declared interface and parameters; nullopt for an unknown type.
  std::optional<ComponentDescription> describe(const std::string& type) const;

 private:
  struct Entry {
    std::string summary;
    Factory factory;
  };
  std::map<std::string, Entry> entries_;
};

}  // namespace starfish
