#include <doctest/doctest.h>

#include <random>

#include "common/mission_script.hpp"
#include "test_support.hpp"

using namespace starfish;

namespace {

std::string wrap(const std::string& legs, const std::string& parameters =
                     R"(<parameters CruisingSpeed="1" SafetyDistance="2" WaypointRadius="10" MaximumDepth="50" MinimumAltitude="1"/>)") {
  return "<missions>\n<mission no=\"1\" TimeOut=\"10\">\n" + parameters + "\n" + legs + "\n</mission>\n</missions>\n";
}

// Parses and returns the first error; the line must be the one named.
Diagnostic firstError(const std::string& text) {
  Diagnostics d;
  auto script = parseMissionScript(text, "m.xml", d);
  CHECK_FALSE(script.has_value());
  for (const auto& item : d.all())
    if (item.level == Diagnostic::Level::Error) return item;
  FAIL("no error reported");
  return {};
}

}  // namespace

TEST_SUITE("test_mission_script") {
  TEST_CASE("the corrected Table 3.1 parses into both missions with effective parameters") {
    Diagnostics d;
    auto script = loadMissionScript(test::sourcePath("missions/thesis-table-3-1.xml"), d);
    REQUIRE(script.has_value());
    CHECK(d.all().empty());
    REQUIRE(script->missions.size() == 2);
    const Mission& m1 = *script->find(1);
    CHECK(m1.timeout_min == 60);
    REQUIRE(m1.legs.size() == 5);
    CHECK(m1.legs[1].type == LegType::StationKeeping);
    CHECK(m1.legs[1].duration_s == 100);
    CHECK(m1.legs[0].x == -399);
    CHECK(m1.legs[0].y == 947);
    CHECK(m1.legs[0].z == -5);
    const Mission& m2 = *script->find(2);
    CHECK(m2.defaults.minimum_altitude_m == 4);
    CHECK_FALSE(m2.legs[2].duration_s.has_value());
    REQUIRE(m2.legs[1].payloads.size() == 1);
    CHECK(m2.legs[1].payloads[0].device == "SIDESONARSCAN");
    CHECK(m2.legs[1].payloads[0].duration_s == 10);
  }

  TEST_CASE("mission 2 translates into the task sequence of Fig. 3.2") {
    Diagnostics d;
    auto script = loadMissionScript(test::sourcePath("missions/thesis-table-3-1.xml"), d);
    REQUIRE(script);
    auto tasks = toTaskSequence(*script->find(2));
    using T = MissionTask::Type;
    REQUIRE(tasks.size() == 6);
    CHECK(tasks[0].type == T::Steer);
    CHECK(tasks[0].x == 200);
    CHECK(tasks[1].type == T::PayloadOn);
    CHECK(tasks[1].device == "SIDESONARSCAN");
    CHECK(tasks[1].duration_s == 10);
    CHECK(tasks[2].type == T::Steer);
    CHECK(tasks[2].leg == 1);
    CHECK(tasks[3].type == T::PayloadOff);
    CHECK(tasks[4].type == T::StationKeeping);
    CHECK(tasks[4].duration_s < 0);  // open-ended: until CONTINUE
    CHECK(tasks[5].type == T::Steer);
    CHECK(tasks[5].z == 0);
    for (const auto& t : tasks) CHECK(t.parameters.minimum_altitude_m == 4);
  }

  TEST_CASE("leg overrides change only that leg's effective parameters") {
    Diagnostics d;
    auto script = loadMissionScript(test::sourcePath("tests/data/missions/good.xml"), d);
    REQUIRE(script);
    const Mission& m = script->missions.at(0);
    CHECK(m.legs[0].parameters.waypoint_radius_m == 5);
    CHECK(m.legs[0].parameters.maximum_depth_m == 30);
    CHECK(m.legs[0].parameters.cruising_speed_m_s == 1.2);
    CHECK(m.legs[1].parameters.waypoint_radius_m == 8);
    CHECK(m.legs[1].duration_s == 0);
    CHECK(m.legs[0].payloads.size() == 2);
    CHECK_FALSE(m.legs[0].payloads[0].duration_s.has_value());
  }

  TEST_CASE("the thesis's DTD (Table 3.2) in the document is accepted") {
    const std::string text = R"(<?xml version="1.0"?>
<!DOCTYPE missions [
  <!ELEMENT missions (mission*)>
  <!ATTLIST mission no ID #REQUIRED>
]>
)" + wrap(R"(<leg type="STEER" x="1" y="2" z="-3"/>)");
    Diagnostics d;
    CHECK(parseMissionScript(text, "m.xml", d).has_value());
  }

  TEST_CASE("each class of bad input names the file, line and field") {
    SUBCASE("not well-formed: the thesis's Table 3.1 as printed") {
      auto e = firstError(wrap("<leg type=\"STEER\" x=\"1\" y=\"2\" z=\"-3\" >\n<leg type=\"STEER\" x=\"1\" y=\"2\" z=\"-3\"/>"));
      CHECK(e.message.find("not well-formed") != std::string::npos);
      CHECK(e.file == "m.xml");
      CHECK(e.line > 0);
    }
    SUBCASE("unknown leg type") {
      auto e = firstError(wrap("<leg type=\"HOVER\" x=\"1\" y=\"2\" z=\"-3\"/>"));
      CHECK(e.line == 4);
      CHECK(e.message.find("unknown leg type 'HOVER'") != std::string::npos);
    }
    SUBCASE("missing attribute") {
      auto e = firstError(wrap("<leg type=\"STEER\" x=\"1\" z=\"-3\"/>"));
      CHECK(e.line == 4);
      CHECK(e.message.find("missing attribute 'y'") != std::string::npos);
    }
    SUBCASE("non-numeric attribute") {
      auto e = firstError(wrap("<leg type=\"STEER\" x=\"ten\" y=\"2\" z=\"-3\"/>"));
      CHECK(e.message.find("'x' is not a number") != std::string::npos);
    }
    SUBCASE("non-finite attribute") {
      auto e = firstError(wrap("<leg type=\"STEER\" x=\"1\" y=\"nan\" z=\"-3\"/>"));
      CHECK(e.message.find("'y' is not a finite number") != std::string::npos);
      auto e2 = firstError(wrap("<leg type=\"STEER\" x=\"1e999\" y=\"1\" z=\"-3\"/>"));
      CHECK(e2.message.find("'x' is not a finite number") != std::string::npos);
    }
    SUBCASE("z above the surface") {
      auto e = firstError(wrap("<leg type=\"STEER\" x=\"1\" y=\"2\" z=\"3\"/>"));
      CHECK(e.message.find("above the surface") != std::string::npos);
    }
    SUBCASE("deeper than MaximumDepth, unless the leg overrides it") {
      auto e = firstError(wrap("<leg type=\"STEER\" x=\"1\" y=\"2\" z=\"-60\"/>"));
      CHECK(e.message.find("deeper than MaximumDepth") != std::string::npos);
      Diagnostics d;
      CHECK(parseMissionScript(wrap("<leg type=\"STEER\" x=\"1\" y=\"2\" z=\"-60\"><parameter MaximumDepth=\"70\"/></leg>"),
                               "m.xml", d));
    }
    SUBCASE("negative speed, radius and duration") {
      auto e = firstError(wrap("<leg type=\"STEER\" x=\"1\" y=\"2\" z=\"-3\"/>",
                               R"(<parameters CruisingSpeed="-1" SafetyDistance="2" WaypointRadius="10" MaximumDepth="50" MinimumAltitude="1"/>)"));
      CHECK(e.line == 3);
      CHECK(e.message.find("'CruisingSpeed' must be positive") != std::string::npos);
      auto r = firstError(wrap("<leg type=\"STEER\" x=\"1\" y=\"2\" z=\"-3\"><parameter WaypointRadius=\"-2\"/></leg>"));
      CHECK(r.message.find("'WaypointRadius' must be positive") != std::string::npos);
      auto t = firstError(wrap("<leg type=\"STATIONKEEPING\" duration=\"-5\" x=\"1\" y=\"2\" z=\"-3\"/>"));
      CHECK(t.message.find("'duration' must be non-negative") != std::string::npos);
      auto p = firstError(wrap("<leg type=\"STEER\" x=\"1\" y=\"2\" z=\"-3\">\n<payload device=\"X\" duration=\"-1\"/></leg>"));
      CHECK(p.line == 5);
    }
    SUBCASE("missing parameters") {
      auto e = firstError(wrap("<leg type=\"STEER\" x=\"1\" y=\"2\" z=\"-3\"/>",
                               R"(<parameters CruisingSpeed="1" SafetyDistance="2" WaypointRadius="10" MaximumDepth="50"/>)"));
      CHECK(e.message.find("missing attribute 'MinimumAltitude'") != std::string::npos);
      auto none = firstError("<missions><mission no=\"1\" TimeOut=\"5\"><leg type=\"STEER\" x=\"1\" y=\"2\" z=\"-3\"/></mission></missions>");
      CHECK(none.message.find("missing <parameters>") != std::string::npos);
    }
    SUBCASE("duplicate mission numbers") {
      const std::string m = "<mission no=\"3\" TimeOut=\"5\"><parameters CruisingSpeed=\"1\" SafetyDistance=\"2\" WaypointRadius=\"10\" MaximumDepth=\"50\" MinimumAltitude=\"1\"/><leg type=\"STEER\" x=\"1\" y=\"2\" z=\"-3\"/></mission>\n";
      auto e = firstError("<missions>\n" + m + m + "</missions>");
      CHECK(e.line == 3);
      CHECK(e.message.find("duplicate mission number 3 (first on line 2)") != std::string::npos);
    }
    SUBCASE("a mission without legs") {
      auto e = firstError(wrap(""));
      CHECK(e.line == 2);
      CHECK(e.message.find("no <leg>") != std::string::npos);
    }
    SUBCASE("duration on a STEER leg") {
      auto e = firstError(wrap("<leg type=\"STEER\" duration=\"5\" x=\"1\" y=\"2\" z=\"-3\"/>"));
      CHECK(e.message.find("only applies to STATIONKEEPING") != std::string::npos);
    }
    SUBCASE("wrong root, empty input, garbage") {
      CHECK(firstError("<mission/>").message.find("root element must be <missions>") != std::string::npos);
      CHECK(firstError("").message.find("not well-formed") != std::string::npos);
      CHECK(firstError(std::string("\x89PNG\r\n\x1a\n\0\0\0", 11)).message.find("NUL byte") != std::string::npos);
    }
  }

  TEST_CASE("a leg may hold an altitude above the seabed instead of a depth") {
    Diagnostics d;
    auto script = parseMissionScript(wrap(R"(<leg type="STEER" x="1" y="2" altitude="3"/>)"), "m.xml", d);
    REQUIRE(script);
    CHECK(d.all().empty());
    const Leg& leg = script->missions[0].legs[0];
    CHECK(leg.altitude_m == 3);
    CHECK(leg.z == 0);
    CHECK(toTaskSequence(script->missions[0])[0].altitude_m == 3);
  }

  TEST_CASE("an altitude leg's errors, word for word") {
    auto error = [](const std::string& leg) { return firstError(wrap(leg)).str(); };
    CHECK(error(R"(<leg type="STEER" x="1" y="2" z="-3" altitude="3"/>)") ==
          "m.xml:4: <leg>: give either 'z' or 'altitude', not both");
    CHECK(error(R"(<leg type="STEER" x="1" y="2"/>)") == "m.xml:4: <leg>: missing attribute 'z' or 'altitude'");
    CHECK(error(R"(<leg type="STEER" x="1" y="2" altitude="0"/>)") ==
          "m.xml:4: <leg>: attribute 'altitude' must be positive, got 0");
    CHECK(error(R"(<leg type="STEER" x="1" y="2" altitude="low"/>)") ==
          "m.xml:4: <leg>: attribute 'altitude' is not a number: 'low'");
    CHECK(error(R"(<leg type="STEER" x="1" y="2" altitude="0.5"/>)") ==
          "m.xml:4: <leg>: altitude 0.5 m is below MinimumAltitude 1 m");
    CHECK(error(R"(<leg type="STEER" x="1" y="2" altitude="2"><parameter MinimumAltitude="3"/></leg>)") ==
          "m.xml:4: <leg>: altitude 2 m is below MinimumAltitude 3 m");  // the leg's effective MinimumAltitude
  }

  TEST_CASE("a leg within the depth-keeping margin of MaximumDepth or MinimumAltitude is refused, word for word") {
    auto error = [](const std::string& leg) { return firstError(wrap(leg)).str(); };
    CHECK(error(R"(<leg type="STEER" x="1" y="2" z="-49.5"/>)") ==
          "m.xml:4: <leg>: leg depth 49.5 m is within the 1 m depth-keeping margin of MaximumDepth 50 m");
    CHECK(error(R"(<leg type="STEER" x="1" y="2" altitude="1.5"/>)") ==
          "m.xml:4: <leg>: altitude 1.5 m is within the 1 m depth-keeping margin of MinimumAltitude 1 m");
    Diagnostics d;
    CHECK(parseMissionScript(wrap(R"(<leg type="STEER" x="1" y="2" z="-49"/><leg type="STEER" x="1" y="2" altitude="2"/>)"),
                             "m.xml", d));  // exactly the margin away: legal
  }

  TEST_CASE("AvoidanceMode: depth by default, altitude on request, per leg; anything else is an error") {
    const std::string leg = R"(<leg type="STEER" x="1" y="2" z="-3"/>)";
    const std::string altitude_leg = R"(<leg type="STEER" x="1" y="2" z="-3"><parameter AvoidanceMode="altitude"/></leg>)";
    Diagnostics d;
    auto script = parseMissionScript(wrap(leg + "\n" + altitude_leg), "m.xml", d);
    REQUIRE(script);
    CHECK(d.all().empty());
    CHECK(script->missions[0].legs[0].parameters.avoidance == AvoidanceMode::Depth);
    CHECK(script->missions[0].legs[1].parameters.avoidance == AvoidanceMode::Altitude);
    CHECK(firstError(wrap(leg, R"(<parameters CruisingSpeed="1" SafetyDistance="2" WaypointRadius="10" MaximumDepth="50" )"
                               R"(MinimumAltitude="1" AvoidanceMode="sideways"/>)"))
              .str() == "m.xml:3: <parameters>: attribute 'AvoidanceMode' must be depth or altitude, got sideways");
  }

  TEST_CASE("OperatingArea: a mission parameter polygon every leg lies in; its errors word for word") {
    const std::string params = R"(<parameters CruisingSpeed="1" SafetyDistance="2" WaypointRadius="10" MaximumDepth="50" )"
                               R"(MinimumAltitude="1" OperatingArea=")";
    const std::string leg = R"(<leg type="STEER" x="10" y="20" z="-3"/>)";
    Diagnostics d;
    auto script = parseMissionScript(wrap(leg, params + R"(0,0 100,0 100,100 0,100"/>)"), "m.xml", d);
    REQUIRE(script);
    CHECK(script->missions[0].operating_area.size() == 4);
    CHECK(script->missions[0].operating_area[1].x == 100);
    CHECK(firstError(wrap(leg, params + R"(0,0 100,0 100,5"/>)")).str() ==
          "m.xml:4: leg at x=10 y=20 is outside the mission's OperatingArea");
    CHECK(firstError(wrap(leg, params + R"(0,0 100,0"/>)")).str() ==
          "m.xml:3: <parameters>: attribute 'OperatingArea' needs at least 3 vertices");
    CHECK(firstError(wrap(leg, params + R"(-50,-10 500,10 500,-10 -50,10"/>)")).str() ==
          "m.xml:3: <parameters>: attribute 'OperatingArea' has crossing edges (1 and 3)");
    CHECK(firstError(wrap(leg, params + R"(0,0 0,0 0,0"/>)")).str() == "m.xml:3: <parameters>: attribute 'OperatingArea' encloses no area");
    CHECK(firstError(wrap(leg, params + R"(0,0 100,x 5,5"/>)")).str() ==
          "m.xml:3: <parameters>: attribute 'OperatingArea' bad vertex '100,x' (expected X,Y)");
    CHECK(firstError(wrap(R"(<leg type="STEER" x="1" y="2" z="-3"><parameter OperatingArea="0,0 1,0 1,1"/></leg>)")).str() ==
          "m.xml:4: <parameter>: attribute 'OperatingArea' is the mission's, not a leg's");
  }

  TEST_CASE("LostLink: continue by default, abort_to_start on request, the mission's only; errors word for word") {
    const std::string params = R"(<parameters CruisingSpeed="1" SafetyDistance="2" WaypointRadius="10" MaximumDepth="50" )"
                               R"(MinimumAltitude="1")";
    const std::string leg = R"(<leg type="STEER" x="10" y="20" z="-3"/>)";
    Diagnostics d;
    auto plain = parseMissionScript(wrap(leg), "m.xml", d);
    REQUIRE(plain);
    CHECK(plain->missions[0].lost_link == LostLinkRule::Continue);
    auto aborting = parseMissionScript(wrap(leg, params + R"( LostLink="abort_to_start"/>)"), "m.xml", d);
    REQUIRE(aborting);
    CHECK(aborting->missions[0].lost_link == LostLinkRule::AbortToStart);
    CHECK(firstError(wrap(leg, params + R"( LostLink="wait"/>)")).str() ==
          "m.xml:3: <parameters>: attribute 'LostLink' must be continue or abort_to_start, got wait");
    CHECK(firstError(wrap(R"(<leg type="STEER" x="1" y="2" z="-3"><parameter LostLink="continue"/></leg>)")).str() ==
          "m.xml:4: <parameter>: attribute 'LostLink' is the mission's, not a leg's");
  }

  TEST_CASE("unknown elements and attributes warn with their line but do not fail") {
    Diagnostics d;
    auto script = parseMissionScript(wrap("<leg type=\"STEER\" x=\"1\" y=\"2\" z=\"-3\" colour=\"red\"/>\n<waypoint/>"), "m.xml", d);
    REQUIRE(script);
    REQUIRE(d.all().size() == 2);
    CHECK(d.all()[0].str() == "m.xml:4: warning: <leg>: unknown attribute 'colour' ignored");
    CHECK(d.all()[1].line == 5);
  }

  // A hang would be the suite's timeout (CTest's --timeout): no wall-clock bound here, which a busy
  // machine would break.
  TEST_CASE("hostile input ends with an error or a result, never a crash") {
    SUBCASE("entity expansion tricks") {
      const std::string laughs = R"(<?xml version="1.0"?>
<!DOCTYPE lolz [<!ENTITY lol "lol"><!ENTITY lol2 "&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;">
<!ENTITY lol3 "&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;">]>
<missions><mission no="1" TimeOut="5"><parameters CruisingSpeed="&lol3;" SafetyDistance="2" WaypointRadius="10" MaximumDepth="50" MinimumAltitude="1"/>
<leg type="STEER" x="1" y="2" z="-3"/></mission></missions>)";
      Diagnostics d;
      CHECK_FALSE(parseMissionScript(laughs, "m.xml", d));
    }
    SUBCASE("deep nesting") {
      std::string deep;
      for (int i = 0; i < 100000; ++i) deep += "<a>";
      Diagnostics d;
      CHECK_FALSE(parseMissionScript(deep, "m.xml", d));
    }
    SUBCASE("many legs") {
      std::string legs;
      for (int i = 0; i < 50000; ++i) legs += "<leg type=\"STEER\" x=\"1\" y=\"2\" z=\"-3\"/>\n";
      Diagnostics d;
      CHECK_FALSE(parseMissionScript(wrap(legs), "m.xml", d));  // one error, at the 257th (test_messages.cpp)
      CHECK(d.all().size() == 1);
    }
    SUBCASE("random bytes") {
      std::mt19937 rng(1234);
      for (int round = 0; round < 200; ++round) {
        std::string junk(static_cast<std::size_t>(rng() % 2000), ' ');
        for (auto& c : junk) c = static_cast<char>(rng() % 256);
        if (round % 2 == 0) junk = wrap(junk);
        Diagnostics d;
        parseMissionScript(junk, "m.xml", d);
      }
    }
  }

  TEST_CASE("every number of a mission has a physical range; beyond it is an error at its line, word for word") {
    const std::string p = R"(CruisingSpeed="1" SafetyDistance="2" WaypointRadius="10" MaximumDepth="50" MinimumAltitude="1")";
    auto parameters = [&](const std::string& name, const std::string& value) {
      std::string text = p;
      const auto at = text.find(name + "=\"");
      const auto end = text.find('"', at + name.size() + 2);
      return "<parameters " + text.replace(at, end - at + 1, name + "=\"" + value + "\"") + "/>";
    };
    const std::string leg = "<leg type=\"STEER\" x=\"1\" y=\"2\" z=\"-3\"/>";
    const std::vector<std::pair<std::string, std::string>> cases{
        {wrap(leg, parameters("SafetyDistance", "1e5")), "m.xml:3: <parameters>: attribute 'SafetyDistance' must be at most 1000 m, got 1e5"},
        {wrap(leg, parameters("CruisingSpeed", "11")), "m.xml:3: <parameters>: attribute 'CruisingSpeed' must be at most 10 m/s, got 11"},
        {wrap(leg, parameters("WaypointRadius", "5000")), "m.xml:3: <parameters>: attribute 'WaypointRadius' must be at most 1000 m, got 5000"},
        {wrap(leg, parameters("MaximumDepth", "20000")), "m.xml:3: <parameters>: attribute 'MaximumDepth' must be at most 11000 m, got 20000"},
        {wrap(leg, parameters("MinimumAltitude", "1e300")),
         "m.xml:3: <parameters>: attribute 'MinimumAltitude' must be at most 1000 m, got 1e300"},
        {wrap(leg, parameters("SafetyDistance", "nan")), "m.xml:3: <parameters>: attribute 'SafetyDistance' is not a finite number: 'nan'"},
        {wrap("<leg type=\"STEER\" x=\"1\" y=\"2\" z=\"-3\"><parameter SafetyDistance=\"1e6\"/></leg>"),
         "m.xml:4: <parameter>: attribute 'SafetyDistance' must be at most 1000 m, got 1e6"},
        {wrap("<leg type=\"STEER\" x=\"1e308\" y=\"2\" z=\"-3\"/>"), "m.xml:4: <leg>: attribute 'x' must be within 1e+06 m of the origin, got 1e308"},
        {wrap("<leg type=\"STEER\" x=\"1\" y=\"-2e6\" z=\"-3\"/>"), "m.xml:4: <leg>: attribute 'y' must be within 1e+06 m of the origin, got -2e6"},
        {wrap("<leg type=\"STEER\" x=\"1\" y=\"2\" altitude=\"2e4\"/>"), "m.xml:4: <leg>: attribute 'altitude' must be at most 11000 m, got 2e4"},
        {wrap("<leg type=\"STATIONKEEPING\" x=\"1\" y=\"2\" z=\"-3\" duration=\"1e308\"/>"),
         "m.xml:4: <leg>: attribute 'duration' must be at most 1e+06 s, got 1e308"},
        {wrap("<leg type=\"STEER\" x=\"1\" y=\"2\" z=\"-3\">\n<payload device=\"X\" duration=\"1e7\"/></leg>"),
         "m.xml:5: <payload>: attribute 'duration' must be at most 1e+06 s, got 1e7"},
        {"<missions>\n<mission no=\"1\" TimeOut=\"1e308\">\n<parameters " + p + "/>\n" + leg + "\n</mission>\n</missions>\n",
         "m.xml:2: <mission>: attribute 'TimeOut' must be at most 1e+05 minutes, got 1e308"},
        {wrap(leg, "<parameters " + p + " OperatingArea=\"0,0 2e6,0 0,10\"/>"),
         "m.xml:3: <parameters>: attribute 'OperatingArea' has a vertex farther than 1e+06 m from the origin in x or y"},
    };
    for (const auto& c : cases) {  // not a structured binding: clang 14 cannot capture one (CAPTURE)
      CAPTURE(c.first);
      CHECK(firstError(c.first).str() == c.second);
    }
  }

  TEST_CASE("a mission checked against the vehicle and the chart: speed, depth and extent at the leg's line") {
    Diagnostics d;
    const auto script = parseMissionScript(
        wrap("<leg type=\"STEER\" x=\"100\" y=\"2\" z=\"-3\"><parameter CruisingSpeed=\"3\"/></leg>\n"
             "<leg type=\"STEER\" x=\"5000\" y=\"2\" z=\"-45\"/>",
             R"(<parameters CruisingSpeed="1" SafetyDistance="2" WaypointRadius="10" MaximumDepth="100" MinimumAltitude="1"/>)"),
        "m.xml", d);
    REQUIRE(script);
    MissionSurroundings around;
    around.maximum_speed_m_s = 2;
    around.maximum_depth_m = 40;
    around.chart = MissionSurroundings::Extent{-3000, 3000, -3000, 3000, "the chart c.grid"};
    checkMissionWithin(script->missions[0], around, "m.xml", d);
    CHECK(test::linesOf(d) == std::vector<std::string>{
                                  "m.xml:4: mission 1 leg 0: CruisingSpeed 3 m/s is more than the vehicle's maximum speed 2 m/s",
                                  "m.xml:5: mission 1 leg 1: depth 45 m is deeper than the vehicle's maximum depth 40 m",
                                  "m.xml:5: mission 1 leg 1: x=5000 y=2 is off the chart c.grid (x -3000..3000, y -3000..3000)"});
    const auto r = test::runCommand(test::starfishBinary() + " mission check " + test::sourcePath("missions/default.xml") +
                                    " --chart " + test::sourcePath("missions/charts/terrain-15m.grid"));
    CHECK(r.exit_code == 0);
  }

  TEST_CASE("starfish mission check: exit 0 and both sequences for the thesis file; FILE:LINE and exit 2 otherwise") {
    auto ok = test::runCommand(test::starfishBinary() + " mission check " + test::sourcePath("missions/thesis-table-3-1.xml"));
    CHECK(ok.exit_code == 0);
    CHECK(ok.output.find("mission 1") != std::string::npos);
    CHECK(ok.output.find("PAYLOAD_ON      SIDESONARSCAN for 10.0 s") != std::string::npos);
    CHECK(ok.output.find("keep until CONTINUE") != std::string::npos);

    auto json = test::runCommand(test::starfishBinary() + " mission check --json --mission 2 " +
                                 test::sourcePath("missions/thesis-table-3-1.xml"));
    CHECK(json.exit_code == 0);
    CHECK(json.output.find("\"device\": \"SIDESONARSCAN\"") != std::string::npos);
    CHECK(json.output.find("\"duration_s\": null") != std::string::npos);

    auto altitude = test::runCommand(test::starfishBinary() + " mission check " +
                                     test::sourcePath("missions/scenarios/terrain-following.xml"));
    CHECK(altitude.exit_code == 0);
    CHECK(altitude.output.find("STEER           to x=100.0 y=1800.0 altitude=5.0 (above the seabed)") != std::string::npos);
    auto altitude_json = test::runCommand(test::starfishBinary() + " mission check --json " +
                                          test::sourcePath("missions/scenarios/terrain-following.xml"));
    CHECK(altitude_json.output.find("\"altitude\": 5.0") != std::string::npos);

    auto missing = test::runCommand(test::starfishBinary() + " mission check --mission 9 " +
                                    test::sourcePath("missions/thesis-table-3-1.xml"));
    CHECK(missing.exit_code == 2);
    CHECK(missing.output.find("no mission number 9") != std::string::npos);

    const test::TempDir dir("mission-check");
    const std::string bad_mission = dir.file("bad_mission.xml");
    auto bad = test::runCommand("printf '<missions>\\n<mission no=\"1\" TimeOut=\"5\">\\n</missions>' > " + bad_mission +
                                " && " + test::starfishBinary() + " mission check " + bad_mission);
    CHECK(bad.exit_code == 2);
    CHECK(bad.output.find(bad_mission + ":") == 0);

    auto no_file = test::runCommand(test::starfishBinary() + " mission check /nonexistent.xml");
    CHECK(no_file.exit_code == 2);
    CHECK(no_file.output.find("/nonexistent.xml: cannot open file") != std::string::npos);

    auto bad_arg = test::runCommand(test::starfishBinary() + " mission check --mission abc x.xml");
    CHECK(bad_arg.exit_code == 2);
    CHECK(bad_arg.output.rfind("starfish: ", 0) == 0);
  }
}
