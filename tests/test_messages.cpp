// Messages people can act on (issue 13): a file-level diagnostic says `FILE:`, not `FILE:0:`; a
// long value from the input is cut; numbers read as numbers.
#include <doctest/doctest.h>

#include <string>
#include <tinyxml2.h>

#include "common/diagnostics.hpp"
#include "common/numbers.hpp"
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
}
