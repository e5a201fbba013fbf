#include "vehicle/components.hpp"

#include "vehicle/captain/captain_component.hpp"
#include "vehicle/chart_checker/chart_checker_component.hpp"
#include "vehicle/chief_scientist/chief_scientist_component.hpp"
#include "vehicle/health_monitor/health_monitor_component.hpp"
#include "vehicle/navigator/navigator_component.hpp"
#include "vehicle/obstacle_detector/obstacle_detector_component.hpp"
#include "vehicle/path_executor/path_executor_component.hpp"
#include "vehicle/safety_officer/safety_officer_component.hpp"
#include "vehicle/side_scan_scientist/side_scan_scientist_component.hpp"
#include "vehicle/signalling_officer/signalling_officer_component.hpp"
#include "vehicle/task_planner/task_planner_component.hpp"

namespace starfish {

void registerVehicleComponents(ComponentRegistry& registry) {
  registry.add("Captain",
               "supervisory level (thesis 3.3.1): starts the mission when every component is ready, oversees it "
               "and decides aborts with IF-THEN rules",
               makeCaptainComponent);
  registry.add("Chart_Checker",
               "vehicle level (thesis 3.5.2): the Chart Room (chart plus newly found obstacles) and the collision "
               "check of the path against them (Algorithm 2)",
               makeChartCheckerComponent);
  registry.add("Chief_Scientist",
               "supervisory level (thesis 3.3.2): switches each payload's Scientist on for the legs that name it "
               "and off after; tells the Captain when a payload fails",
               makeChiefScientistComponent);
  registry.add("Health_Monitor",
               "vehicle level (thesis 3.5.5): one health record per device, published and served as GET health",
               makeHealthMonitorComponent);
  registry.add("Navigator",
               "vehicle level: dead reckoning on the DVL (bottom track, else water track, else a thrust model) reset by GPS fixes",
               makeNavigatorComponent);
  registry.add("Obstacle_Detector",
               "vehicle level (thesis 3.5.1): FLS returns nearer than the surface and seabed, located and confirmed "
               "over consecutive scans",
               makeObstacleDetectorComponent);
  registry.add("Path_Executor",
               "vehicle level (thesis 3.5.3): SteerToXY with current compensation, MaintainPosition, abort manoeuvres",
               makePathExecutorComponent);
  registry.add("Safety_Officer",
               "supervisory level (thesis 3.3.3, Algorithm 1): health records and limits every tick; drops the "
               "ballast and cuts the power itself in an emergency, demands an abort of the Captain otherwise",
               makeSafetyOfficerComponent);
  registry.add("Side_Scan_Scientist",
               "vehicle level (thesis 3.5.4): the side-scan payload's Scientist; locates each contact from the "
               "navigation estimate and the sonar's geometry",
               makeSideScanScientistComponent);
  registry.add("Signalling_Officer",
               "external (thesis 3.6.1): the acoustic link's vehicle side; status, path, errors and reports out as "
               "32-byte CCL frames on a schedule, the operator's MDAT_COMMAND in, each acted on once",
               makeSignallingOfficerComponent);
  registry.add("Task_Planner",
               "mission level (thesis 3.4.1): mission script to tasks, and the path over the chart",
               makeTaskPlannerComponent);
}

}  // namespace starfish
