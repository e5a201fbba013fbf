#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <starfish/depth_t.hpp>
#include <thread>

#include "common/inbox.hpp"
#include "common/lcm_bus.hpp"
#include "common/log_recorder.hpp"
#include "test_support.hpp"

#include <lcm/lcm-cpp.hpp>

using namespace starfish;

namespace {

depth_t depthOf(double metres) {
  depth_t d{};
  d.utime = 1234;
  d.depth_m = metres;
  d.valid = true;
  return d;
}

// Waits up to `seconds` for the inbox to deliver at least one message.
bool pumpUntil(LcmBus& bus, Inbox& inbox, const std::function<bool()>& done, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    bus.handleFor(20);
    inbox.drain();
    if (done()) return true;
  }
  return false;
}

}  // namespace

TEST_SUITE("test_lcm") {
  TEST_CASE("round trip over memq:// in one process") {
    LcmBus bus("memq://");
    Inbox inbox(bus);
    std::vector<double> got;
    inbox.on<depth_t>("DEPTH", [&](const depth_t& d) { got.push_back(d.depth_m); });
    bus.send("DEPTH", depthOf(3.25));
    CHECK(pumpUntil(bus, inbox, [&] { return !got.empty(); }, 2.0));
    REQUIRE(got.size() == 1);
    CHECK(got[0] == 3.25);
  }

  TEST_CASE("two handlers on one channel of one inbox each see a message once") {
    LcmBus bus("memq://");
    Inbox inbox(bus);
    int first = 0, second = 0;
    inbox.on<depth_t>("DEPTH", [&](const depth_t&) { ++first; });
    inbox.on<depth_t>("DEPTH", [&](const depth_t&) { ++second; });
    bus.send("DEPTH", depthOf(1));
    CHECK(pumpUntil(bus, inbox, [&] { return first > 0; }, 2.0));
    bus.handleFor(50);
    inbox.drain();
    CHECK(first == 1);
    CHECK(second == 1);
  }

  TEST_CASE("an LCM packet that is not the expected type is dropped, not misread") {
    LcmBus bus("memq://");
    Inbox inbox(bus);
    int handled = 0;
    inbox.on<depth_t>("DEPTH", [&](const depth_t&) { ++handled; });
    const char garbage[] = "not an LCM message at all";
    bus.publish("DEPTH", AnyMessage::fromBytes(garbage, sizeof garbage, 0));
    CHECK(pumpUntil(bus, inbox, [&] { return inbox.undecodableCount() > 0; }, 2.0));
    CHECK(handled == 0);
  }

  TEST_CASE("round trip over udpm:// between two processes, on a port of its own") {
    const std::string url = "udpm://239.255.76.67:7691?ttl=0";
    const pid_t child = fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      // The other process: answers each DEPTH with ECHO carrying depth + 1, until killed; it
      // drops doctest's signal handlers so being killed is quiet.
      signal(SIGTERM, SIG_DFL);
      LcmBus bus(url);
      Inbox inbox(bus);
      inbox.on<depth_t>("DEPTH", [&](const depth_t& d) { bus.send("ECHO", depthOf(d.depth_m + 1)); });
      for (int i = 0; i < 500; ++i) {
        bus.handleFor(20);
        inbox.drain();
      }
      _exit(0);
    }
    LcmBus bus(url);
    Inbox inbox(bus);
    std::vector<double> echoes;
    inbox.on<depth_t>("ECHO", [&](const depth_t& d) { echoes.push_back(d.depth_m); });
    bool answered = false;
    for (int attempt = 0; attempt < 50 && !answered; ++attempt) {
      bus.send("DEPTH", depthOf(41.0));
      answered = pumpUntil(bus, inbox, [&] { return !echoes.empty(); }, 0.1);
    }
    kill(child, SIGTERM);
    waitpid(child, nullptr, 0);
    REQUIRE(answered);
    CHECK(echoes[0] == 42.0);
  }

  TEST_CASE("the log recorder writes a log that lcm::LogFile reads back") {
    const test::TempDir dir("recorder");
    const std::string path = dir.file("recorder.lcm");
    {
      LogRecorder recorder(path);
      InMemoryBus bus;
      bus.addTap([&](const std::string& channel, const AnyMessage& m) { recorder.record(channel, m); });
      bus.send("DEPTH", depthOf(5));
      bus.send("DEPTH", depthOf(6));
      CHECK(recorder.events() == 2);
    }
    lcm::LogFile log(path, "r");
    REQUIRE(log.good());
    const lcm::LogEvent* event = log.readNextEvent();
    REQUIRE(event != nullptr);
    CHECK(event->channel == "DEPTH");
    CHECK(event->timestamp == 1234);
    depth_t d{};
    CHECK(d.decode(event->data, 0, event->datalen) >= 0);
    CHECK(d.depth_m == 5);
    CHECK(log.readNextEvent() != nullptr);
    CHECK(log.readNextEvent() == nullptr);
  }

  TEST_CASE("a bad LCM URL is an error naming it") {
    CHECK_THROWS_WITH_AS(LcmBus("nosuch://x"), "cannot open LCM at 'nosuch://x'", std::runtime_error);
  }

  TEST_CASE("starfish launch runs each container as a process and stops them cleanly") {
    auto ok = test::runCommand(test::starfishBinary() + " launch --config " + test::sourcePath("vehicle/config/starfish.xml") +
                               " --lcm-url 'udpm://239.255.76.67:7692?ttl=0' --duration 0.5");
    CHECK(ok.exit_code == 0);

    const test::TempDir dir("launch");
    const std::string bad_config = dir.file("bad_child.xml");
    std::ofstream bad(bad_config);
    bad << "<vehicle><container name=\"good\" rate_hz=\"2\"><component type=\"Health_Monitor\"/></container>"
           "<container name=\"broken\" rate_hz=\"2\"><component type=\"NoSuchThing\"/></container></vehicle>";
    bad.close();
    auto died = test::runCommand(test::starfishBinary() + " launch --config " + bad_config +
                                 " --lcm-url 'udpm://239.255.76.67:7693?ttl=0' --duration 20");
    CHECK(died.exit_code == 1);
    CHECK(died.output.find("container broken exited with status 2") != std::string::npos);
  }

  TEST_CASE("starfish launch forwards SIGTERM to its children") {
    auto result = test::runCommand("( " + test::starfishBinary() + " launch --config " +
                                   test::sourcePath("vehicle/config/starfish.xml") +
                                   " --lcm-url 'udpm://239.255.76.67:7694?ttl=0' & pid=$!; sleep 1; kill -TERM $pid; wait $pid; echo exit=$? )");
    CHECK(result.output.find("exit=0") != std::string::npos);
  }
}
