#pragma once
#include <memory>
#include <string>

#include "common/chart.hpp"
#include "common/vehicle_config.hpp"

namespace starfish {

// The chart a component knows the sea by: its `chart` setting, or a flat seabed of its
// `seabed_depth` when none is given. A chart that does not load is the setting's error.
std::shared_ptr<const Chart> knownChart(const ComponentSettings& settings);

}  // namespace starfish
