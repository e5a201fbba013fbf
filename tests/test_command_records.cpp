#include <doctest/doctest.h>

#include <lcm/lcm-cpp.hpp>

#include "ccl/status.hpp"
#include "ccl/text_and_path.hpp"
#include "common/bus.hpp"
#include "common/channels.hpp"
#include "common/modem_frame.hpp"
#include "operator/backend/command_records.hpp"
#include "operator/backend/operator_link.hpp"
#include "test_support.hpp"
#include "tools/headless/headless_run.hpp"

using namespace starfish;

namespace {

constexpr TimeUs kS = kMicrosPerSecond;
constexpr int kVehicle = 1, kMothership = 2;
using Code = ccl::Command::Code;

ccl::Command command(Code code, int mission = 0) {
  ccl::Command c;
  c.code = code;
  c.mission = mission;
  return c;
}

// A frame from the vehicle as the mothership's modem hands it over, stamped with its arrival.
void hear(MessageBus& bus, const ccl::Frame& frame, TimeUs at) {
  bus.send(kMothershipChannels(channel::kModemRx), modemFrame(frame, at, kVehicle, kMothership));
}

ccl::Frame statusEchoing(int id, TimeUs at) {
  ccl::Status s;
  s.time = ccl::timeDateOf(at);
  s.last_command_id = id;
  return *ccl::encoded(s);
}

std::vector<CommandQueue::Entry> entriesOf(const OperatorLink& link) {
  return {link.commands().entries().begin(), link.commands().entries().end()};
}

}  // namespace

