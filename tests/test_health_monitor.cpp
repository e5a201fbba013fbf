#include <doctest/doctest.h>

#include <starfish/health_report_t.hpp>
#include <starfish/leak_t.hpp>
#include <starfish/depth_t.hpp>

#include "common/component_registry.hpp"
#include "common/request_reply.hpp"
#include "test_support.hpp"
#include "vehicle/components.hpp"
#include "vehicle/health_monitor/health_monitor.hpp"

using namespace starfish;

TEST_SUITE("test_health_monitor") {
  TEST_CASE("records follow reports and go NO_DATA when a device falls silent") {
    HealthMonitor monitor;
    monitor.expect("depth", {health_record_t::ABORT, 2 * kMicrosPerSecond});
    auto before = monitor.records(0);
    REQUIRE(before.size() == 1);
    CHECK(before[0].health == +health_record_t::NO_DATA);
    monitor.report("depth", kMicrosPerSecond, true);
    CHECK(monitor.records(2 * kMicrosPerSecond)[0].health == +health_record_t::HEALTHY);
    CHECK(monitor.records(4 * kMicrosPerSecond)[0].health == +health_record_t::NO_DATA);
    CHECK(monitor.records(4 * kMicrosPerSecond)[0].severity == +health_record_t::ABORT);
    monitor.report("depth", 5 * kMicrosPerSecond, false, "no reading");
    CHECK(monitor.records(5 * kMicrosPerSecond)[0].health == +health_record_t::FAILED);
  }

  TEST_CASE("an actuator that does not follow its command fails after the grace time") {
    HealthMonitor monitor;
    const TimeUs grace = 2 * kMicrosPerSecond;
    monitor.reportActuator("thruster", 0, true, true, grace);
    monitor.reportActuator("thruster", kMicrosPerSecond, true, false, grace);
    CHECK(monitor.records(kMicrosPerSecond)[0].health == +health_record_t::HEALTHY);
    monitor.reportActuator("thruster", 3 * kMicrosPerSecond, true, false, grace);
    CHECK(monitor.records(3 * kMicrosPerSecond)[0].health == +health_record_t::FAILED);
    monitor.reportActuator("thruster", 4 * kMicrosPerSecond, true, true, grace);
    CHECK(monitor.records(4 * kMicrosPerSecond)[0].health == +health_record_t::HEALTHY);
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
}
