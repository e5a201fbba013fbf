#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hpp"
#include "common/chart.hpp"
#include "common/numbers.hpp"
#include "common/mission_script.hpp"
#include "common/vehicle_config.hpp"

namespace starfish::cli {
namespace {

struct MissionCheckOptions {
  std::string file;
  std::string config;  // vehicle configuration whose payload sections the legs' payloads must name
  std::string chart;   // chart whose extent every leg must lie in
  int mission = 0;
  bool json = false;
};

nlohmann::json toJson(const MissionParameters& p) {
  return {{"CruisingSpeed", p.cruising_speed_m_s}, {"SafetyDistance", p.safety_distance_m},
          {"WaypointRadius", p.waypoint_radius_m}, {"MaximumDepth", p.maximum_depth_m},
          {"MinimumAltitude", p.minimum_altitude_m}, {"AvoidanceMode", nameOf(p.avoidance)}};
}

nlohmann::json toJson(const Mission& mission) {
  nlohmann::json tasks = nlohmann::json::array();
  for (const MissionTask& t : toTaskSequence(mission)) {
    nlohmann::json task = {{"type", nameOf(t.type)}, {"leg", t.leg}, {"x", t.x}, {"y", t.y}};
    if (t.altitude_m) task["altitude"] = *t.altitude_m;
    else task["z"] = t.z;
    if (t.type == MissionTask::Type::PayloadOn || t.type == MissionTask::Type::PayloadOff) task["device"] = t.device;
    if (t.type == MissionTask::Type::StationKeeping || t.type == MissionTask::Type::PayloadOn)
      task["duration_s"] = t.duration_s < 0 ? nlohmann::json(nullptr) : nlohmann::json(t.duration_s);
    if (t.type == MissionTask::Type::Steer || t.type == MissionTask::Type::StationKeeping)
      task["parameters"] = toJson(t.parameters);
    tasks.push_back(task);
  }
  return {{"number", mission.number}, {"timeout_min", mission.timeout_min}, {"legs", mission.legs.size()},
          {"parameters", toJson(mission.defaults)}, {"tasks", tasks}};
}

std::string describe(const MissionTask& t) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1);
  switch (t.type) {
    case MissionTask::Type::Steer:
    case MissionTask::Type::StationKeeping:
      s << std::left << std::setw(15) << nameOf(t.type) << " to x=" << t.x << " y=" << t.y;
      if (t.altitude_m) s << " altitude=" << *t.altitude_m << " (above the seabed)";
      else if (t.z == 0) s << " z=" << t.z << " (surface)";
      else s << " z=" << t.z << " (" << -t.z << " m deep)";
      if (t.type == MissionTask::Type::StationKeeping) {
        if (t.duration_s < 0) s << ", keep until CONTINUE";
        else s << ", keep " << t.duration_s << " s";
      }
      s << ", speed " << t.parameters.cruising_speed_m_s << " m/s, radius " << t.parameters.waypoint_radius_m << " m";
      break;
    case MissionTask::Type::PayloadOn:
      s << std::left << std::setw(15) << "PAYLOAD_ON" << " " << t.device;
      if (t.duration_s < 0) s << " for the whole leg";
      else s << " for " << t.duration_s << " s";
      break;
    case MissionTask::Type::PayloadOff:
      s << std::left << std::setw(15) << "PAYLOAD_OFF" << " " << t.device;
      break;
  }
  return s.str();
}

void printHuman(const MissionScript& script, const std::vector<const Mission*>& missions) {
  std::cout << script.file << ": " << script.missions.size() << " mission(s), valid\n";
  for (const Mission* m : missions) {
    const MissionParameters& p = m->defaults;
    std::cout << "\nmission " << m->number << ": TimeOut " << m->timeout_min << " min, " << m->legs.size()
              << " legs\n  limits: MaximumDepth " << p.maximum_depth_m << " m, MinimumAltitude "
              << p.minimum_altitude_m << " m, SafetyDistance " << p.safety_distance_m << " m, AvoidanceMode "
              << nameOf(p.avoidance) << "\n";
    int index = 0;
    for (const MissionTask& t : toTaskSequence(*m))
      std::cout << "  " << std::setw(2) << index++ << "  leg " << t.leg << "  " << describe(t) << "\n";
  }
}

