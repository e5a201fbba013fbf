#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <starfish/actuator_status_t.hpp>
#include <starfish/altimeter_t.hpp>
#include <starfish/attitude_t.hpp>
#include <starfish/battery_t.hpp>
#include <starfish/depth_t.hpp>
#include <starfish/dvl_t.hpp>
#include <starfish/gps_fix_t.hpp>
#include <starfish/imu_t.hpp>
#include <starfish/leak_t.hpp>
#include <starfish/sonar_scan_t.hpp>
#include <starfish/temperature_t.hpp>

#include "sim_support.hpp"

using namespace starfish;
using namespace starfish::sim;

namespace {
constexpr double kDeg = std::numbers::pi / 180;

// A hull at rest at `depth` with `pitch` (nose up positive), heading north.
SensedWorld restingAt(double depth, double pitch) {
  SensedWorld w;
  w.hull.position = {0, 0, -depth};
  w.hull.euler = {0, pitch, 0};
  w.hull.velocity.setZero();
  w.hull.body_rates.setZero();
  w.hull.body_acceleration = {0, 0, -9.8};
  // Body to (north, east, down) for pure pitch about the starboard axis.
  w.hull.body_to_world << std::cos(pitch), 0, std::sin(pitch), 0, 1, 0, -std::sin(pitch), 0, std::cos(pitch);
  w.battery_capacity_wh = 1350;
  w.battery_remaining_wh = 1000;
  return w;
}

template <class M>
std::vector<M> sampleOnce(SensorSuite& suite, const SensedWorld& w, const Environment& env, std::string_view channel) {
  std::vector<M> out;
  suite.sample(0, w, env, [&](std::string_view c, std::shared_ptr<const AnyMessage> m) {
    M decoded;
    if (c == channel && m->extract(decoded)) out.push_back(decoded);
  });
  return out;
}
}  // namespace

