#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "ccl/command.hpp"
#include "ccl/reports.hpp"
#include "ccl/script_report.hpp"
#include "ccl/status.hpp"
#include "ccl/text_and_path.hpp"
#include "common/modem_frame.hpp"
#include "vehicle/signalling_officer/command_window.hpp"
#include "vehicle/signalling_officer/frame_schedule.hpp"
#include "vehicle/signalling_officer/signalling_officer.hpp"
#include "test_support.hpp"

using namespace starfish;

namespace {

constexpr TimeUs kS = kMicrosPerSecond;
constexpr int kVehicle = 1, kMothership = 2;

// A fresh file name in a folder not yet made, inside a temporary directory of this run's own.
struct TempFile {
  test::TempDir dir{"so"};
  std::filesystem::path folder = dir.path() / "state";
  std::string path = (folder / "window").string();
};

modem_frame_t fromMothership(const ccl::Frame& frame, TimeUs at = 0) { return modemFrame(frame, at, kMothership, kVehicle); }

ccl::Frame commandFrame(int id, ccl::Command::Code code = ccl::Command::Code::AbortToStart, int mission = 0) {
  ccl::Command c;
  c.message_id = id;
  c.code = code;
  c.mission = mission;
  return std::get<ccl::Frame>(encode(c));
}

operator_reply_t reply(int id, bool accepted, const std::string& reason = "", std::int16_t code = operator_command_t::ABORT_TO_START) {
  operator_reply_t r{};
  r.message_id = static_cast<std::int16_t>(id);
  r.command = code;
  r.accepted = accepted;
  r.reason = reason;
  return r;
}

// Every frame the officer sends until `until`, ticking at 10 Hz from `from`.
std::vector<ccl::Frame> run(SignallingOfficer& officer, TimeUs from, TimeUs until) {
  std::vector<ccl::Frame> frames;
  for (TimeUs t = from; t <= until; t += kS / 10)
    for (const modem_frame_t& f : officer.tick(t).frames) frames.push_back(bytesOf(f));
  return frames;
}

mission_tasks_t tasksOf(int mission, std::uint32_t crc32, TimeUs planned) {
  mission_tasks_t t{};
  t.utime = planned;
  t.mission = static_cast<std::int16_t>(mission);
  t.script_crc32 = crc32;
  return t;
}

// The texts of the MDAT_ERROR frames among `frames`, in order; "status" for a status frame.
std::vector<std::string> textsAndStatus(const std::vector<ccl::Frame>& frames) {
  std::vector<std::string> out;
  for (const ccl::Frame& f : frames) {
    if (f[0] == ccl::kModeError) out.push_back(std::get<ccl::ErrorText>(ccl::decodeError(f)).text);
    else if (f[0] == ccl::kModeStatus) out.emplace_back("status");
  }
  return out;
}

SignallingOfficer::Settings settingsWith(const std::string& window_file = "") {
  SignallingOfficer::Settings s;
  s.address = kVehicle;
  s.mothership_address = kMothership;
  s.window_file = window_file;
  s.schedule.frame_period_s = 10;  // a slot every 10 s, to keep the times below round
  return s;
}

}  // namespace

