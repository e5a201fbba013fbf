#include "vehicle/components.hpp"

#include "vehicle/captain/captain_component.hpp"
#include "vehicle/health_monitor/health_monitor_component.hpp"
#include "vehicle/navigator/navigator_component.hpp"
#include "vehicle/path_executor/path_executor_component.hpp"
#include "vehicle/task_planner/task_planner_component.hpp"

namespace starfish {

void registerVehicleComponents(ComponentRegistry& registry) {
  registry.add("Captain", makeCaptainComponent);
  registry.add("Health_Monitor", makeHealthMonitorComponent);
  registry.add("Navigator", makeNavigatorComponent);
  registry.add("Path_Executor", makePathExecutorComponent);
  registry.add("Task_Planner", makeTaskPlannerComponent);
}

}  // namespace starfish
