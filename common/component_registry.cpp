#include "common/component_registry.hpp"

namespace starfish {

void ComponentRegistry::add(const std::string& type, std::string summary, Factory factory) {
  entries_[type] = Entry{std::move(summary), std::move(factory)};
}

std::vector<std::string> ComponentRegistry::types() const {
  std::vector<std::string> names;
  for (const auto& [type, entry] : entries_) names.push_back(type);
  return names;
}

std::vector<std::unique_ptr<Container>> ComponentRegistry::build(const VehicleConfig& config, MessageBus& bus,
                                                                 Diagnostics& out, const std::string& only) const {
  std::vector<std::unique_ptr<Container>> containers;
  auto shared_config = std::make_shared<const VehicleConfig>(config);
  for (const ContainerConfig& cc : config.containers) {
    if (!only.empty() && cc.name != only) continue;
    auto container = std::make_unique<Container>(cc.name, cc.rate_hz, bus, Channels(config.channel_prefix));
    for (const ComponentConfig& component : cc.components) {
      auto it = entries_.find(component.type);
      if (it == entries_.end()) {
        std::string known;
        for (const std::string& type : types()) known += (known.empty() ? "" : ", ") + type;
        out.error(config.file, component.line, "unknown component type '" + component.type + "' (known: " + known + ")");
        continue;
      }
      // RESTART builds the component again from the same configuration.
      auto settings = std::make_shared<const ComponentSettings>(component.settings);
      container->add([factory = it->second.factory, name = component.name, settings, shared_config](ComponentContext& context) {
        return factory(name, context, *settings, *shared_config);
      });
      settings->report(component.name, out);
    }
    containers.push_back(std::move(container));
  }
  if (!only.empty() && containers.empty()) out.error(config.file, 0, "no container named '" + only + "'");
  return containers;
}

std::optional<ComponentDescription> ComponentRegistry::describe(const std::string& type) const {
  auto it = entries_.find(type);
  if (it == entries_.end()) return std::nullopt;
  InMemoryBus bus;
  Container container("describe", 1, bus, Channels());
  VehicleConfig config;
  ComponentSettings settings;
  auto component = it->second.factory(type, container.context(), settings, config);
  return ComponentDescription{type, it->second.summary, component->interface(), settings.declared()};
}

}  // namespace starfish
