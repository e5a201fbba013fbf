#pragma once
#include "common/component_registry.hpp"

namespace starfish::sim {

// Registers the "Simulator" component type: the simulator runs in a container like any other.
void registerSimComponents(ComponentRegistry& registry);

}  // namespace starfish::sim
