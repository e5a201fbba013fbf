// Real-time factor of the simulator: one simulated hour with every sensor (FLS included) and the
// idle vehicle stack, lockstep on one core. Prints the median of several runs and peak memory.
#include <cstdlib>
#include <numbers>
#include <string>

#include <starfish/fin_cmd_t.hpp>
#include <starfish/thruster_cmd_t.hpp>

#include "bench_support.hpp"
#include "common/component_registry.hpp"
#include "common/scheduler.hpp"
#include "sim/simulator_component.hpp"
#include "vehicle/components.hpp"

using namespace starfish;

namespace {

const char* kConfig = R"(<vehicle>
  <container name="sim" rate_hz="50" drives_clock="true">
    <component type="Simulator" chart="CHART" current="0.5@45" start="0,0,-8,30" seed="1"/>
  </container>
  <container name="health" rate_hz="2"><component type="Health_Monitor"/></container>
</vehicle>)";

double runOnce(const std::string& chart, double sim_seconds) {
  std::string text = kConfig;
  text.replace(text.find("CHART"), 5, chart);
  Diagnostics d;
  auto config = parseVehicleConfig(text, "bench.xml", d);
  InMemoryBus bus;
  ComponentRegistry registry;
  registerVehicleComponents(registry);
  sim::registerSimComponents(registry);
  auto containers = registry.build(*config, bus, d);
  if (d.hasErrors()) {
    for (const auto& item : d.all()) std::fprintf(stderr, "%s\n", item.str().c_str());
    std::exit(1);
  }
  // The idle stack does not steer, so hold a gentle cruising turn: the sensors see real motion.
  thruster_cmd_t thrust{};
  thrust.percent = 60;
  bus.send("THRUSTER_CMD", thrust);
  fin_cmd_t fins{};
  fins.rudder_rad = 4 * std::numbers::pi / 180;
  bus.send("FIN_CMD", fins);
  LockstepScheduler scheduler;
  for (auto& c : containers) scheduler.add(*c);
  return bench::wallSeconds([&] { scheduler.runUntil(fromSeconds(sim_seconds)); });
}

}  // namespace

int main(int argc, char** argv) {
  bench::pinToOneCore();
  const std::string chart = argc > 1 ? argv[1] : STARFISH_SOURCE_DIR "/missions/charts/terrain-15m.grid";
  const int runs = argc > 2 ? std::atoi(argv[2]) : 5;
  const double sim_seconds = 3600;
  std::vector<double> factors;
  for (int i = 0; i < runs; ++i) factors.push_back(sim_seconds / runOnce(chart, sim_seconds));
  std::printf("simulator, 1 h simulated, all sensors incl. FLS (30 beams x 8 rays at 5 Hz), idle stack cruising a 60%% turn, 1 core\n");
  std::printf("  chart: %s\n", chart.c_str());
  std::printf("  real-time factor: median %.0fx over %d runs (min %.0fx, max %.0fx)\n", bench::median(factors), runs,
              *std::min_element(factors.begin(), factors.end()), *std::max_element(factors.begin(), factors.end()));
  std::printf("  wall time per simulated second: %.0f us\n", 1e6 / bench::median(factors));
  std::printf("  peak memory: %.1f MiB\n", bench::peakMemoryMiB());
  return 0;
}
