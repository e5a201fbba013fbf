#pragma once
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/component.hpp"
#include "common/container.hpp"
#include "common/vehicle_config.hpp"

namespace starfish {

// Builds components by the type named in the vehicle configuration.
class ComponentRegistry {
 public:
  using Factory = std::function<std::unique_ptr<C2Component>(const std::string& name, ComponentContext&,
                                                             const ComponentSettings&, const VehicleConfig&)>;
  void add(const std::string& type, Factory factory);
  std::vector<std::string> types() const;
  // Builds the named containers (all when `only` is empty); errors name FILE:LINE.
  std::vector<std::unique_ptr<Container>> build(const VehicleConfig& config, MessageBus& bus, Diagnostics& out,
                                                const std::string& only = "") const;

 private:
  std::map<std::string, Factory> factories_;
};

}  // namespace starfish
