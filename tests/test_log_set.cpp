#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <lcm/lcm-cpp.hpp>
#include <starfish/depth_t.hpp>

#include "common/log_recorder.hpp"
#include "common/log_set.hpp"
#include "common/message_set.hpp"
#include "test_support.hpp"

using namespace starfish;

namespace {

// A log of `events`, each (channel, utime), as lcm-logger writes one: no header.
void writeLog(const std::string& path, const std::vector<std::pair<std::string, std::int64_t>>& events) {
  lcm::LogFile log(path, "w");
  REQUIRE(log.good());
  std::uint8_t bytes[3] = {1, 2, 3};
  for (const auto& [channel, utime] : events) {
    lcm::LogEvent event;
    event.eventnum = 0;
    event.timestamp = utime;
    event.channel = channel;
    event.datalen = sizeof bytes;
    event.data = bytes;
    log.writeEvent(&event);
  }
}

struct Read {
  std::vector<std::string> channels;  // "CHANNEL@UTIME/FILE"
  std::string error;
};
Read readAll(LogSet& set) {
  Read read;
  for (RecordedEvent e; set.next(e);)
    read.channels.push_back(e.channel + "@" + std::to_string(e.utime) + "/" + std::to_string(e.file));
  read.error = set.error();
  return read;
}

}  // namespace