TEST_SUITE("test_signalling_officer") {
  TEST_CASE("a command is passed to the Captain once; a repeat is echoed but not passed again") {
    SignallingOfficer officer(settingsWith());
    officer.onFrame(fromMothership(commandFrame(7, ccl::Command::Code::Start, 2)), 0);
    auto orders = officer.tick(kS);
    REQUIRE(orders.commands.size() == 1);
    CHECK(orders.commands[0].message_id == 7);
    CHECK(orders.commands[0].command == int{operator_command_t::START});
    CHECK(orders.commands[0].mission == 2);
    // Heard again before the Captain answered: not passed again.
    officer.onFrame(fromMothership(commandFrame(7, ccl::Command::Code::Start, 2)), 2 * kS);
    CHECK(officer.tick(2 * kS).commands.empty());
    officer.onReply(reply(7, true, "mission 2 starting", operator_command_t::START));
    CHECK(officer.echoedCommandId() == 7);
    // After the answer, a repeat is only echoed.
    officer.onFrame(fromMothership(commandFrame(7, ccl::Command::Code::Start, 2)), 3 * kS);
    CHECK(officer.tick(3 * kS).commands.empty());
    CHECK(officer.echoedCommandId() == 7);
  }

  TEST_CASE("the echo in status byte 28 follows the last command handled, repeats included") {
    SignallingOfficer officer(settingsWith());
    for (int id : {3, 4}) {
      officer.onFrame(fromMothership(commandFrame(id)), 0);
      officer.tick(0);
      officer.onReply(reply(id, true));
    }
    CHECK(officer.echoedCommandId() == 4);
    officer.onFrame(fromMothership(commandFrame(3)), kS);  // 3's echo was overtaken by 4's: sent again
    CHECK(officer.tick(kS).commands.empty());
    CHECK(officer.echoedCommandId() == 3);
    // The next status frame carries it.
    std::optional<ccl::Status> status;
    for (const ccl::Frame& f : run(officer, kS, 12 * kS))
      if (f[0] == ccl::kModeStatus) status = std::get<ccl::Status>(ccl::decodeStatus(f));
    REQUIRE(status);
    CHECK(status->last_command_id == 3);
  }

  TEST_CASE("a refused command is echoed and answered with an MDAT_ERROR naming its ID and reason") {
    SignallingOfficer officer(settingsWith());
    officer.onFrame(fromMothership(commandFrame(9, ccl::Command::Code::Continue)), 0);
    officer.tick(0);
    officer.onReply(reply(9, false, "not keeping station", operator_command_t::CONTINUE));
    const auto frames = run(officer, 0, 25 * kS);
    REQUIRE(frames.size() >= 2);
    REQUIRE(frames[0][0] == ccl::kModeError);  // the error goes first...
    CHECK(std::get<ccl::ErrorText>(ccl::decodeError(frames[0])).text == "#9 not keeping station");
    REQUIRE(frames[1][0] == ccl::kModeStatus);  // ...then the status with the echo
    CHECK(std::get<ccl::Status>(ccl::decodeStatus(frames[1])).last_command_id == 9);
  }

  TEST_CASE("an accepted abort is acknowledged before its ABORT notice goes out") {
    SignallingOfficer officer(settingsWith());
    officer.tick(0);  // the first slot's status
    officer.onFrame(fromMothership(commandFrame(5)), kS);
    officer.tick(kS);
    mission_state_t aborting{};
    aborting.mode = mission_state_t::ABORTING;
    aborting.reason = "operator ABORT";
    officer.onMissionState(aborting);
    officer.onReply(reply(5, true, "aborting"));
    const auto frames = run(officer, 2 * kS, 25 * kS);
    REQUIRE(frames.size() >= 2);
    REQUIRE(frames[0][0] == ccl::kModeStatus);  // the echo first...
    CHECK(std::get<ccl::Status>(ccl::decodeStatus(frames[0])).last_command_id == 5);
    CHECK(std::get<ccl::ErrorText>(ccl::decodeError(frames[1])).text == "ABORT: operator ABORT");  // ...then the notice
  }

  TEST_CASE("a command frame that does not decode is answered by ID with the byte it failed at") {
    SignallingOfficer officer(settingsWith());
    ccl::Frame bad = commandFrame(12);
    bad[2] = 99;  // no such command code
    officer.onFrame(fromMothership(bad), 0);
    const auto orders = officer.tick(0);
    CHECK(orders.commands.empty());
    REQUIRE(orders.events.size() == 1);
    CHECK(orders.events[0] == "MDAT_COMMAND refused: byte 2 (command): unknown command code 99");
    CHECK(officer.echoedCommandId() == 12);
    REQUIRE(orders.frames.size() == 1);  // the slot at 0 s carries the answer
    CHECK(std::get<ccl::ErrorText>(ccl::decodeError(bytesOf(orders.frames[0]))).text == "#12 bad byte 2 (command)");
  }

  TEST_CASE("frames from another modem or for another vehicle are not acted on") {
    SignallingOfficer officer(settingsWith());
    modem_frame_t stranger = fromMothership(commandFrame(5));
    stranger.source = 9;
    officer.onFrame(stranger, 0);
    modem_frame_t other = fromMothership(commandFrame(5));
    other.destination = 3;
    officer.onFrame(other, 0);
    CHECK(officer.tick(0).commands.empty());
    modem_frame_t broadcast = fromMothership(commandFrame(5));
    broadcast.destination = 255;
    officer.onFrame(broadcast, 0);
    CHECK(officer.tick(0).commands.size() == 1);
  }

  TEST_CASE("the 64-ID window survives a restart of the Signalling_Officer, and old IDs leave it") {
    TempFile file;
    {
      SignallingOfficer officer(settingsWith(file.path));
      for (int id = 1; id <= 70; ++id) {
        officer.onFrame(fromMothership(commandFrame(id)), 0);
        officer.tick(0);
        officer.onReply(reply(id, true));
      }
    }
    SignallingOfficer restarted(settingsWith(file.path));
    CHECK(restarted.echoedCommandId() == 70);
    restarted.onFrame(fromMothership(commandFrame(70)), 0);  // handled before the restart
    CHECK(restarted.tick(0).commands.empty());
    restarted.onFrame(fromMothership(commandFrame(7)), 0);  // 64 commands ago: within the window
    CHECK(restarted.tick(0).commands.empty());
    restarted.onFrame(fromMothership(commandFrame(6)), 0);  // 65 commands ago: out of it, so new
    CHECK(restarted.tick(0).commands.size() == 1);
  }

  TEST_CASE("IDs wrap after 255 to 1: the 1 after a wrap is a new command") {
    SignallingOfficer officer(settingsWith());
    int acted = 0;
    for (int n = 0; n < 300; ++n) {
      const int id = n % 255 + 1;
      officer.onFrame(fromMothership(commandFrame(id)), 0);
      officer.onFrame(fromMothership(commandFrame(id)), 0);  // each sent twice
      acted += static_cast<int>(officer.tick(0).commands.size());
      officer.onReply(reply(id, true));
    }
    CHECK(acted == 300);
  }

  TEST_CASE("CommandWindow: a file that does not parse is named and the window starts empty") {
    TempFile file;
    std::filesystem::create_directories(file.folder);
    std::ofstream(file.path) << "1 2 three\n";
    CommandWindow window(file.path);
    CHECK(window.loadProblem() == file.path + ": 'three' is not one of at most 64 command IDs 1..255; window cleared");
    CHECK(window.last() == 0);
    std::ofstream(file.path) << "1 2 300\n";
    CHECK(!CommandWindow(file.path).loadProblem().empty());
  }

  TEST_CASE("the frame schedule: one frame a slot, errors first, reports twice, status and path by their periods") {
    FrameSchedule schedule({10, 0, 10, 30});
    const ccl::Frame error = std::get<ccl::Frame>(encode(ccl::ErrorText{"x"}));
    const ccl::Frame report = std::get<ccl::Frame>(encode(ccl::Obstacles{{{1, 2, 3, 4}}, 0}));
    std::vector<std::string> sent;
    const auto take = [&](TimeUs t) {
      const auto c = schedule.next(t);
      if (!c) return std::string("-");
      if (c->frame) return std::string((*c->frame)[0] == ccl::kModeError ? "error" : "report");
      return std::string(*c->kind == FrameSchedule::Kind::Status ? "status" : "path");
    };
    sent.push_back(take(0));
    CHECK(take(kS) == "-");  // between slots
    schedule.queueReport(report);
    schedule.queueError(error, false);
    for (TimeUs t = 10 * kS; t <= 70 * kS; t += 10 * kS) sent.push_back(take(t));
    CHECK(sent == std::vector<std::string>{"status", "error", "report", "path", "report", "status", "status", "path"});
  }

  TEST_CASE("a stream of errors cannot starve the status: at most two in a row while it is due") {
    FrameSchedule schedule({10, 0, 10, 30});
    const ccl::Frame error = std::get<ccl::Frame>(encode(ccl::ErrorText{"x"}));
    schedule.next(0);  // the first status
    for (int i = 0; i < 6; ++i) schedule.queueError(error, false);
    std::string kinds;
    for (TimeUs t = 10 * kS; t <= 80 * kS; t += 10 * kS) {
      const auto c = schedule.next(t);
      kinds += c && c->frame ? 'e' : 'p';  // an error, or a periodic frame
    }
    CHECK(kinds == "eepeepee");
  }

  TEST_CASE("script check: an accepted START is followed, after its echo, by the script of the mission planned") {
    SignallingOfficer officer(settingsWith());
    officer.onTasks(tasksOf(1, 0x11111111u, 0));  // an earlier mission's: not what this START runs
    officer.tick(0);                               // the first slot's status
    officer.onFrame(fromMothership(commandFrame(7, ccl::Command::Code::Start, 2)), kS);
    officer.tick(kS);
    operator_reply_t started = reply(7, true, "mission 2 starting", operator_command_t::START);
    started.utime = 2 * kS;
    officer.onReply(started);
    officer.onTasks(tasksOf(2, 0x1a2b3c4du, 2 * kS + kS / 10));  // planned after the answer
    // Slots every 10 s: the echo at 10 s, the report at 20 s, then the status again.
    const auto frames = run(officer, 2 * kS, 30 * kS);
    CHECK(textsAndStatus(frames) == std::vector<std::string>{"status", "mission 2 script 1a2b3c4d", "status"});
    CHECK(std::get<ccl::Status>(ccl::decodeStatus(frames[0])).last_command_id == 7);
  }

  TEST_CASE("script check: a repeated START is answered with the report again; a refused START gets none") {
    SignallingOfficer officer(settingsWith());
    officer.onFrame(fromMothership(commandFrame(7, ccl::Command::Code::Start, 1)), 0);
    officer.tick(0);
    officer.onReply(reply(7, true, "mission 1 starting", operator_command_t::START));
    officer.onTasks(tasksOf(1, 0xcbf43926u, kS));
    CHECK(textsAndStatus(run(officer, kS, 25 * kS)) == std::vector<std::string>{"status", "mission 1 script cbf43926"});
    // The echo was lost: the operator sends START 7 again, twice before the next slot.
    officer.onFrame(fromMothership(commandFrame(7, ccl::Command::Code::Start, 1)), 26 * kS);
    officer.onFrame(fromMothership(commandFrame(7, ccl::Command::Code::Start, 1)), 27 * kS);
    CHECK(officer.tick(27 * kS).commands.empty());  // not acted on again
    CHECK(textsAndStatus(run(officer, 28 * kS, 45 * kS)) == std::vector<std::string>{"status", "mission 1 script cbf43926"});

    officer.onFrame(fromMothership(commandFrame(8, ccl::Command::Code::Start, 1)), 46 * kS);
    officer.tick(46 * kS);
    officer.onReply(reply(8, false, "mission 1 is RUNNING", operator_command_t::START));
    officer.onTasks(tasksOf(1, 0xcbf43926u, 47 * kS));  // a replan's tasks: no report owed
    CHECK(textsAndStatus(run(officer, 47 * kS, 75 * kS)) == std::vector<std::string>{"#8 mission 1 is RUNNING", "status", "status"});
  }

  TEST_CASE("the frame schedule: a script report goes after the echo, before older notices") {
    FrameSchedule schedule({10, 0, 10, 30});
    const ccl::Frame notice = std::get<ccl::Frame>(encode(ccl::ErrorText{"ABORT: old"}));
    const ccl::Frame report = std::get<ccl::Frame>(encode(ccl::ErrorText{"mission 1 script 00000001"}));
    const ccl::Frame newer = std::get<ccl::Frame>(encode(ccl::ErrorText{"mission 1 script 00000002"}));
    schedule.next(0);  // the first status
    schedule.queueError(notice, false);
    schedule.statusSoon();
    schedule.queueScriptReport(report);
    schedule.queueScriptReport(newer);  // replaces the one not yet sent
    std::vector<std::string> sent;
    for (TimeUs t = 10 * kS; t <= 40 * kS; t += 10 * kS) {
      const auto c = schedule.next(t);
      sent.push_back(!c ? "-" : c->frame ? std::get<ccl::ErrorText>(ccl::decodeError(*c->frame)).text : "periodic");
    }
    CHECK(sent == std::vector<std::string>{"periodic", "mission 1 script 00000002", "ABORT: old", "periodic"});
  }

  TEST_CASE("new Chart Room obstacles go out in batches of four, each batch twice, with its sequence number") {
    SignallingOfficer officer(settingsWith());
    chart_room_t room{};
    for (int i = 0; i < 5; ++i) {
      room.x_m.push_back(10 * i);
      room.y_m.push_back(-5);
      room.radius_m.push_back(3);
      room.top_z_m.push_back(-12);
      room.bottom_z_m.push_back(-20);
    }
    room.count = 5;
    officer.onChartRoom(room);
    officer.onChartRoom(room);  // the same layer again: nothing new
    std::vector<ccl::Obstacles> batches;
    for (const ccl::Frame& f : run(officer, 0, 60 * kS))
      if (f[0] == ccl::kModeObstacles) batches.push_back(std::get<ccl::Obstacles>(ccl::decodeObstacles(f)));
    REQUIRE(batches.size() == 4);
    CHECK(batches[0].obstacles.size() == 4);
    CHECK(batches[1].obstacles.size() == 1);
    CHECK(batches[1].obstacles[0].x == 40);
    CHECK(batches[1].obstacles[0].top_depth == doctest::Approx(12));
    CHECK(batches[2].sequence == batches[0].sequence);  // the repeat
    CHECK(batches[3].sequence == batches[1].sequence);
  }

  TEST_CASE("the link is lost after lost_link_s of silence and regained by any frame from the mothership") {
    SignallingOfficer::Settings s = settingsWith();
    s.lost_link_s = 30;
    SignallingOfficer officer(s);
    CHECK(!officer.tick(0).link->lost);
    const auto at31 = officer.tick(31 * kS);
    REQUIRE(at31.link);
    CHECK(at31.link->lost);
    CHECK(at31.events == std::vector<std::string>{"acoustic link lost: nothing heard from the mothership for 31 s"});
    officer.onFrame(fromMothership(std::get<ccl::Frame>(encode(ccl::ErrorText{"ping"}))), 32 * kS);
    const auto at33 = officer.tick(33 * kS);
    CHECK(!at33.link->lost);
    CHECK(at33.link->frames_heard == 1);
  }
}
