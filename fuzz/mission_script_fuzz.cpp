// libFuzzer target (issue 13): the mission script parser on any bytes never crashes, hangs or
// grows without bound (ASan, UBSan and float-cast-overflow), and anything it accepts has every
// numeric field finite: a NaN that passes the parser would pass every later range check too.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <initializer_list>
#include <string>

#include "common/diagnostics.hpp"
#include "common/mission_script.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  starfish::Diagnostics diagnostics;
  const auto script = starfish::parseMissionScript(std::string(reinterpret_cast<const char*>(data), size), "fuzz.xml", diagnostics);
  if (script.has_value() == diagnostics.hasErrors()) std::abort();  // a result exactly when there is no error
  if (!script) return 0;
  auto finite = [](std::initializer_list<double> values) {
    for (double v : values)
      if (!std::isfinite(v)) std::abort();
  };
  auto finiteParameters = [&](const starfish::MissionParameters& p) {
    finite({p.cruising_speed_m_s, p.safety_distance_m, p.waypoint_radius_m, p.maximum_depth_m, p.minimum_altitude_m});
  };
  for (const auto& mission : script->missions) {
    finite({mission.timeout_min});
    finiteParameters(mission.defaults);
    for (const auto& point : mission.operating_area) finite({point.x, point.y});
    for (const auto& leg : mission.legs) {
      finite({leg.x, leg.y, leg.z, leg.altitude_m.value_or(0), leg.duration_s.value_or(0)});
      finiteParameters(leg.parameters);
      for (const auto& payload : leg.payloads) finite({payload.duration_s.value_or(0)});
    }
  }
  return 0;
}
