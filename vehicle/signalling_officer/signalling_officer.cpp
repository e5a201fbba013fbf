#include "signalling_officer.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "ccl/command.hpp"
#include "ccl/reports.hpp"
#include "ccl/script_report.hpp"
#include "common/modem_frame.hpp"
#include "common/numbers.hpp"

namespace starfish {
namespace {

constexpr std::size_t kTextBytes = 31;                  // MDAT_ERROR's text
constexpr TimeUs kReplyWait = 10 * kMicrosPerSecond;    // a command the Captain never answered may pass again
constexpr TimeUs kLinkPeriod = kMicrosPerSecond;
constexpr std::size_t kObstaclesPerFrame = 4, kTargetsPerFrame = 5;

// MDAT_ERROR carries 31 printable ASCII characters: anything else becomes '?', the rest is cut.
std::string asErrorText(const std::string& text) {
  std::string out;
  for (char c : text.substr(0, kTextBytes)) out += (c >= 0x20 && c < 0x7F) ? c : '?';
  return out;
}

// A local coordinate as an int16 slot carries it: whole metres, held at the slot's ends.
double slotMetres(double metres) { return std::clamp(std::round(metres), -32768.0, 32767.0); }

operator_command_t toOperatorCommand(const ccl::Command& c, TimeUs now) {
  operator_command_t m{};
  m.utime = now;
  m.message_id = static_cast<std::int16_t>(c.message_id);
  m.command = static_cast<std::int16_t>(c.code);  // operator_command_t's codes are CCL's
  m.mission = static_cast<std::int16_t>(c.mission);
  m.first_index = static_cast<std::int16_t>(c.first_index);
  for (const ccl::Waypoint& w : c.waypoints) {
    m.x_m.push_back(w.x);
    m.y_m.push_back(w.y);
    m.z_m.push_back(-w.depth);
  }
  m.waypoint_count = static_cast<std::int16_t>(c.waypoints.size());
  return m;
}

}  // namespace

SignallingOfficer::SignallingOfficer(Settings settings)
    : settings_(std::move(settings)),
      datum_(std::make_shared<const LocalFrame>(settings_.datum_lat_deg, settings_.datum_lon_deg)),
      window_(settings_.window_file),
      schedule_(settings_.schedule),
      echo_id_(window_.last()) {
  if (!window_.loadProblem().empty()) orders_.events.push_back(window_.loadProblem());
  else if (window_.last() != 0) orders_.events.push_back("command window restored, last ID " + std::to_string(window_.last()));
}

void SignallingOfficer::queueText(const std::string& text, bool answers_command) {
  if (const auto frame = ccl::encoded(ccl::ErrorText{asErrorText(text)})) schedule_.queueError(*frame, answers_command);
}

// The vehicle's report of the script it runs: "mission N script HHHHHHHH" (ccl/script_report.hpp).
void SignallingOfficer::queueScriptReport() {
  const ccl::ScriptReport report{tasks_->mission, static_cast<std::uint32_t>(tasks_->script_crc32)};
  if (const auto frame = ccl::encoded(ccl::ErrorText{ccl::scriptReportText(report)})) schedule_.queueScriptReport(*frame);
}

void SignallingOfficer::onFrame(const modem_frame_t& frame, TimeUs now) {
  if (frame.source != settings_.mothership_address ||
      (frame.destination != settings_.address && frame.destination != kModemBroadcast))
    return;  // another vehicle's traffic, or not the mothership's
  last_heard_ = now;
  ++link_.frames_heard;
  const ccl::Frame bytes = bytesOf(frame);
  if (bytes[0] == ccl::kModeCommand) onCommandFrame(bytes, now);
}

// Each ID is acted on once within the window (shared CCL.md, MDAT_COMMAND byte 1): a repeat is
// echoed in status byte 28 again, in the next slot, so a sender whose first echo was lost or
// overtaken by a later command's still sees its acknowledgement.
void SignallingOfficer::onCommandFrame(const ccl::Frame& frame, TimeUs now) {
  const int id = frame[1];
  const auto decoded = ccl::decodeCommand(frame);
  if (const auto* error = std::get_if<ccl::DecodeError>(&decoded)) {
    ++link_.frames_refused;
    orders_.events.push_back("MDAT_COMMAND refused: " + error->str());
    if (id < 1 || window_.contains(id)) return;  // no ID to answer, or answered already
    window_.add(id);
    echo_id_ = id;
    schedule_.statusSoon();
    queueText(ccl::commandAnswer(id, "bad byte " + std::to_string(error->offset) + " (" + error->field + ")"), true);
    return;
  }
  const ccl::Command& command = std::get<ccl::Command>(decoded);
  if (window_.contains(id)) {
    echo_id_ = id;
    schedule_.statusSoon();
    // The sender did not hear the echo, so may have missed the script report too.
    if (id == started_id_ && !report_owed_since_ && tasks_) queueScriptReport();
    orders_.events.push_back("command " + std::to_string(id) + " repeated: echoed, not acted on again");
    return;
  }
  if (const auto passed = passed_on_.find(id); passed != passed_on_.end() && now - passed->second < kReplyWait) return;
  passed_on_[id] = now;
  orders_.commands.push_back(toOperatorCommand(command, now));
  orders_.events.push_back("command " + std::to_string(id) + " " + ccl::nameOf(command.code) + " passed to the Captain");
}

void SignallingOfficer::onReply(const operator_reply_t& reply) {
  const std::string key = std::to_string(reply.message_id) + (reply.accepted ? "+" : "-") + reply.reason;
  if (key == last_reply_ || reply.message_id < 1 || reply.message_id > 255) return;
  last_reply_ = key;
  passed_on_.erase(reply.message_id);
  if (!window_.contains(reply.message_id)) {
    window_.add(reply.message_id);
    if (!window_.saveProblem().empty()) orders_.events.push_back(window_.saveProblem());
  }
  echo_id_ = reply.message_id;
  schedule_.statusSoon();
  // The ID names the command; the 31 characters go to the reason.
  if (!reply.accepted) queueText(ccl::commandAnswer(reply.message_id, reply.reason), true);
  // The Captain answers START before it orders the Task_Planner to plan: the report waits for
  // the tasks planned after this answer, not those of an earlier mission.
  if (reply.accepted && reply.command == operator_command_t::START) {
    started_id_ = reply.message_id;
    report_owed_since_ = reply.utime;
    reportIfOwed();
  }
}

void SignallingOfficer::onTasks(const mission_tasks_t& tasks) {
  tasks_ = tasks;
  reportIfOwed();
}

void SignallingOfficer::reportIfOwed() {
  if (!report_owed_since_ || !tasks_ || tasks_->utime < *report_owed_since_) return;
  report_owed_since_.reset();
  queueScriptReport();
}

// Notable failures go to the operator as MDAT_ERROR text: why the mission aborted, failed or
// ended in an emergency.
void SignallingOfficer::onMissionState(const mission_state_t& state) {
  snapshot_.mission = state;
  const bool changed = state.mode != last_mode_;
  last_mode_ = state.mode;
  if (!changed) return;
  if (state.mode == mission_state_t::ABORTING) queueText("ABORT: " + state.reason);
  else if (state.mode == mission_state_t::FAULT) queueText("FAULT: " + state.reason);
  else if (state.mode == mission_state_t::EMERGENCY && !emergency_told_) queueText("EMERGENCY: " + state.reason);
  if (state.mode == mission_state_t::EMERGENCY) emergency_told_ = true;
  if (state.mode == mission_state_t::RUNNING) emergency_told_ = false;
}

// The Safety_Officer acts without the Captain: its emergency is told even when the Captain is silent.
void SignallingOfficer::onSafety(const safety_action_t& action) {
  if (action.action != safety_action_t::EMERGENCY || emergency_told_) return;
  emergency_told_ = true;
  queueText("EMERGENCY: " + action.cause + " " + action.reason);
}

// The Chart Room's layer comes whole on each change and only grows during a mission: the
// obstacles past those already sent are new. A smaller layer is a new mission's.
void SignallingOfficer::onChartRoom(const chart_room_t& room) {
  if (room.count < obstacles_sent_) obstacles_sent_ = 0;
  for (std::size_t first = obstacles_sent_; first < static_cast<std::size_t>(room.count); first += kObstaclesPerFrame) {
    ccl::Obstacles batch;
    for (std::size_t i = first; i < std::min<std::size_t>(first + kObstaclesPerFrame, room.count); ++i)
      batch.obstacles.push_back({slotMetres(room.x_m[i]), slotMetres(room.y_m[i]), std::max(0.0, -room.top_z_m[i]), room.radius_m[i]});
    batch.sequence = obstacle_sequence_++ & 0xFFFF;
    if (const auto frame = ccl::encoded(batch)) schedule_.queueReport(*frame);
  }
  obstacles_sent_ = room.count;
}

void SignallingOfficer::onTargets(const seabed_targets_t& targets) {
  if (targets.mission != targets_mission_ || targets.count < targets_sent_) targets_sent_ = 0;
  targets_mission_ = targets.mission;
  for (std::size_t first = targets_sent_; first < static_cast<std::size_t>(targets.count); first += kTargetsPerFrame) {
    ccl::Targets batch;
    const std::size_t end = std::min<std::size_t>(first + kTargetsPerFrame, targets.count);
    for (std::size_t i = first; i < end; ++i) {
      const seabed_target_t& t = targets.targets[i];
      batch.targets.push_back({slotMetres(t.x_m), slotMetres(t.y_m), static_cast<int>(std::lround(std::clamp(t.confidence, 0.0, 1.0) * 100))});
    }
    batch.time = ccl::timeDateOf(targets.targets[end - 1].utime);
    batch.sequence = target_sequence_++ & 0xFFFF;
    if (const auto frame = ccl::encoded(batch)) schedule_.queueReport(*frame);
  }
  targets_sent_ = targets.count;
}

SignallingOfficer::Orders SignallingOfficer::tick(TimeUs now) {
  if (!started_) started_ = now;
  if (const auto choice = schedule_.next(now)) {
    std::optional<ccl::Frame> frame = choice->frame;
    if (choice->kind == FrameSchedule::Kind::Path)
      if (const auto path = currentPathOf(snapshot_)) frame = ccl::encoded(*path);
    // No path being followed: the slot carries the status instead.
    if (choice->kind && !frame) {
      const ccl::Status status = statusOf(snapshot_, *datum_, echo_id_, status_sequence_++, now);
      frame = ccl::encoded(status);
      if (!frame) orders_.events.push_back("status frame not sent: " + std::get<std::string>(encode(status)));
    }
    if (frame) {
      orders_.frames.push_back(modemFrame(*frame, now, settings_.address, settings_.mothership_address));
      ++link_.frames_sent;
    }
  }
  if (schedule_.dropped() > dropped_told_) {
    orders_.events.push_back("frame queue full: " + std::to_string(schedule_.dropped() - dropped_told_) +
                             " frame(s) dropped, the oldest first");
    dropped_told_ = schedule_.dropped();
  }
  // Rule: the link is lost after lost_link_s of silence; the Captain applies the mission's LostLink.
  link_.silence_s = toSeconds(now - last_heard_.value_or(*started_));
  const bool lost = link_.silence_s > settings_.lost_link_s;
  if (lost != link_lost_)
    orders_.events.push_back(lost ? "acoustic link lost: nothing heard from the mothership for " + formatRounded(link_.silence_s, 0) + " s"
                                  : "acoustic link regained");
  link_lost_ = lost;
  link_.lost = lost;
  if (!next_link_ || now >= *next_link_) {
    next_link_ = now + kLinkPeriod;
    link_.utime = now;
    orders_.link = link_;
  }
  return std::exchange(orders_, Orders{});
}

}  // namespace starfish
