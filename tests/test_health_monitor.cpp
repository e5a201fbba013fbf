#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include <starfish/health_report_t.hpp>
#include <starfish/leak_t.hpp>
#include <starfish/depth_t.hpp>
#include <starfish/payload_state_t.hpp>

#include "common/component_registry.hpp"
#include "common/request_reply.hpp"
#include "test_support.hpp"
#include "vehicle/components.hpp"
#include "vehicle/health_monitor/compass_cross_check.hpp"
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
    const auto at_timeout = monitor.records(3 * kMicrosPerSecond + 1);  // find points into it
    const auto* silent = find(at_timeout, "depth");
    CHECK(silent->health == +health_record_t::NO_DATA);
    CHECK(silent->severity == +health_record_t::ABORT);
    monitor.onSensor("depth", 5 * kMicrosPerSecond, false);
    const auto at_failure = monitor.records(5 * kMicrosPerSecond);
    const auto* failed = find(at_failure, "depth");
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

  // A turn at a steady rate, the IMU at 20 Hz and the compass at 10 Hz, level, the compass with
  // `noise_deg` of noise (a fixed seed). From `stuck_at_s` its heading stays where it was, keeping a
  // jitter (stuck in its card, not in its electronics, so the flat-line test does not see it and
  // the turn test must). Returns the verdict after `seconds`, and the first there was.
  struct Flight {
    std::string verdict, first_verdict;
  };
  Flight fly(double start_deg, double rate_deg_s, double stuck_at_s, double seconds, double noise_deg = 0) {
    constexpr double kDegree = 3.14159265358979323846 / 180;
    CompassCrossCheck check;
    std::mt19937 generator(7);
    std::normal_distribution<double> noise(0, noise_deg * kDegree + 1e-12);
    double stuck_heading = 0;
    Flight flight;
    for (int k = 0; k <= static_cast<int>(seconds * 20); ++k) {
      const TimeUs t = k * kMicrosPerSecond / 20;
      check.onGyro(t, 0, rate_deg_s * kDegree);
      if (k % 2 != 0) continue;
      const double heading = (start_deg + rate_deg_s * toSeconds(t)) * kDegree + noise(generator);
      if (toSeconds(t) < stuck_at_s) stuck_heading = heading;
      const double jitter = 0.1 * kDegree * (k / 2 % 3 - 1);
      const double reading = toSeconds(t) < stuck_at_s ? heading : stuck_heading + jitter;
      check.onCompass(t, std::fmod(reading + 720 * kDegree, 360 * kDegree), 0, 0);
      if (flight.first_verdict.empty()) flight.first_verdict = check.disagreement();
    }
    flight.verdict = check.disagreement();
    return flight;
  }

  TEST_CASE("the compass against the IMU's turn, row by row") {
    struct Row {
      const char* what;
      double start_deg, rate_deg_s, stuck_at_s;
      const char* verdict;
    };
    constexpr double kNever = 1e9;
    const Row rows[] = {
        {"straight flight, compass stuck: no turn, no verdict", 90, 0, 0, ""},
        {"a turn too slow to judge (2 deg/s, 10 deg in 5 s), compass stuck", 90, 2, 0, ""},
        {"a 5 deg/s turn, compass following", 90, 5, kNever, ""},
        {"a 5 deg/s turn, compass stuck", 90, 5, 0, "stuck: heading moved 0 deg in 5 s while the IMU turned 25 deg"},
        {"a turn to starboard through north (350 to 20 deg), compass following", 350, 5, kNever, ""},
        {"a turn to port through north (10 to 340 deg), compass following", 10, -5, kNever, ""},
        {"a turn to port through north, compass stuck at 0 deg", 10, -5, 2, "stuck: heading moved 0 deg in 5 s while the IMU turned 25 deg"},
    };
    for (const Row& row : rows) {
      CAPTURE(row.what);
      CHECK(fly(row.start_deg, row.rate_deg_s, row.stuck_at_s, 8).verdict == row.verdict);
    }
  }

  TEST_CASE("a compass ten times as noisy as it should be is not taken for a stuck one") {
    // 5 deg of noise through a 210 deg turn: single samples fall short of a quarter of the turn,
    // never a second's worth of them in a row.
    CHECK(fly(90, 3.5, 1e9, 60, 5).first_verdict == "");
  }

  TEST_CASE("a compass stuck as a turn begins is found within 5 s, before a flat line could be") {
    // Straight on 45 deg until 10 s, then a 10 deg/s turn; the compass sticks at 10 s, keeping its jitter.
    constexpr double kDegree = 3.14159265358979323846 / 180;
    CompassCrossCheck check;
    double first = -1;
    for (int k = 0; k <= 20 * 20; ++k) {
      const double t = k / 20.0;
      check.onGyro(fromSeconds(t), 0, t >= 10 ? 10 * kDegree : 0);
      if (k % 2 != 0) continue;
      check.onCompass(fromSeconds(t), (45 + 0.1 * (k / 2 % 3 - 1)) * kDegree, 0, 0);
      if (first < 0 && !check.disagreement().empty()) first = t;
    }
    CHECK(first >= 12.45);  // 15 deg of turn, the least that is judged, then falling short for 1 s
    CHECK(first <= 12.5);
  }

  TEST_CASE("a heading repeated exactly for 5 s is stuck, whatever the IMU says; a noisy one is not") {
    constexpr double kDegree = 3.14159265358979323846 / 180;
    for (const bool stuck : {false, true}) {
      CAPTURE(stuck);
      CompassCrossCheck check;
      for (int k = 0; k <= 50; ++k) {  // 10 Hz for 5 s, on a straight leg
        const TimeUs t = k * kMicrosPerSecond / 10;
        check.onGyro(t, 0, 0);
        check.onCompass(t, (123 + (stuck ? 0 : 0.3 * (k % 3 - 1))) * kDegree, 0, 0);
        if (k == 49) CHECK(check.disagreement().empty());
      }
      if (stuck) CHECK(check.disagreement() == "stuck: the same heading of 123 deg for 5 s");
      else CHECK(check.disagreement().empty());
    }
  }

  TEST_CASE("a stuck compass fails the attitude record with severity ABORT, naming the disagreement") {
    HealthMonitor monitor({});
    const double turning[3] = {0, 0, 5 * 3.14159265358979323846 / 180};
    for (int k = 0; k <= 120; ++k) {  // 20 Hz for 6 s: the compass stuck at 1 rad, the IMU turning
      const TimeUs t = k * kMicrosPerSecond / 20;
      monitor.onImu(t, true, turning);
      if (k % 2 == 0) monitor.onAttitude(t, true, 1 + 0.001 * (k / 2 % 3 - 1), 0, 0);
    }
    const auto records = monitor.records(6 * kMicrosPerSecond);
    const auto* r = find(records, "attitude");
    REQUIRE(r != nullptr);
    CHECK(r->health == +health_record_t::FAILED);
    CHECK(r->severity == +health_record_t::ABORT);
    CHECK(r->detail == "stuck: heading moved 0 deg in 5 s while the IMU turned 25 deg");
    CHECK(find(records, "imu")->health == +health_record_t::HEALTHY);
  }

  TEST_CASE("a payload's record is its Scientist's report, INFO whatever it says, NO_DATA once silent") {
    HealthMonitor monitor({}, {"SIDESONARSCAN"});
    monitor.watchFrom(0);
    const auto before = monitor.records(4 * kMicrosPerSecond);
    const auto* expected = find(before, "payload.SIDESONARSCAN");
    REQUIRE(expected != nullptr);
    CHECK(expected->health == +health_record_t::NO_DATA);
    CHECK(expected->severity == +health_record_t::INFO);
    monitor.onPayload("SIDESONARSCAN", 5 * kMicrosPerSecond, payload_state_t::HEALTHY, "");
    CHECK(find(monitor.records(5 * kMicrosPerSecond), "payload.SIDESONARSCAN")->health == +health_record_t::HEALTHY);
    monitor.onPayload("SIDESONARSCAN", 6 * kMicrosPerSecond, payload_state_t::DEGRADED, "at 2 m altitude");
    CHECK(find(monitor.records(6 * kMicrosPerSecond), "payload.SIDESONARSCAN")->health == +health_record_t::DEGRADED);
    monitor.onPayload("SIDESONARSCAN", 7 * kMicrosPerSecond, payload_state_t::FAILED, "no ping for 2 s");
    const auto after_failure = monitor.records(7 * kMicrosPerSecond);
    const auto* failed = find(after_failure, "payload.SIDESONARSCAN");
    CHECK(failed->health == +health_record_t::FAILED);
    CHECK(failed->severity == +health_record_t::INFO);  // never a reason for the Safety_Officer to abort
    CHECK(failed->detail == "no ping for 2 s");
    const auto later = monitor.records(11 * kMicrosPerSecond);
    const auto* silent = find(later, "payload.SIDESONARSCAN");
    CHECK(silent->health == +health_record_t::NO_DATA);
    CHECK(silent->severity == +health_record_t::INFO);
    monitor.onPayload("SIDESONARSCAN", 12 * kMicrosPerSecond, 7, "");  // not a payload_state_t health
    const auto garbled = monitor.records(12 * kMicrosPerSecond);
    CHECK(find(garbled, "payload.SIDESONARSCAN")->health == +health_record_t::FAILED);
    CHECK(find(garbled, "payload.SIDESONARSCAN")->detail == "unknown health 7");
  }
}
