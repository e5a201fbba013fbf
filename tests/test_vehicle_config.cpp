#include <doctest/doctest.h>

#include "common/component_registry.hpp"
#include "common/vehicle_config.hpp"
#include "test_support.hpp"
#include "sim/simulator_component.hpp"
#include "vehicle/components.hpp"

using namespace starfish;

namespace {

// Builds every container of `config` on a throw-away bus; findings go to `d`.
std::size_t buildAll(const VehicleConfig& config, Diagnostics& d) {
  InMemoryBus bus;
  ComponentRegistry registry;
  registerVehicleComponents(registry);
  sim::registerSimComponents(registry);
  return registry.build(config, bus, d).size();
}

}  // namespace

TEST_SUITE("test_vehicle_config") {
  TEST_CASE("the shipped STARFISH configurations load and build without findings") {
    const char* file = "vehicle/config/starfish.xml";
    SUBCASE("hardware") {}
    SUBCASE("with the simulator") { file = "vehicle/config/starfish-sim.xml"; }
    CAPTURE(file);
    Diagnostics d;
    auto config = loadVehicleConfig(test::sourcePath(file), d);
    REQUIRE(config);
    for (const auto& item : d.all()) MESSAGE(item.str());
    CHECK(d.all().empty());
    CHECK(config->name == "STARFISH");
    CHECK(config->limits.maximum_depth_m == 50);
    CHECK_FALSE(config->containers.empty());
    const std::size_t built = buildAll(*config, d);
    for (const auto& item : d.all()) MESSAGE(item.str());
    CHECK(d.all().empty());
    CHECK(built == config->containers.size());
  }

  TEST_CASE("unknown keys warn with FILE:LINE; bad values are errors") {
    const std::string text = R"(<vehicle name="T" channel_prefix="SF2_" wheels="4">
  <limits maximum_depth_m="30" maximum_pitch_deg="abc"/>
  <container name="health" rate_hz="2">
    <component type="Health_Monitor" publish_period_s="1" colour="blue"/>
  </container>
</vehicle>)";
    Diagnostics d;
    auto config = parseVehicleConfig(text, "v.xml", d);
    CHECK_FALSE(config);
    const auto lines = test::linesOf(d);
    REQUIRE(lines.size() == 2);
    CHECK(lines[0] == "v.xml:1: warning: <vehicle>: unknown attribute 'wheels' ignored");
    CHECK(lines[1] == "v.xml:2: <limits>: attribute 'maximum_pitch_deg' is not a number: 'abc'");
  }

  TEST_CASE("component settings nobody reads are reported at the component's line") {
    const std::string text = R"(<vehicle>
  <container name="health" rate_hz="2">
    <component type="Health_Monitor" colour="blue" publish_period_s="x"/>
  </container>
</vehicle>)";
    Diagnostics d;
    auto config = parseVehicleConfig(text, "v.xml", d);
    REQUIRE(config);
    buildAll(*config, d);
    const auto lines = test::linesOf(d);
    REQUIRE(lines.size() == 2);
    CHECK(lines[0] == "v.xml:3: warning: Health_Monitor: unknown setting 'colour' ignored");
    CHECK(lines[1] == "v.xml:3: Health_Monitor: publish_period_s='x' is not a finite number");
  }

  TEST_CASE("structural errors") {
    auto error_of = [](const std::string& text) {
      Diagnostics d;
      CHECK_FALSE(parseVehicleConfig(text, "v.xml", d));
      for (const auto& item : d.all())
        if (item.level == Diagnostic::Level::Error) return item.str();
      return std::string("none");
    };
    CHECK(error_of("<vehicle/>") == "v.xml:1: <vehicle>: no <container>");
    CHECK(error_of("<vehicle><container name=\"a\" rate_hz=\"0\"/></vehicle>") ==
          "v.xml:1: <container>: attribute 'rate_hz' must be in (0, 1000]");
    CHECK(error_of("<vehicle channel_prefix=\"bad.prefix\"><container name=\"a\" rate_hz=\"1\"/></vehicle>") ==
          "v.xml:1: <vehicle>: attribute 'channel_prefix' must use only A-Z, 0-9 and _");
    CHECK(error_of("<vehicle>\n<container name=\"a\" rate_hz=\"1\"/>\n<container name=\"a\" rate_hz=\"1\"/></vehicle>") ==
          "v.xml:3: <container>: duplicate container name 'a'");
    CHECK(error_of("<vehicle><container name=\"a\" rate_hz=\"1\"><component/></container></vehicle>") ==
          "v.xml:1: <component>: missing attribute 'type'");
    CHECK(error_of("<vehicle>") .find("not well-formed") != std::string::npos);
  }

  TEST_CASE("payload sections: the shipped vehicle carries the DVL's payload and the side scan") {
    Diagnostics d;
    auto config = loadVehicleConfig(test::sourcePath("vehicle/config/starfish.xml"), d);
    REQUIRE(config);
    CHECK(config->carriesDvl());
    const PayloadConfig* side_scan = config->findPayload("SIDESONARSCAN");
    REQUIRE(side_scan);
    CHECK(side_scan->type == PayloadConfig::Type::SideScan);
    CHECK(side_scan->scientist == "Side_Scan_Scientist");
    CHECK(side_scan->range_m == 50);
    CHECK(side_scan->minimum_altitude_m == 3);
    CHECK(side_scan->maximum_altitude_m == 25);
    CHECK(config->findPayload("ADVANCED_NAVIGATION"));
    const auto none = parseVehicleConfig("<vehicle><container name=\"a\" rate_hz=\"1\"/></vehicle>", "v.xml", d);
    REQUIRE(none);
    CHECK_FALSE(none->carriesDvl());
  }

  TEST_CASE("bad payload sections are FILE:LINE errors") {
    const std::string text = R"(<vehicle>
  <payload name="ADVANCED_NAVIGATION" type="advanced_navigation" range_m="50"/>
  <payload name="ADVANCED_NAVIGATION" type="advanced_navigation"/>
  <payload name="SONAR" type="multibeam"/>
  <payload type="side_scan" scientist="Side_Scan_Scientist"/>
  <payload name="SSS" type="side_scan"/>
  <payload name="SSS2" type="side_scan" scientist="Nobody" range_m="-5"/>
  <payload name="SSS3" type="side_scan" scientist="Nobody" minimum_altitude_m="20" maximum_altitude_m="10"/>
  <payload name="SSS4" type="side_scan" scientist="Nobody" range_m="NaN"/>
  <payload name="SSS5" type="side_scan" scientist="Nobody"/>
  <container name="a" rate_hz="1"/>
</vehicle>)";
    Diagnostics d;
    CHECK_FALSE(parseVehicleConfig(text, "v.xml", d));
    const auto lines = test::linesOf(d);
    const std::vector<std::string> expected{
        "v.xml:2: warning: <payload>: unknown attribute 'range_m' ignored",
        "v.xml:3: <payload>: duplicate payload name 'ADVANCED_NAVIGATION'",
        "v.xml:4: <payload>: attribute 'type' must be advanced_navigation or side_scan, not 'multibeam'",
        "v.xml:5: <payload>: missing attribute 'name'",
        "v.xml:6: <payload>: missing attribute 'scientist'",
        "v.xml:7: <payload>: attribute 'range_m' must be in (0, 500] metres",
        "v.xml:8: <payload>: the altitude band must rise from minimum_altitude_m to maximum_altitude_m below range_m",
        "v.xml:9: <payload>: attribute 'range_m' is not a finite number: 'NaN'",
        "v.xml:10: <payload>: scientist 'Nobody' is not a component of this vehicle",
    };
    CHECK(lines == expected);
  }

  TEST_CASE("an unknown component type is an error naming the line and the known types") {
    const std::string text = "<vehicle>\n<container name=\"a\" rate_hz=\"1\">\n<component type=\"Navigatorr\"/>\n</container></vehicle>";
    Diagnostics d;
    auto config = parseVehicleConfig(text, "v.xml", d);
    REQUIRE(config);
    buildAll(*config, d);
    REQUIRE(d.hasErrors());
    CHECK(d.all()[0].str().rfind("v.xml:3: unknown component type 'Navigatorr' (known: ", 0) == 0);
  }

  TEST_CASE("a bad simulator setting is a configuration error at its line") {
    const std::string text = "<vehicle>\n<container name=\"sim\" rate_hz=\"50\" drives_clock=\"true\">\n"
                             "<component type=\"Simulator\" current=\"fast@north\" chart=\"/nonexistent.grid\"/>\n</container></vehicle>";
    Diagnostics d;
    auto config = parseVehicleConfig(text, "v.xml", d);
    REQUIRE(config);
    CHECK(config->hasClockDriver());
    buildAll(*config, d);
    const auto lines = test::linesOf(d);
    REQUIRE(lines.size() == 2);
    CHECK(lines[0] == "v.xml:3: Simulator: chart: /nonexistent.grid: cannot open file");
    CHECK(lines[1].rfind("v.xml:3: Simulator: current 'fast@north': expected KNOTS@BEARING", 0) == 0);
  }

  TEST_CASE("the simulated vehicle runs as threads of one process on the simulator's clock") {
    auto run = test::runCommand(test::starfishBinary() + " vehicle --config " + test::sourcePath("vehicle/config/starfish-sim.xml") +
                                " --lcm-url 'udpm://239.255.76.67:7695?ttl=0' --warp 20 --duration 10");
    CHECK(run.exit_code == 0);
  }

  TEST_CASE("runner commands reject bad arguments and bad configurations with exit 2") {
    auto no_config = test::runCommand(test::starfishBinary() + " vehicle --config /nonexistent.xml");
    CHECK(no_config.exit_code == 2);
    CHECK(no_config.output.find("/nonexistent.xml") != std::string::npos);
    auto bad_clock = test::runCommand(test::starfishBinary() + " vehicle --config " +
                                      test::sourcePath("vehicle/config/starfish.xml") + " --clock sundial");
    CHECK(bad_clock.exit_code == 2);
  }
}
