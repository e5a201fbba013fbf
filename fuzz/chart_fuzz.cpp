// libFuzzer target (issue 13): the chart loader on any bytes never crashes, hangs or allocates
// beyond its grid bound (ASan, UBSan, float-cast-overflow), and a chart it accepts answers depth
// and ray queries anywhere, even far off the grid, without an overflowed index.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "common/chart.hpp"
#include "common/diagnostics.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  starfish::Diagnostics diagnostics;
  const auto chart = starfish::Chart::parse(std::string(reinterpret_cast<const char*>(data), size), "fuzz.grid", diagnostics);
  if (chart.has_value() == diagnostics.hasErrors()) std::abort();  // a chart exactly when there is no error
  if (!chart) return 0;
  for (const double x : {0.0, -1e5, 1e7, 1e300, -1e300}) (void)chart->depthAt(x, -x);
  // A ray from the grid's middle, slanting down across it, as the sonar model casts them.
  const double origin[3] = {(chart->originX() + chart->maxX()) / 2, (chart->originY() + chart->maxY()) / 2, -1};
  const double down[3] = {0.6, 0, -0.8};
  (void)chart->raySeabed(origin, down, 500);
  return 0;
}
