// Issue 13: without the DVL's bottom lock (too high over the seabed, or the DVL lost) the Navigator
// dead-reckons on the water track, then on a thrust model, each plus the current last measured,
// and says so; a mission without headway aborts with the measured cause, never a guessed one.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "test_support.hpp"
#include "vehicle/navigator/navigator.hpp"
#include "vehicle/path_executor/no_progress.hpp"

using namespace starfish;

namespace {
constexpr TimeUs kDvlPeriod = 200'000;  // 5 Hz
const double kNorthAt1_5[3] = {1.5, 0, 0};  // body frame: 1.5 m/s ahead

// A vehicle heading north at 1.5 m/s through the water in a 0.5 m/s current towards the west, for
// `seconds`, its DVL giving bottom track (when `bottom`), water track, or nothing.
void fly(Navigator& nav, TimeUs& t, double seconds, bool bottom, bool water, double shaft_percent = 75) {
  const double over_ground[3] = {1.5, -0.5, 0};  // body frame heading north: forward is north, starboard east
  for (const TimeUs end = t + static_cast<TimeUs>(seconds * kMicrosPerSecond); t < end; t += kDvlPeriod) {
    nav.onAttitude(t, 0, 0, 0);
    nav.onShaftSpeed(t, shaft_percent);
    if (bottom || water) nav.onDvl(t, bottom, over_ground);
    if (water) nav.onWaterTrack(t, kNorthAt1_5);
    nav.propagate(t);
  }
}
}  // namespace

TEST_SUITE("test_dvl_loss") {
  TEST_CASE("bottom track and water track together measure the current (eq. 3.5.7)") {
    Navigator nav;
    nav.setInitialPosition(0, 0, 1);
    TimeUs t = 0;
    fly(nav, t, 120, true, true);
    CHECK(nav.velocitySource() == +nav_state_t::VELOCITY_BOTTOM_TRACK);
    CHECK(std::abs(nav.current().x()) < 1e-9);
    CHECK(nav.current().y() == doctest::Approx(-0.5));  // westward
  }

  TEST_CASE("bottom lock lost: the water track plus the current last measured carries the position") {
    Navigator nav;
    nav.setInitialPosition(0, 0, 1);
    TimeUs t = 0;
    fly(nav, t, 120, true, true);
    const nav_state_t before = nav.state(t);
    fly(nav, t, 100, false, true);
    const nav_state_t after = nav.state(t);
    CHECK(nav.velocitySource() == +nav_state_t::VELOCITY_WATER_TRACK);
    CHECK(after.velocity_source == +nav_state_t::VELOCITY_WATER_TRACK);
    CHECK_FALSE(after.velocity_valid);  // nothing measured over ground
    CHECK(after.position_m[0] - before.position_m[0] == doctest::Approx(150).epsilon(0.01));
    CHECK(after.position_m[1] - before.position_m[1] == doctest::Approx(-50).epsilon(0.01));
    // 3 % of 158 m run plus 0.02 m/s for 100 s, against bottom track's 1 %.
    CHECK(after.position_error_m - before.position_error_m == doctest::Approx(0.03 * std::hypot(150, 50) + 2).epsilon(0.02));
  }

  TEST_CASE("the DVL silent: the thrust model, calibrated on the water track, plus the current") {
    Navigator nav(2.5);  // a prior of 2.5 m/s at full shaft speed; the water track says 1.5 at 75 %: 2.0
    nav.setInitialPosition(0, 0, 1);
    TimeUs t = 0;
    fly(nav, t, 600, true, true);
    CHECK(nav.speedAtFullShaft() == doctest::Approx(2.0).epsilon(0.02));
    const nav_state_t before = nav.state(t);
    fly(nav, t, 100, false, false);
    const nav_state_t after = nav.state(t);
    CHECK(nav.velocitySource() == +nav_state_t::VELOCITY_THRUST_MODEL);
    CHECK(after.position_m[0] - before.position_m[0] == doctest::Approx(150).epsilon(0.03));
    CHECK(after.position_m[1] - before.position_m[1] == doctest::Approx(-50).epsilon(0.03));
    CHECK(after.position_error_m - before.position_error_m == doctest::Approx(0.10 * std::hypot(150, 50) + 5).epsilon(0.03));
  }

  TEST_CASE("no DVL, no shaft speed: no velocity, the position stays and its error grows 0.5 m/s") {
    Navigator nav;
    nav.setInitialPosition(10, 20, 1);
    for (TimeUs t = 0; t <= 10 * kMicrosPerSecond; t += kDvlPeriod) {
      nav.onAttitude(t, 0, 0, 0);
      nav.propagate(t);
    }
    const nav_state_t s = nav.state(10 * kMicrosPerSecond);
    CHECK(s.velocity_source == +nav_state_t::VELOCITY_NONE);
    CHECK(s.position_m[0] == 10);
    CHECK(s.position_m[1] == 20);
    CHECK(s.position_error_m == doctest::Approx(1 + 0.5 * 10));
  }

  TEST_CASE("the no-progress reason names what was measured, first cause first") {
    HeadwayEvidence e;
    e.thrust_commanded_percent = 80;
    e.thruster_answers = true;
    e.shaft_percent = 80;
    e.battery_valid = true;
    e.battery_remaining_wh = 100;
    e.velocity_source = nav_state_t::VELOCITY_BOTTOM_TRACK;
    e.water_speed_m_s = 1.6;
    e.water_speed_measured = true;
    e.to_waypoint = {1, 0};  // north
    e.current = {-1.8, 0};   // from the north, against
    CHECK(noProgressReason(e) ==
          "a current of 1.8 m/s from 0 deg, 1.8 m/s of it against 1.6 m/s through the water (DVL water track); "
          "velocity from the DVL's bottom track");
    e.current = {0, 0.3};
    CHECK(noProgressReason(e) ==
          "no headway at 1.6 m/s through the water (DVL water track), head current 0 m/s; velocity from the DVL's bottom track");
    e.water_speed_measured = false;
    e.velocity_source = nav_state_t::VELOCITY_THRUST_MODEL;
    CHECK(noProgressReason(e) ==
          "no headway at 1.6 m/s through the water (thrust model), head current 0 m/s; velocity from the thrust model (DVL lost)");
    e.velocity_source = nav_state_t::VELOCITY_NONE;
    CHECK(noProgressReason(e) == "no velocity estimate (no DVL, no thruster feedback): the position moves only with GPS fixes");
    e.shaft_percent = 0;
    CHECK(noProgressReason(e) == "the thruster turns at 0 % of full shaft speed for 80 % commanded");
    e.thruster_answers = false;
    CHECK(noProgressReason(e) == "the thruster's driver does not answer");
    e.battery_remaining_wh = 0;
    CHECK(noProgressReason(e) == "the battery is empty");
  }
}