TEST_SUITE("test_sim_sensors") {
  TEST_CASE("altimeter and every FLS beam agree with eqs 3.5.1-3.5.5 over a flat seabed") {
    const double seabed = 30;
    Environment env(Chart::flat(seabed, 500, 10), {});
    LocalFrame frame(1.3171, 103.7482);
    for (double pitch_deg : {0.0, 6.0, -6.0}) {
      CAPTURE(pitch_deg);
      const double pitch = pitch_deg * kDeg;
      const double depth = 8;
      SensorSuite suite(3, frame);
      const SensedWorld w = restingAt(depth, pitch);
      auto altimeter = sampleOnce<altimeter_t>(suite, w, env, "ALTIMETER");
      REQUIRE(altimeter.size() == 1);
      // eq 3.5.3: AUV_Altitude = Altimeter_Altitude * cos(phi)
      CHECK(altimeter[0].range_m * std::cos(pitch) == doctest::Approx(seabed - depth).epsilon(0.01));

      SonarGeometry without_clutter;
      without_clutter.clutter.rate_per_beam = 0;
      SensorSuite fls_suite(3, frame, without_clutter);
      auto scans = sampleOnce<sonar_scan_t>(fls_suite, w, env, "FLS");
      REQUIRE(scans.size() == 1);
      REQUIRE(scans[0].beam_count == 30);
      // The sonar sits 0.8 m forward on the nose; its depth changes with pitch.
      const double sonar_depth = depth - 0.8 * std::sin(pitch);
      const double altitude = seabed - sonar_depth;
      // eqs 3.5.1-3.5.2 with the thesis's pitch sign (nose down positive): phi = -pitch here.
      const double phi = -pitch;
      const double s = (17.5 * kDeg) - phi, b = (17.5 * kDeg) + phi;
      const double s_length = sonar_depth / std::sin(s);   // eq 3.5.4
      const double b_length = altitude / std::sin(b);      // eq 3.5.5
      const double expected = std::min({s_length, b_length, 60.0});
      for (int i = 0; i < 30; ++i) {
        CAPTURE(i);
        const double azimuth = (-45 + 1.5 + 3 * i) * kDeg;
        const double range = scans[0].range_m[static_cast<std::size_t>(i)];
        CHECK(scans[0].beam_angle_rad[static_cast<std::size_t>(i)] == doctest::Approx(azimuth));
        // The equations describe the fan in the vehicle's vertical plane: exact at zero pitch for
        // every beam, and for the centre beams when pitched. A pitched fan also tilts sideways, so
        // off a centre beam the edges' true angles to the surface and seabed are used instead.
        const double edge = 17.5 * kDeg;
        const double top_up = std::sin(pitch) * std::cos(edge) * std::cos(azimuth) + std::cos(pitch) * std::sin(edge);
        const double bottom_down = -std::sin(pitch) * std::cos(edge) * std::cos(azimuth) + std::cos(pitch) * std::sin(edge);
        const double exact = std::min({sonar_depth / top_up, altitude / bottom_down, 60.0});
        if (pitch_deg == 0.0 || std::abs(azimuth) < 5 * kDeg) CHECK(range == doctest::Approx(expected).epsilon(0.02));
        CHECK(range == doctest::Approx(exact).epsilon(0.02));
      }
    }
  }

  TEST_CASE("GPS has a fix only at the surface") {
    Environment env(Chart::flat(30, 500, 10), {});
    LocalFrame frame(1.3171, 103.7482);
    int surface_fixes = 0, submerged_fixes = 0;
    for (int i = 0; i < 50; ++i) {
      SensorSuite a(static_cast<std::uint64_t>(i), frame), b(static_cast<std::uint64_t>(i), frame);
      for (const auto& g : sampleOnce<gps_fix_t>(a, restingAt(0.05, 0), env, "GPS")) {
        surface_fixes += g.fix;
        if (g.fix) CHECK(std::abs(g.latitude_deg - 1.3171) < 1e-3);
      }
      for (const auto& g : sampleOnce<gps_fix_t>(b, restingAt(2, 0), env, "GPS")) submerged_fixes += g.fix;
    }
    CHECK(surface_fixes >= 40);  // a fix may drop out now and then
    CHECK(submerged_fixes == 0);
  }

  TEST_CASE("the DVL locks on the bottom only within its range") {
    LocalFrame frame(1.3171, 103.7482);
    SensorSuite near(1, frame), far(1, frame);
    Environment shallow(Chart::flat(40, 500, 10), {}), deep(Chart::flat(300, 500, 10), {});
    CHECK(sampleOnce<dvl_t>(near, restingAt(5, 0), shallow, "DVL").at(0).bottom_lock);
    CHECK_FALSE(sampleOnce<dvl_t>(far, restingAt(5, 0), deep, "DVL").at(0).bottom_lock);
  }

  TEST_CASE("the DVL's water track reads the velocity through the water, beyond bottom-lock range too") {
    LocalFrame frame(1.3171, 103.7482);
    SensorSuite suite(1, frame);
    Environment deep(Chart::flat(300, 500, 10), {});
    SensedWorld still = restingAt(5, 0);
    still.current = {0.5, -0.3};  // the hull drifts with the water: zero through it, 0.58 m/s over ground
    still.hull.velocity = {0.5, -0.3, 0};
    const dvl_t m = sampleOnce<dvl_t>(suite, still, deep, "DVL").at(0);
    CHECK_FALSE(m.bottom_lock);
    REQUIRE(m.water_track);
    for (double v : m.water_velocity_m_s) CHECK(std::abs(v) < 0.1);
  }

  TEST_CASE("each fault appears at its time in the sensor data") {
    SimSettings s;
    s.chart = Chart::flat(40, 500, 10);
    s.start = {0, 0, 0, 0};
    std::string error;
    for (const char* text : {"leak:nose@10", "stuck:depth@20", "dropout:altimeter@5+10", "gps_loss@30",
                             "thruster@15", "battery_drain:50@25", "noisy:compass,20@35"})
      s.faults.push_back(*parseFault(text, error));
    test::SimRecorder sim(std::move(s));
    sim.world.commandThruster(50);
    sim.runFor(40);

    auto first_time = [](const auto& messages, auto predicate) {
      for (const auto& m : messages)
        if (predicate(m)) return toSeconds(m.utime);
      return -1.0;
    };
    const auto leaks = sim.all<leak_t>("LEAK");
    CHECK(first_time(leaks, [](const leak_t& m) { return m.leak && m.section == "nose"; }) == doctest::Approx(10).epsilon(0.02));
    CHECK(first_time(leaks, [](const leak_t& m) { return m.leak && m.section != "nose"; }) < 0);

    const auto altimeter = sim.all<altimeter_t>("ALTIMETER");
    bool gap = false;
    for (std::size_t i = 1; i < altimeter.size(); ++i)
      if (toSeconds(altimeter[i].utime) - toSeconds(altimeter[i - 1].utime) > 9) {
        gap = true;
        CHECK(toSeconds(altimeter[i - 1].utime) == doctest::Approx(4.8).epsilon(0.05));
        CHECK(toSeconds(altimeter[i].utime) == doctest::Approx(15).epsilon(0.02));
      }
    CHECK(gap);

    const auto depths = sim.all<depth_t>("DEPTH");
    std::set<double> after_stuck;
    for (const auto& d : depths)
      if (d.utime > 20'100'000) after_stuck.insert(d.depth_m);
    CHECK(after_stuck.size() == 1);  // frozen value

    const auto gps = sim.all<gps_fix_t>("GPS");
    CHECK(first_time(gps, [](const gps_fix_t& m) { return m.fix && m.utime > 30'000'000; }) < 0);

    const auto thruster = sim.all<actuator_status_t>("ACTUATORS");
    bool spinning_before = false, stopped_after = false;
    for (const auto& a : thruster) {
      if (a.device != "thruster") continue;
      if (a.utime < 15'000'000 && a.measured > 40) spinning_before = true;
      if (a.utime > 20'000'000 && a.commanded == 50 && std::abs(a.measured) < 1) stopped_after = true;
    }
    CHECK(spinning_before);
    CHECK(stopped_after);

    const auto battery = sim.all<battery_t>("BATTERY");
    REQUIRE(battery.size() > 30);
    const double slow = battery[20].remaining_wh - battery[21].remaining_wh;   // 20-21 s
    const double fast = battery[30].remaining_wh - battery[31].remaining_wh;   // 30-31 s, drain x50
    CHECK(fast > 20 * slow);

    const auto events = sim.all<sim_event_t>("EVENTS");
    CHECK(events.size() == 7);
    CHECK(events.front().event == "fault injected: dropout:altimeter@5+10");
  }

  TEST_CASE("a power cut shows as invalid readings") {
    SimSettings s;
    s.chart = Chart::flat(40, 500, 10);
    test::SimRecorder sim(std::move(s));
    sim.runFor(2);
    sim.world.cutPower("test");
    sim.runFor(2);
    const auto depths = sim.all<depth_t>("DEPTH");
    CHECK(depths.front().valid);
    CHECK_FALSE(depths.back().valid);
  }

  TEST_CASE("bad scenario values are rejected with the field named") {
    std::string error;
    CHECK_FALSE(parseFault("meltdown@5", error));
    CHECK(error.find("KIND") != std::string::npos);
    CHECK_FALSE(parseFault("stuck:sextant@5", error));
    CHECK(error.find("unknown sensor 'sextant'") != std::string::npos);
    CHECK_FALSE(parseFault("leak:nose@-3", error));
    CHECK_FALSE(parseCurrent("2knots@90", error));
    CHECK(error.find("KNOTS@BEARING") != std::string::npos);
    CHECK_FALSE(parseCurrent("2@400", error));
    CHECK_FALSE(parseObstacle("1,2,3", error));
    CHECK(error.find("X,Y,RADIUS,HEIGHT") != std::string::npos);
    CHECK_FALSE(parseObstacle("1,2,-3,4", error));
    CHECK_FALSE(parseStartPose("0,0,5,0", error));
    auto current = parseCurrent("2@334", error);
    REQUIRE(current);
    CHECK(current->speed_m_s == doctest::Approx(1.0289).epsilon(0.001));
  }
}

