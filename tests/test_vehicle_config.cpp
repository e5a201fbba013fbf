#include <doctest/doctest.h>

#include <fstream>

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
          "v.xml:1: <container>: attribute 'rate_hz' must be from 0.01 to 1000 Hz");
    CHECK(error_of("<vehicle channel_prefix=\"bad.prefix\"><container name=\"a\" rate_hz=\"1\"/></vehicle>") ==
          "v.xml:1: <vehicle>: attribute 'channel_prefix' must use only A-Z, 0-9 and _");
    CHECK(error_of("<vehicle>\n<container name=\"a\" rate_hz=\"1\"/>\n<container name=\"a\" rate_hz=\"1\"/></vehicle>") ==
          "v.xml:3: <container>: duplicate container name 'a'");
    CHECK(error_of("<vehicle><container name=\"a\" rate_hz=\"1\"><component/></container></vehicle>") ==
          "v.xml:1: <component>: missing attribute 'type'");
    CHECK(error_of("<vehicle>") .find("not well-formed") != std::string::npos);
  }

  TEST_CASE("container and component names, the clock driver, rates and the mission script are checked at their line") {
    const std::string text = R"(<vehicle mission_script="missions/nosuch.xml">
  <container name="" rate_hz="1"/>
  <container name="slow" rate_hz="1e-9"/>
  <container name="fast" rate_hz="1001"/>
  <container name="sim" rate_hz="50" drives_clock="true"/>
  <container name="sim2" rate_hz="50" drives_clock="true"/>
  <container name="sim" rate_hz="5"/>
  <container name="pilot" rate_hz="0.01">
    <component type="Health_Monitor" name=""/>
  </container>
</vehicle>)";
    Diagnostics d;
    CHECK_FALSE(parseVehicleConfig(text, "v.xml", d));
    const std::vector<std::string> expected{
        "v.xml:1: <vehicle>: attribute 'mission_script' names no file: 'missions/nosuch.xml'",
        "v.xml:2: <container>: attribute 'name' must not be empty",
        "v.xml:3: <container>: attribute 'rate_hz' must be from 0.01 to 1000 Hz",
        "v.xml:4: <container>: attribute 'rate_hz' must be from 0.01 to 1000 Hz",
        "v.xml:6: <container>: 'sim2' drives the clock, but 'sim' already does: one clock source per vehicle",
        "v.xml:7: <container>: duplicate container name 'sim'",
        "v.xml:9: <component>: attribute 'name' must not be empty",
    };
    CHECK(test::linesOf(d) == expected);
  }

  TEST_CASE("NaN, infinities and numbers past their type in every numeric attribute are FILE:LINE errors") {
    struct Attribute {
      std::string element, name, text;  // the configuration, with V where the value goes
    };
    const std::string side_scan = "<container name=\"a\" rate_hz=\"1\"><component type=\"Health_Monitor\" name=\"H\"/></container>"
                                  "<payload name=\"S\" type=\"side_scan\" scientist=\"H\" ";
    std::vector<Attribute> attributes{
        {"vehicle", "modem_address", "<vehicle modem_address=\"V\"><container name=\"a\" rate_hz=\"1\"/></vehicle>"},
        {"container", "rate_hz", "<vehicle><container name=\"a\" rate_hz=\"V\"/></vehicle>"},
        {"payload", "range_m", "<vehicle>" + side_scan + "range_m=\"V\"/></vehicle>"},
        {"payload", "minimum_altitude_m", "<vehicle>" + side_scan + "minimum_altitude_m=\"V\"/></vehicle>"},
        {"payload", "maximum_altitude_m", "<vehicle>" + side_scan + "maximum_altitude_m=\"V\"/></vehicle>"},
    };
    for (const LimitField& f : limitFields())
      attributes.push_back({"limits", f.name, "<vehicle><limits " + std::string(f.name) + "=\"V\"/><container name=\"a\" rate_hz=\"1\"/></vehicle>"});
    for (const Attribute& a : attributes) {
      const bool integer = a.name == "modem_address";
      for (const std::string value : {"nan", "NaN", "inf", "-inf", "1e309", "99999999999999999999"}) {
        CAPTURE(a.name);
        CAPTURE(value);
        std::string text = a.text;
        text.replace(text.find("\"V\""), 3, "\"" + value + "\"");
        Diagnostics d;
        CHECK_FALSE(parseVehicleConfig(text, "v.xml", d));
        const auto lines = test::linesOf(d);
        REQUIRE_FALSE(lines.empty());
        if (!integer && value == "99999999999999999999") continue;  // a finite number: its range refuses it
        CHECK(lines[0] == "v.xml:1: <" + a.element + ">: attribute '" + a.name + "' " +
                              (integer ? "is not an integer: '" : "is not a finite number: '") + value + "'");
      }
    }
  }

  TEST_CASE("component settings: zero periods, NaN, integers past their type and missing mission scripts") {
    const std::string text = R"(<vehicle>
  <container name="a" rate_hz="1">
    <component type="Health_Monitor" publish_period_s="0"/>
    <component type="Health_Monitor" name="H2" publish_period_s="nan"/>
    <component type="Health_Monitor" name="H3" device_timeout_s="inf"/>
    <component type="Task_Planner" mission_script="nosuch.xml" particles="1e9" seed="99999999999999999999"/>
  </container>
</vehicle>)";
    Diagnostics d;
    auto config = parseVehicleConfig(text, "v.xml", d);
    REQUIRE(config);
    buildAll(*config, d);
    const std::vector<std::string> expected{
        "v.xml:3: Health_Monitor: publish_period_s=0 is out of range [0.05, 60] s",
        "v.xml:4: H2: publish_period_s='nan' is not a finite number",
        "v.xml:5: H3: device_timeout_s='inf' is not a finite number",
        "v.xml:6: Task_Planner: seed='99999999999999999999' is not an integer",
        "v.xml:6: Task_Planner: particles='1e9' is not an integer",
        "v.xml:6: Task_Planner: mission_script='nosuch.xml' names no file",
    };
    CHECK(test::linesOf(d) == expected);
  }

  TEST_CASE("vehicle, launch and sim --config refuse a bad configuration with its FILE:LINE error and exit 2") {
    const test::TempDir dir("bad-config");
    const std::string file = dir.file("two-clocks.xml");
    std::ofstream(file) << "<vehicle>\n<container name=\"sim\" rate_hz=\"50\" drives_clock=\"true\"/>\n"
                           "<container name=\"sim2\" rate_hz=\"50\" drives_clock=\"true\"/>\n</vehicle>\n";
    const std::string two_clocks = file + ":3: <container>: 'sim2' drives the clock, but 'sim' already does: one clock source per vehicle\n";
    const std::string zero = dir.file("zero-period.xml");
    std::ofstream(zero) << "<vehicle>\n<container name=\"a\" rate_hz=\"1\">\n<component type=\"Health_Monitor\" publish_period_s=\"0\"/>\n"
                           "</container>\n</vehicle>\n";
    const std::string zero_period = zero + ":3: Health_Monitor: publish_period_s=0 is out of range [0.05, 60] s\n";
    const std::string url = " --lcm-url '" + test::lcmUrl(179) + "'";
    for (const std::string command : {"vehicle", "launch"}) {
      CAPTURE(command);
      auto r = test::runCommand(test::starfishBinary() + " " + command + " --config " + file + url + " --duration 5");
      CHECK(r.exit_code == 2);
      CHECK(r.output == two_clocks);
      r = test::runCommand(test::starfishBinary() + " " + command + " --config " + zero + url + " --duration 5");
      CHECK(r.exit_code == 2);
      CHECK(r.output == zero_period);
    }
    const auto sim = test::runCommand(test::starfishBinary() + " sim " + test::sourcePath("missions/default.xml") + " --config " + file);
    CHECK(sim.exit_code == 2);
    CHECK(sim.output.find(two_clocks) != std::string::npos);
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
                                 " --lcm-url '" + test::lcmUrl(5) + "' --warp 20 --duration 10");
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
