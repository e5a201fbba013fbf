#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <lcm/lcm-cpp.hpp>
#include <starfish/mission_state_t.hpp>
#include <starfish/sim_clock_t.hpp>

#include "test_support.hpp"

using namespace starfish;
using starfish::test::runCommand;

namespace {

// A folder of its own under the build tree's temporary directory, emptied first.
nlohmann::json withoutWallClock(nlohmann::json summary) {
  summary.erase("wall_time_s");
  summary.erase("real_time_factor");
  return summary;
}

// Copies a log, passing each event through `change`, which may rewrite its data, and keeps those
// it returns true for.
void copyLog(const std::string& from, const std::string& to, const std::function<bool(lcm::LogEvent&, std::vector<std::uint8_t>&)>& change) {
  lcm::LogFile in(from, "r"), out(to, "w");
  REQUIRE(in.good());
  REQUIRE(out.good());
  for (const lcm::LogEvent* e = in.readNextEvent(); e; e = in.readNextEvent()) {
    lcm::LogEvent copy = *e;
    std::vector<std::uint8_t> data(static_cast<const std::uint8_t*>(e->data), static_cast<const std::uint8_t*>(e->data) + e->datalen);
    if (!change(copy, data)) continue;
    copy.data = data.data();
    copy.datalen = static_cast<std::int32_t>(data.size());
    out.writeEvent(&copy);
  }
}

// The width and height a PNG's header gives.
std::pair<int, int> pngSize(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  unsigned char header[24] = {};
  in.read(reinterpret_cast<char*>(header), sizeof header);
  const auto big = [&](int at) { return header[at] << 24 | header[at + 1] << 16 | header[at + 2] << 8 | header[at + 3]; };
  return {big(16), big(20)};
}

}  // namespace

TEST_SUITE("test_report") {
  TEST_CASE("the report of a run's log: its figures, and a summary equal to the live one but for the wall clock") {
    const test::TempDir dir("report-equal");  // of this run's own: a second checkout's runs beside it
    const std::filesystem::path& folder = dir.path();
    const std::string log = (folder / "run.lcm").string();
    const std::string chart = test::sourcePath("missions/charts/terrain-15m.grid");
    const auto live = runCommand(test::starfishBinary() + " sim " + test::sourcePath("missions/default.xml") + " --mission 1 --chart " + chart +
                                 " --command abort_to_start@400 --json --log " + log + " 2>/dev/null");
    REQUIRE(live.exit_code == 1);  // aborted: not COMPLETED
    const nlohmann::json live_summary = nlohmann::json::parse(live.output);
    REQUIRE(live_summary["link"]["commands"].size() == 2);  // START and the abort

    const auto report = runCommand(test::starfishBinary() + " report " + log + " --chart " + chart + " --out " + (folder / "out").string());
    INFO(report.output);
    REQUIRE(report.exit_code == 0);
    const nlohmann::json reported = nlohmann::json::parse(test::fileText((folder / "out/summary.json").string()));
    CHECK(reported["wall_time_s"] == 0);
    CHECK(withoutWallClock(reported) == withoutWallClock(live_summary));
    CHECK(pngSize(folder / "out/top-view.png") == std::pair{1600, 1200});
    for (const char* figure : {"side-view.png", "bearing.png", "depth.png", "link.png"})
      CHECK(pngSize(folder / "out" / figure) == std::pair{1400, 600});

    SUBCASE("computed from the log's messages: one message altered changes the summary") {
      // The last MISSION_STATE said SURFACED after the abort; the altered copy says COMPLETED.
      const std::string altered = (folder / "altered.lcm").string();
      int last = -1, index = 0;
      copyLog(log, (folder / "scan.lcm").string(), [&](lcm::LogEvent& e, std::vector<std::uint8_t>&) {
        if (e.channel == "MISSION_STATE") last = index;
        ++index;
        return false;
      });
      REQUIRE(last >= 0);
      index = 0;
      copyLog(log, altered, [&](lcm::LogEvent&, std::vector<std::uint8_t>& data) {
        if (index++ != last) return true;
        mission_state_t state;
        REQUIRE(state.decode(data.data(), 0, static_cast<int>(data.size())) > 0);
        state.mode = mission_state_t::COMPLETED;
        data.resize(static_cast<std::size_t>(state.getEncodedSize()));
        state.encode(data.data(), 0, static_cast<int>(data.size()));
        return true;
      });
      const auto again = runCommand(test::starfishBinary() + " report " + altered + " --out " + (folder / "altered").string());
      REQUIRE(again.exit_code == 0);
      const nlohmann::json changed = nlohmann::json::parse(test::fileText((folder / "altered/summary.json").string()));
      CHECK(live_summary["outcome"] == "ABORTED");
      CHECK(changed["outcome"] == "COMPLETED");
      CHECK(changed["distance_m"] == live_summary["distance_m"]);
    }

    SUBCASE("the two-file form, the vehicle's network and the mothership's under one stem, reports the same") {
      const auto networkOf = [&](bool mothership) {
        return [mothership](lcm::LogEvent& e, std::vector<std::uint8_t>&) { return e.channel.starts_with("MOTHERSHIP_") == mothership; };
      };
      copyLog(log, (folder / "pair-vehicle.lcm").string(), networkOf(false));
      copyLog(log, (folder / "pair-mothership.lcm").string(), networkOf(true));
      const auto pair = runCommand(test::starfishBinary() + " report " + (folder / "pair").string() + " --out " + (folder / "pair-out").string());
      INFO(pair.output);
      REQUIRE(pair.exit_code == 0);
      nlohmann::json from_pair = nlohmann::json::parse(test::fileText((folder / "pair-out/summary.json").string()));
      // The same run; only the log's name and its count (one header per file) differ.
      nlohmann::json expected = withoutWallClock(reported);
      expected["log"] = (folder / "pair").string();
      from_pair = withoutWallClock(from_pair);
      CHECK(from_pair == expected);
    }
  }

  TEST_CASE("a missing or foreign log is a one-line error and exit 2") {
    const test::TempDir dir("report-bad");
    const std::filesystem::path& folder = dir.path();
    const auto missing = runCommand(test::starfishBinary() + " report " + (folder / "none.lcm").string() + " --out " + (folder / "o").string());
    CHECK(missing.exit_code == 2);
    CHECK(missing.output == (folder / "none.lcm").string() + ": no such file\n");
    std::ofstream(folder / "text.lcm") << "not a log\n";
    const auto foreign = runCommand(test::starfishBinary() + " report " + (folder / "text.lcm").string() + " --out " + (folder / "o").string());
    CHECK(foreign.exit_code == 2);
    CHECK(foreign.output == (folder / "text.lcm").string() + ": not an LCM log (it does not begin with an event)\n");
    // A log, but of no vehicle's run: the mothership's network alone.
    const std::string lone = (folder / "lone.lcm").string();
    {
      lcm::LogFile out(lone, "w");
      sim_clock_t clock{};
      std::vector<std::uint8_t> data(static_cast<std::size_t>(clock.getEncodedSize()));
      clock.encode(data.data(), 0, static_cast<int>(data.size()));
      lcm::LogEvent e{0, 0, "MOTHERSHIP_SIM_CLOCK", static_cast<std::int32_t>(data.size()), data.data()};
      out.writeEvent(&e);
    }
    const auto no_vehicle = runCommand(test::starfishBinary() + " report " + lone + " --out " + (folder / "o").string());
    CHECK(no_vehicle.exit_code == 2);
    CHECK(no_vehicle.output == lone + ": no MISSION_STATE message: not the log of a vehicle's run\n");
  }
}