TEST_SUITE("test_dvl_loss") {
  // Whether any event of the run starts with `prefix`.
  bool said(const nlohmann::json& summary, const std::string& prefix) {
    for (const auto& e : summary["events"])
      if (e["event"].get<std::string>().rfind(prefix, 0) == 0) return true;
    return false;
  }
  double distanceFromStart(const nlohmann::json& summary) {
    return std::hypot(summary["final_position"]["x"].get<double>(), summary["final_position"]["y"].get<double>());
  }

  TEST_CASE("seabed at 150 m, beyond bottom lock: the Fig. 5.2 loop flown on the water track, back within 15 m") {
    const test::Scenario s = test::runScenario("deep-water-no-bottom-lock");
    CHECK(s.summary["outcome"] == "COMPLETED");
    CHECK(s.summary["waypoints_reached"] == s.summary["waypoints_total"]);
    CHECK(said(s.summary, "no DVL bottom lock: velocity from the DVL's water track plus no current"));
    CHECK(distanceFromStart(s.summary) < 15);  // measured 6.9 m after 1164 s
  }

  TEST_CASE("the DVL lost at 60 s: the loop flown on the thrust model and the compass, back within 15 m") {
    const test::Scenario s = test::runScenario("dvl-dropout");
    CHECK(s.summary["outcome"] == "COMPLETED");
    CHECK(s.summary["waypoints_reached"] == s.summary["waypoints_total"]);
    CHECK(said(s.summary, "DVL lost: velocity from the thrust model ("));
    CHECK(distanceFromStart(s.summary) < 15);  // measured 4.5 m after 1178 s
  }

  TEST_CASE("a current stronger than the vehicle: the abort says so with the measured speeds") {
    const test::Scenario s = test::runScenario("current-too-strong");
    const std::string reason = s.summary["abort_reason"];
    CHECK(reason.rfind("no progress towards waypoint 0: a current of 2.", 0) == 0);
    CHECK(reason.find(" through the water (DVL water track); velocity from the DVL's bottom track") != std::string::npos);
  }
}
