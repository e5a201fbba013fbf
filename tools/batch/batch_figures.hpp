#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace starfish::batch {

// The report's PNG plots, drawn with QtCharts as `starfish report` draws a run's (needs a
// QApplication; offscreen will do): outcomes.png, one histogram per distribution, one
// success-by-PARAMETER.png per varied parameter, and current.png, each case at its current's
// speed and bearing, when both varied. The files written; `problem` set when one could not be.
std::vector<std::string> writeBatchFigures(const std::vector<nlohmann::json>& records, const nlohmann::json& statistics,
                                           const std::string& dir, std::string& problem);

}  // namespace starfish::batch