namespace {
// Each sensor's channel, configured rate and messages per sample (one leak_t per section, one
// actuator_status_t per actuator).
struct SensorStream {
  const char* channel;
  double rate_hz;
  std::size_t per_sample;
};
const std::vector<SensorStream> kStreams{
    {"DEPTH", 10, 1}, {"ALTIMETER", 5, 1}, {"ATTITUDE", 10, 1}, {"IMU", 20, 1},         {"DVL", 5, 1},
    {"GPS", 1, 1},    {"FLS", 5, 1},       {"LEAK", 4, 4},      {"TEMPERATURE", 1, 1}, {"BATTERY", 1, 1},
    {"ACTUATORS", 5, 3}};

// The sample times on a channel, read from whichever message type it carries.
std::vector<TimeUs> sampleTimes(const test::SimRecorder& sim, const std::string& channel) {
  std::vector<TimeUs> times;
  auto collect = [&]<class M>(M) {
    for (const M& m : sim.all<M>(channel)) times.push_back(m.utime);
  };
  if (channel == "DEPTH") collect(depth_t{});
  else if (channel == "ALTIMETER") collect(altimeter_t{});
  else if (channel == "ATTITUDE") collect(attitude_t{});
  else if (channel == "IMU") collect(imu_t{});
  else if (channel == "DVL") collect(dvl_t{});
  else if (channel == "GPS") collect(gps_fix_t{});
  else if (channel == "FLS") collect(sonar_scan_t{});
  else if (channel == "LEAK") collect(leak_t{});
  else if (channel == "TEMPERATURE") collect(temperature_t{});
  else if (channel == "BATTERY") collect(battery_t{});
  else if (channel == "ACTUATORS") collect(actuator_status_t{});
  return times;
}
}  // namespace

