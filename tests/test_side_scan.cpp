#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "sim/side_scan.hpp"
#include "vehicle/side_scan_scientist/side_scan_scientist.hpp"
#include "vehicle/side_scan_scientist/target_locator.hpp"

using namespace starfish;

TEST_SUITE("test_side_scan") {
  TEST_CASE("the swath: from the nadir gap (60 deg depression) to the slant range, only inside the altitude band") {
    const sim::SideScanGeometry g;  // 50 m slant range, 3-25 m altitude band
    const auto at10 = sim::swathAt(g, 10);
    REQUIRE(at10);
    CHECK(at10->inner_m == doctest::Approx(10 / std::sqrt(3.0)));
    CHECK(at10->outer_m == doctest::Approx(std::sqrt(50.0 * 50 - 10 * 10)));
    CHECK(sim::swathAt(g, 2.9) == std::nullopt);
    CHECK(sim::swathAt(g, 25.1) == std::nullopt);
    REQUIRE(sim::swathAt(g, 25));
    CHECK(sim::swathAt(g, 25)->outer_m == doctest::Approx(std::sqrt(50.0 * 50 - 25 * 25)));
  }

  TEST_CASE("detection probability falls linearly across the swath and is zero outside it") {
    const sim::SideScanGeometry g;
    const sim::Swath swath{10, 50};
    CHECK(sim::detectionProbability(g, swath, 10) == doctest::Approx(0.95));
    CHECK(sim::detectionProbability(g, swath, 30) == doctest::Approx(0.725));
    CHECK(sim::detectionProbability(g, swath, 50) == doctest::Approx(0.5));
    CHECK(sim::detectionProbability(g, swath, 40) < sim::detectionProbability(g, swath, 20));
    CHECK(sim::detectionProbability(g, swath, 9.9) == 0);  // the nadir gap
    CHECK(sim::detectionProbability(g, swath, 50.1) == 0);
    CHECK(sim::detectionProbability(g, swath, std::nan("")) == 0);
  }

  TEST_CASE("a contact is placed across the estimated heading, at the ground range of its slant range") {
    nav_state_t nav{};
    nav.utime = 1'000'000;
    nav.position_m[0] = 100;
    nav.position_m[1] = 50;
    nav.velocity_m_s[0] = 1.5;  // northwards
    nav.heading_rad = 0;
    nav.depth_m = 10;
    nav.position_error_m = 2.5;
    side_scan_contact_t contact{};
    contact.side = side_scan_contact_t::STARBOARD;
    contact.slant_range_m = std::hypot(20.0, 10.0);
    contact.strength = 0.8;
    // 0.2 s after the estimate: carried 0.3 m north on its velocity; 20 m to starboard is east.
    const seabed_target_t t = locateContact(nav, 1'200'000, 10, contact);
    CHECK(t.x_m == doctest::Approx(100.3));
    CHECK(t.y_m == doctest::Approx(70));
    CHECK(t.ground_range_m == doctest::Approx(20));
    CHECK(t.depth_m == doctest::Approx(20));
    CHECK(t.confidence == doctest::Approx(0.8));
    CHECK(t.position_error_m == doctest::Approx(2.5));
    // Heading east, port is north.
    nav.heading_rad = std::numbers::pi / 2;
    nav.velocity_m_s[0] = 0;
    contact.side = side_scan_contact_t::PORT;
    const seabed_target_t p = locateContact(nav, 1'000'000, 10, contact);
    CHECK(p.x_m == doctest::Approx(120));
    CHECK(p.y_m == doctest::Approx(50));
  }

  TEST_CASE("the Scientist locates contacts only while switched on, and fails when the pings stop") {
    SideScanScientist scientist({});
    nav_state_t nav{};
    nav.depth_m = 10;
    scientist.onNav(nav);
    side_scan_t ping{};
    ping.valid = true;
    ping.altitude_m = 10;
    side_scan_contact_t contact{};
    contact.side = side_scan_contact_t::PORT;
    contact.slant_range_m = 20;
    ping.contacts = {contact};
    ping.contact_count = 1;
    scientist.onPing(ping, 0);
    CHECK(scientist.takeOrders().found.empty());
    payload_cmd_t on{};
    on.device = "SIDESONARSCAN";
    on.on = true;
    scientist.onCommand(on, kMicrosPerSecond);
    scientist.onPing(ping, kMicrosPerSecond);
    const auto orders = scientist.takeOrders();
    REQUIRE(orders.found.size() == 1);
    CHECK(orders.found[0].sequence == 1);
    CHECK(orders.found[0].device == "SIDESONARSCAN");
    REQUIRE(orders.events.size() == 1);
    CHECK(orders.events[0] == "SIDESONARSCAN: target 1 at x=0 y=-17, 17.3 m to port, confidence 0 %");
    CHECK(scientist.state(2 * kMicrosPerSecond).health == +payload_state_t::HEALTHY);
    const payload_state_t silent = scientist.state(3'100'000);
    CHECK(silent.health == +payload_state_t::FAILED);
    CHECK(silent.detail == "no ping for 2 s");
    ping.altitude_m = 30;
    scientist.onPing(ping, 3'200'000);
    const payload_state_t high = scientist.state(3'300'000);
    CHECK(high.health == +payload_state_t::DEGRADED);
    CHECK(high.detail == "at 30 m altitude, outside its 3 m to 25 m band: it sees nothing");
  }
}
