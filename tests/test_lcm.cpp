#include <doctest/doctest.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <starfish/depth_t.hpp>
#include <starfish/imu_t.hpp>
#include <starfish/nav_state_t.hpp>
#include <thread>

#include "common/inbox.hpp"
#include "common/lcm_bus.hpp"
#include "common/log_recorder.hpp"
#include "common/log_set.hpp"
#include "common/message_set.hpp"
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

// Pumps `bus` for `seconds`, draining `inbox` each time (for "nothing more arrives" checks).
void pumpFor(LcmBus& bus, Inbox& inbox, double seconds) {
  pumpUntil(bus, inbox, [] { return false; }, seconds);
}

// Ports of their own, the build's at these offsets: lanes use offset .. offset + 3, so tests keep 10
// apart (offsets 10-100).
std::string urlOn(int offset) { return test::lcmUrl(offset); }

}  // namespace

TEST_SUITE("test_lcm") {
  TEST_CASE("round trip over memq:// in one process") {
    LcmBus bus("memq://");
    Inbox inbox(bus);
    std::vector<double> got;
    inbox.on<depth_t>("DEPTH", [&](const depth_t& d) { got.push_back(d.depth_m); });
    bus.send("DEPTH", depthOf(3.25));
    CHECK(pumpUntil(bus, inbox, [&] { return !got.empty(); }, test::kEventCap_s));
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
    CHECK(pumpUntil(bus, inbox, [&] { return first > 0; }, test::kEventCap_s));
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
    CHECK(pumpUntil(bus, inbox, [&] { return inbox.undecodableCount() > 0; }, test::kEventCap_s));
    CHECK(handled == 0);
  }

  TEST_CASE("round trip over udpm:// between two processes, on a port of its own") {
    const std::string url = urlOn(40);
    const pid_t child = fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      // The other process: answers each DEPTH with ECHO carrying depth + 1, until killed; it
      // drops doctest's signal handlers so being killed is quiet.
      signal(SIGTERM, SIG_DFL);
      LcmBus bus(url);
      Inbox inbox(bus);
      inbox.on<depth_t>("DEPTH", [&](const depth_t& d) { bus.send("ECHO", depthOf(d.depth_m + 1)); });
      for (int i = 0; i < static_cast<int>(test::kEventCap_s * 50); ++i) {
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
    // Until the child answers (it may take a while to start on a busy machine), at most kEventCap_s.
    for (int attempt = 0; attempt < static_cast<int>(test::kEventCap_s * 10) && !answered; ++attempt) {
      bus.send("DEPTH", depthOf(41.0));
      answered = pumpUntil(bus, inbox, [&] { return !echoes.empty(); }, 0.1);
    }
    kill(child, SIGTERM);
    waitpid(child, nullptr, 0);
    REQUIRE(answered);
    CHECK(echoes[0] == 42.0);
  }

  TEST_CASE("the log recorder's buffered events are byte for byte what lcm's own writer writes") {
    const test::TempDir dir("recorder-bytes");
    const std::string ours = dir.file("ours.lcm"), stock = dir.file("stock.lcm");
    {
      LogRecorder recorder(ours);  // writes the message-set header as event 0
      lcm::LogFile reference(stock, "w");  // numbers its events itself, from 0
      const auto stockEvent = [&](const std::string& channel, const AnyMessage& m) {
        const std::vector<std::uint8_t> bytes = m.encode();
        lcm::LogEvent event;
        event.eventnum = recorder.events() - 1;
        event.timestamp = m.utime();
        event.channel = channel;
        event.datalen = static_cast<std::int32_t>(bytes.size());
        event.data = const_cast<std::uint8_t*>(bytes.data());
        reference.writeEvent(&event);
      };
      stockEvent(kLogHeaderChannel, *AnyMessage::of(logHeader(0)));
      for (int i = 0; i < 20000; ++i) {  // past one buffer write-out
        recorder.record("DEPTH", *AnyMessage::of(depthOf(i)));
        stockEvent("DEPTH", *AnyMessage::of(depthOf(i)));
      }
      CHECK(recorder.flush());
    }
    const std::string our_bytes = test::fileText(ours), stock_bytes = test::fileText(stock);
    CHECK(our_bytes.size() == stock_bytes.size());
    CHECK((our_bytes == stock_bytes));
  }

  TEST_CASE("a log write error is reported, naming the file, not swallowed") {
    LogRecorder recorder("/dev/full");
    for (int i = 0; i < 100; ++i) recorder.record("DEPTH", *AnyMessage::of(depthOf(i)));
    CHECK_FALSE(recorder.flush());
    CHECK(recorder.writeError() == "/dev/full: No space left on device");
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
      CHECK(recorder.events() == 3);  // the header, then the two messages
    }
    lcm::LogFile log(path, "r");
    REQUIRE(log.good());
    const lcm::LogEvent* event = log.readNextEvent();
    REQUIRE(event != nullptr);
    CHECK(event->channel == "STARFISH_LOG_HEADER");
    log_header_t header;
    CHECK(header.decode(event->data, 0, event->datalen) >= 0);
    CHECK(header.message_set_version == kMessageSetVersion);
    event = log.readNextEvent();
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
                               " --lcm-url '" + urlOn(10) + "' --duration 0.5");
    CHECK(ok.exit_code == 0);

    const test::TempDir dir("launch");
    const std::string bad_config = dir.file("bad_child.xml");
    std::ofstream bad(bad_config);
    bad << "<vehicle><container name=\"good\" rate_hz=\"2\"><component type=\"Health_Monitor\"/></container>"
           "<container name=\"broken\" rate_hz=\"2\"><component type=\"NoSuchThing\"/></container></vehicle>";
    bad.close();
    // Found before any container starts: the configuration's error, not a container to respawn.
    auto refused = test::runCommand(test::starfishBinary() + " launch --config " + bad_config +
                                    " --lcm-url '" + urlOn(20) + "' --duration 20");
    CHECK(refused.exit_code == 2);
    CHECK(refused.output.rfind(bad_config + ":1: unknown component type 'NoSuchThing' (known: ", 0) == 0);
  }

  TEST_CASE("vehicle and launch refuse an LCM URL that LCM cannot open: one line naming where it came from, exit 2") {
    const test::TempDir dir("bad-url");
    const std::string config = dir.file("bad-url.xml");
    std::ofstream(config) << "<vehicle lcm_url=\"nosuch://x\"><container name=\"a\" rate_hz=\"2\">"
                             "<component type=\"Health_Monitor\"/></container></vehicle>\n";
    for (const std::string command : {"vehicle", "launch"}) {
      CAPTURE(command);
      auto r = test::runCommand(test::starfishBinary() + " " + command + " --config " +
                                test::sourcePath("vehicle/config/starfish.xml") + " --lcm-url nosuch://x --duration 5");
      CHECK(r.exit_code == 2);
      CHECK(r.output == "starfish " + command + ": cannot open LCM at 'nosuch://x': LCM provider \"nosuch\" not found (--lcm-url)\n");
      r = test::runCommand(test::starfishBinary() + " " + command + " --config " + config + " --duration 5");
      CHECK(r.exit_code == 2);
      CHECK(r.output == "starfish " + command + ": cannot open LCM at 'nosuch://x': LCM provider \"nosuch\" not found (the lcm_url of " +
                            config + ")\n");
    }
    const auto modem = test::runCommand(test::starfishBinary() + " modem --config " + test::sourcePath("vehicle/config/starfish-sim.xml") +
                                        " --operator-config " + test::sourcePath("operator/config/mothership.xml") +
                                        " --vehicle-url nosuch://x --duration 1");
    CHECK(modem.exit_code == 2);
    CHECK(modem.output == "starfish modem: cannot open LCM at 'nosuch://x': LCM provider \"nosuch\" not found (--vehicle-url)\n");
  }

  TEST_CASE("a log the disk refuses part of keeps its whole events, readable, and says why") {
    const test::TempDir dir("log-full");
    const std::string path = dir.file("full.lcm");
    constexpr rlim_t kLimit = 300'000;  // bytes: a file-size limit stands in for a full disk
    const pid_t child = fork();
    if (child == 0) {
      signal(SIGXFSZ, SIG_IGN);  // the write fails with EFBIG instead
      const rlimit limit{kLimit, kLimit};
      setrlimit(RLIMIT_FSIZE, &limit);
      LogRecorder recorder(path);
      for (int i = 0; i < 50'000; ++i) recorder.record("DEPTH", *AnyMessage::of(depthOf(i)));  // past one write-out
      const bool flushed = recorder.flush();
      _exit(!flushed && recorder.writeError() == path + ": File too large" ? 0 : 1);
    }
    int status = 0;
    waitpid(child, &status, 0);
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);
    std::string error;
    const auto set = LogSet::open(path, error);
    REQUIRE_MESSAGE(set, error);
    std::size_t events = 0;
    for (RecordedEvent e; set->next(e);) ++events;
    CHECK(set->error() == "");
    CHECK(events > 1000);
    CHECK(std::filesystem::file_size(path) <= kLimit);
  }

  TEST_CASE("a sim --log run ended by SIGTERM leaves a log that ends on a whole event") {
    const test::TempDir dir("log-sigterm");
    const std::string path = dir.file("cut.lcm");
    const auto r = test::runCommand(test::starfishBinary() + " sim " + test::sourcePath("missions/default.xml") +
                                    " --mission 1 --chart " + test::sourcePath("missions/charts/terrain-15m.grid") +
                                    " --warp 100 --log " + path + " >/dev/null 2>&1 & pid=$!; " +
                                    // past the recorder's first write-out (1 MiB), however fast the run goes
                                    "for i in $(seq 1200); do [ $(stat -c %s " + path + " 2>/dev/null || echo 0) -gt 1048576 ] && break; "
                                    "sleep 0.1; done; kill -TERM $pid; wait $pid");
    CHECK(r.exit_code == 1);  // stopped mid-run, not at its end: the mission did not complete
    REQUIRE(std::filesystem::file_size(path) > (1u << 20));  // past the recorder's first write-out
    std::string error;
    const auto set = LogSet::open(path, error);
    REQUIRE_MESSAGE(set, error);
    std::size_t events = 0;
    bool said_stopped = false;  // the run ended as at a limit: its last events are in the log
    const std::string stopped = "stopped by a signal";
    for (RecordedEvent e; set->next(e);) {
      ++events;
      said_stopped |= e.channel == "EVENTS" && std::search(e.data.begin(), e.data.end(), stopped.begin(), stopped.end()) != e.data.end();
    }
    CHECK(set->error() == "");
    CHECK(events > 1000);
    CHECK(said_stopped);
  }

  TEST_CASE("starfish launch forwards SIGTERM to its children") {
    const test::TempDir dir("launch-sigterm");
    const std::string errors = dir.file("launch.txt");
    // SIGTERM once launch has started its containers: its handlers are installed before that line.
    auto result = test::runCommand("( " + test::starfishBinary() + " launch --config " +
                                   test::sourcePath("vehicle/config/starfish.xml") + " --lcm-url '" + urlOn(30) + "' 2>" + errors +
                                   " & pid=$!; " + test::shellWaitForText(errors, " containers on ") +
                                   "; kill -TERM $pid; wait $pid; echo exit=$? )");
    INFO(test::fileText(errors));
    CHECK(result.output.find("exit=0") != std::string::npos);
  }

  TEST_CASE("a publish reaches the inboxes of this process at once, typed, without a dispatch thread") {
    LcmBus bus(urlOn(50));
    Inbox inbox(bus);
    std::vector<double> got;
    inbox.on<depth_t>("DEPTH", [&](const depth_t& d) { got.push_back(d.depth_m); });
    bus.send("DEPTH", depthOf(7.5));
    CHECK(inbox.drain() == 1);  // no handleFor, no start(): delivered inside publish()
    REQUIRE(got.size() == 1);
    CHECK(got[0] == 7.5);
    CHECK(bus.stats().delivered_in_process == 1);
  }

  TEST_CASE("own messages are delivered exactly once: the multicast echo is dropped") {
    LcmBus bus(urlOn(60));
    Inbox inbox(bus);
    std::vector<double> got;
    inbox.on<depth_t>("DEPTH", [&](const depth_t& d) { got.push_back(d.depth_m); });
    for (int i = 0; i < 20; ++i) bus.send("DEPTH", depthOf(i));
    inbox.drain();
    CHECK(got.size() == 20);
    // Every echo comes back over loopback and is recognised.
    const auto echoed = [&] { return bus.stats().lanes[0].echoes_dropped == 20; };
    CHECK(pumpUntil(bus, inbox, echoed, test::kEventCap_s));
    pumpFor(bus, inbox, 0.2);
    CHECK(got.size() == 20);
    CHECK(bus.echoTableSize() == 0);
    // Two identical publishes are two messages, and both echoes are dropped.
    bus.send("DEPTH", depthOf(99));
    bus.send("DEPTH", depthOf(99));
    CHECK(pumpUntil(bus, inbox, [&] { return bus.stats().lanes[0].echoes_dropped == 22; }, test::kEventCap_s));
    pumpFor(bus, inbox, 0.2);
    CHECK(got.size() == 22);
  }

  TEST_CASE("a second LcmBus on the same URL (another process) still receives each message once") {
    const std::string url = urlOn(70);
    LcmBus first(url), second(url);
    Inbox mine(first), theirs(second);
    int in_first = 0, in_second = 0;
    mine.on<depth_t>("DEPTH", [&](const depth_t&) { ++in_first; });
    theirs.on<depth_t>("DEPTH", [&](const depth_t&) { ++in_second; });
    for (int i = 0; i < 20; ++i) first.send("DEPTH", depthOf(i));
    CHECK(pumpUntil(second, theirs, [&] { return in_second == 20; }, test::kEventCap_s));
    CHECK(pumpUntil(first, mine, [&] { return first.stats().lanes[0].echoes_dropped == 20; }, test::kEventCap_s));
    pumpFor(second, theirs, 0.2);
    pumpFor(first, mine, 0.2);
    CHECK(in_first == 20);
    CHECK(in_second == 20);
    CHECK(second.stats().lanes[0].echoes_dropped == 0);
    // And the other way round.
    second.send("DEPTH", depthOf(1));
    CHECK(pumpUntil(first, mine, [&] { return in_first == 21; }, test::kEventCap_s));
    pumpFor(second, theirs, 0.2);
    CHECK(in_second == 21);
  }

  TEST_CASE("the echo table stays bounded when echoes never arrive") {
    LcmBusOptions options;
    options.echo_capacity = 64;
    LcmBus bus(urlOn(80), options);
    Inbox inbox(bus);
    inbox.on<depth_t>("DEPTH", [](const depth_t&) {});
    // Nobody handles the bus, so no echo is ever matched.
    for (int i = 0; i < 1000; ++i) bus.send("DEPTH", depthOf(i));
    CHECK(bus.echoTableSize() == 64);
    CHECK(bus.stats().echoes_expired == 1000 - 64);
    inbox.drain();

    // Entries also expire with time.
    EchoFilter filter(8, std::chrono::milliseconds(100));
    const auto t0 = EchoFilter::Clock::now();
    filter.remember(1, t0);
    filter.remember(2, t0);
    CHECK(filter.consume(2, t0));
    CHECK_FALSE(filter.consume(2, t0));  // one arrival dropped per publish
    CHECK(filter.size() == 2);  // a consumed entry is freed once the older ones before it leave
    CHECK_FALSE(filter.consume(1, t0 + std::chrono::milliseconds(200)));
    CHECK(filter.size() == 0);
    CHECK(filter.expired() == 1);
  }

  TEST_CASE("the echo hash tells channels and payloads apart") {
    const char a[] = "abc", b[] = "abd";
    CHECK(EchoFilter::hashOf("DEPTH", a, 3) == EchoFilter::hashOf("DEPTH", a, 3));
    CHECK(EchoFilter::hashOf("DEPTH", a, 3) != EchoFilter::hashOf("DEPTH", b, 3));
    CHECK(EchoFilter::hashOf("DEPTH", a, 3) != EchoFilter::hashOf("ALTIMETER", a, 3));
  }

  TEST_CASE("lanes: sensor traffic on port + 1, derived from the configured URL") {
    CHECK(laneUrl("udpm://239.255.76.67:7667?ttl=0", 0) == "udpm://239.255.76.67:7667?ttl=0");
    CHECK(laneUrl("udpm://239.255.76.67:7667?ttl=0", 1) == "udpm://239.255.76.67:7668?ttl=0");
    CHECK(laneUrl("udpm://239.255.76.67:7667", 3) == "udpm://239.255.76.67:7670");
    CHECK(laneUrl("udpm://?ttl=0", 2) == "udpm://239.255.76.67:7669?ttl=0");
    CHECK(laneUrl("memq://", 1) == "memq://");
    const LaneOf lanes = stackLanes("SF1_");
    CHECK(lanes("SF1_IMU") == 1);
    CHECK(lanes("SF1_DEPTH") == 1);
    CHECK(lanes("SF1_SIM_TRUTH") == 2);
    CHECK(lanes("SF1_ACTUATORS") == 2);
    CHECK(lanes("SF1_FLS") == 2);
    CHECK(lanes("SF1_SIM_CLOCK") == 3);
    CHECK(lanes("SF1_NAV_STATE") == 0);
    CHECK(lanes("SF1_MISSION_PATH") == 0);
    CHECK(lanes("IMU") == 0);  // another vehicle's prefix: not ours to sort
    CHECK(stackLanes()("DVL") == 1);
  }

  TEST_CASE("a process opens a lane only when it uses one, and hears only the lanes it subscribes to") {
    const std::string url = urlOn(90);
    LcmBusOptions options{.lane_of = stackLanes()};
    LcmBus sensors(url, options), control(url, options), pilot(url, options);
    Inbox control_inbox(control), pilot_inbox(pilot);
    int nav_in_control = 0, imu_in_pilot = 0;
    control_inbox.on<nav_state_t>("NAV_STATE", [&](const nav_state_t&) { ++nav_in_control; });
    pilot_inbox.on<imu_t>("IMU", [&](const imu_t&) { ++imu_in_pilot; });
    CHECK_FALSE(control.stats().lanes[1].open);
    CHECK(pilot.stats().lanes[1].open);
    CHECK_FALSE(sensors.stats().lanes[1].open);
    imu_t imu{};
    imu.utime = 1;
    for (int i = 0; i < 10; ++i) sensors.send("IMU", imu);
    CHECK(sensors.stats().lanes[1].open);
    CHECK(sensors.stats().lanes[1].published == 10);
    nav_state_t nav{};
    sensors.send("NAV_STATE", nav);
    CHECK(pumpUntil(pilot, pilot_inbox, [&] { return imu_in_pilot == 10; }, test::kEventCap_s));
    CHECK(pumpUntil(control, control_inbox, [&] { return nav_in_control == 1; }, test::kEventCap_s));
    pumpFor(control, control_inbox, 0.2);
    // The control process never received a sensor datagram: it has no socket on lane 1.
    CHECK(control.stats().lanes[0].received == 1);
    CHECK_FALSE(control.stats().lanes[1].open);
    CHECK(pilot.stats().lanes[0].received == 0);
  }
}
