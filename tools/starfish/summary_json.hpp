#pragma once
#include <nlohmann/json.hpp>

#include "tools/headless/headless_run.hpp"

namespace starfish::cli {

// A run's summary as `starfish sim --json` prints it and `starfish report` writes it.
nlohmann::json toJson(const HeadlessResult& result);
// The fields that measure the machine, not the run: a report of a log leaves them 0.
inline constexpr const char* kWallClockFields[] = {"wall_time_s", "real_time_factor"};

}  // namespace starfish::cli
