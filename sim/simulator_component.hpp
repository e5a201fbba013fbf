#pragma once
#include "common/component_registry.hpp"
#include "sim/sim_world.hpp"

namespace starfish::sim {

// The simulator as a component; `warp` is only reported on SIM_CLOCK, which goes out every
// `clock_period` (> 0) of sim time.
std::unique_ptr<C2Component> makeSimulatorComponent(const std::string& name, ComponentContext& context,
                                                    SimSettings settings, double warp, TimeUs clock_period);

// Why the simulator component stopped simulating ("physics engine error: ..."), or never started
// (its start not in open water); nullptr while it runs, or when `simulator` is not one.
const std::string* simulatorFailureOf(const C2Component& simulator);

// Registers the "Simulator" component type: the simulator runs in a container like any other.
void registerSimComponents(ComponentRegistry& registry);

}  // namespace starfish::sim
