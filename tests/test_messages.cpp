// Messages people can act on (issue 13): a file-level diagnostic says `FILE:`, not `FILE:0:`; a
// long value from the input is cut; numbers read as numbers.
#include <doctest/doctest.h>

#include <string>
#include <tinyxml2.h>

#include "common/diagnostics.hpp"
#include "common/mission_script.hpp"
#include "common/numbers.hpp"
#include "common/vehicle_config.hpp"
#include "common/xml_input.hpp"
#include "test_support.hpp"

using namespace starfish;

TEST_SUITE("test_messages") {
  TEST_CASE("a diagnostic names FILE:LINE, or FILE alone when it is about the whole file") {
    Diagnostics d;
    d.error("m.xml", 12, "bad");
    d.error("m.xml", 0, "cannot open file");
    d.warning("--fault", 0, "odd");
    CHECK(test::linesOf(d) == std::vector<std::string>{"m.xml:12: bad", "m.xml: cannot open file", "--fault: warning: odd"});
  }

  TEST_CASE("a quoted value is cut after 40 characters, with its length") {
    CHECK(quotedValue("abc") == "'abc'");
    CHECK(quotedValue(std::string(40, 'x')) == "'" + std::string(40, 'x') + "'");
    CHECK(quotedValue(std::string(1'000'000, '9')) == "'" + std::string(40, '9') + "...' (1000000 characters)");
  }

  TEST_CASE("an attribute's bad value is cut in its message") {
    const std::string value(5000, '7');
    tinyxml2::XMLDocument doc;
    Diagnostics d;
    REQUIRE(parseXml(doc, "<leg\n x='" + value + "x'/>", "m.xml", d));
    const std::string file = "m.xml";  // the reader keeps a reference to it
    XmlElementReader reader(*doc.RootElement(), file, d);
    CHECK_FALSE(reader.number("x", true));
    REQUIRE(d.all().size() == 1);
    CHECK(d.all()[0].str() == "m.xml:1: <leg>: attribute 'x' is not a number: '" + std::string(40, '7') + "...' (5001 characters)");
  }

  TEST_CASE("numbers in messages: shortest round trip, and never -0") {
    CHECK(formatNumber(1e6) == "1e+06");
    CHECK(formatNumber(1000) == "1000");
    CHECK(formatNumber(-0.0) == "0");
    CHECK(formatRounded(-0.001, 2) == "0");
  }

  TEST_CASE("an input file is read up to its cap whatever its size claims: /dev/zero and a directory are refused at once") {
    Diagnostics d;
    CHECK_FALSE(readInputFile("/dev/zero", d, 1 << 20));
    CHECK_FALSE(readInputFile("/tmp", d));
    CHECK(test::linesOf(d) == std::vector<std::string>{"/dev/zero: file is larger than 1 MiB", "/tmp: is a directory, not a file"});
    const auto report = test::runCommand("timeout 20 " + test::starfishBinary() + " report /dev/zero --out /tmp/unused-report");
    CHECK(report.exit_code == 2);
    CHECK(report.output.find("/dev/zero: not a regular file, so not a log\n") != std::string::npos);
  }

  TEST_CASE("a mission of more than 256 legs is refused at the 257th: MODIFY_PATH names a leg in one byte") {
    std::string legs;
    for (int i = 0; i < 257; ++i) legs += "<leg type=\"STEER\" x=\"" + std::to_string(i) + "\" y=\"0\" z=\"-2\"/>\n";
    Diagnostics d;
    const auto script = parseMissionScript(
        "<missions>\n<mission no=\"1\" TimeOut=\"60\">\n<parameters CruisingSpeed=\"1\" SafetyDistance=\"2\" WaypointRadius=\"10\" "
        "MaximumDepth=\"50\" MinimumAltitude=\"1\"/>\n" + legs + "</mission>\n</missions>",
        "m.xml", d);
    CHECK_FALSE(script);
    CHECK(test::linesOf(d) == std::vector<std::string>{"m.xml:260: <mission>: more than 256 legs (the operator's MODIFY_PATH names a leg in one CCL byte)"});
  }

  TEST_CASE("an empty --lcm-url is refused, not taken for the configuration's URL") {
    for (const std::string command : {"vehicle", "launch"}) {
      const auto run = test::runCommand(test::starfishBinary() + " " + command + " --config " +
                                        test::sourcePath("vehicle/config/starfish.xml") + " --duration 1 --lcm-url ''");
      CAPTURE(run.output);
      CHECK(run.exit_code == 2);
      CHECK(run.output.find("--lcm-url: must not be empty") != std::string::npos);
    }
  }

  TEST_CASE("a path the system refuses (a name too long) is a missing file, never an exception (found by vehicle_config_fuzz)") {
    const std::string too_long(300, 'n');
    Diagnostics d;
    const auto config = parseVehicleConfig("<vehicle mission_script=\"" + too_long + "\">\n<container name=\"c\" rate_hz=\"1\">"
                                           "<component type=\"Navigator\"/></container></vehicle>", "v.xml", d);
    CHECK_FALSE(config);
    CHECK(test::linesOf(d) == std::vector<std::string>{"v.xml:1: <vehicle>: attribute 'mission_script' names no file: '" + too_long + "'"});
    const auto report = test::runCommand(test::starfishBinary() + " report /tmp/" + too_long + ".lcm --out /tmp/unused-report");
    CHECK(report.exit_code == 2);
    CHECK(report.output == "/tmp/" + too_long + ".lcm: no such file\n");
  }
}
