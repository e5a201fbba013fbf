#include "common/component_registry.hpp"

namespace starfish {

void ComponentRegistry::add(const std::string& type, Factory factory) { factories_[type] = std::move(factory); }

std::vector<std::string> ComponentRegistry::types() const {
  std::vector<std::string> names;
  for (const auto& [type, factory] : factories_) names.push_back(type);
  return names;
}

std::vector<std::unique_ptr<Container>> ComponentRegistry::build(const VehicleConfig& config, MessageBus& bus,
                                                                 Diagnostics& out, const std::string& only) const {
  std::vector<std::unique_ptr<Container>> containers;
  for (const ContainerConfig& cc : config.containers) {
    if (!only.empty() && cc.name != only) continue;
    auto container = std::make_unique<Container>(cc.name, cc.rate_hz, bus, Channels(config.channel_prefix));
    for (const ComponentConfig& component : cc.components) {
      auto it = factories_.find(component.type);
      if (it == factories_.end()) {
        std::string known;
        for (const std::string& type : types()) known += (known.empty() ? "" : ", ") + type;
        out.error(config.file, component.line, "unknown component type '" + component.type + "' (known: " + known + ")");
        continue;
      }
      container->add(it->second(component.name, container->context(), component.settings, config));
      component.settings.report(component.name, out);
    }
    containers.push_back(std::move(container));
  }
  if (!only.empty() && containers.empty()) out.error(config.file, 0, "no container named '" + only + "'");
  return containers;
}

}  // namespace starfish
