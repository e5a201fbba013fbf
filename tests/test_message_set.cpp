#include <doctest/doctest.h>

#include <fstream>
#include <iomanip>
#include <lcm/lcm-cpp.hpp>
#include <sstream>

#include "common/message_set.hpp"
#include "test_support.hpp"

using namespace starfish;

namespace {

std::string hex(std::int64_t value) {
  std::ostringstream s;
  s << "0x" << std::hex << std::setw(16) << std::setfill('0') << static_cast<std::uint64_t>(value);
  return s.str();
}

void writeEvent(lcm::LogFile& log, const std::string& channel, const std::vector<std::uint8_t>& bytes) {
  lcm::LogEvent event;
  event.eventnum = 0;
  event.timestamp = 0;
  event.channel = channel;
  event.datalen = static_cast<std::int32_t>(bytes.size());
  event.data = const_cast<std::uint8_t*>(bytes.data());
  log.writeEvent(&event);
}

template <class M>
std::vector<std::uint8_t> encoded(const M& message) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(message.getEncodedSize()));
  message.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

}  // namespace

TEST_SUITE("test_message_set") {
  TEST_CASE("a changed message type needs a new message-set version") {
    // LCM's fingerprint changes with every field; old logs then no longer decode. When this fails,
    // bump kMessageSetVersion in common/message_set.hpp and pin the fingerprint printed here.
    INFO("the message set's fingerprint is now " << hex(messageSetFingerprint()));
    CHECK(messageSetFingerprint() == kMessageSetFingerprint);
    CHECK(messageTypes().size() >= 38);
    CHECK(findMessageType(nav_state_t::getHash())->name == "nav_state_t");
  }

  TEST_CASE("starfish log check reads a log starfish sim wrote, and names the version it refuses") {
    const test::TempDir dir("message-set");
    const std::string good = dir.file("good.lcm");
    const auto sim = test::runCommand(test::starfishBinary() + " sim " + test::sourcePath("missions/default.xml") +
                                      " --max-time 20 --log " + good + " >/dev/null 2>&1");
    CHECK(sim.exit_code == 1);  // TIMEOUT at the run's limit, with a log
    const auto ok = test::runCommand(test::starfishBinary() + " log check " + good);
    CHECK(ok.exit_code == 0);
    CHECK(ok.output.find("message set version " + std::to_string(kMessageSetVersion)) != std::string::npos);

    const std::string old = dir.file("old.lcm");
    {
      lcm::LogFile log(old, "w");
      log_header_t header = logHeader(0);
      header.message_set_version = 1;
      writeEvent(log, kLogHeaderChannel, encoded(header));
    }
    const auto refused = test::runCommand(test::starfishBinary() + " log check " + old);
    CHECK(refused.exit_code == 2);
    CHECK(refused.output == old + ": written with message set version 1; this starfish reads version " +
                                std::to_string(kMessageSetVersion) + "\n");

    const std::string foreign = dir.file("foreign.lcm");
    {
      lcm::LogFile log(foreign, "w");
      writeEvent(log, "NAV_STATE", {1, 2, 3, 4, 5, 6, 7, 8, 9});
    }
    const auto unknown = test::runCommand(test::starfishBinary() + " log check " + foreign);
    CHECK(unknown.exit_code == 2);
    CHECK(unknown.output.find("messages of types this starfish does not know") != std::string::npos);
    CHECK(unknown.output.find("NAV_STATE (1)") != std::string::npos);
    const auto missing = test::runCommand(test::starfishBinary() + " log check " + dir.file("none.lcm"));
    CHECK(missing.exit_code == 2);
    const std::string garbage = dir.file("garbage.lcm");
    std::ofstream(garbage) << "this is not an LCM log\n";
    const auto not_a_log = test::runCommand(test::starfishBinary() + " log check " + garbage);
    CHECK(not_a_log.exit_code == 2);
    CHECK(not_a_log.output == garbage + ": not an LCM log (it does not begin with an event)\n");
    const std::string empty = dir.file("empty.lcm");
    std::ofstream{empty};
    const auto nothing = test::runCommand(test::starfishBinary() + " log check " + empty);
    CHECK(nothing.exit_code == 2);
    CHECK(nothing.output == empty + ": no LCM log events (empty)\n");
  }
}
