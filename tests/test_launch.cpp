// `starfish launch`: one process per container, and RESTART of a component restarts its process.
#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <optional>
#include <lcm/lcm-cpp.hpp>
#include <sstream>
#include <thread>
#include <vector>

#include "common/channels.hpp"
#include "common/state_machine.hpp"
#include "common/time.hpp"
#include "test_support.hpp"

using namespace starfish;

namespace {

const std::string kUrl = test::lcmUrl(110);  // this test's own port

// Watches the bus of a launched vehicle from the test's side.
struct Watcher {
  lcm::LCM lcm{kUrl};
  TimeUs sim_time = 0;
  std::vector<std::int8_t> navigator_states;
  std::int64_t last_sequence = -1;
  bool new_process = false;  // a status whose sequence started again from 0
  Watcher() {
    lcm.subscribeFunction<sim_clock_t, Watcher*>(
        "SIM_CLOCK", [](const lcm::ReceiveBuffer*, const std::string&, const sim_clock_t* m, Watcher* w) {
          w->sim_time = m->utime;
        }, this);
    lcm.subscribeFunction<component_status_t, Watcher*>(
        "C2_STATUS_NAVIGATOR", [](const lcm::ReceiveBuffer*, const std::string&, const component_status_t* m, Watcher* w) {
          if (w->navigator_states.empty() || w->navigator_states.back() != m->state) w->navigator_states.push_back(m->state);
          if (m->sequence < w->last_sequence) w->new_process = true;
          w->last_sequence = m->sequence;
        }, this);
  }
  // Handles traffic until `done` or the wall-time limit.
  bool until(const std::function<bool()>& done, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      lcm.handleTimeout(50);
      if (done()) return true;
    }
    return false;
  }
  void order(Event event) {
    component_command_t c{};
    c.utime = sim_time;
    c.target = "Navigator";
    c.source = "test";
    c.event = static_cast<std::int8_t>(event);
    c.reason = "test_launch";
    lcm.publish("C2_COMMAND_NAVIGATOR", &c);
  }
};


// `starfish launch` of the simulated vehicle on `url` in a child process, its stderr to `errors`.
// Each test ends it itself; the --duration (1000 s of wall time at warp 4) only backs that up.
pid_t startLaunch(const std::string& url, const std::string& errors, const std::vector<std::string>& extra) {
  std::vector<std::string> args{"launch", "--config", test::sourcePath("vehicle/config/starfish-sim.xml"), "--warp", "4",
                                "--lcm-url", url, "--duration", "4000"};
  args.insert(args.end(), extra.begin(), extra.end());
  return test::startStarfish(args, errors);
}

// Waits until the container process `pid` has said it runs: its stop handlers are installed then.
bool running(const std::string& errors, pid_t pid) {
  return test::waitForText(errors, "starfish container: one container as pid " + std::to_string(pid) + " on ");
}

// The pid launch last reported for `container` ("... started, pid N" or "..., pid N"), once it has.
pid_t reportedPid(const std::string& errors, const std::string& container, std::size_t nth, double seconds = test::kEventCap_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    std::istringstream log(test::fileText(errors));
    std::vector<pid_t> pids;
    for (std::string line; std::getline(log, line);)
      if (line.starts_with("starfish launch: container " + container + " ") && line.find(", pid ") != std::string::npos)
        pids.push_back(static_cast<pid_t>(std::stol(line.substr(line.rfind(", pid ") + 6))));
      else if (line.starts_with("starfish launch: container " + container + " started, pid "))
        pids.push_back(static_cast<pid_t>(std::stol(line.substr(line.rfind("pid ") + 4))));
    if (pids.size() > nth) return pids[nth];
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return -1;
}