TEST_SUITE("test_command_records") {
  TEST_CASE("the operator link publishes a record of a command at each change: queued, each send, answered, failed") {
    InMemoryBus bus;
    test::Capture<command_record_t> records(bus, kMothershipChannels(channel::kCommandRecord));
    OperatorLink::Settings settings;  // slots at 7 s, then every 14 s
    settings.retries = {14, 2};
    OperatorLink link(bus, settings);

    link.send(command(Code::Start, 1), kS);
    REQUIRE(records.messages().size() == 1);
    const command_record_t queued = records.messages()[0];
    CHECK(queued.utime == kS);
    CHECK(queued.message_id == 1);
    CHECK(queued.command == int{operator_command_t::START});
    CHECK(queued.mission == 1);
    CHECK(queued.outcome == int{command_record_t::PENDING});
    CHECK(queued.queued_utime == kS);
    CHECK(queued.last_sent_utime == -1);
    CHECK(queued.answered_utime == -1);
    CHECK(queued.sends == 0);

    link.tick(7 * kS);  // the mothership's slot: sent
    REQUIRE(records.messages().size() == 2);
    CHECK(records.messages()[1].utime == 7 * kS);
    CHECK(records.messages()[1].sends == 1);
    CHECK(records.messages()[1].last_sent_utime == 7 * kS);
    CHECK(records.messages()[1].outcome == int{command_record_t::PENDING});

    hear(bus, statusEchoing(1, 12 * kS), 12 * kS);
    link.tick(12 * kS);  // the echo: acknowledged
    REQUIRE(records.messages().size() == 3);
    CHECK(records.messages()[2].outcome == int{command_record_t::ACKNOWLEDGED});
    CHECK(records.messages()[2].answered_utime == 12 * kS);
    hear(bus, statusEchoing(1, 13 * kS), 13 * kS);
    link.tick(13 * kS);  // the echo again: no change, no record
    CHECK(records.messages().size() == 3);

    hear(bus, *ccl::encoded(ccl::ErrorText{ccl::commandAnswer(1, "mission 1 is RUNNING")}), 20 * kS);
    link.tick(20 * kS);  // a refusal after the echo
    REQUIRE(records.messages().size() == 4);
    CHECK(records.messages()[3].utime == 20 * kS);
    CHECK(records.messages()[3].outcome == int{command_record_t::REFUSED});
    CHECK(records.messages()[3].reason == "mission 1 is RUNNING");
    CHECK(records.messages()[3].answered_utime == 12 * kS);  // answered when first heard

    ccl::Command modify = command(Code::ModifyPath);
    modify.first_index = 2;
    modify.waypoints = {{100, -50, 12.5}, {200, 0, 20}};
    link.send(modify, 21 * kS);
    for (TimeUs t = 21 * kS; t <= 49 * kS; t += 14 * kS) link.tick(t);  // sent at 21 and 35 s, failed at 49 s
    REQUIRE(records.messages().size() == 8);
    const command_record_t& failed = records.messages()[7];
    CHECK(failed.utime == 49 * kS);
    CHECK(failed.message_id == 2);
    CHECK(failed.command == int{operator_command_t::MODIFY_PATH});
    CHECK(failed.first_index == 2);
    CHECK(failed.waypoint_count == 2);
    CHECK(failed.depth_m == std::vector<double>{12.5, 20});
    CHECK(failed.outcome == int{command_record_t::FAILED});
    CHECK(failed.reason == "no acknowledgement after 2 sends (28 s)");
    CHECK(failed.sends == 2);
    CHECK(failed.last_sent_utime == 35 * kS);
    CHECK(failed.answered_utime == -1);

    // The records alone give back the queue's entries, field for field.
    CHECK(commandsOf(records.messages()) == entriesOf(link));
  }

  TEST_CASE("the record reader: latest per ID and queue time, in queue order; old and unreadable records change nothing") {
    CommandQueue::Entry first;
    first.id = 7;
    first.command = command(Code::Stop);
    first.command.message_id = 7;
    first.queued = kS;
    CommandQueue::Entry sent = first;
    sent.sends = 1;
    sent.last_sent = 7 * kS;
    CommandQueue::Entry later = first;  // ID 7 again after the IDs wrapped: another command
    later.queued = 900 * kS;
    CommandQueue::Entry other = first;
    other.id = other.command.message_id = 8;
    other.queued = 2 * kS;

    CommandRecordReader reader;
    CHECK(reader.take(commandRecord(first, kS)));
    CHECK(reader.take(commandRecord(other, 2 * kS)));
    CHECK(reader.take(commandRecord(sent, 7 * kS)));
    CHECK(reader.take(commandRecord(first, 3 * kS)));  // read late: older than what the reader holds
    CHECK(reader.take(commandRecord(later, 900 * kS)));
    command_record_t unknown = commandRecord(first, 8 * kS);
    unknown.outcome = 9;
    CHECK(!reader.take(unknown));
    command_record_t no_id = commandRecord(first, 8 * kS);
    no_id.message_id = 0;
    CHECK(!reader.take(no_id));
    command_record_t short_arrays = commandRecord(first, 8 * kS);
    short_arrays.waypoint_count = 1;  // and no points in the arrays
    CHECK(!reader.take(short_arrays));
    CHECK(reader.commands() == std::vector<CommandQueue::Entry>{sent, other, later});
  }

  TEST_CASE("sim: the mothership network's records rebuild the summary's commands") {
    const test::TempDir dir("command-records");
    HeadlessOptions o = test::defaultMission();
    TimedCommand needless;  // refused: the vehicle is not keeping station
    needless.at = 30 * kS;
    needless.command.code = Code::Continue;
    o.commands = {needless};
    o.max_time_s = 90;
    o.log_file = dir.file("run.lcm");
    Diagnostics d;
    const auto r = runHeadless(o, d);
    REQUIRE(r);
    std::vector<command_record_t> records;
    lcm::LogFile log(r->log_file, "r");
    while (const lcm::LogEvent* event = log.readNextEvent()) {
      if (event->channel != kMothershipChannels(channel::kCommandRecord)) continue;
      command_record_t record;
      REQUIRE(record.decode(event->data, 0, event->datalen) == event->datalen);
      records.push_back(record);
    }
    const std::vector<CommandQueue::Entry> commands = commandsOf(records);
    REQUIRE(r->link.commands.size() == 2);
    REQUIRE(commands.size() == 2);
    for (std::size_t i = 0; i < commands.size(); ++i) {
      const LinkSummary::Command& summary = r->link.commands[i];
      const CommandQueue::Entry& e = commands[i];
      CAPTURE(i);
      CHECK(e.id == summary.id);
      CHECK(ccl::nameOf(e.command.code) == summary.name);
      CHECK(nameOf(e.outcome) == summary.outcome);
      CHECK(e.reason == summary.reason);
      CHECK(toSeconds(e.queued) == summary.sent_s);
      CHECK(e.sends == summary.sends);
      REQUIRE(e.answered);
      REQUIRE(summary.answered_s);
      CHECK(toSeconds(*e.answered) == *summary.answered_s);
    }
    CHECK(r->link.commands[0].outcome == "acknowledged");
    CHECK(r->link.commands[1].outcome == "refused");
    CHECK(r->link.commands[1].reason == "not keeping station");
  }
}