TEST_SUITE("test_log_set") {
  TEST_CASE("one log: its events, in file order, whatever the log is called") {
    const test::TempDir dir("log-set");
    const std::string path = dir.file("run.lcm");
    {
      LogRecorder recorder(path);
      depth_t d{};
      d.utime = 500;
      recorder.record("DEPTH", *AnyMessage::of(d));
      d.utime = 700;
      recorder.record("MOTHERSHIP_MODEM_RX", *AnyMessage::of(d));
    }
    std::string error;
    const auto set = LogSet::open(path, error);
    REQUIRE_MESSAGE(set, error);
    CHECK(set->files() == std::vector<std::string>{path});
    const Read read = readAll(*set);
    CHECK(read.channels == std::vector<std::string>{std::string(kLogHeaderChannel) + "@0/0", "DEPTH@500/0",
                                                     "MOTHERSHIP_MODEM_RX@700/0"});
    CHECK(read.error.empty());
  }

  TEST_CASE("a stem or either of its two files: both networks merged in timestamp order") {
    const test::TempDir dir("log-set");
    const std::string stem = dir.file("20261215-120000");
    writeLog(stem + "-vehicle.lcm", {{"NAV_STATE", 10}, {"NAV_STATE", 30}, {"NAV_STATE", 30}, {"NAV_STATE", 50}});
    writeLog(stem + "-mothership.lcm", {{"MOTHERSHIP_MODEM_RX", 20}, {"MOTHERSHIP_MODEM_TX", 30}, {"MOTHERSHIP_MODEM_RX", 60}});
    const std::vector<std::string> merged{"NAV_STATE@10/0", "MOTHERSHIP_MODEM_RX@20/1", "NAV_STATE@30/0", "NAV_STATE@30/0",
                                          "MOTHERSHIP_MODEM_TX@30/1", "NAV_STATE@50/0", "MOTHERSHIP_MODEM_RX@60/1"};
    for (const std::string& named : {stem, stem + "-vehicle.lcm", stem + "-mothership.lcm"}) {
      CAPTURE(named);
      std::string error;
      const auto set = LogSet::open(named, error);
      REQUIRE_MESSAGE(set, error);
      CHECK(set->files() == std::vector<std::string>{stem + "-vehicle.lcm", stem + "-mothership.lcm"});
      const Read read = readAll(*set);
      CHECK(read.channels == merged);
      CHECK(read.error.empty());
    }
    // lcm-logger's receive stamps can step back within a file (NAV_STATE@25): the file's order is kept.
    writeLog(stem + "-vehicle.lcm", {{"NAV_STATE", 10}, {"NAV_STATE", 30}, {"NAV_STATE", 25}, {"NAV_STATE", 50}});
    writeLog(stem + "-mothership.lcm", {{"MOTHERSHIP_MODEM_RX", 20}, {"MOTHERSHIP_MODEM_TX", 28}, {"MOTHERSHIP_MODEM_RX", 60}});
    std::string error;
    const auto set = LogSet::open(stem, error);
    REQUIRE_MESSAGE(set, error);
    CHECK(readAll(*set).channels == std::vector<std::string>{"NAV_STATE@10/0", "MOTHERSHIP_MODEM_RX@20/1", "MOTHERSHIP_MODEM_TX@28/1",
                                                              "NAV_STATE@30/0", "NAV_STATE@25/0", "NAV_STATE@50/0",
                                                              "MOTHERSHIP_MODEM_RX@60/1"});
  }

  TEST_CASE("a half named alone is read alone when its other half was never recorded; a stem needs both") {
    const test::TempDir dir("log-set");
    const std::string stem = dir.file("launch-only");
    writeLog(stem + "-vehicle.lcm", {{"NAV_STATE", 10}});
    std::string error;
    const auto alone = LogSet::open(stem + "-vehicle.lcm", error);
    REQUIRE_MESSAGE(alone, error);
    CHECK(alone->files() == std::vector<std::string>{stem + "-vehicle.lcm"});
    CHECK(readAll(*alone).channels == std::vector<std::string>{"NAV_STATE@10/0"});

    CHECK_FALSE(LogSet::open(stem, error));
    CHECK(error == stem + "-mothership.lcm: no such file (the stem " + stem + " names " + stem + "-vehicle.lcm and " + stem +
                       "-mothership.lcm)");
    CHECK_FALSE(LogSet::open(stem + "-mothership.lcm", error));
    CHECK(error == stem + "-mothership.lcm: no such file");
    CHECK_FALSE(LogSet::open(dir.file("none.lcm"), error));
    CHECK(error == dir.file("none.lcm") + ": no such file");
    CHECK_FALSE(LogSet::open(dir.path().string(), error));
    CHECK(error == dir.path().string() + ": a folder, not a log");
  }

  TEST_CASE("a file that is no log, or a log cut off or broken, is an error naming the file and the byte") {
    const test::TempDir dir("log-set");
    const std::string text = dir.file("text.lcm");
    std::ofstream(text) << "this is not an LCM log\n";
    std::string error;
    CHECK_FALSE(LogSet::open(text, error));
    CHECK(error == text + ": not an LCM log (it does not begin with an event)");

    // Each event here is 28 + 9 + 3 = 40 bytes: cut the third one short.
    const std::string cut = dir.file("cut.lcm");
    writeLog(cut, {{"NAV_STATE", 1}, {"NAV_STATE", 2}, {"NAV_STATE", 3}});
    std::filesystem::resize_file(cut, 100);
    auto set = LogSet::open(cut, error);
    REQUIRE_MESSAGE(set, error);
    Read read = readAll(*set);
    CHECK(read.channels == std::vector<std::string>{"NAV_STATE@1/0", "NAV_STATE@2/0"});
    CHECK(read.error == cut + ": an event cut off or broken at or just after byte 80");

    CHECK(LogSet::wholeEventBytes(cut) == 80);

    // Cut one to three bytes into the third event's sync word, which LCM reads on into to check the
    // second: the second is whole, the cut is after it (a logger killed there left such files).
    for (const int kept : {81, 82, 83}) {
      CAPTURE(kept);
      writeLog(cut, {{"NAV_STATE", 1}, {"NAV_STATE", 2}, {"NAV_STATE", 3}});
      std::filesystem::resize_file(cut, kept);
      set = LogSet::open(cut, error);
      REQUIRE_MESSAGE(set, error);
      read = readAll(*set);
      CHECK(read.channels == std::vector<std::string>{"NAV_STATE@1/0", "NAV_STATE@2/0"});
      CHECK(read.error == cut + ": an event cut off or broken at or just after byte 80");
      CHECK(LogSet::wholeEventBytes(cut) == 80);
    }
    writeLog(cut, {{"NAV_STATE", 1}, {"NAV_STATE", 2}, {"NAV_STATE", 3}});
    CHECK(LogSet::wholeEventBytes(cut) == 120);
    CHECK(LogSet::wholeEventBytes(text) == -1);

    // A broken event among good ones: LCM refuses the one before it too (no sync word after it).
    const std::string broken = dir.file("broken.lcm");
    writeLog(broken, {{"NAV_STATE", 1}, {"NAV_STATE", 2}, {"NAV_STATE", 3}, {"NAV_STATE", 4}});
    {
      std::fstream file(broken, std::ios::in | std::ios::out | std::ios::binary);
      file.seekp(80);
      file.write("junk", 4);  // the third event's sync word
    }
    set = LogSet::open(broken, error);
    REQUIRE_MESSAGE(set, error);
    read = readAll(*set);
    CHECK(read.channels == std::vector<std::string>{"NAV_STATE@1/0"});
    CHECK(read.error == broken + ": an event cut off or broken at or just after byte 40");
  }
}
