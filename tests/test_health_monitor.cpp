#include <doctest/doctest.h>

#include <cmath>

#include <starfish/health_report_t.hpp>
#include <starfish/leak_t.hpp>
#include <starfish/depth_t.hpp>

#include "common/component_registry.hpp"
#include "common/request_reply.hpp"
#include "test_support.hpp"
#include "vehicle/components.hpp"
#include "vehicle/health_monitor/depth_cross_check.hpp"
#include "vehicle/health_monitor/health_monitor.hpp"

using namespace starfish;

TEST_SUITE("test_health_monitor") {
  const health_record_t* find(const std::vector<health_record_t>& records, const std::string& device) {
    for (const auto& r : records)
      if (r.device == device) return &r;
    return nullptr;
  }

  TEST_CASE("the STARFISH devices are expected with their severities, NO_DATA until they report") {
    HealthMonitor monitor({});
    monitor.watchFrom(kMicrosPerSecond);
    const auto just_started = monitor.records(4 * kMicrosPerSecond), records = monitor.records(4'000'001);
    for (const char* device : {"depth", "attitude", "imu", "battery", "fls", "thruster", "rudder", "elevator"}) {
      CAPTURE(device);
      const auto* r = find(records, device);
      REQUIRE(r != nullptr);
      CHECK(r->health == +health_record_t::NO_DATA);
      CHECK(r->severity == +health_record_t::ABORT);
      // Within the 3 s device timeout of the monitor's start, not heard from yet is no failure.
      CHECK(find(just_started, device)->health == +health_record_t::NO_DATA);
      CHECK(find(just_started, device)->severity == +health_record_t::INFO);
    }
    for (const char* device : {"altimeter", "dvl", "gps"}) {
      CAPTURE(device);
      const auto* r = find(records, device);
      REQUIRE(r != nullptr);
      CHECK(r->severity == +health_record_t::INFO);
    }
    CHECK(records.size() == 11);
  }

  TEST_CASE("a sensor is healthy while valid, FAILED when not, NO_DATA once silent for the timeout") {
    HealthMonitor::Thresholds t;
    t.device_timeout = 2 * kMicrosPerSecond;
    HealthMonitor monitor(t);
    monitor.onSensor("depth", kMicrosPerSecond, true);
    CHECK(find(monitor.records(2 * kMicrosPerSecond), "depth")->health == +health_record_t::HEALTHY);
    CHECK(find(monitor.records(3 * kMicrosPerSecond), "depth")->health == +health_record_t::HEALTHY);
    const auto* silent = find(monitor.records(3 * kMicrosPerSecond + 1), "depth");
    CHECK(silent->health == +health_record_t::NO_DATA);
    CHECK(silent->severity == +health_record_t::ABORT);
    monitor.onSensor("depth", 5 * kMicrosPerSecond, false);
    const auto* failed = find(monitor.records(5 * kMicrosPerSecond), "depth");
    CHECK(failed->health == +health_record_t::FAILED);
    CHECK(failed->detail == "no reading");
  }

  TEST_CASE("water in a section is an EMERGENCY, a dead detector an ABORT") {
    HealthMonitor monitor({});
    monitor.onLeak("nose", 0, true, false);
    monitor.onLeak("tail", 0, true, true);
    monitor.onLeak("mid", 0, false, false);
    const auto records = monitor.records(0);
    CHECK(find(records, "leak.nose")->health == +health_record_t::HEALTHY);
    CHECK(find(records, "leak.nose")->severity == +health_record_t::EMERGENCY);
    CHECK(find(records, "leak.tail")->health == +health_record_t::FAILED);
    CHECK(find(records, "leak.tail")->severity == +health_record_t::EMERGENCY);
    CHECK(find(records, "leak.tail")->detail == "water in tail");
    CHECK(find(records, "leak.mid")->health == +health_record_t::FAILED);
    CHECK(find(records, "leak.mid")->severity == +health_record_t::ABORT);
  }

  TEST_CASE("a temperature over the limit is DEGRADED and demands an ABORT; an unreadable one is INFO") {
    HealthMonitor::Thresholds t;
    t.maximum_temperature_c = 60;
    HealthMonitor monitor(t);
    monitor.onTemperature("cpu", 0, true, 60);
    CHECK(find(monitor.records(0), "temperature.cpu")->health == +health_record_t::HEALTHY);
    monitor.onTemperature("cpu", 0, true, 61);
    CHECK(find(monitor.records(0), "temperature.cpu")->health == +health_record_t::DEGRADED);
    CHECK(find(monitor.records(0), "temperature.cpu")->severity == +health_record_t::ABORT);
    monitor.onTemperature("cpu", 0, true, std::nan(""));
    CHECK(find(monitor.records(0), "temperature.cpu")->health == +health_record_t::FAILED);
    CHECK(find(monitor.records(0), "temperature.cpu")->severity == +health_record_t::INFO);
  }

  TEST_CASE("a battery below its minimum charge is DEGRADED, an unreadable gauge FAILED") {
    HealthMonitor::Thresholds t;
    t.minimum_battery_fraction = 0.1;
    HealthMonitor monitor(t);
    monitor.onBattery(0, true, 0.1);
    CHECK(find(monitor.records(0), "battery")->health == +health_record_t::HEALTHY);
    monitor.onBattery(0, true, 0.09);
    CHECK(find(monitor.records(0), "battery")->health == +health_record_t::DEGRADED);
    CHECK(find(monitor.records(0), "battery")->detail == "9% left");
    monitor.onBattery(0, false, 0.5);
    CHECK(find(monitor.records(0), "battery")->health == +health_record_t::FAILED);
  }

  TEST_CASE("an actuator that does not follow its command fails after the grace time") {
    HealthMonitor::Thresholds t;
    t.actuator_grace = 2 * kMicrosPerSecond;
    HealthMonitor monitor(t);
    auto health = [&](TimeUs now) { return find(monitor.records(now), "thruster")->health; };
    monitor.onActuator("thruster", 0, true, 80, 40);  // turning at half its command: following
    monitor.onActuator("thruster", kMicrosPerSecond, true, 80, 10);  // under a fifth: not following
    CHECK(health(kMicrosPerSecond) == +health_record_t::HEALTHY);
    monitor.onActuator("thruster", 3 * kMicrosPerSecond, true, 80, 10);
    CHECK(health(3 * kMicrosPerSecond) == +health_record_t::FAILED);
    monitor.onActuator("thruster", 4 * kMicrosPerSecond, true, 5, 0);  // idle: anything follows
    CHECK(health(4 * kMicrosPerSecond) == +health_record_t::HEALTHY);
    monitor.onActuator("thruster", 5 * kMicrosPerSecond, false, 0, 0);
    CHECK(health(5 * kMicrosPerSecond) == +health_record_t::FAILED);
    CHECK(find(monitor.records(5 * kMicrosPerSecond), "thruster")->detail == "driver not answering");
  }

  TEST_CASE("a fin follows within its tolerance") {
    HealthMonitor::Thresholds t;
    t.actuator_grace = 0;
    HealthMonitor monitor(t);
    monitor.onActuator("rudder", 0, true, 0.2, 0.2 - 0.08);
    CHECK(find(monitor.records(0), "rudder")->health == +health_record_t::HEALTHY);
    monitor.onActuator("rudder", 0, true, 0.2, 0.2 - 0.09);
    CHECK(find(monitor.records(0), "rudder")->health == +health_record_t::FAILED);
  }

  TEST_CASE("the component answers GET health with a leak as an EMERGENCY record") {
    InMemoryBus bus;
    Diagnostics d;
    auto config = parseVehicleConfig(
        "<vehicle><container name=\"h\" rate_hz=\"2\"><component type=\"Health_Monitor\"/></container></vehicle>", "v.xml", d);
    REQUIRE(config);
    ComponentRegistry registry;
    registerVehicleComponents(registry);
    auto containers = registry.build(*config, bus, d);
    REQUIRE(containers.size() == 1);
    Inbox client_inbox(bus);
    ComponentContext client{bus, client_inbox, Channels()};
    Requester requester("Safety_Officer", client);

    leak_t leak{};
    leak.utime = 0;
    leak.section = "nose";
    leak.leak = true;
    leak.valid = true;
    bus.send("LEAK", leak);
    containers[0]->tick(0);
    health_report_t report{};
    bool answered = false;
    requester.ask("Health_Monitor", "health", 0, kMicrosPerSecond, [&](const Reply& r) { answered = r.decode(report); });
    containers[0]->tick(500'000);
    client_inbox.drain();
    REQUIRE(answered);
    bool found = false;
    for (const auto& r : report.records) {
      if (r.device == "leak.nose") {
        found = true;
        CHECK(r.health == +health_record_t::FAILED);
        CHECK(r.severity == +health_record_t::EMERGENCY);
      }
    }
    CHECK(found);
    test::Capture<health_report_t> published(bus, "HEALTH");
    containers[0]->tick(1'500'000);  // first publish was at 0.5 s, period 1 s
    CHECK(published.messages().size() == 1);
  }

  TEST_CASE("a depth sensor that repeats itself while the DVL measures a dive is stuck; one that follows is not") {
    // 30 deg nose down at 1 m/s: 0.5 m/s downward, 2.5 m in the 5 s window.
    const double pitch = -30 * 3.14159265358979323846 / 180, ahead[3] = {1, 0, 0};
    for (const bool stuck : {false, true}) {
      CAPTURE(stuck);
      DepthCrossCheck check;
      check.onAttitude(pitch, 0);
      double depth = 10;
      for (int k = 0; k <= 60; ++k) {  // 10 Hz for 6 s
        const TimeUs t = k * kMicrosPerSecond / 10;
        check.onDvl(t, ahead);
        if (!stuck) depth = 10 + 0.5 * toSeconds(t);
        check.onDepth(t, depth + 0.01 * (k % 3 - 1));  // stuck in the water, not in its electronics: its noise goes on
      }
      CHECK(check.disagreement().empty() != stuck);
      if (stuck) CHECK(check.disagreement() == "stuck: moved -0.01 m in 5 s while the DVL measured 2.5 m");
    }
  }

  TEST_CASE("level flight at the trim's angle of attack gives the depth cross-check nothing to judge") {
    // 7 deg nose down, flying level: the DVL's body velocity has the matching downward part.
    const double pitch = -7 * 3.14159265358979323846 / 180;
    const double level[3] = {std::cos(pitch), 0, std::sin(pitch)};
    DepthCrossCheck check;
    check.onAttitude(pitch, 0);
    for (int k = 0; k <= 100; ++k) {
      const TimeUs t = k * kMicrosPerSecond / 10;
      check.onDvl(t, level);
      check.onDepth(t, 20 + 0.01 * (k % 3 - 1));  // a pressure sensor's noise
    }
    CHECK(check.disagreement().empty());
  }

  TEST_CASE("a depth reading repeated exactly for 5 s below the surface is stuck, whatever the DVL says; at the surface it is not") {
    const double still[3] = {0, 0, 0};
    for (const double depth : {5.01, 0.0}) {
      CAPTURE(depth);
      DepthCrossCheck check;
      for (int k = 0; k <= 50; ++k) {  // 10 Hz for 5 s
        const TimeUs t = k * kMicrosPerSecond / 10;
        check.onDvl(t, still);
        check.onDepth(t, depth);
        if (k == 49) CHECK(check.disagreement().empty());
      }
      if (depth > 0) CHECK(check.disagreement() == "stuck: the same reading of 5.01 m for 5 s");
      else CHECK(check.disagreement().empty());
    }
  }
}
