#pragma once
#include <cstdint>

namespace starfish {

// Time everywhere in the stack: microseconds on the clock the runner chose (sim or wall).
using TimeUs = std::int64_t;

constexpr TimeUs kMicrosPerSecond = 1'000'000;

constexpr double toSeconds(TimeUs t) { return static_cast<double>(t) / kMicrosPerSecond; }
constexpr TimeUs fromSeconds(double s) { return static_cast<TimeUs>(s * kMicrosPerSecond + (s >= 0 ? 0.5 : -0.5)); }

}  // namespace starfish
