// The thesis's simulation figures (5.2, 5.5, 5.6, 5.11) and two hazards as headless missions,
// asserted on the numbers `starfish sim --json` reports. Each runs by hand with
// tools/run-scenario.sh NAME (docs/scenarios.md).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <lcm/lcm-cpp.hpp>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <nlohmann/json.hpp>
#include <starfish/ground_truth_t.hpp>

#include "test_support.hpp"

using namespace starfish;

namespace {

using test::Scenario;
// What tests/scenarios/expected-outcomes allows the scenario: its outcomes (tools/run-scenario.sh's
// verdict) and its abort causes, each a '|' list.
struct Expected {
  std::vector<std::string> outcomes, causes;
};

std::vector<std::string> alternatives(const std::string& list) {
  std::vector<std::string> allowed;
  std::istringstream words(list);
  for (std::string word; std::getline(words, word, '|');) allowed.push_back(word);
  return allowed;
}

Expected expected(const std::string& name) {
  std::istringstream table(test::fileText(test::sourcePath("tests/scenarios/expected-outcomes")));
  for (std::string line; std::getline(table, line);) {
    std::istringstream fields(line);
    std::string scenario, outcomes, causes;
    if (fields >> scenario >> outcomes >> causes && scenario == name) return {alternatives(outcomes), alternatives(causes)};
  }
  return {};
}

Scenario run(const std::string& name) {
  Scenario s = test::runScenario(name);
  const Expected allowed = expected(name);
  CHECK_MESSAGE(std::ranges::find(allowed.outcomes, s.summary["outcome"].get<std::string>()) != allowed.outcomes.end(),
                name << ": the outcome tests/scenarios/expected-outcomes gives it");
  CHECK_MESSAGE(std::ranges::find(allowed.causes, s.summary["abort_cause"].get<std::string>()) != allowed.causes.end(),
                name << ": the abort_cause tests/scenarios/expected-outcomes gives it, not " << s.summary["abort_cause"]);
  return s;
}

// Figs 5.5-5.6: one 300 s keep, inside WaypointRadius at least 95 % of it, depth within 1 m.
void checkStationKeeping(const Scenario& s) {
  CHECK(s.summary["outcome"] == "COMPLETED");
  REQUIRE(s.summary["station_keeping"].size() == 1);
  const auto& keep = s.summary["station_keeping"][0];
  CHECK(keep["duration_s"].get<double>() == doctest::Approx(300).epsilon(0.01));
  CHECK(keep["within_radius_fraction"].get<double>() >= 0.95);
  CHECK(keep["depth_error_max_m"].get<double>() <= 1.0);
}

}  // namespace

