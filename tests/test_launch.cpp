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


}  // namespace

TEST_SUITE("test_launch") {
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