// Every leg's <payload device="..."/> must be a payload section of the vehicle (thesis 3.3.2).
void checkPayloads(const Mission& mission, const VehicleConfig& vehicle, const std::string& file, Diagnostics& out) {
  std::string carried;
  for (const PayloadConfig& p : vehicle.payloads) carried += (carried.empty() ? "" : ", ") + p.name;
  for (std::size_t leg = 0; leg < mission.legs.size(); ++leg)
    for (const Payload& payload : mission.legs[leg].payloads)
      if (!vehicle.findPayload(payload.device))
        out.error(file, payload.line,
                  "mission " + std::to_string(mission.number) + " leg " + std::to_string(leg) + ": payload '" +
                      payload.device + "' is not attached to the vehicle of " + vehicle.file + " (it carries " +
                      (carried.empty() ? "no payload" : carried) + ")");
}

int runMissionCheck(const MissionCheckOptions& options) {
  Diagnostics diagnostics;
  auto script = loadMissionScript(options.file, diagnostics);
  std::vector<const Mission*> selected;
  if (script) {
    if (options.mission != 0) {
      if (const Mission* m = script->find(options.mission)) selected.push_back(m);
      else diagnostics.error(options.file, 0, "no mission number " + std::to_string(options.mission) + " in the script");
    } else {
      for (const Mission& m : script->missions) selected.push_back(&m);
    }
  }
  // What the script cannot know alone: the vehicle's limits (every leg's speed and depth within
  // them) and the chart (every leg on it).
  MissionSurroundings surroundings;
  std::optional<VehicleConfig> vehicle;
  if (!options.config.empty() && !diagnostics.hasErrors())
    if ((vehicle = loadVehicleConfig(options.config, diagnostics))) {
      surroundings.maximum_speed_m_s = vehicle->limits.maximum_speed_m_s;
      surroundings.maximum_depth_m = vehicle->limits.maximum_depth_m;
    }
  if (!options.chart.empty() && !diagnostics.hasErrors())
    if (const auto chart = Chart::load(options.chart, diagnostics))
      surroundings.chart = MissionSurroundings::Extent{chart->originX(), chart->maxX(), chart->originY(), chart->maxY(), "the chart " + options.chart};
  if (!diagnostics.hasErrors())
    for (const Mission* m : selected) {
      if (vehicle) checkPayloads(*m, *vehicle, options.file, diagnostics);
      checkMissionWithin(*m, surroundings, options.file, diagnostics);
    }
  for (const Diagnostic& d : diagnostics.all()) std::cerr << d.str() << "\n";
  if (diagnostics.hasErrors()) return kExitBadInput;
  if (options.json) {
    nlohmann::json missions = nlohmann::json::array();
    for (const Mission* m : selected) missions.push_back(toJson(*m));
    std::cout << nlohmann::json{{"file", options.file}, {"missions", missions}}.dump(2) << "\n";
  } else {
    printHuman(*script, selected);
  }
  return 0;
}

}  // namespace

void addMissionCommand(CLI::App& app, Runner& run) {
  auto options = std::make_shared<MissionCheckOptions>();
  CLI::App* mission = app.add_subcommand("mission", "mission script tools");
  mission->require_subcommand(1);
  CLI::App* check = mission->add_subcommand("check", "validate a mission script and print its task sequences");
  check->add_option("FILE", options->file, "mission script (XML)")->required();
  check->add_option("--mission", options->mission, "only this mission number")->check(CLI::Range(1, 255));
  check->add_option("--config", options->config, "vehicle configuration: every leg's payload must be attached to it, every leg within its limits")
      ->check(CLI::ExistingFile);
  check->add_option("--chart", options->chart, "chart: every leg must lie on it")->check(CLI::ExistingFile);
  check->add_flag("--json", options->json, "print the task sequences as JSON");
  check->callback([&run, options] { run = [options] { return runMissionCheck(*options); }; });
}

}  // namespace starfish::cli