TEST_SUITE("test_scenarios") {
  TEST_CASE("Fig. 5.2: in a 2-knot current at 90 deg both modes complete; path following tracks far better") {
    const Scenario waypoint = run("fig-5-2-waypoint");
    const Scenario path = run("fig-5-2-path");
    CHECK(waypoint.exit_code == 0);
    CHECK(path.exit_code == 0);
    CHECK(waypoint.summary["outcome"] == "COMPLETED");
    CHECK(path.summary["outcome"] == "COMPLETED");
    CHECK(path.summary["waypoints_reached"] == path.summary["waypoints_total"]);
    const double path_rms = path.summary["cross_track_rms_m"], waypoint_rms = waypoint.summary["cross_track_rms_m"];
    MESSAGE("cross-track rms: path " << path_rms << " m, waypoint " << waypoint_rms << " m");
    CHECK(path_rms < 5);
    CHECK(path_rms * 3 < waypoint_rms);
    CHECK(path.summary["max_turn_per_waypoint_deg"].get<double>() < 360);  // no loop around any waypoint
    CHECK(path.summary["collisions"] == 0);
    CHECK(path.summary["seabed_contacts"] == 0);
  }

  TEST_CASE("Fig. 5.5: 300 s of station keeping without current stays inside the radius and depth") {
    checkStationKeeping(run("fig-5-5-keeping"));
  }

  TEST_CASE("Fig. 5.6: 300 s of station keeping in 2 knots at 334 deg") {
    checkStationKeeping(run("fig-5-6-keeping-current"));
  }

  TEST_CASE("an open-ended station keeping waits for CONTINUE") {
    const Scenario continued = run("keeping-until-continue");
    CHECK(continued.summary["outcome"] == "COMPLETED");
    REQUIRE(continued.summary["station_keeping"].size() == 1);
    bool keeping_ended_on_continue = false;
    for (const auto& e : continued.summary["events"])
      if (e["event"] == "CONTINUE passed to Path_Executor") keeping_ended_on_continue = e["t"].get<double>() >= 400;
    CHECK(keeping_ended_on_continue);

    const Scenario waiting = run("keeping-without-continue");
    CHECK(waiting.exit_code == 1);
    CHECK(waiting.summary["outcome"] == "TIMEOUT");
    REQUIRE(waiting.summary["station_keeping"].size() == 1);
    CHECK(waiting.summary["station_keeping"][0]["duration_s"].get<double>() > 600);  // still keeping at the end
  }

  TEST_CASE("Fig. 5.11: the full mission on the terrain chart visits every waypoint without collision") {
    const Scenario s = run("fig-5-11-full-mission");
    CHECK(s.exit_code == 0);
    CHECK(s.summary["outcome"] == "COMPLETED");
    CHECK(s.summary["waypoints_reached"] == s.summary["waypoints_total"]);
    CHECK(s.summary["bearing_error_mean_deg"].get<double>() < 5);
    CHECK(s.summary["collisions"] == 0);
    CHECK(s.summary["seabed_contacts"] == 0);
    CHECK(s.summary["max_depth_m"].get<double>() < 15);
    CHECK(s.summary["min_altitude_m"].get<double>() > 1);
    CHECK(s.summary["distance_m"].get<double>() > 2000);
  }

  TEST_CASE("Figs 5.7-5.10: the four operator aborts surface and stop at their assigned places") {
    auto distance = [](const nlohmann::json& p, double x, double y) {
      return std::hypot(p["x"].get<double>() - x, p["y"].get<double>() - y);
    };
    const Scenario immediate = run("abort-immediate");
    CHECK(immediate.summary["outcome"] == "ABORTED");
    CHECK(immediate.summary["abort_mode"] == "immediate");
    REQUIRE(immediate.summary["abort_position"].is_object());
    const auto& at = immediate.summary["abort_position"];
    // Surfaces where it is: the climb from 6 m carries it on a few tens of metres at most.
    CHECK(distance(immediate.summary["final_position"], at["x"], at["y"]) < 40);
    const std::vector<std::tuple<const char*, const char*, double, double>> targets{
        {"abort-next-point", "next_point", 400, 100},  // the first mission point: next when aborted
        {"abort-to-start", "start", 0, 0},
        {"abort-to-destination", "destination", -100, 300},
    };
    for (const auto& [name, mode, x, y] : targets) {
      const std::string& shown_name = name;  // clang 14 cannot capture a structured binding
      CAPTURE(shown_name);
      const Scenario s = run(name);
      CHECK(s.summary["outcome"] == "ABORTED");
      CHECK(s.summary["abort_mode"] == mode);
      CHECK(distance(s.summary["final_position"], x, y) < 15);  // within WaypointRadius plus the coast
    }
    for (const char* name : {"abort-immediate", "abort-next-point", "abort-to-start", "abort-to-destination"}) {
      const Scenario s = run(name);
      CHECK(s.summary["final_position"]["z"].get<double>() > -0.5);  // on the surface
      CHECK(s.summary["collisions"] == 0);
      CHECK(s.summary["seabed_contacts"] == 0);
    }
  }

  TEST_CASE("after an operator STOP a later START restarts the stopped components and completes the mission") {
    const Scenario s = run("stop-then-start");
    CHECK(s.exit_code == 0);
    CHECK(s.summary["outcome"] == "COMPLETED");
    CHECK(s.summary["waypoints_reached"] == s.summary["waypoints_total"]);
    bool stopped = false, restarted = false, started_twice = false;
    int starts = 0;
    for (const auto& e : s.summary["events"]) {
      const std::string text = e["event"];
      stopped |= text == "mission stopped by the operator";
      restarted |= text == "Path_Executor in STOP: restart before the new mission" && e["t"].get<double>() >= 140;
      starts += text == "mission 1 started";
    }
    started_twice = starts == 2;
    CHECK(stopped);
    CHECK(restarted);
    CHECK(started_twice);
  }

  TEST_CASE("a planned transit of the coastal chart, with either planner, stays clear of shoals and the reserve") {
    for (const char* name : {"coastal-theta", "coastal-particle"}) {
      CAPTURE(name);
      const Scenario s = run(name);
      CHECK(s.summary["outcome"] == "COMPLETED");
      CHECK(s.summary["waypoints_reached"] == s.summary["waypoints_total"]);
      CHECK(s.summary["waypoints_total"].get<int>() > 3);  // the planner had to bend the legs
      CHECK(s.summary["collisions"] == 0);
      CHECK(s.summary["seabed_contacts"] == 0);
      CHECK(s.summary["min_altitude_m"].get<double>() > 3);  // MinimumAltitude held
    }
  }

  TEST_CASE("terrain following: 1.8 km at 5 m above the rolling terrain chart, altitude held within 1.25 m") {
    const Scenario s = run("terrain-following");
    CHECK(s.exit_code == 0);
    CHECK(s.summary["outcome"] == "COMPLETED");
    CHECK(s.summary["collisions"] == 0);
    CHECK(s.summary["seabed_contacts"] == 0);
    CHECK(s.summary["min_altitude_m"].get<double>() >= 3);  // MinimumAltitude
    // The charted up-slopes ahead, 5 m below the sonar, are terrain: no obstacle, no avoidance.
    CHECK(s.summary["obstacles_detected"] == 0);
    CHECK(s.summary["avoidance_manoeuvres"]["count"] == 0);
    REQUIRE(s.summary["altitude_legs"].size() == 1);
    const auto& leg = s.summary["altitude_legs"][0];
    MESSAGE("altitude held " << leg["min_m"] << "-" << leg["max_m"] << " m for 5 m");
    REQUIRE(leg["settled"] == true);
    CHECK(leg["min_m"].get<double>() >= 3.75);
    CHECK(leg["max_m"].get<double>() <= 6.25);
  }

  TEST_CASE("a target inside a forbidden zone is refused with the reason and the vehicle does not move") {
    const Scenario s = run("forbidden-target");
    CHECK(s.exit_code == 1);
    CHECK(s.summary["outcome"] == "ABORTED");
    CHECK(s.summary["abort_reason"].get<std::string>().find("forbidden zone 'marine_reserve'") != std::string::npos);
    CHECK(s.summary["distance_m"].get<double>() < 2);
  }

  TEST_CASE("a current stronger than the vehicle aborts for lack of progress instead of looping forever") {
    const Scenario s = run("current-too-strong");
    CHECK(s.exit_code == 1);
    CHECK(s.summary["outcome"] == "ABORTED");
    CHECK(s.summary["abort_reason"].get<std::string>().find("no progress") != std::string::npos);
    CHECK(s.summary["sim_time_s"].get<double>() < 600);
  }

  TEST_CASE("the speed reserve: a 3-knot current against the survey lines costs time, not the mission") {
    const Scenario s = run("lawnmower-3kn-against");
    CHECK(s.summary["outcome"] == "COMPLETED");
    CHECK(s.summary["waypoints_reached"] == s.summary["waypoints_total"]);
    bool raised = false;
    for (const auto& e : s.summary["events"]) raised |= e["event"].get<std::string>().rfind("speed raised to 2 m/s", 0) == 0;
    CHECK(raised);
  }

  TEST_CASE("a lawnmower in 1 knot across its lines: within 5 m of the active segment, turns included") {
    const Scenario s = run("lawnmower-1kn-across");
    CHECK(s.summary["outcome"] == "COMPLETED");
    CHECK(s.summary["cross_track_max_m"].get<double>() <= 5.0);
    CHECK(s.summary["turn_overshoot_max_m"].get<double>() <= 5.0);
    CHECK(s.summary["bearing_oscillation_pp_deg"].get<double>() < 1.0);
  }

  TEST_CASE("station keeping in 3 knots that carry the vehicle onto the point") {
    checkStationKeeping(run("keeping-3kn-following"));
  }

  TEST_CASE("an unknown cylinder on the first leg: found, marked and gone round, no collision") {
    const Scenario s = run("obstacle-first-leg");
    CHECK(s.summary["outcome"] == "COMPLETED");
    CHECK(s.summary["collisions"] == 0);
    CHECK(s.summary["seabed_contacts"] == 0);
    CHECK(s.summary["obstacles_detected"].get<int>() >= 1);
    CHECK(s.summary["avoidance_manoeuvres"]["depth"].get<int>() >= 1);
    int blind = 0;
    for (const auto& e : s.summary["events"]) blind += e["event"].get<std::string>().starts_with("obstacle detection blind");
    CHECK(blind == 0);
  }

  TEST_CASE("Fig. 5.3: two unknown cylinders on a straight path, depth mode: round them at depth, and back") {
    const Scenario s = run("fig-5-3-depth-mode");
    CHECK(s.summary["outcome"] == "COMPLETED");
    CHECK(s.summary["collisions"] == 0);
    CHECK(s.summary["seabed_contacts"] == 0);
    CHECK(s.summary["min_clearance_m"].get<double>() >= 5.0);  // the mission's SafetyDistance
    CHECK(s.summary["obstacles_detected"].get<int>() >= 2);     // both in the Chart Room afterwards
    CHECK(s.summary["avoidance_manoeuvres"]["depth"] == 2);
    CHECK(s.summary["max_depth_m"].get<double>() <= 21.0);      // held its 20 m
    // It left the path sideways (the cross-track error) and rejoined it before the end.
    CHECK(s.summary["cross_track_max_m"].get<double>() >= 8.0);
    int passed = 0;
    for (const auto& e : s.summary["events"]) passed += e["event"].get<std::string>().ends_with("passed; back on the path");
    CHECK(passed == 2);
    const double final_y = s.summary["final_position"]["y"];
    CHECK(std::abs(final_y) < 3.0);
  }

  TEST_CASE("Fig. 5.4: the same two cylinders in altitude mode: over them on the xy path, and back down") {
    const test::TempDir dir("fig-5-4");
    const std::string log = dir.file("fig-5-4.lcm");
    const Scenario s = test::runScenario("fig-5-4-altitude-mode", " --log " + log);
    // Over each cylinder (tops at 15 m, 5 m radius) the vehicle was above its top by SafetyDistance.
    lcm::LogFile file(log, "r");
    REQUIRE(file.good());
    double deepest_over[2] = {-1, -1};
    const double centres[2][2] = {{150, 2}, {300, -3}};
    for (const lcm::LogEvent* e = file.readNextEvent(); e; e = file.readNextEvent()) {
      if (e->channel != "SIM_TRUTH") continue;
      ground_truth_t truth{};
      if (truth.decode(e->data, 0, e->datalen) < 0) continue;
      for (int c = 0; c < 2; ++c)
        if (std::hypot(truth.position_m[0] - centres[c][0], truth.position_m[1] - centres[c][1]) < 5)
          deepest_over[c] = std::max(deepest_over[c], -truth.position_m[2]);
    }
    for (const double depth : deepest_over) {
      CHECK(depth > 0);             // it passed over the cylinder, not round it
      CHECK(depth <= 15.0 - 2.0);  // and SafetyDistance above its top
    }
    CHECK(s.summary["outcome"] == "COMPLETED");
    CHECK(s.summary["collisions"] == 0);
    CHECK(s.summary["seabed_contacts"] == 0);
    CHECK(s.summary["min_clearance_m"].get<double>() >= 2.0);  // the mission's SafetyDistance
    CHECK(s.summary["obstacles_detected"].get<int>() >= 2);
    CHECK(s.summary["avoidance_manoeuvres"]["altitude"] == 2);
    CHECK(s.summary["avoidance_manoeuvres"]["depth"] == 0);
    CHECK(s.summary["cross_track_max_m"].get<double>() <= 5.0);  // stayed on the xy path
    const double final_depth = -s.summary["final_position"]["z"].get<double>();
    CHECK(final_depth == doctest::Approx(20).epsilon(0.05));  // back at the leg's depth
  }

  TEST_CASE("altitude mode in a following current: where it cannot go over in time, a safe stop that names it") {
    // Measured limit (docs/obstacles.md): a 0.5 m/s current behind the vehicle brings it within
    // SafetyDistance of the first cylinder before the Chart Room's bound is proven; it must stop
    // short, not drift onto it.
    const Scenario s = run("fig-5-4-following-current");
    CHECK(s.summary["collisions"] == 0);
    CHECK(s.summary["seabed_contacts"] == 0);
    if (s.summary["outcome"] != "COMPLETED") {
      CHECK(s.summary["outcome"] == "ABORTED");
      CHECK(s.summary["abort_reason"].get<std::string>().find("the obstacle at") != std::string::npos);
    }
  }

  TEST_CASE("a ring of unknown cylinders round the destination: no way through, a safe abort that names it") {
    const Scenario s = run("obstacle-ring-no-way");
    CHECK(s.summary["outcome"] == "ABORTED");
    CHECK(s.summary["collisions"] == 0);
    CHECK(s.summary["seabed_contacts"] == 0);
    CHECK(s.summary["replans"].get<int>() >= 1);
    CHECK(s.summary["abort_reason"].get<std::string>().starts_with("no way past the obstacle"));
  }

  TEST_CASE("hills the vehicle's flat chart does not show: no collision, MinimumAltitude kept, in both modes") {
    for (const char* name : {"unknown-hills-depth-mode", "unknown-hills-altitude-mode"}) {
      CAPTURE(name);
      const Scenario s = run(name);
      CHECK(s.summary["collisions"] == 0);
      CHECK(s.summary["seabed_contacts"] == 0);
      CHECK(s.summary["min_altitude_m"].get<double>() >= 3.0 - 0.5);
      CHECK(s.summary["outcome"] == "COMPLETED");
    }
  }

  TEST_CASE("a leak: the Safety_Officer drops the ballast and cuts the power within 1 s, the vehicle surfaces") {
    const Scenario s = run("leak-emergency");
    CHECK(s.exit_code == 1);
    CHECK(s.summary["outcome"] == "EMERGENCY");
    REQUIRE(s.summary["safety_actions"].size() == 1);
    const auto& action = s.summary["safety_actions"][0];
    CHECK(action["action"] == "EMERGENCY");
    CHECK(action["t"].get<double>() >= 100.0);
    CHECK(action["t"].get<double>() <= 101.0);
    bool ballast = false, power = false;
    for (const auto& e : s.summary["events"]) {
      const std::string text = e["event"];
      ballast = ballast || (text.starts_with("ballast released") && e["t"].get<double>() <= 101.0);
      power = power || (text.starts_with("power cut") && e["t"].get<double>() <= 101.0);
    }
    CHECK(ballast);
    CHECK(power);
    CHECK(-s.summary["final_position"]["z"].get<double>() < 0.5);  // afloat
    // The dark vehicle's beacon gives its GPS position once it has surfaced.
    bool beacon = false;
    for (const auto& e : s.summary["events"])
      beacon = beacon || (e["source"] == "Emergency_Beacon" && e["event"].get<std::string>().starts_with("emergency beacon: GPS lat "));
    CHECK(beacon);
    // ...and the mothership hears it over the acoustic link, as an MDAT_STATE from the beacon's modem.
    REQUIRE(s.summary["link"]["beacon_heard_s"].is_number());
    CHECK(s.summary["link"]["beacon_heard_s"].get<double>() > 100.0);
  }

  TEST_CASE("the Captain killed mid-mission, then a leak: the Safety_Officer still drops the ballast and cuts the power") {
    const Scenario s = run("leak-captain-dead");
    CHECK(s.summary["outcome"] == "EMERGENCY");
    REQUIRE(s.summary["safety_actions"].size() == 1);
    // Sent at 100 s: in the mothership's next slot (105 s: 7 s into the 14 s cycle), 3.2 s in the
    // water, acted on at once.
    CHECK(s.summary["safety_actions"][0]["t"].get<double>() <= 105 + 3.2 + 0.5);
    bool captain_heard_after_kill = false;
    for (const auto& e : s.summary["events"])
      captain_heard_after_kill = captain_heard_after_kill || (e["source"] == "Captain" && e["t"].get<double>() > 60.5);
    CHECK_FALSE(captain_heard_after_kill);  // it really was dead
    CHECK(-s.summary["final_position"]["z"].get<double>() < 0.5);
  }

  TEST_CASE("the Health_Monitor hung: the Captain's restart cannot reach it, and the Safety_Officer has the mission aborted") {
    const Scenario s = run("health-monitor-dead");
    CHECK(s.summary["outcome"] == "ABORTED");
    CHECK(s.summary["abort_reason"].get<std::string>().starts_with("safety: no health records from Health_Monitor"));
    bool restarted = false;
    for (const auto& e : s.summary["events"])
      restarted = restarted || (e["source"] == "Captain" && e["event"].get<std::string>().starts_with("Health_Monitor ") &&
                                e["event"].get<std::string>().ends_with(": restart") && e["t"].get<double>() <= 100 + 2.5);
    CHECK(restarted);
  }

  TEST_CASE("a killed component: silent 2 s, the Captain restarts it (a new process), the mission completes") {
    const Scenario s = run("killed-component-restarted");
    CHECK(s.summary["outcome"] == "COMPLETED");
    CHECK(s.summary["waypoints_reached"] == s.summary["waypoints_total"]);
    bool restarted = false;
    for (const auto& e : s.summary["events"])
      restarted = restarted || (e["source"] == "Captain" && e["event"].get<std::string>().starts_with("Health_Monitor silent for") &&
                                e["t"].get<double>() <= 300 + 2.5);
    CHECK(restarted);
    CHECK(s.summary["safety_actions"].size() <= 1);  // at most the Safety_Officer's own RESTART request
  }

  TEST_CASE("a component killed again and again: restarted twice, the third failure within 60 s aborts") {
    const Scenario s = run("killed-again-and-again");
    CHECK(s.summary["outcome"] == "ABORTED");
    CHECK(s.summary["abort_reason"].get<std::string>().starts_with("Health_Monitor keeps failing (silent for"));
    CHECK(-s.summary["final_position"]["z"].get<double>() < 0.5);
  }

  TEST_CASE("the Path_Executor killed mid-mission: its restart loses the mission, aborted; the idle hull rises by itself") {
    const Scenario s = run("path-executor-killed");
    CHECK(s.summary["outcome"] == "ABORTED");
    CHECK(s.summary["abort_reason"] == "Path_Executor restarted mid-mission");
    CHECK(-s.summary["final_position"]["z"].get<double>() < 0.5);
  }

  TEST_CASE("MODIFY_PATH mid-mission: a point on land, one in a forbidden zone and one too deep are refused, the path flown stays; two new points are flown") {
    const Scenario s = run("modify-path");
    CHECK(s.summary["outcome"] == "COMPLETED");
    std::vector<std::pair<double, std::string>> answers;
    for (const auto& e : s.summary["events"])
      if (e["source"] == "Captain" && e["event"].get<std::string>().starts_with("MODIFY_PATH ") &&
          !e["event"].get<std::string>().ends_with("passed to Task_Planner"))
        answers.emplace_back(e["t"].get<double>(), e["event"].get<std::string>());
    REQUIRE(answers.size() == 4);
    CHECK(answers[0].second == "MODIFY_PATH refused: leg 0 (x=300 y=1800): target is on land (the chart's 3 m above the water)");
    CHECK(answers[1].second == "MODIFY_PATH refused: leg 1 (x=650 y=0): target is in the forbidden zone 'marine_reserve'");
    CHECK(answers[2].second.starts_with("MODIFY_PATH flown: 3 waypoints"));
    CHECK(answers[3].second.starts_with("MODIFY_PATH refused: MODIFY_PATH point 1: depth 60 m is outside 0 to 49 m"));
    const double sent[] = {60, 90, 120, 130};
    // Each answered after the acoustic link's delay: a slot of the mothership's (one a 14 s TDMA
    // cycle, so the command at 130 s waits behind the one at 120 s), 3.2 s in the water.
    for (std::size_t k = 0; k < answers.size(); ++k) CHECK(answers[k].first - sent[k] <= 2 * 14 + 3.2 + 0.5);
    // The two new points were flown: the run ends at the second, on the surface.
    CHECK(s.summary["waypoints_reached"] == s.summary["waypoints_total"]);
    CHECK(std::hypot(s.summary["final_position"]["x"].get<double>() - 200, s.summary["final_position"]["y"].get<double>() - 100) < 15);
  }

  TEST_CASE("going round an obstacle takes the vehicle out of the mission's 20 m corridor: aborted, the area named, surfaced") {
    const Scenario s = run("operating-area");
    CHECK(s.summary["outcome"] == "ABORTED");
    const std::string reason = s.summary["abort_reason"];
    CHECK(reason.starts_with("safety: position x="));
    CHECK(reason.ends_with(" outside the mission's OperatingArea"));
    CHECK(s.summary["collisions"] == 0);
    CHECK(s.summary["seabed_contacts"] == 0);
    CHECK(-s.summary["final_position"]["z"].get<double>() < 0.5);
  }

  TEST_CASE("the altimeter lost on an altitude leg: aborted within 5 s of the altitude going, surfaced") {
    const Scenario s = run("altimeter-lost");
    CHECK(s.summary["outcome"] == "ABORTED");
    CHECK(s.summary["abort_reason"] == "safety: no altitude for 5 s on altitude leg 0");
    REQUIRE(s.summary["safety_actions"].size() >= 1);
    CHECK(s.summary["safety_actions"][0]["t"].get<double>() <= 200 + 2 + 5 + 0.5);  // 2 s stale, then 5 s
    CHECK(-s.summary["final_position"]["z"].get<double>() < 0.5);
  }

  TEST_CASE("MODIFY_PATH of a later leg while keeping station: the keep runs its 300 s, not more, then the new point is flown") {
    const Scenario s = run("modify-path-keeping");
    CHECK(s.summary["outcome"] == "COMPLETED");
    REQUIRE(s.summary["station_keeping"].size() == 1);
    CHECK(s.summary["station_keeping"][0]["duration_s"].get<double>() == doctest::Approx(300).epsilon(0.01));
    CHECK(s.summary["waypoints_reached"] == s.summary["waypoints_total"]);
    CHECK(std::hypot(s.summary["final_position"]["x"].get<double>() - 300, s.summary["final_position"]["y"].get<double>() - 100) < 15);
  }

  TEST_CASE("a battery draining fast: the Safety_Officer has the mission aborted before it is empty") {
    const Scenario s = run("low-battery-abort");
    CHECK(s.summary["outcome"] == "ABORTED");
    CHECK(s.summary["abort_reason"].get<std::string>().starts_with("safety: battery"));
    REQUIRE(s.summary["safety_actions"].size() == 1);
    CHECK(s.summary["safety_actions"][0]["action"] == "ABORT");
    CHECK(-s.summary["final_position"]["z"].get<double>() < 0.5);  // the abort surfaced it
  }

  TEST_CASE("the depth sensor stuck as the vehicle dives over a 16 m seabed: aborted and surfaced before MinimumAltitude is broken") {
    const Scenario s = run("stuck-depth-dive");
    CHECK(s.summary["outcome"] == "ABORTED");
    CHECK(s.summary["abort_reason"].get<std::string>().starts_with("safety: depth: stuck"));
    REQUIRE(s.summary["safety_actions"].size() >= 1);
    CHECK(s.summary["safety_actions"][0]["t"].get<double>() <= 1148 + 5.0);
    CHECK(s.summary["min_altitude_m"].get<double>() > 1.0);  // MinimumAltitude of the mission
    CHECK(-s.summary["final_position"]["z"].get<double>() < 0.5);  // surfaced on the DVL's depth, not the stuck one
  }

  TEST_CASE("the compass stuck as the vehicle turns: aborted within 5 s on the IMU's disagreement, and surfaced") {
    // Default mission: the compass sticks at 2027 s, as the turn after waypoint 3 begins.
    const Scenario s = run("stuck-compass-turn");
    CHECK(s.summary["outcome"] == "ABORTED");
    const std::string reason = s.summary["abort_reason"];
    CHECK(reason.starts_with("safety: attitude: stuck: heading moved "));
    CHECK(reason.find(" while the IMU turned ") != std::string::npos);
    REQUIRE(s.summary["safety_actions"].size() >= 1);
    CHECK(s.summary["safety_actions"][0]["t"].get<double>() <= 2027 + 5.5);  // before the flat line, 5.6 s after the sticking
    CHECK(-s.summary["final_position"]["z"].get<double>() < 0.5);
  }

  TEST_CASE("pitch beyond a 10 deg limit for 3 s: aborted, the limit named") {
    const Scenario s = run("pitch-limit-abort");
    CHECK(s.summary["outcome"] == "ABORTED");
    const std::string reason = s.summary["abort_reason"];
    CHECK(reason.starts_with("safety: pitch "));
    CHECK(reason.ends_with(" deg beyond 10 deg"));
    CHECK(-s.summary["final_position"]["z"].get<double>() < 0.5);
  }

  TEST_CASE("the operator's EMERGENCY is the Safety_Officer's emergency action") {
    const Scenario s = run("operator-emergency");
    CHECK(s.summary["outcome"] == "EMERGENCY");
    REQUIRE(s.summary["safety_actions"].size() == 1);
    CHECK(s.summary["safety_actions"][0]["reason"] == "operator EMERGENCY");
    // Sent at 100 s: in the mothership's slot at 105 s, 3.2 s in the water, acted on at once.
    CHECK(s.summary["safety_actions"][0]["t"].get<double>() <= 105 + 3.2 + 0.5);
    CHECK(-s.summary["final_position"]["z"].get<double>() < 0.5);
  }

  TEST_CASE("starfish sim records every channel in an LCM log that LogFile reads back") {
    const test::TempDir dir("sim-log");
    const std::string log = dir.file("sim.lcm");
    const auto r = test::runCommand(test::starfishBinary() + " sim " + test::sourcePath("missions/scenarios/hazards.xml") +
                                    " --mission 2 --seabed-depth 40 --max-time 60 --log " + log + " --json");
    CHECK(r.exit_code == 1);  // TIMEOUT at the run's limit
    lcm::LogFile file(log, "r");
    REQUIRE(file.good());
    std::map<std::string, int> counts;
    for (const lcm::LogEvent* e = file.readNextEvent(); e; e = file.readNextEvent()) ++counts[e->channel];
    for (const char* channel : {"SIM_CLOCK", "SIM_TRUTH", "DEPTH", "FLS", "NAV_STATE", "THRUSTER_CMD", "MISSION_PATH",
                                "MISSION_STATE", "OPERATOR_COMMAND", "C2_STATUS_CAPTAIN", "HEALTH"})
      CHECK_MESSAGE(counts[channel] > 0, channel);
    CHECK(counts["SIM_TRUTH"] == doctest::Approx(600).epsilon(0.02));  // 10 Hz for 60 s
  }

  TEST_CASE("the whole stack is deterministic for a seed: the same run twice gives the same summary") {
    auto summary = [](const std::string& seed) {
      const auto r = test::runCommand(test::starfishBinary() + " sim " + test::sourcePath("missions/default.xml") + " --chart " +
                                      test::sourcePath("missions/charts/terrain-15m.grid") +
                                      " --current 0.5@45 --current-variation 0.05 --max-time 600 --json --seed " + seed);
      auto json = nlohmann::json::parse(r.output, nullptr, false);
      REQUIRE_FALSE(json.is_discarded());
      json.erase("wall_time_s");
      json.erase("real_time_factor");
      return json;
    };
    const auto a = summary("3"), b = summary("3"), c = summary("4");
    CHECK(a == b);
    CHECK(a["final_position"] != c["final_position"]);
  }

  TEST_CASE("starfish sim rejects bad arguments with one line and exit 2") {
    const std::string sim = test::starfishBinary() + " sim " + test::sourcePath("missions/default.xml");
    const std::vector<std::pair<std::string, std::string>> cases{
        {" --current 2knots", "starfish sim: current '2knots': expected KNOTS@BEARING"},
        {" --obstacle 1,2", "starfish sim: obstacle '1,2': expected X,Y,RADIUS,HEIGHT"},
        {" --command dance@3", "starfish sim: command 'dance@3': unknown command 'dance'"},
        {" --fault meltdown@3", "starfish sim: fault 'meltdown@3': expected KIND"},
        {" --mission 9", "default.xml: no mission number 9 in the script"},
        {" --chart /nonexistent.grid", "/nonexistent.grid: cannot open file"},
        {" --nav sideways", "starfish sim: --nav: sideways not in {path,waypoint}"},
        {" --command modify_path:2@5", "starfish sim: command 'modify_path:2@5': expected modify_path:INDEX:X,Y,DEPTH[;X,Y,DEPTH]...@SECONDS"},
        {" --command modify_path:1:5,5@5", "starfish sim: command 'modify_path:1:5,5@5': point '5,5' is not X,Y,DEPTH"},
        {" --command 'modify_path:1:1,1,1;2,2,2;3,3,3;4,4,4;5,5,5@5'", "MODIFY_PATH carries at most 4 points"},
        {" --limit maximum_pitch=10", "starfish sim: limit 'maximum_pitch=10': expected NAME=VALUE with NAME one of maximum_depth_m, "},
        {" --limit maximum_depth_m=nan", "starfish sim: limit 'maximum_depth_m=nan': maximum_depth_m must be a number from 1 to 11000"},
        {" --limit maximum_pitch_deg=200", "starfish sim: limit 'maximum_pitch_deg=200': maximum_pitch_deg must be a number from 1 to 90"},
        {" --limit maximum_pitch_deg", "starfish sim: limit 'maximum_pitch_deg': expected NAME=VALUE"},
        {" --fault kill:Nobody@10", "--fault: fault 'kill:Nobody@10': no component 'Nobody' in the vehicle configuration"},
        {" --fault kill:Simulator@10", "--fault: fault 'kill:Simulator@10': the Simulator is the world, not a component of the vehicle"},
        {" --fault kill:Captain,3@10", "starfish sim: fault 'kill:Captain,3@10': kill takes no FACTOR or DURATION"},
        {" --fault hang:Captain@10+5", "starfish sim: fault 'hang:Captain@10+5': hang takes no FACTOR or DURATION"},
        {" --target 1,nan", "starfish sim: target '1,nan': 'nan' is not a finite number (expected X,Y)"},
        {" --target 1", "starfish sim: target '1': expected X,Y"},
        {" --target 1e6,0", "starfish sim: target '1e6,0': X and Y must be within 100000 m of the origin"},
        {" --target 5000,0", "--target: target 5000,0 is off the chart (x -3000..3000, y -3000..3000)"},
    };
    test::checkOneLineRefusals(sim, cases);
  }

  TEST_CASE("tools/run-scenario.sh gives the scenario's verdict, not the mission's outcome") {
    std::set<std::string> listed;
    std::istringstream table(test::fileText(test::sourcePath("tests/scenarios/expected-outcomes")));
    for (std::string line; std::getline(table, line);)
      if (!line.empty() && line[0] != '#') listed.insert(line.substr(0, line.find(' ')));
    for (const auto& entry : std::filesystem::directory_iterator(test::sourcePath("tests/scenarios")))
      if (entry.path().extension() == ".args") CHECK_MESSAGE(listed.contains(entry.path().stem().string()), entry.path());
    const std::string script = test::sourcePath("tools/run-scenario.sh");
    // payload-not-attached must FAIL (the mission's exit 1): the scenario passes.
    const auto passed = test::runCommand(script + " payload-not-attached");
    CHECK(passed.exit_code == 0);
    CHECK(passed.output.find("outcome: FAILED") != std::string::npos);
    CHECK(passed.output.find("run-scenario: payload-not-attached passed: outcome FAILED, as expected") != std::string::npos);
    // The same run stopped at 1 s, before its START: not what the scenario expects.
    const auto failed = test::runCommand(script + " payload-not-attached --max-time 1 --json");
    CHECK(failed.exit_code == 1);
    CHECK(failed.output.find("run-scenario: payload-not-attached FAILED: outcome TIMEOUT, expected FAILED") != std::string::npos);
    const auto unknown = test::runCommand(script + " no-such-scenario");
    CHECK(unknown.exit_code == 2);
  }

  TEST_CASE("a side-scan leg over two targets finds both within 5 m; a target outside the swath is not found") {
    const Scenario s = run("side-scan-targets");
    CHECK(s.exit_code == 0);
    CHECK(s.summary["outcome"] == "COMPLETED");
    std::map<int, int> found;  // true target index -> detections
    for (const auto& d : s.summary["targets_detected"]) {
      REQUIRE(d["target"].is_number());
      const int target = d["target"];
      MESSAGE("target " << target << ": error " << d["error_m"].get<double>() << " m, ground range "
                        << d["ground_range_m"].get<double>() << " m, confidence " << d["confidence"].get<double>());
      CHECK(target != 2);  // 70 m across the track: beyond the 49 m swath at 10 m altitude
      CHECK(d["error_m"].get<double>() < 5);
      ++found[target];
    }
    CHECK(found[0] == 1);  // 12 m to starboard, passed abeam once
    CHECK(found[1] == 1);  // 20 m to port
    CHECK_FALSE(found.contains(2));
    bool switched_on = false, switched_off = false;
    for (const auto& e : s.summary["events"]) {
      switched_on |= e["event"] == "SIDESONARSCAN on: leg 1 (the whole leg)";
      switched_off |= e["event"] == "SIDESONARSCAN off: leg 1 ended";
    }
    CHECK(switched_on);
    CHECK(switched_off);
  }

  TEST_CASE("the side scan failing mid-leg: the Captain's rule 14 aborts, the mission still needing it; no safety action") {
    // The SIDESONARSCAN's pings stop at 158 s, between the two targets.
    const Scenario s = run("side-scan-dropout");
    CHECK(s.summary["outcome"] == "ABORTED");
    CHECK(s.summary["abort_reason"] == "payload SIDESONARSCAN failed: Side_Scan_Scientist reports FAILED: no ping for 2 s");
    CHECK(s.summary["abort_mode"] == "immediate");
    CHECK(s.summary["safety_actions"].empty());  // the Health_Monitor's payload record is INFO
    double aborted_at = -1;
    for (const auto& e : s.summary["events"])
      if (e["event"].get<std::string>().starts_with("mission aborted (immediate): payload SIDESONARSCAN failed")) aborted_at = e["t"];
    CHECK(aborted_at > 158);
    CHECK(aborted_at <= 158 + 3.0);  // the Scientist's 2 s ping timeout, then the Chief_Scientist and the Captain
    std::set<int> found;
    for (const auto& d : s.summary["targets_detected"]) found.insert(d["target"].get<int>());
    CHECK(found == std::set<int>{0});  // the one passed before the dropout
    CHECK(-s.summary["final_position"]["z"].get<double>() < 0.5);
  }

  TEST_CASE("a payload mission on a vehicle without that payload is refused before the start") {
    const Scenario s = run("payload-not-attached");
    CHECK(s.exit_code == 1);
    CHECK(s.summary["outcome"] == "FAILED");
    CHECK(s.summary["abort_reason"] ==
          "START refused: leg 1 needs payload SIDESONARSCAN, which this vehicle does not carry");
    CHECK(s.summary["distance_m"].get<double>() < 1);  // it never moved
    CHECK(s.summary["targets_detected"].empty());
    const auto check = test::runCommand("cd " + test::sourcePath("") + " && " + test::starfishBinary() +
                                        " mission check missions/scenarios/side-scan.xml --config "
                                        "tests/data/vehicle-without-side-scan.xml");
    CHECK(check.exit_code == 2);
    CHECK(check.output ==
          "missions/scenarios/side-scan.xml:9: mission 1 leg 1: payload 'SIDESONARSCAN' is not attached to the vehicle "
          "of tests/data/vehicle-without-side-scan.xml (it carries ADVANCED_NAVIGATION)\n");
    const auto fits = test::runCommand("cd " + test::sourcePath("") + " && " + test::starfishBinary() +
                                       " mission check missions/scenarios/side-scan.xml --config vehicle/config/starfish.xml");
    CHECK(fits.exit_code == 0);
  }

  TEST_CASE("a vehicle without the Advanced Navigation payload has no DVL: its Navigator says so and dead-reckons on thrust") {
    const auto r = test::runCommand("cd " + test::sourcePath("") + " && " + test::starfishBinary() +
                                    " sim missions/default.xml --config tests/data/vehicle-without-dvl.xml --max-time 20 --json");
    const auto summary = nlohmann::json::parse(r.output, nullptr, false);
    REQUIRE_FALSE(summary.is_discarded());
    bool said = false, thrust_model = false;
    for (const auto& e : summary["events"]) {
      said |= e["source"] == "Navigator" &&
              e["event"] == "no DVL on this vehicle (no advanced_navigation payload): dead reckoning on the thrust model and the compass";
      thrust_model |= e["source"] == "Navigator" && e["event"].get<std::string>().rfind("velocity from the thrust model (", 0) == 0;
    }
    CHECK(said);
    CHECK(thrust_model);
  }
}
