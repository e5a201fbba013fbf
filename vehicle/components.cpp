#include "vehicle/components.hpp"

#include "vehicle/health_monitor/health_monitor_component.hpp"

namespace starfish {

void registerVehicleComponents(ComponentRegistry& registry) {
  registry.add("Health_Monitor", makeHealthMonitorComponent);
}

}  // namespace starfish