TEST_SUITE("test_sim_sensors") {
  TEST_CASE("every sensor keeps its configured rate exactly, whatever the physics rate (issue 7)") {
    // 50 Hz: the 20 Hz IMU falls between steps. 30 Hz: no step is a whole number of microseconds.
    // 47 Hz: almost no sample falls on a step.
    for (double physics_hz : {50.0, 30.0, 47.0}) {
      CAPTURE(physics_hz);
      SimSettings s;
      s.chart = Chart::flat(40, 500, 10);
      s.physics_hz = physics_hz;
      test::SimRecorder sim(std::move(s));
      sim.world.commandThruster(60);
      sim.world.commandFins(0.1, 0.05);
      const double duration_s = 60;
      sim.runFor(duration_s);
      CHECK(sim.world.now() == fromSeconds(duration_s));
      for (const SensorStream& stream : kStreams) {
        CAPTURE(stream.channel);
        const std::vector<TimeUs> times = sampleTimes(sim, stream.channel);
        const TimeUs period = fromSeconds(1 / stream.rate_hz);
        const auto in_window = std::count_if(times.begin(), times.end(), [&](TimeUs t) { return t < fromSeconds(duration_s); });
        // Samples at 0, T, 2T, ...: exactly duration * rate of them in [0, duration).
        CHECK(static_cast<std::size_t>(in_window) == static_cast<std::size_t>(duration_s * stream.rate_hz) * stream.per_sample);
        bool on_schedule = true, evenly_spaced = true;
        for (std::size_t i = 0; i < times.size(); ++i) {
          on_schedule = on_schedule && times[i] % period == 0;
          const std::size_t sample = i / stream.per_sample;
          evenly_spaced = evenly_spaced && times[i] == static_cast<TimeUs>(sample) * period;
        }
        CHECK(on_schedule);
        CHECK(evenly_spaced);
      }
    }
  }

  TEST_CASE("a rate whose period is not a whole number of microseconds stays on its schedule") {
    SimSettings s;
    s.chart = Chart::flat(40, 500, 10);
    s.sonar.rate_hz = 3;  // period 333333.3 us: adding a rounded period would drift 60 us a minute
    test::SimRecorder sim(std::move(s));
    sim.runFor(60);
    const std::vector<TimeUs> times = sampleTimes(sim, "FLS");
    REQUIRE(times.size() == 181);  // 0 .. 60 s inclusive
    for (std::size_t k = 0; k < times.size(); ++k) {
      CAPTURE(k);
      CHECK(times[k] == (static_cast<TimeUs>(k) * 1'000'000 + 1) / 3);  // k / 3 s to the nearest microsecond
    }
  }

  TEST_CASE("a late call gets one sample and the schedule does not slip") {
    Environment env(Chart::flat(30, 500, 10), {});
    LocalFrame frame(1.3171, 103.7482);
    SensorSuite suite(1, frame);
    std::size_t depth_samples = 0;
    const Emit count_depth = [&](std::string_view channel, std::shared_ptr<const AnyMessage>) {
      depth_samples += channel == "DEPTH";
    };
    const SensedWorld w = restingAt(5, 0);
    suite.sample(0, w, env, count_depth);
    CHECK(depth_samples == 1);
    CHECK(suite.nextDue() == 50'000);  // the IMU's next slot
    suite.sample(1'000'010, w, env, count_depth);  // ten depth slots missed, and late by 10 us
    CHECK(depth_samples == 2);
    CHECK(suite.nextDue() == 1'050'000);  // still on the grid, not 10 us late
  }
}
