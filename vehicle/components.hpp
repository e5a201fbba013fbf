#pragma once
#include "common/component_registry.hpp"

namespace starfish {

// Registers every vehicle-side component type under the name the configuration uses.
void registerVehicleComponents(ComponentRegistry& registry);

}  // namespace starfish
