#include <doctest/doctest.h>

#include <csignal>
#include <chrono>
#include <lcm/lcm-cpp.hpp>
#include <filesystem>
#include <map>
#include <regex>
#include <vector>

#include "common/log_set.hpp"
#include "test_support.hpp"

using namespace starfish;

namespace {

// This test's own ports: the vehicle's network (and its lanes, unused) and the mothership's.
const std::string kVehicleUrl = test::shellQuoted(test::lcmUrl(132));
const std::string kMothershipUrl = test::shellQuoted(test::lcmUrl(136));

std::string launchLine(const std::string& extra) {
  return test::starfishBinary() + " launch --config " + test::sourcePath("vehicle/config/starfish-sim.xml") +
         " --lcm-url " + kVehicleUrl + " " + extra;
}

// lcm-logger stamps each event with its receive time, which within one file can step back by as
// much as the receive thread was kept from running: no tolerance holds on a busy machine. So the
// merge is checked exactly: each file's events in the file's order, and each event no later than
// the event the other file had ready beside it (the next one of that file), ties to the vehicle's.
bool mergedInOrder(const std::vector<RecordedEvent>& merged, const LogSet& set, const test::TempDir& dir) {
  for (std::size_t file = 0; file < set.files().size(); ++file) {
    const std::string copy = dir.file("alone.lcm");  // a name of no stem: the file read by itself
    std::filesystem::copy_file(set.files()[file], copy, std::filesystem::copy_options::overwrite_existing);
    std::string error;
    const auto alone = LogSet::open(copy, error);
    std::vector<std::int64_t> own, kept;
    for (RecordedEvent e; alone && alone->next(e);) own.push_back(e.utime);
    for (const RecordedEvent& e : merged)
      if (e.file == file) kept.push_back(e.utime);
    if (!alone || own != kept) return false;
  }
  std::map<std::size_t, const RecordedEvent*> next_of_file;  // walking back: each file's next event
  for (auto e = merged.rbegin(); e != merged.rend(); ++e) {
    for (const auto& [file, next] : next_of_file) {
      if (file == e->file) continue;
      if (next->utime < e->utime || (next->utime == e->utime && next->file < e->file)) return false;
    }
    next_of_file[e->file] = &*e;
  }
  return true;
}

// `text` matched literally in a std::regex.
std::string regexEscaped(const std::string& text) { return std::regex_replace(text, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)"); }

// Whether `count` messages on `channel` of the LCM network `url` come (within test::kEventCap_s).
bool heardOn(const std::string& url, const std::string& channel, int count) {
  lcm::LCM lcm(url);
  int heard = 0;
  lcm.subscribeFunction(channel, +[](const lcm::ReceiveBuffer*, const std::string&, int* n) { ++*n; }, &heard);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(test::kEventCap_s);
  while (heard < count && std::chrono::steady_clock::now() < end) lcm.handleTimeout(50);
  return heard >= count;
}

// The pid of the lcm-logger that launch reports in `errors` once it has started it; -1 if never.
pid_t loggerPid(const std::string& errors) {
  if (!test::waitForText(errors, "lcm-logger (pid ")) return -1;
  std::smatch match;
  const std::string text = test::fileText(errors);
  return std::regex_search(text, match, std::regex("lcm-logger \\(pid ([0-9]+)\\)")) ? std::stoi(match[1]) : -1;
}

}  // namespace

TEST_SUITE("test_network_recorder") {
  TEST_CASE("launch --log STEM and modem --log STEM record the two networks, which the log set reads as one") {
    const test::TempDir dir("recorder");
    const std::string stem = dir.file("runs/flight");  // the folder is created
    const std::string modem_text = dir.file("modem.txt"), launch_text = dir.file("launch.txt");
    // The modem first, on the vehicle's network before the vehicle talks; it runs until launch has
    // ended (SIGTERM then), so neither has to guess how long the other takes to start.
    const auto r = test::runCommand(
        "export STARFISH_STATE_DIR=" + dir.file("state") + "; " + test::starfishBinary() + " -v modem --config " +
        test::sourcePath("vehicle/config/starfish-sim.xml") + " --vehicle-url " + kVehicleUrl + " --mothership-url " + kMothershipUrl +
        " --log " + stem + " >" + modem_text + " 2>&1 & modem=$!; " + test::shellWaitForText(modem_text, "modem: vehicle ") + "; " +
        launchLine("--warp 10 --duration 50 --log " + stem) + " 2>" + launch_text +
        "; code=$?; kill -TERM $modem; wait $modem; modem_code=$?; [ $code = 0 ] || exit $code; exit $modem_code");
    INFO(test::fileText(modem_text) << test::fileText(launch_text));
    REQUIRE(r.exit_code == 0);
    CHECK(test::fileText(modem_text).find("modem: recorded " + stem + "-mothership.lcm") != std::string::npos);
    CHECK(test::fileText(launch_text).find("starfish launch: recorded " + stem + "-vehicle.lcm") != std::string::npos);

    std::string error;
    const auto set = LogSet::open(stem, error);
    REQUIRE_MESSAGE(set, error);
    std::map<std::string, int> counts;
    std::vector<RecordedEvent> merged;
    for (RecordedEvent e; set->next(e);) {
      ++counts[e.channel];
      merged.push_back(std::move(e));
    }
    CHECK(set->error().empty());
    CHECK(mergedInOrder(merged, *set, dir));
    CHECK(counts["NAV_STATE"] > 10);           // the vehicle's network
    CHECK(counts["MOTHERSHIP_SIM_CLOCK"] > 10);  // the mothership's
    CHECK(counts["MOTHERSHIP_MODEM_RX"] >= 1);   // frames the vehicle sent, heard
    CHECK(counts["MODEM_TX"] >= 1);
    const auto check = test::runCommand(test::starfishBinary() + " log check " + stem);
    CHECK(check.exit_code == 0);
  }

  TEST_CASE("launch --log stopped by SIGTERM, or its logger stopped by one from outside, leaves a whole, readable log") {
    const test::TempDir dir("recorder-sigterm");
    const std::string url = test::lcmUrl(175);
    const auto launch = [&](const std::string& stem) {
      return test::startStarfish({"launch", "--config", test::sourcePath("vehicle/config/starfish-sim.xml"), "--lcm-url", url, "--warp",
                                  "4", "--log", dir.file(stem)}, dir.file(stem + ".txt"));
    };
    // SIGTERM to launch, once the vehicle has published: the containers stop, then the logger
    // (SIGINT), which closes on a whole record.
    pid_t pid = launch("launch");
    CHECK(heardOn(url, "SIM_CLOCK", 50));  // 5 s of sim time
    kill(pid, SIGTERM);
    CHECK(test::exitWithin(pid) == 0);
    INFO(test::fileText(dir.file("launch.txt")));
    // SIGTERM to the logger alone: launch stops everything (exit 1); what the logger wrote stays whole.
    pid = launch("logger");
    const pid_t logger = loggerPid(dir.file("logger.txt"));
    REQUIRE(logger > 0);
    CHECK(heardOn(url, "SIM_CLOCK", 50));  // 5 s of sim time
    kill(logger, SIGTERM);
    CHECK(test::exitWithin(pid) == 1);
    INFO(test::fileText(dir.file("logger.txt")));
    for (const std::string stem : {"launch", "logger"}) {
      CAPTURE(stem);
      std::string error;
      const auto set = LogSet::open(dir.file(stem + "-vehicle.lcm"), error);
      REQUIRE_MESSAGE(set, error);
      int nav_states = 0;
      for (RecordedEvent e; set->next(e);) nav_states += e.channel == "NAV_STATE";
      CHECK(set->error() == "");
      CHECK(nav_states > 10);
    }
  }

  TEST_CASE("a log write the logger cannot finish (a file-size limit for a full disk) fails launch, and the log is cut back to whole events") {
    const test::TempDir dir("recorder-full");
    const std::string stem = dir.file("full"), file = stem + "-vehicle.lcm";
    // 200 blocks of 512 bytes (sh's ulimit -f): lcm-logger dies of SIGXFSZ once its file has
    // reached them, as it would stop being able to write; mid-event almost always, and on an
    // event's end now and then (once in five CI runs), when there is nothing to cut.
    constexpr std::uintmax_t kLimitBytes = 200 * 512;
    const auto r = test::runCommand("export STARFISH_STATE_DIR=" + dir.file("state") + "; ulimit -f 200; " +
                                    test::starfishBinary() + " launch --config " + test::sourcePath("vehicle/config/starfish-sim.xml") +
                                    " --lcm-url '" + test::lcmUrl(178) + "' --warp 10 --duration 60 --log " + stem);
    INFO(r.output);
    CHECK(r.exit_code == 1);
    CHECK(std::regex_search(r.output, std::regex("starfish launch: lcm-logger \\(pid [0-9]+\\) recording " + regexEscaped(test::lcmUrl(178)) + " to " +
                                                 file + " killed by signal 25: stopping every container\n")));
    std::smatch cut;
    const std::regex cut_line("starfish launch: " + regexEscaped(file) + " ended on a cut event: cut back to its last whole one \\(([0-9]+) of " +
                              std::to_string(kLimitBytes) + " bytes kept\\)\n");
    const std::uintmax_t size = std::filesystem::file_size(file);
    if (std::regex_search(r.output, cut, cut_line)) CHECK(size == std::stoul(cut[1]));
    else CHECK(size == kLimitBytes);  // it died on an event's end: the file is whole as it is (read below)
    CHECK(size <= kLimitBytes);
    std::string error;
    const auto set = LogSet::open(file, error);
    REQUIRE_MESSAGE(set, error);
    int events = 0;
    for (RecordedEvent e; set->next(e);) ++events;
    CHECK(set->error() == "");
    CHECK(events > 100);
  }

  TEST_CASE("a stem whose file exists is refused (exit 2); a logger that cannot run, or dies, is an error naming it (exit 1)") {
    const test::TempDir dir("recorder");
    const std::string stem = dir.file("taken");
    test::runCommand("touch " + stem + "-vehicle.lcm");
    auto r = test::runCommand(launchLine("--duration 5 --log " + stem));
    CHECK(r.exit_code == 2);
    CHECK(r.output == "starfish launch: --log: " + stem + "-vehicle.lcm exists: give another stem\n");

    r = test::runCommand("PATH=/nonexistent " + launchLine("--duration 5 --log " + dir.file("none")));
    CHECK(r.exit_code == 1);
    CHECK(r.output ==
          "starfish launch: --log: cannot run lcm-logger: No such file or directory (lcm-logger comes with Debian's liblcm-bin)\n");

    // The logger killed under a running launch: launch stops every container and says so.
    const std::string errors = dir.file("launch.txt");
    const pid_t launch = test::startStarfish({"launch", "--config", test::sourcePath("vehicle/config/starfish-sim.xml"), "--lcm-url",
                                              test::lcmUrl(132), "--warp", "4", "--log", dir.file("killed")}, errors);
    const pid_t logger = loggerPid(errors);
    REQUIRE(logger > 0);
    kill(logger, SIGKILL);
    CHECK(test::exitWithin(launch) == 1);
    INFO(test::fileText(errors));
    CHECK(std::regex_search(test::fileText(errors),
                            std::regex("starfish launch: lcm-logger \\(pid [0-9]+\\) recording " + regexEscaped(test::lcmUrl(132)) + " to " +
                                       dir.file("killed") + "-vehicle.lcm killed by signal 9: stopping every container")));
  }
}
