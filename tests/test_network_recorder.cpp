#include <doctest/doctest.h>

#include <csignal>
#include <map>
#include <regex>

#include "common/log_set.hpp"
#include "test_support.hpp"

using namespace starfish;

namespace {

// This test's own ports: the vehicle's network (and its lanes, unused) and the mothership's.
constexpr const char* kVehicleUrl = "'udpm://239.255.76.67:7822?ttl=0'";
constexpr const char* kMothershipUrl = "'udpm://239.255.76.67:7826?ttl=0'";

std::string launchLine(const std::string& extra) {
  return test::starfishBinary() + " launch --config " + test::sourcePath("vehicle/config/starfish-sim.xml") +
         " --lcm-url " + kVehicleUrl + " " + extra;
}

}  // namespace

TEST_SUITE("test_network_recorder") {
  TEST_CASE("launch --log STEM and modem --log STEM record the two networks, which the log set reads as one") {
    const test::TempDir dir("recorder");
    const std::string stem = dir.file("runs/flight");  // the folder is created
    const auto r = test::runCommand(
        "export STARFISH_STATE_DIR=" + dir.file("state") + "; { " + launchLine("--warp 10 --duration 50 --log " + stem) +
        " 2>" + dir.file("launch.txt") + " & }; " + test::starfishBinary() + " modem --config " +
        test::sourcePath("vehicle/config/starfish-sim.xml") + " --vehicle-url " + kVehicleUrl + " --mothership-url " +
        kMothershipUrl + " --duration 40 --log " + stem + "; code=$?; wait $! && exit $code");
    INFO(r.output << test::fileText(dir.file("launch.txt")));
    REQUIRE(r.exit_code == 0);
    CHECK(r.output.find("modem: recorded " + stem + "-mothership.lcm") != std::string::npos);
    CHECK(test::fileText(dir.file("launch.txt")).find("starfish launch: recorded " + stem + "-vehicle.lcm") != std::string::npos);

    std::string error;
    const auto set = LogSet::open(stem, error);
    REQUIRE_MESSAGE(set, error);
    std::map<std::string, int> counts;
    std::int64_t last = 0;
    bool ordered = true;
    // lcm-logger stamps each event with its receive time, which within one file can step back a few
    // milliseconds (LCM's receive thread): the merge keeps each file's order and interleaves by time.
    for (RecordedEvent e; set->next(e);) {
      ++counts[e.channel];
      ordered = ordered && e.utime >= last - 20'000;
      last = std::max(last, e.utime);
    }
    CHECK(set->error().empty());
    CHECK(ordered);
    CHECK(counts["NAV_STATE"] > 10);           // the vehicle's network
    CHECK(counts["MOTHERSHIP_SIM_CLOCK"] > 10);  // the mothership's
    CHECK(counts["MOTHERSHIP_MODEM_RX"] >= 1);   // frames the vehicle sent, heard
    CHECK(counts["MODEM_TX"] >= 1);
    const auto check = test::runCommand(test::starfishBinary() + " log check " + stem);
    CHECK(check.exit_code == 0);
  }

  TEST_CASE("launch --log stopped by SIGTERM, or its logger stopped by one from outside, leaves a whole, readable log") {
    const test::TempDir dir("recorder-sigterm");
    const std::string url = "'udpm://239.255.76.67:7865?ttl=0'";
    const std::string line = test::starfishBinary() + " launch --config " + test::sourcePath("vehicle/config/starfish-sim.xml") +
                             " --lcm-url " + url + " --warp 4 --log ";
    const std::string errors = dir.file("launch.txt");
    // SIGTERM to launch: the containers stop, then the logger (SIGINT), which closes on a whole record.
    auto r = test::runCommand("export STARFISH_STATE_DIR=" + dir.file("state") + "; " + line + dir.file("launch") + " 2>" + errors +
                              " & pid=$!; sleep 6; kill -TERM $pid; wait $pid");
    INFO(test::fileText(errors));
    CHECK(r.exit_code == 0);
    // SIGTERM to the logger alone: launch stops everything (exit 1); what the logger wrote stays whole.
    r = test::runCommand("export STARFISH_STATE_DIR=" + dir.file("state") + "; " + line + dir.file("logger") + " 2>" + errors +
                         " & for i in $(seq 100); do pid=$(sed -n 's/.*lcm-logger (pid \\([0-9]*\\)).*/\\1/p' " + errors +
                         " | head -1); [ -n \"$pid\" ] && break; sleep 0.1; done; sleep 5; kill -TERM $pid; wait $!");
    CHECK(r.exit_code == 1);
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
    // 200 blocks: lcm-logger dies of SIGXFSZ mid-event, as it would stop being able to write.
    const auto r = test::runCommand("export STARFISH_STATE_DIR=" + dir.file("state") + "; ulimit -f 200; " +
                                    test::starfishBinary() + " launch --config " + test::sourcePath("vehicle/config/starfish-sim.xml") +
                                    " --lcm-url 'udpm://239.255.76.67:7868?ttl=0' --warp 10 --duration 60 --log " + stem);
    INFO(r.output);
    CHECK(r.exit_code == 1);
    CHECK(std::regex_search(r.output, std::regex("starfish launch: lcm-logger \\(pid [0-9]+\\) recording udpm://239.255.76.67:7868\\?ttl=0 to " +
                                                 file + " killed by signal 25: stopping every container\n")));
    CHECK(std::regex_search(r.output, std::regex("starfish launch: " + file +
                                                 " ended on a cut event: cut back to its last whole one \\([0-9]+ of [0-9]+ bytes kept\\)\n")));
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
    r = test::runCommand("export STARFISH_STATE_DIR=" + dir.file("state") + "; " + launchLine("--warp 4 --duration 120 --log " +
                         dir.file("killed")) + " 2>" + errors + " & for i in $(seq 100); do "
                         "pid=$(sed -n 's/.*lcm-logger (pid \\([0-9]*\\)).*/\\1/p' " + errors + " | head -1); "
                         "[ -n \"$pid\" ] && break; sleep 0.1; done; sleep 1; kill -9 $pid; wait $!");
    INFO(test::fileText(errors));
    CHECK(r.exit_code == 1);
    CHECK(std::regex_search(test::fileText(errors),
                            std::regex("starfish launch: lcm-logger \\(pid [0-9]+\\) recording udpm://239.255.76.67:7822\\?ttl=0 to " +
                                       dir.file("killed") + "-vehicle.lcm killed by signal 9: stopping every container")));
  }
}
