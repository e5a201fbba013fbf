// `starfish launch`: one process per container, and RESTART of a component restarts its process.
#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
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

constexpr const char* kUrl = "udpm://239.255.76.67:7800?ttl=0";  // this test's own port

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
pid_t startLaunch(const std::string& url, const std::string& errors, const std::vector<std::string>& extra) {
  const pid_t launch = fork();
  if (launch == 0) {
    const std::string config = test::sourcePath("vehicle/config/starfish-sim.xml");
    freopen(errors.c_str(), "w", stderr);
    freopen("/dev/null", "w", stdout);
    std::vector<std::string> args{"starfish", "launch", "--config", config, "--warp", "4", "--lcm-url", url, "--duration", "120"};
    args.insert(args.end(), extra.begin(), extra.end());
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(test::starfishBinary().c_str(), argv.data());
    _exit(127);
  }
  return launch;
}

// The pid launch last reported for `container` ("... started, pid N" or "..., pid N"), once it has.
pid_t reportedPid(const std::string& errors, const std::string& container, std::size_t nth, double seconds) {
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

bool gone(pid_t pid, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (kill(pid, 0) != 0) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

}  // namespace

TEST_SUITE("test_launch") {
  TEST_CASE("launch respawns a container killed with SIGKILL, within its budget; over it, stops everything and exits 1") {
    const test::TempDir dir("launch-respawn");
    const std::string errors = dir.file("launch.err");
    const pid_t launch = startLaunch("udpm://239.255.76.67:7801?ttl=0", errors, {"--respawn-limit", "1"});
    REQUIRE(launch > 0);
    const pid_t first = reportedPid(errors, "pilot", 0, 20);
    REQUIRE(first > 0);
    kill(first, SIGKILL);
    const pid_t second = reportedPid(errors, "pilot", 1, 20);
    REQUIRE(second > 0);
    CHECK(second != first);
    kill(second, SIGKILL);
    int status = 0;
    waitpid(launch, &status, 0);
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 1);
    const std::string log = test::fileText(errors);
    INFO(log);
    CHECK(log.find("starfish launch: container pilot (pid " + std::to_string(first) +
                   ") killed by signal 9: respawned (1 of 1 in 60 s), pid " + std::to_string(second)) != std::string::npos);
    CHECK(log.find("starfish launch: container pilot killed by signal 9, its respawn budget (1 in 60 s) spent: stopping every container") !=
          std::string::npos);
  }

  TEST_CASE("a container stopped by SIGTERM from outside is respawned too; launch killed with SIGKILL takes its containers with it") {
    const test::TempDir dir("launch-orphans");
    const std::string errors = dir.file("launch.err");
    const pid_t launch = startLaunch("udpm://239.255.76.67:7802?ttl=0", errors, {});
    REQUIRE(launch > 0);
    const pid_t health = reportedPid(errors, "health", 0, 20);
    REQUIRE(health > 0);
    std::this_thread::sleep_for(std::chrono::seconds(3));  // running, its own stop handler installed
    kill(health, SIGTERM);  // from outside: it stops cleanly, but nobody asked launch
    const pid_t respawned = reportedPid(errors, "health", 1, 20);
    CHECK(respawned > 0);
    const pid_t pilot = reportedPid(errors, "pilot", 0, 5);
    REQUIRE(pilot > 0);
    kill(launch, SIGKILL);
    int status = 0;
    waitpid(launch, &status, 0);
    CHECK(gone(pilot, 5));
    if (respawned > 0) CHECK(gone(respawned, 5));
    INFO(test::fileText(errors));
    CHECK(test::fileText(errors).find("starfish launch: container health (pid " + std::to_string(health) +
                                      ") exited with status 143: respawned (1 of 3 in 60 s)") != std::string::npos);
  }


  TEST_CASE("RESTART of a component under starfish launch restarts its container's process") {
    const test::TempDir dir("launch");
    const std::string errors = dir.file("launch.err");
    Watcher watcher;
    REQUIRE(watcher.lcm.good());
    const pid_t launch = fork();
    if (launch == 0) {
      const std::string config = test::sourcePath("vehicle/config/starfish-sim.xml");
      freopen(errors.c_str(), "w", stderr);
      freopen("/dev/null", "w", stdout);
      execl(test::starfishBinary().c_str(), "starfish", "launch", "--config", config.c_str(), "--warp", "4",
            "--lcm-url", kUrl, "--duration", "120", static_cast<char*>(nullptr));
      _exit(127);
    }
    REQUIRE(launch > 0);
    const auto standby = static_cast<std::int8_t>(State::Standby);
    const bool ready = watcher.until([&] { return !watcher.navigator_states.empty() && watcher.navigator_states.back() == standby; }, 20);
    CHECK(ready);
    if (ready) {
      watcher.navigator_states.clear();
      watcher.order(Event::Stop);
      const bool stopped = watcher.until([&] {
        return !watcher.navigator_states.empty() && watcher.navigator_states.back() == static_cast<std::int8_t>(State::Stop);
      }, 5);
      CHECK(stopped);
      watcher.order(Event::Restart);
      // A new process's Navigator: its status sequence starts again, and it reaches STANDBY.
      const bool back = watcher.until([&] {
        return watcher.new_process && watcher.navigator_states.back() == standby;
      }, 20);
      std::string states;
      for (auto st : watcher.navigator_states) states += std::string(nameOf(static_cast<State>(st))) + " ";
      INFO("Navigator states: " << states);
      CHECK(back);
    }
    kill(launch, SIGTERM);
    int status = 0;
    waitpid(launch, &status, 0);
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);
    const std::string log = test::fileText(errors);
    INFO(log);
    CHECK(log.find("starfish launch: container pilot restarts (RESTART of one of its components)") != std::string::npos);
  }
}
