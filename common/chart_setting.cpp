#include "common/chart_setting.hpp"

#include "common/diagnostics.hpp"

namespace starfish {

std::shared_ptr<const Chart> knownChart(const ComponentSettings& settings) {
  const double seabed_depth =
      settings.real({"seabed_depth", "m", 50, 0.5, 11000, "depth of the flat seabed known when no chart is given"});
  const std::string chart_path =
      settings.path({"chart", "", "the chart the vehicle knows the sea by (docs/charts.md); none: flat seabed"});
  if (!chart_path.empty()) {
    Diagnostics d;
    if (auto loaded = Chart::load(chart_path, d)) return std::make_shared<Chart>(std::move(*loaded));
    for (const auto& item : d.all()) settings.invalid("chart: " + item.str());
  }
  return std::make_shared<Chart>(Chart::flat(seabed_depth));
}

}  // namespace starfish
