#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <lcm/lcm-cpp.hpp>

#include "ccl/script_report.hpp"
#include "ccl/text_and_path.hpp"
#include "common/channels.hpp"
#include "common/file_checksum.hpp"
#include "common/modem_frame.hpp"
#include "operator/backend/script_check.hpp"
#include "test_support.hpp"
#include "tools/headless/headless_run.hpp"

using namespace starfish;

namespace {

constexpr TimeUs kS = kMicrosPerSecond;

ccl::Frame errorFrame(const std::string& text) { return *ccl::encoded(ccl::ErrorText{text}); }

// What the mothership heard in a recorded run: its MODEM_RX frames, in order, as the operator
// link's picture takes them.
VehiclePicture pictureFromLog(const std::string& path) {
  VehiclePicture picture;
  lcm::LogFile log(path, "r");
  const std::string rx = kMothershipChannels(channel::kModemRx);
  while (const lcm::LogEvent* event = log.readNextEvent()) {
    if (event->channel != rx) continue;
    modem_frame_t frame;
    REQUIRE(frame.decode(event->data, 0, event->datalen) == event->datalen);
    picture.take(bytesOf(frame), frame.utime);
  }
  return picture;
}

}  // namespace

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
    CHECK(test::linesOf(d) == std::vector<std::string>{dir.file("missing.xml") + ": cannot open file"});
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

  TEST_CASE("the picture keeps the last script report; the check compares it with the operator's CRC") {
    VehiclePicture picture;
    CHECK(picture.take(errorFrame("ABORT: leak"), kS).empty());
    CHECK(!picture.script);  // another text
    const auto unreported = checkScript(picture, 0x1a2b3c4du, 1, 0);
    CHECK(unreported.result == ScriptCheck::Result::NotReported);
    CHECK(describe(unreported, "m.xml") == "the vehicle has not reported the script it runs: cannot check it is mission 1 of m.xml (script 1a2b3c4d)");
    picture.take(errorFrame("mission 1 script 1a2b3c4d"), 30 * kS);
    REQUIRE(picture.script);
    CHECK(picture.script->at == 30 * kS);
    CHECK(picture.texts.back().text == "mission 1 script 1a2b3c4d");  // still one of the texts
    const auto matches = checkScript(picture, 0x1a2b3c4du, 1, 2 * kS);
    CHECK(matches.result == ScriptCheck::Result::Matches);
    CHECK(describe(matches, "m.xml") == "the vehicle runs mission 1 of m.xml (script 1a2b3c4d)");
    const auto differs = checkScript(picture, 0x0000beefu, 1, 2 * kS);
    CHECK(differs.result == ScriptCheck::Result::Differs);
    CHECK(describe(differs, "m.xml") == "the vehicle runs mission 1 script 1a2b3c4d, not mission 1 of m.xml (script 0000beef)");
    CHECK(checkScript(picture, 0x1a2b3c4du, 2, 2 * kS).result == ScriptCheck::Result::Differs);  // it runs another mission
    CHECK(checkScript(picture, 0x1a2b3c4du, 1, 31 * kS).result == ScriptCheck::Result::NotReported);  // an earlier start's report
    Diagnostics d;
    CHECK(!checkScriptFile(picture, "/no/such/script.xml", 1, 0, d));
    CHECK(test::linesOf(d) == std::vector<std::string>{"/no/such/script.xml: cannot open file"});
  }

  TEST_CASE("sim: the mothership hears the script report of missions/default.xml after the START's echo") {
    const test::TempDir dir("script-check");
    HeadlessOptions o = test::defaultMission();
    o.max_time_s = 60;
    o.log_file = dir.file("run.lcm");
    Diagnostics d;
    const auto r = runHeadless(o, d);
    REQUIRE(r);
    const VehiclePicture picture = pictureFromLog(r->log_file);
    REQUIRE(picture.script);
    // The START is echoed in the vehicle's slot at 14 s; the report goes in the next, at 28 s.
    CHECK(picture.script->at > 28 * kS);
    CHECK(picture.script->at < 32 * kS);
    const auto check = checkScriptFile(picture, o.mission_file, 1, 0, d);
    REQUIRE(check);
    CHECK(check->result == ScriptCheck::Result::Matches);
    CHECK(check->reported->crc32 == *fileCrc32(o.mission_file, d));
    // A copy with one byte more is another script.
    const std::string edited = dir.file("edited.xml");
    std::filesystem::copy_file(o.mission_file, edited);
    std::ofstream(edited, std::ios::app) << "\n";
    CHECK(checkScriptFile(picture, edited, 1, 0, d)->result == ScriptCheck::Result::Differs);
  }

  TEST_CASE("starfish operator start --mission: a script that cannot be checked is bad input") {
    const test::TempDir dir("script-check-cli");
    const std::string op = test::starfishBinary() + " operator ";
    const std::string script = test::sourcePath("missions/default.xml");
    const auto missing = test::runCommand(op + "start 1 --mission " + dir.file("missing.xml") + " 2>&1");
    CHECK(missing.exit_code == 2);
    CHECK(missing.output == dir.file("missing.xml") + ": cannot open file\n");
    const auto no_mission = test::runCommand(op + "start 9 --mission " + script + " 2>&1");
    CHECK(no_mission.exit_code == 2);
    CHECK(no_mission.output == script + ": no mission number 9\n");
    const auto not_start = test::runCommand(op + "stop --mission " + script + " 2>&1");
    CHECK(not_start.exit_code == 2);
    CHECK(not_start.output == "starfish operator: --mission: only with start\n");
  }
}
