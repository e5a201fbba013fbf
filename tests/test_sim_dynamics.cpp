#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include <starfish/actuator_status_t.hpp>
#include <starfish/battery_t.hpp>

#include "sim_support.hpp"

using namespace starfish;
using namespace starfish::sim;

namespace {
constexpr double kDeg = std::numbers::pi / 180;

SimSettings deepWater(double start_depth) {
  SimSettings s;
  s.chart = Chart::flat(200, 3000, 50);
  s.start = {0, 0, -start_depth, 0};
  return s;
}

double speedOverGround(const ground_truth_t& t) { return std::hypot(t.velocity_m_s[0], t.velocity_m_s[1]); }
}  // namespace

TEST_SUITE("test_sim_dynamics") {
  TEST_CASE("an unpowered hull rises to the surface and floats there") {
    test::SimRecorder sim(deepWater(10));
    sim.runFor(600);
    const ground_truth_t t = sim.world.truth();
    CHECK(t.position_m[2] > -0.15);   // centre within a radius of the surface
    CHECK(t.position_m[2] < 0.1);     // never flies out of the water
    CHECK(std::abs(t.velocity_m_s[2]) < 0.02);
    CHECK(std::abs(t.euler_rad[0]) < 5 * kDeg);  // upright: buoyancy above gravity
  }

  TEST_CASE("full starboard rudder turns a closed circle to starboard") {
    test::SimRecorder sim(deepWater(20));
    sim.world.commandThruster(75);
    sim.runFor(20);
    sim.world.commandFins(25 * kDeg, 0);
    double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
    double previous_heading = sim.world.truth().euler_rad[2], turned = 0;
    for (int i = 0; i < 600 && turned < 2 * 2 * std::numbers::pi; ++i) {
      sim.runFor(0.2);
      const ground_truth_t t = sim.world.truth();
      double dh = t.euler_rad[2] - previous_heading;
      if (dh < -std::numbers::pi) dh += 2 * std::numbers::pi;
      if (dh > std::numbers::pi) dh -= 2 * std::numbers::pi;
      // Once the rudder has bitten (the open-loop hull may be swinging the other way before, as it
      // is unstable in yaw), always turning to starboard (heading increases).
      if (i >= 5) CHECK(dh >= -0.01);
      turned += dh;
      previous_heading = t.euler_rad[2];
      if (turned > 2 * std::numbers::pi) {  // second lap: steady circle
        min_x = std::min(min_x, t.position_m[0]), max_x = std::max(max_x, t.position_m[0]);
        min_y = std::min(min_y, t.position_m[1]), max_y = std::max(max_y, t.position_m[1]);
      }
    }
    CHECK(turned >= 4 * std::numbers::pi - 0.1);
    const double diameter = 0.5 * ((max_x - min_x) + (max_y - min_y));
    MESSAGE("turning circle diameter " << diameter << " m");
    // Open loop, without depth keeping; test_hull_model measures the figure under an autopilot.
    CHECK(diameter > 10);
    CHECK(diameter < 15);
  }

  TEST_CASE("the elevator changes depth: nose down dives, nose up climbs") {
    test::SimRecorder sim(deepWater(10));
    sim.world.commandThruster(75);
    sim.world.commandFins(0, -10 * kDeg);
    sim.runFor(30);
    const double deeper = -sim.world.truth().position_m[2];
    CHECK(deeper > 15);
    CHECK(sim.world.truth().collisions == 0);
    sim.world.commandFins(0, 10 * kDeg);
    sim.runFor(20);
    CHECK(-sim.world.truth().position_m[2] < deeper - 2.5);  // it first has to pull out of the dive
  }

  TEST_CASE("an unpowered hull drifts with the current") {
    SimSettings s = deepWater(0);
    s.current = {1.0, 90, 0, 600};  // 1 m/s towards the east
    test::SimRecorder sim(std::move(s));
    sim.runFor(120);
    const ground_truth_t t = sim.world.truth();
    CHECK(t.velocity_m_s[0] == doctest::Approx(0).epsilon(0).scale(1).epsilon(0.05));
    CHECK(t.velocity_m_s[1] == doctest::Approx(1.0).epsilon(0.03));
    CHECK(std::hypot(t.water_velocity_m_s[0], t.water_velocity_m_s[1]) < 0.03);
  }

  TEST_CASE("a slowly varying current wanders around its mean") {
    SimSettings s = deepWater(0);
    s.current = {0.5, 0, 0.1, 60};
    test::SimRecorder sim(std::move(s));
    std::vector<double> north;
    for (int i = 0; i < 60; ++i) {
      sim.runFor(10);
      north.push_back(sim.world.truth().current_m_s[0]);
    }
    double mean = 0;
    for (double v : north) mean += v / static_cast<double>(north.size());
    CHECK(mean == doctest::Approx(0.5).epsilon(0.15));
    CHECK(*std::max_element(north.begin(), north.end()) - *std::min_element(north.begin(), north.end()) > 0.05);
  }

  TEST_CASE("hitting the seabed is a seabed contact, not a collision, counted once per contact") {
    SimSettings s;
    s.chart = Chart::flat(15, 500, 10);
    s.start = {0, 0, -5, 0};
    test::SimRecorder sim(std::move(s));
    sim.world.commandThruster(100);
    sim.world.commandFins(0, -25 * kDeg);
    sim.runFor(40);
    const ground_truth_t t = sim.world.truth();
    CHECK(t.seabed_contacts >= 1);
    CHECK(t.collisions == 0);
    CHECK(t.position_m[2] > -15.2);  // the hull stays on top of the seabed
    CHECK_FALSE(sim.all<sim_event_t>("EVENTS").empty());
  }

  TEST_CASE("an obstacle in the way is a collision") {
    SimSettings s;
    s.chart = Chart::flat(20, 500, 10);
    s.start = {28, 0, -15, 0};  // near enough to reach the cylinder before the unsteered hull sinks to the seabed
    s.obstacles = {{40, 0, 3, 15}};
    test::SimRecorder sim(std::move(s));
    sim.world.commandThruster(60);
    double nearest_axis_m = INFINITY;  // the hull's centre from the cylinder's axis
    for (int k = 0; k < 120; ++k) {
      sim.runFor(0.5);
      const ground_truth_t t = sim.world.truth();
      nearest_axis_m = std::min(nearest_axis_m, std::hypot(t.position_m[0] - 40, t.position_m[1]));
    }
    CHECK(sim.world.truth().collisions >= 1);
    CHECK(sim.world.truth().seabed_contacts == 0);  // the cylinder standing on the seabed is no contact of the hull's
    CHECK(nearest_axis_m > 3);  // pushed aside round it, never through it
    // The energy the loads drew is what the battery lost (no battery_drain fault), to the second
    // since the gauge's last 1 Hz reading (at most a few hundred watts: 0.1 Wh).
    const battery_t gauge = sim.all<battery_t>("BATTERY").back();
    CHECK(sim.world.truth().energy_used_wh > 0);
    CHECK(std::abs(sim.world.truth().energy_used_wh - (gauge.capacity_wh - gauge.remaining_wh)) < 0.1);
  }

  TEST_CASE("a ray from above an obstacle's top sees the top, not the obstacle at range 0") {
    const Environment sea(Chart::flat(20, 500, 10), {{0, 0, 5, 10}});  // top 10 m below the surface
    const auto down = sea.castRay({0, 0, -5}, {0, 0, -1}, 60);
    REQUIRE(down);
    CHECK(down->target == RayHit::Target::Obstacle);
    CHECK(down->range == doctest::Approx(5));
    const auto level = sea.castRay({0, 0, -5}, {1, 0, 0}, 60);  // passes over it, to the end of the chart
    CHECK((!level || level->target != RayHit::Target::Obstacle));
    CHECK(sea.castRay({0, 0, -15}, {1, 0, 0}, 60)->range == 0);  // from inside it
  }

  TEST_CASE("emergency ballast makes the hull rise faster; a power cut kills thrust") {
    test::SimRecorder normal(deepWater(20)), dropped(deepWater(20));
    dropped.world.releaseBallast("test");
    normal.runFor(15);
    dropped.runFor(15);
    CHECK(dropped.world.truth().position_m[2] > normal.world.truth().position_m[2] + 1.5);
    CHECK(dropped.world.truth().ballast_released);

    test::SimRecorder cut(deepWater(20));
    cut.world.commandThruster(100);
    cut.runFor(30);
    cut.world.cutPower("test");
    cut.runFor(30);
    CHECK(speedOverGround(cut.world.truth()) < 0.6);  // coasting down from about 1.9 m/s
    CHECK_FALSE(cut.world.truth().powered);
  }

  TEST_CASE("same seed, same trajectory and the same log; another seed differs") {
    auto run = [](std::uint64_t seed) {
      SimSettings s = deepWater(5);
      s.seed = seed;
      s.current = {0.5, 45, 0.1, 100};
      test::SimRecorder sim(std::move(s));
      sim.world.commandThruster(60);
      sim.world.commandFins(5 * kDeg, -3 * kDeg);
      std::vector<std::uint8_t> log;
      for (int i = 0; i < 60; ++i) {
        sim.runFor(1);
        auto bytes = AnyMessage::of(sim.world.truth())->encode();
        log.insert(log.end(), bytes.begin(), bytes.end());
        for (const auto& m : sim.messages["DEPTH"]) {
          auto b = m->encode();
          log.insert(log.end(), b.begin(), b.end());
        }
        sim.messages.clear();
      }
      return log;
    };
    const auto a = run(7), b = run(7), c = run(8);
    CHECK(a == b);
    CHECK(a != c);
  }

  TEST_CASE("the battery supplies the hotel load plus the thrust power over the propulsive efficiency") {
    const HullCoefficients hull = HullCoefficients::starfish();
    const SimSettings defaults;
    for (double speed : {1.0, 1.5}) {
      test::SimRecorder sim(deepWater(30));
      const double fraction = speed / 2.0;  // thrust goes as the command squared; drag as speed squared
      sim.world.commandThruster(fraction * 100);
      sim.runFor(60);
      sim.messages.clear();
      sim.runFor(60);
      const ground_truth_t t = sim.world.truth();
      const double thrust = fraction * fraction * hull.max_thrust_n;
      const double propulsion_w = thrust * t.water_velocity_m_s[0] / defaults.propulsive_efficiency;
      const double expected_w = defaults.hotel.total() + propulsion_w;
      const auto battery = sim.all<battery_t>("BATTERY");
      REQUIRE(battery.size() >= 2);
      double current = 0;
      for (const battery_t& b : battery) current += b.current_a / static_cast<double>(battery.size());
      const double used_wh = battery.front().remaining_wh - battery.back().remaining_wh;
      const double hours = toSeconds(battery.back().utime - battery.front().utime) / 3600;
      const double endurance_h = defaults.battery_capacity_wh / (used_wh / hours);
      // Open loop the hull dives nose-down (docs/simulator.md), slower through the water than level;
      // test_hull_model gives the endurance at level speeds.
      MESSAGE(t.water_velocity_m_s[0] << " m/s through the water: " << current * 48 << " W (propulsion "
                                      << propulsion_w << " W), endurance " << endurance_h << " h");
      CHECK(current * 48 == doctest::Approx(expected_w).epsilon(0.02));
      CHECK(used_wh / hours == doctest::Approx(expected_w).epsilon(0.02));
      double thruster_current = 0;
      int samples = 0;
      for (const actuator_status_t& a : sim.all<actuator_status_t>("ACTUATORS"))
        if (a.device == "thruster") thruster_current += a.current_a, ++samples;
      CHECK(thruster_current / samples * 48 == doctest::Approx(propulsion_w).epsilon(0.02));
    }
  }
}
