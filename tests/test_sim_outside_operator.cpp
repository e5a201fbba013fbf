#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "test_support.hpp"

using namespace starfish;

namespace {

const std::string kUrl = test::shellQuoted(test::lcmUrl(130));  // this test's own port

std::string defaultMission() {
  return test::starfishBinary() + " sim " + test::sourcePath("missions/default.xml") + " --mission 1 --chart " +
         test::sourcePath("missions/charts/terrain-15m.grid") + " --current 0.5@45";
}

bool startedMission(const nlohmann::json& summary) {
  for (const auto& e : summary["events"])
    if (e["source"] == "Captain" && e["event"] == "mission 1 started") return true;
  return false;
}

}  // namespace

TEST_SUITE("test_sim_outside_operator") {
  TEST_CASE("starfish sim --mothership-url: `starfish operator start 1` on that network starts the mission") {
    const test::TempDir dir("outside-operator");
    const std::string summary_file = dir.file("summary.json");
    // The sim in the background; the operator's exit code is the command line's. 600 s of sim time
    // (12 s of wall time at warp 50) leave the operator, however late it starts, time to hear a
    // status, start the mission and see it flown, and still end mid-mission.
    const auto r = test::runCommand("{ " + defaultMission() + " --warp 50 --max-time 600 --json --mothership-url " + kUrl +
                                    " >" + summary_file + " 2>" + dir.file("sim.txt") + " & }; " + test::starfishBinary() +
                                    " operator start 1 --wait " + std::to_string(static_cast<int>(test::kEventCap_s)) + " --lcm-url " +
                                    kUrl + "; code=$?; wait; exit $code");
    INFO(r.output);
    CHECK(r.exit_code == 0);  // acknowledged
    CHECK(r.output.find("command 1 START: acknowledged") != std::string::npos);
    const auto summary = nlohmann::json::parse(test::fileText(summary_file), nullptr, false);
    REQUIRE_FALSE(summary.is_discarded());
    CHECK(startedMission(summary));
    CHECK(summary["distance_m"].get<double>() > 50);  // and flown
    CHECK(summary["outcome"] == "TIMEOUT");           // at --max-time, mid-mission
    CHECK(summary["link"]["to_vehicle"]["received"].get<int>() >= 1);
    // The outside operator's command, from the command records it published on the network.
    REQUIRE(summary["link"]["commands"].size() == 1);
    CHECK(summary["link"]["commands"][0]["command"] == "START");
    CHECK(summary["link"]["commands"][0]["outcome"] == "acknowledged");
  }

  TEST_CASE("with no operator on the network, nothing starts the mission: no START of its own") {
    const auto r = test::runCommand(defaultMission() + " --warp 50 --max-time 40 --json --mothership-url " + kUrl + " 2>/dev/null");
    const auto summary = nlohmann::json::parse(r.output, nullptr, false);
    REQUIRE_FALSE(summary.is_discarded());
    CHECK_FALSE(startedMission(summary));
    CHECK(summary["waypoints_reached"] == 0);
  }

  TEST_CASE("--mothership-url refuses --command, and a run too fast to follow, in one line each") {
    auto r = test::runCommand(defaultMission() + " --warp 50 --mothership-url " + kUrl + " --command stop@5");
    CHECK(r.exit_code == 2);
    CHECK(r.output == "--command: not with --mothership-url: the operator on that network sends the commands\n");
    r = test::runCommand(defaultMission() + " --mothership-url " + kUrl);
    CHECK(r.exit_code == 2);
    CHECK(r.output == "--mothership-url: needs --warp X or --realtime, so that an operator can follow the run\n");
  }
}
