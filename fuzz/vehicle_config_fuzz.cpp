// libFuzzer target (issue 13): a vehicle configuration on any bytes is parsed, then its containers
// are built with every vehicle component on an in-memory bus, as `starfish vehicle` builds them:
// no crash, hang or unbounded growth (ASan, UBSan, float-cast-overflow), a configuration exactly
// when there is no parse error, and every container built when the build says nothing. The
// Simulator is left out: it would load whatever chart the input names.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "common/bus.hpp"
#include "common/component_registry.hpp"
#include "common/diagnostics.hpp"
#include "common/vehicle_config.hpp"
#include "vehicle/components.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const starfish::ComponentRegistry registry = [] {
    starfish::ComponentRegistry r;
    starfish::registerVehicleComponents(r);
    return r;
  }();
  starfish::Diagnostics diagnostics;
  const auto config = starfish::parseVehicleConfig(std::string(reinterpret_cast<const char*>(data), size), "fuzz.xml", diagnostics);
  if (config.has_value() == diagnostics.hasErrors()) std::abort();  // a configuration exactly when there is no error
  if (!config) return 0;
  starfish::InMemoryBus bus;
  const auto containers = registry.build(*config, bus, diagnostics);
  // Without an error every container is built (with one, those built so far come back).
  if (!diagnostics.hasErrors() && containers.size() != config->containers.size()) std::abort();
  return 0;
}
