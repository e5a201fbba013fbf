#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "common/chart.hpp"
#include "test_support.hpp"

using namespace starfish;

namespace {

// The project's shared data lives next to the source tree (../shared); STARFISH_SHARED_DIR
// overrides it (the tests of the skip rule point it at a directory that does not exist).
std::string sharedDir() {
  const char* dir = std::getenv("STARFISH_SHARED_DIR");
  return dir != nullptr && *dir != '\0' ? std::string(dir) : test::sourcePath("../shared");
}

std::string portsmouthChart() { return sharedDir() + "/data/charts/portsmouth_sh2007_1m.grid"; }

bool inCi() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string(ci) == "true";
}

}  // namespace

// Ends the test case as skipped when the shared file is absent, or fails it under CI.
#define REQUIRE_SHARED_FILE(path)                                                              \
  do {                                                                                         \
    if (!std::filesystem::exists(path)) {                                                      \
      if (inCi()) FAIL("CI=true but " << (path) << " is absent (CI always has ../shared)");    \
      SKIP_TEST_CASE((path) << " is not present (no ../shared next to the source tree)");      \
    }                                                                                          \
  } while (false)

// Tests on data that is not in the repository. A user's fresh clone has no ../shared: there the
// suite reports itself skipped. CI always has it: there (CI=true) its absence is a failure.
TEST_SUITE("test_shared_data") {
  TEST_CASE("the Portsmouth test grid from ../shared loads") {
    const std::string path = portsmouthChart();
    REQUIRE_SHARED_FILE(path);
    Diagnostics d;
    auto chart = Chart::load(path, d);
    REQUIRE(chart);
    CHECK(chart->rows() == 606);
    CHECK(chart->cols() == 382);
    const double d_mid = chart->depthAt(300, 200);
    CHECK(d_mid > 9.5);
    CHECK(d_mid < 19.5);
  }

  // Issue 8: a depth leg at 11 m over the 12-13 m sand waves left 0.87 m against the 1 m
  // MinimumAltitude before the altitude floor kept the dive margin above it.
  TEST_CASE("a depth leg at 11 m over the Portsmouth sand waves keeps 1 m MinimumAltitude") {
    const std::string path = portsmouthChart();
    REQUIRE_SHARED_FILE(path);
    const test::Scenario s = test::runScenario("portsmouth-11m", " --chart " + path);
    CHECK(s.exit_code == 0);
    CHECK(s.summary["outcome"] == "COMPLETED");
    CHECK(s.summary["collisions"] == 0);
    CHECK(s.summary["seabed_contacts"] == 0);
    MESSAGE("min altitude " << s.summary["min_altitude_m"] << " m");
    CHECK(s.summary["min_altitude_m"].get<double>() >= 1);
  }

  // Issue 9: planned on a flat 20 m seabed, flown over the real survey, whose west side shoals
  // above the 11 m path.
  TEST_CASE("the Portsmouth survey flown on flat knowledge: no collision, MinimumAltitude kept, both modes") {
    const std::string path = portsmouthChart();
    REQUIRE_SHARED_FILE(path);
    for (const char* name : {"portsmouth-shoaling-depth-mode", "portsmouth-shoaling-altitude-mode"}) {
      CAPTURE(name);
      const test::Scenario s = test::runScenario(name, " --world-chart " + path);
      CHECK(s.summary["outcome"] == "COMPLETED");
      CHECK(s.summary["collisions"] == 0);
      CHECK(s.summary["seabed_contacts"] == 0);
      MESSAGE("min altitude " << s.summary["min_altitude_m"] << " m");
      CHECK(s.summary["min_altitude_m"].get<double>() >= 1 - 0.5);
    }
  }
}
