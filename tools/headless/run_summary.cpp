#include "run_summary.hpp"

#include <algorithm>

#include "ccl/state.hpp"
#include "common/modem_frame.hpp"
#include "common/numbers.hpp"

namespace starfish {
namespace {

bool emergencyTaken(const sim::MissionEvaluator& e) {
  return std::ranges::any_of(e.safetyActions(), [](const auto& a) { return a.action == safety_action_t::EMERGENCY; });
}

const char* abortModeName(std::int8_t mode) {
  switch (mode) {
    case mission_state_t::ABORT_IMMEDIATE: return "immediate";
    case mission_state_t::ABORT_NEXT_POINT: return "next_point";
    case mission_state_t::ABORT_START: return "start";
    case mission_state_t::ABORT_DESTINATION: return "destination";
    default: return "none";
  }
}

constexpr const char* kLimitPrefix = "simulation limit of ";

// A Safety_Officer's action as a cause: a device found failed (its health records, a leak, a
// sensor gone) is a fault; everything else it acts on is a limit (docs/batch.md).
const char* safetyCause(const sim::MissionEvaluator::SafetyAction& action) {
  const std::string& c = action.cause;
  if (c == "operator") return "operator";  // the operator's EMERGENCY, which the Safety_Officer carries out
  const bool device = c.starts_with("health.") || c.starts_with("leak.") || c == "no altitude" || c == "no health records";
  return device ? "fault" : "safety_limit";
}

// The Captain's cause for leaving RUNNING (mission_state_t.cause) as a code of docs/batch.md.
const char* captainCause(const sim::MissionEvaluator& e) {
  const auto last_safety = [&]() -> const char* {
    for (auto a = e.safetyActions().rbegin(); a != e.safetyActions().rend(); ++a)
      if (a->action != safety_action_t::RESTART) return safetyCause(*a);
    return "safety_limit";
  };
  switch (e.state().cause) {
    case mission_state_t::CAUSE_OPERATOR: return "operator";
    case mission_state_t::CAUSE_TIMEOUT: return "mission_timeout";
    case mission_state_t::CAUSE_NO_PROGRESS: return "no_progress";
    case mission_state_t::CAUSE_NO_PATH: return "no_path";
    case mission_state_t::CAUSE_COMPONENT_FAILURE: return "component_failure";
    case mission_state_t::CAUSE_START_REFUSED: return "start_refused";
    case mission_state_t::CAUSE_SAFETY: return last_safety();
    case mission_state_t::CAUSE_OBSTACLE: return "obstacle_blocked";
    case mission_state_t::CAUSE_LINK_LOST: return "link_lost";
    default: return "none";
  }
}

}  // namespace

RunObserver::RunObserver(MessageBus& vehicle, const Channels& ch, MessageBus& mothership) : vehicle_(vehicle), mothership_(mothership) {
  sim::MissionEvaluator& e = evaluation_;
  vehicle_.on(ch, channel::kGroundTruth, [&e](const ground_truth_t& m) { e.onTruth(m); });
  vehicle_.on(ch, channel::kMissionPath, [&e](const mission_path_t& m) { e.onPath(m); });
  vehicle_.on(ch, channel::kMissionTasks, [&e](const mission_tasks_t& m) { e.onTasks(m); });
  vehicle_.on(ch, channel::kLegProgress, [&e](const leg_progress_t& m) { e.onProgress(m); });
  vehicle_.on(ch, channel::kMissionState, [&e](const mission_state_t& m) { e.onState(m); });
  vehicle_.on(ch, channel::kEvents, [&e](const sim_event_t& m) { e.onEvent(m); });
  vehicle_.on(ch, channel::kChartRoom, [&e](const chart_room_t& m) { e.onChartRoom(m); });
  vehicle_.on(ch, channel::kSafetyAction, [&e](const safety_action_t& m) { e.onSafety(m); });
  vehicle_.on(ch, channel::kSeabedTargets, [&e](const seabed_targets_t& m) { e.onSeabedTargets(m); });
  vehicle_.on(ch, channel::kSimTargets, [&e](const seabed_targets_t& m) {
    std::vector<sim::SeabedTarget> laid;
    for (const seabed_target_t& t : m.targets) laid.push_back({t.x_m, t.y_m});
    e.targets().setTargets(std::move(laid));
  });
  vehicle_.on(ch, channel::kOperatorReply, [this](const operator_reply_t& m) {
    const std::pair<int, TimeUs> reply{m.message_id, m.utime};
    if (replies_.empty() || replies_.back() != reply) replies_.push_back(reply);  // not the latched repeats
  });
  vehicle_.on(ch, channel::kSimClock, [this](const sim_clock_t& m) { last_clock_ = std::max(last_clock_, m.utime); });
  vehicle_.on(ch, channel::kModemStats, [this](const modem_stats_t& m) { vehicle_modem_ = m; });
  mothership_.on(kMothershipChannels, channel::kModemStats, [this](const modem_stats_t& m) { mothership_modem_ = m; });
  mothership_.on(kMothershipChannels, channel::kCommandRecord, [this](const command_record_t& m) { commands_.take(m); });
  // The mothership knows where the dark vehicle is once it hears its beacon's MDAT_STATE.
  mothership_.on(kMothershipChannels, channel::kModemRx, [this](const modem_frame_t& m) {
    if (beacon_heard_ || m.source != kEmergencyBeaconAddress) return;
    const ccl::Frame frame = bytesOf(m);
    if (frame[0] == ccl::kModeState && std::holds_alternative<ccl::State>(ccl::decodeState(frame))) beacon_heard_ = m.utime;
  });
}

void RunObserver::drain() {
  vehicle_.drain();
  mothership_.drain();
}

LinkSummary RunObserver::link() const {
  LinkSummary summary;
  // Losses are counted at the receiver (sim/acoustic_modems.cpp).
  const auto direction = [](const std::optional<modem_stats_t>& from, const std::optional<modem_stats_t>& to) {
    sim::AcousticModems::Direction d;
    if (from) d.sent = from->frames_sent;
    if (to) d.received = to->frames_received, d.lost = to->lost_noise + to->lost_collision + to->lost_half_duplex;
    return d;
  };
  summary.to_mothership = direction(vehicle_modem_, mothership_modem_);
  summary.to_vehicle = direction(mothership_modem_, vehicle_modem_);
  // Per command: when the operator queued it, when the Captain answered it (the first answer
  // after it was queued), when the operator heard so, and how often it went out.
  for (const CommandQueue::Entry& e : commands_.commands()) {
    LinkSummary::Command c;
    c.id = e.id;
    c.name = ccl::nameOf(e.command.code);
    c.outcome = nameOf(e.outcome);
    c.reason = e.reason;
    c.sent_s = toSeconds(e.queued);
    c.sends = e.sends;
    if (e.answered) c.answered_s = toSeconds(*e.answered);
    for (const auto& [id, at] : replies_)
      if (id == e.id && at >= e.queued) {
        c.acted_s = toSeconds(at);
        break;
      }
    summary.commands.push_back(c);
  }
  if (beacon_heard_) summary.beacon_heard_s = toSeconds(*beacon_heard_);
  return summary;
}

std::optional<std::string> RunObserver::limitReached() const {
  for (const sim::MissionEvaluator::Event& e : evaluation_.events())
    if (e.source == "sim" && e.event.starts_with(kLimitPrefix)) return e.event;
  return std::nullopt;
}

std::string limitEvent(double limit_s) { return kLimitPrefix + formatNumber(limit_s) + " s reached"; }

void decideOutcome(const RunObserver& observer, HeadlessResult& result) {
  const sim::MissionEvaluator& evaluation = observer.evaluation();
  const mission_state_t& state = evaluation.state();
  result.sim_time_s = toSeconds(observer.lastClock());
  result.abort_mode = abortModeName(state.abort_mode);
  result.abort_reason = state.mode == mission_state_t::COMPLETED ? "" : state.reason;
  result.abort_cause = state.mode == mission_state_t::COMPLETED ? "none" : captainCause(evaluation);
  switch (state.mode) {
    case mission_state_t::COMPLETED: result.outcome = "COMPLETED"; break;
    case mission_state_t::EMERGENCY: result.outcome = "EMERGENCY"; break;
    case mission_state_t::FAULT: result.outcome = "FAILED"; break;
    case mission_state_t::IDLE:
      result.outcome = state.mission != 0 ? "ABORTED" : "FAILED";
      result.abort_mode = "stop";
      break;
    default:
      result.outcome = state.cause == mission_state_t::CAUSE_TIMEOUT ? "TIMEOUT" : "ABORTED";
  }
  if (state.mode != mission_state_t::EMERGENCY && emergencyTaken(evaluation)) {
    result.outcome = "EMERGENCY";
    result.abort_mode = "none";
    result.abort_reason = "emergency: " + evaluation.safetyActions().back().reason + " (no word from the Captain)";
    result.abort_cause = safetyCause(evaluation.safetyActions().back());
  } else if (const auto limit = observer.limitReached()) {
    result.outcome = "TIMEOUT";
    result.abort_reason = *limit;
    result.abort_cause = "run_limit";
  }
}

}  // namespace starfish
