#include <doctest/doctest.h>

#include <fstream>
#include <sstream>

#include "test_support.hpp"

using namespace starfish;

namespace {
}  // namespace

TEST_SUITE("test_describe") {
  // The reference docs are generated from the components' own declarations; a component whose
  // interface changed without `tools/update-docs.sh` fails here.
  TEST_CASE("docs/components.md is what `starfish describe --markdown` prints") {
    const auto run = test::runCommand(test::starfishBinary() + " describe --markdown 2>/dev/null");
    REQUIRE(run.exit_code == 0);
    CHECK(run.output == test::fileText(test::sourcePath("docs/components.md")));
  }

  TEST_CASE("docs/channels.md is what `starfish describe --channels --markdown` prints") {
    const auto run = test::runCommand(test::starfishBinary() + " describe --channels --markdown 2>/dev/null");
    REQUIRE(run.exit_code == 0);
    CHECK(run.output == test::fileText(test::sourcePath("docs/channels.md")));
  }

  TEST_CASE("describe prints one component as text or JSON, and refuses an unknown one with exit 2") {
    const auto text = test::runCommand(test::starfishBinary() + " describe Navigator");
    CHECK(text.exit_code == 0);
    CHECK(text.output.find("initial_error_m") != std::string::npos);
    CHECK(text.output.find("NAV_STATE") != std::string::npos);
    const auto json = test::runCommand(test::starfishBinary() + " describe Path_Executor --json");
    CHECK(json.exit_code == 0);
    CHECK(json.output.find("\"lookahead_m\"") != std::string::npos);
    const auto unknown = test::runCommand(test::starfishBinary() + " describe Wizard");
    CHECK(unknown.exit_code == 2);
    CHECK(unknown.output.find("starfish describe: unknown component 'Wizard' (known: Captain, ") == 0);
  }
}
