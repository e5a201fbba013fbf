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

bool inCi() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string(ci) == "true";
}

}  // namespace

// Tests on data that is not in the repository. A user's fresh clone has no ../shared: there the
// suite reports itself skipped. CI always has it: there (CI=true) its absence is a failure.
TEST_SUITE("test_shared_data") {
  TEST_CASE("the Portsmouth test grid from ../shared loads") {
    const std::string path = sharedDir() + "/data/charts/portsmouth_sh2007_1m.grid";
    if (!std::filesystem::exists(path)) {
      if (inCi()) FAIL("CI=true but " << path << " is absent (CI always has ../shared)");
      SKIP_TEST_CASE(path << " is not present (no ../shared next to the source tree)");
    }
    Diagnostics d;
    auto chart = Chart::load(path, d);
    REQUIRE(chart);
    CHECK(chart->rows() == 606);
    CHECK(chart->cols() == 382);
    const double d_mid = chart->depthAt(300, 200);
    CHECK(d_mid > 9.5);
    CHECK(d_mid < 19.5);
  }
}