// Whether `pid` has ended (within `seconds`): no such process, or a zombie that nobody reaps (an
// orphan's new parent, PID 1 of a container, may not).
bool gone(pid_t pid, double seconds = test::kEventCap_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    const std::string stat = test::fileText("/proc/" + std::to_string(pid) + "/stat");
    const auto state = stat.rfind(") ");  // after the command's name, which may hold spaces
    if (kill(pid, 0) != 0 || (state != std::string::npos && stat.compare(state + 2, 1, "Z") == 0)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

}  // namespace

TEST_SUITE("test_launch") {
  TEST_CASE("launch respawns a container killed with SIGKILL, within its budget; over it, stops everything and exits 1") {
    const test::TempDir dir("launch-respawn");
    const std::string errors = dir.file("launch.err");
    const pid_t launch = startLaunch(test::lcmUrl(111), errors, {"--respawn-limit", "1"});
    REQUIRE(launch > 0);
    const pid_t first = reportedPid(errors, "pilot", 0);
    REQUIRE(first > 0);
    kill(first, SIGKILL);
    const pid_t second = reportedPid(errors, "pilot", 1);
    REQUIRE(second > 0);
    CHECK(second != first);
    kill(second, SIGKILL);
    CHECK(test::exitWithin(launch) == 1);
    const std::string log = test::fileText(errors);
    INFO(log);
    CHECK(log.find("starfish launch: container pilot (pid " + std::to_string(first) +
                   ") killed by signal 9: respawned (1 of 1 in 60 s), pid " + std::to_string(second)) != std::string::npos);
    CHECK(log.find("starfish launch: container pilot (pid " + std::to_string(second) +
                   ") killed by signal 9, its respawn budget (1 in 60 s) spent: stopping every container") != std::string::npos);
  }

  TEST_CASE("a container stopped by SIGTERM from outside is respawned too; launch killed with SIGKILL takes its containers with it") {
    const test::TempDir dir("launch-orphans");
    const std::string errors = dir.file("launch.err");
    const pid_t launch = startLaunch(test::lcmUrl(112), errors, {});
    REQUIRE(launch > 0);
    const pid_t health = reportedPid(errors, "health", 0);
    REQUIRE(health > 0);
    REQUIRE(running(errors, health));
    kill(health, SIGTERM);  // from outside: it stops cleanly, but nobody asked launch
    const pid_t respawned = reportedPid(errors, "health", 1);
    CHECK(respawned > 0);
    const pid_t pilot = reportedPid(errors, "pilot", 0);
    REQUIRE(pilot > 0);
    kill(launch, SIGKILL);
    CHECK(test::exitWithin(launch) == 128 + SIGKILL);
    // PR_SET_PDEATHSIG: the kernel sends each container SIGTERM, on which it stops.
    CHECK(gone(pilot));
    if (respawned > 0) CHECK(gone(respawned));
    INFO(test::fileText(errors));
    CHECK(test::fileText(errors).find("starfish launch: container health (pid " + std::to_string(health) +
                                      ") exited with status 143: respawned (1 of 3 in 60 s)") != std::string::npos);
  }


  TEST_CASE("a container that ends when launch did not ask, over its budget, is reported with its pid and stops launch (exit 1)") {
    const test::TempDir dir("launch-unasked");
    const std::string errors = dir.file("launch.err");
    const pid_t launch = startLaunch(test::lcmUrl(170), errors, {"--respawn-limit", "0"});
    REQUIRE(launch > 0);
    const pid_t health = reportedPid(errors, "health", 0);
    REQUIRE(health > 0);
    REQUIRE(running(errors, health));
    kill(health, SIGTERM);  // from outside: it stops cleanly (exit 143), but nobody asked launch
    CHECK(test::exitWithin(launch) == 1);
    const std::string log = test::fileText(errors);
    INFO(log);
    CHECK(log.find("starfish launch: container health (pid " + std::to_string(health) +
                   ") exited with status 143, its respawn budget (0 in 60 s) spent: stopping every container\n") != std::string::npos);
  }

  TEST_CASE("vehicle and launch say what they started and every component's state change without -v") {
    const test::TempDir dir("started");
    const std::string vehicle_errors = dir.file("vehicle.err"), launch_errors = dir.file("launch.err");
    const std::string config = test::sourcePath("vehicle/config/starfish-sim.xml");
    const pid_t vehicle = test::startStarfish({"vehicle", "--config", config, "--warp", "4", "--duration", "8", "--lcm-url",
                                         test::lcmUrl(173)}, vehicle_errors);
    REQUIRE(vehicle > 0);
    CHECK(test::exitWithin(vehicle) == 0);
    const std::string from_vehicle = test::fileText(vehicle_errors);
    INFO(from_vehicle);
    CHECK(from_vehicle.find("info starfish vehicle: container sim (Simulator) at 50 Hz, driving the clock\n") != std::string::npos);
    CHECK(from_vehicle.find("info starfish vehicle: container pilot (Navigator, Path_Executor) at 10 Hz\n") != std::string::npos);
    CHECK(from_vehicle.find("info starfish vehicle: 9 containers as pid " + std::to_string(vehicle) +
                            " on " + test::lcmUrl(173) + ", the simulator's time\n") != std::string::npos);
    CHECK(from_vehicle.find("Navigator: INIT -> STANDBY on INITIALISED") != std::string::npos);

    const pid_t launch = test::startStarfish({"launch", "--config", config, "--warp", "4", "--duration", "8", "--lcm-url",
                                        test::lcmUrl(174)}, launch_errors);
    REQUIRE(launch > 0);
    const pid_t pilot = reportedPid(launch_errors, "pilot", 0);
    CHECK(test::exitWithin(launch) == 0);
    const std::string from_launch = test::fileText(launch_errors);
    INFO(from_launch);
    CHECK(from_launch.find("starfish launch: container pilot started, pid " + std::to_string(pilot) +
                           ": pilot (Navigator, Path_Executor) at 10 Hz\n") != std::string::npos);
    CHECK(from_launch.find("starfish launch: 9 containers on " + test::lcmUrl(174) + " (launch pid " + std::to_string(launch) +
                           ")\n") != std::string::npos);
    CHECK(from_launch.find("Navigator: INIT -> STANDBY on INITIALISED") != std::string::npos);
    CHECK(from_launch.find("starfish launch: container pilot (pid " + std::to_string(pilot) + ") ran its --duration\n") !=
          std::string::npos);
  }

  TEST_CASE("a second clock driver on one network hears the first's named SIM_CLOCK and stops (exit 1)") {
    const test::TempDir dir("two-clocks");
    const std::string url = test::lcmUrl(171);
    const std::vector<std::string> args{"vehicle", "--config", test::sourcePath("vehicle/config/starfish-sim.xml"), "--warp", "4",
                                        "--duration", "400", "--lcm-url", url};
    const std::string first_log = dir.file("first.err"), second_log = dir.file("second.err");
    const pid_t first = test::startStarfish(args, first_log);
    REQUIRE(first > 0);
    REQUIRE(test::waitForText(first_log, "Simulator: INIT -> STANDBY"));
    const pid_t second = test::startStarfish(args, second_log);
    REQUIRE(second > 0);
    const auto second_exit = test::exitWithin(second);
    kill(first, SIGTERM);  // when it runs on: a vehicle stopped by SIGTERM exits 0
    const auto first_exit = test::exitWithin(first);
    char host[256] = {};
    gethostname(host, sizeof host - 1);
    const auto heard = [&](const std::string& log, pid_t other) {
      return test::fileText(log).find("starfish vehicle: SIM_CLOCK on " + url + " also comes from '" + host + " pid " +
                                      std::to_string(other) + "', another clock source: two vehicles on one network share every "
                                      "channel (give each its own --lcm-url or channel_prefix); stopped\n") != std::string::npos;
    };
    INFO(test::fileText(second_log));
    CHECK(heard(second_log, first));
    CHECK(second_exit == 1);
    // The second listened before it ticked: the first never heard it and ran on until SIGTERM.
    INFO(test::fileText(first_log));
    CHECK(first_exit == 0);
    CHECK_FALSE(heard(first_log, second));
  }

  TEST_CASE("vehicle --clock sim with no clock source says it waits, and ends at --duration in wall time (exit 1)") {
    const test::TempDir dir("no-clock");
    const std::string errors = dir.file("vehicle.err");
    const std::string url = test::lcmUrl(172);
    const auto started = std::chrono::steady_clock::now();
    const pid_t vehicle = test::startStarfish({"vehicle", "--config", test::sourcePath("vehicle/config/starfish.xml"), "--clock", "sim",
                                         "--duration", "4", "--lcm-url", url}, errors);
    REQUIRE(vehicle > 0);
    CHECK(test::exitWithin(vehicle) == 1);
    CHECK(std::chrono::steady_clock::now() - started >= std::chrono::seconds(4));
    const std::string log = test::fileText(errors);
    INFO(log);
    CHECK(log.find("warning starfish vehicle: waiting for SIM_CLOCK on " + url +
                   ": no simulator is driving the clock (--duration counts in wall time until it comes)\n") != std::string::npos);
    CHECK(log.find("starfish vehicle: no SIM_CLOCK came on " + url + " in the 4 s of --duration (wall time): nothing ran\n") !=
          std::string::npos);
  }

  TEST_CASE("RESTART of a component under starfish launch restarts its container's process") {
    const test::TempDir dir("launch");
    const std::string errors = dir.file("launch.err");
    Watcher watcher;
    REQUIRE(watcher.lcm.good());
    const pid_t launch = startLaunch(kUrl, errors, {});
    REQUIRE(launch > 0);
    const auto standby = static_cast<std::int8_t>(State::Standby);
    const bool ready = watcher.until([&] { return !watcher.navigator_states.empty() && watcher.navigator_states.back() == standby; }, test::kEventCap_s);
    CHECK(ready);
    if (ready) {
      watcher.navigator_states.clear();
      watcher.order(Event::Stop);
      const bool stopped = watcher.until([&] {
        return !watcher.navigator_states.empty() && watcher.navigator_states.back() == static_cast<std::int8_t>(State::Stop);
      }, test::kEventCap_s);
      CHECK(stopped);
      watcher.order(Event::Restart);
      // A new process's Navigator: its status sequence starts again, and it reaches STANDBY.
      const bool back = watcher.until([&] {
        return watcher.new_process && watcher.navigator_states.back() == standby;
      }, test::kEventCap_s);
      std::string states;
      for (auto st : watcher.navigator_states) states += std::string(nameOf(static_cast<State>(st))) + " ";
      INFO("Navigator states: " << states);
      CHECK(back);
    }
    kill(launch, SIGTERM);
    CHECK(test::exitWithin(launch) == 0);
    const std::string log = test::fileText(errors);
    INFO(log);
    CHECK(log.find("starfish launch: container pilot restarts (RESTART of one of its components)") != std::string::npos);
  }
}
