#include <doctest/doctest.h>

#include <fstream>

#include "ccl/script_report.hpp"
#include "ccl/text_and_path.hpp"
#include "common/file_checksum.hpp"
#include "test_support.hpp"

using namespace starfish;

TEST_SUITE("test_script_check") {
  TEST_CASE("CRC-32: the published check value, and a file's bytes as they are") {
    // The check value of CRC-32/ISO-HDLC (zlib, PNG, Ethernet) in the CRC catalogue.
    CHECK(crc32Of("123456789") == 0xcbf43926u);
    CHECK(crc32Of("") == 0u);
    CHECK(crc32Of("The quick brown fox jumps over the lazy dog") == 0x414fa339u);
    const test::TempDir dir("crc");
    const std::string file = dir.file("script.xml");
    {
      std::ofstream out(file, std::ios::binary);
      out << "123456789";
    }
    Diagnostics d;
    CHECK(fileCrc32(file, d) == 0xcbf43926u);
    CHECK(!fileCrc32(dir.file("missing.xml"), d));
    CHECK(test::linesOf(d) == std::vector<std::string>{dir.file("missing.xml") + ":0: cannot open file"});
  }

  TEST_CASE("the script report's text: its exact form, read back, within MDAT_ERROR's 31 characters") {
    CHECK(ccl::scriptReportText({1, 0x1a2b3c4du}) == "mission 1 script 1a2b3c4d");
    CHECK(ccl::scriptReportText({7, 0x2au}) == "mission 7 script 0000002a");  // always eight digits
    for (const ccl::ScriptReport report : {ccl::ScriptReport{1, 0}, ccl::ScriptReport{42, 0xcbf43926u},
                                           ccl::ScriptReport{255, 0xffffffffu}}) {
      const std::string text = ccl::scriptReportText(report);
      CAPTURE(text);
      CHECK(text.size() <= 31);
      CHECK(ccl::parseScriptReport(text) == report);
      // It travels as MDAT_ERROR text, and no command's answer can be read into it.
      const auto frame = ccl::encoded(ccl::ErrorText{text});
      REQUIRE(frame);
      CHECK(std::get<ccl::ErrorText>(ccl::decodeError(*frame)).text == text);
      CHECK(!ccl::parseCommandAnswer(text));
    }
  }

  TEST_CASE("the script report's text: anything not exactly of its form is refused") {
    for (const char* text : {"", "mission", "mission 1", "mission 1 script", "mission 1 script ",
                             "mission 1 script 1a2b3c4",     // seven digits
                             "mission 1 script 1a2b3c4d5",   // nine
                             "mission 1 script 1A2B3C4D",    // upper case
                             "mission 1 script 1a2b3c4g", "mission 1 script 0x1a2b3c", "mission 0 script 1a2b3c4d",
                             "mission 256 script 1a2b3c4d", "mission 01 script 1a2b3c4d", "mission +1 script 1a2b3c4d",
                             "mission -1 script 1a2b3c4d", "mission  1 script 1a2b3c4d", "mission 1  script 1a2b3c4d",
                             "mission 1 script 1a2b3c4d ", " mission 1 script 1a2b3c4d", "Mission 1 script 1a2b3c4d",
                             "mission 1 scripts 1a2b3c4d", "mission 1x script 1a2b3c4d", "mission 1000 script 1a2b3c4d",
                             "#1 mission 1 script 1a2b3c4d", "ABORT: mission 1 script 1a2b3c4d"}) {
      CAPTURE(text);
      CHECK(!ccl::parseScriptReport(text));
    }
  }
}
