#include "chief_scientist.hpp"

#include <algorithm>
#include <cmath>
#include "common/numbers.hpp"

namespace starfish {
namespace {
std::string seconds(double s) { return formatRounded(s, 1) + " s"; }
}  // namespace

ChiefScientist::ChiefScientist(Settings settings, std::vector<Payload> payloads) : settings_(settings) {
  for (Payload& p : payloads) {
    Tracked t;
    t.payload = std::move(p);
    payloads_.push_back(std::move(t));
  }
}

void ChiefScientist::onMissionState(const mission_state_t& state) {
  const bool was_active = missionActive();
  const bool new_mission = !mission_ || mission_->mission != state.mission;
  mission_ = state;
  // A new mission (or the same one started again) switches every leg's payload on afresh.
  if (missionActive() && (!was_active || new_mission))
    for (Tracked& t : payloads_) t.served_leg = -1;
}

void ChiefScientist::onPayloadState(const payload_state_t& state, TimeUs now) {
  for (Tracked& t : payloads_)
    if (t.payload.device == state.device) {
      t.last_report = state;
      t.last_report_at = now;
    }
}

void ChiefScientist::onScientistStatus(const std::string& scientist, State state) {
  for (Tracked& t : payloads_)
    if (!t.payload.scientist.empty() && t.payload.scientist == scientist) t.scientist_state = state;
}

PayloadSwitchState ChiefScientist::state(const std::string& device) const {
  for (const Tracked& t : payloads_)
    if (t.payload.device == device) return t.state;
  return PayloadSwitchState::Off;
}

bool ChiefScientist::missionActive() const {
  return mission_ && tasks_ && tasks_->mission == mission_->mission &&
         (mission_->mode == mission_state_t::RUNNING || mission_->mode == mission_state_t::STATION_KEEPING);
}

const mission_task_t* ChiefScientist::taskNow(const std::string& device) const {
  if (!missionActive() || leg_ < 0) return nullptr;
  for (const mission_task_t& task : tasks_->tasks)
    if (task.type == mission_task_t::PAYLOAD_ON && task.device == device && task.leg == leg_) return &task;
  return nullptr;
}

bool ChiefScientist::needed(const Tracked& t) const {
  if (t.state == PayloadSwitchState::On) return true;
  if (!missionActive()) return false;
  return std::ranges::any_of(tasks_->tasks, [&](const mission_task_t& task) {
    return task.type == mission_task_t::PAYLOAD_ON && task.device == t.payload.device &&
           (task.leg > leg_ || (task.leg == leg_ && t.served_leg != leg_));
  });
}

std::string ChiefScientist::failure(const Tracked& t, TimeUs now) const {
  if (t.payload.scientist.empty()) return "";
  if (t.scientist_state == State::Error) return t.payload.scientist + " in ERROR";
  if (t.last_report && t.last_report->health == payload_state_t::FAILED)
    return t.payload.scientist + " reports FAILED: " + t.last_report->detail;
  const TimeUs since = t.last_report_at >= 0 ? t.last_report_at : first_tick_;
  if (toSeconds(now - since) > settings_.silence_timeout_s)
    return t.payload.scientist + " silent for " + seconds(toSeconds(now - since));
  return "";
}

void ChiefScientist::apply(Tracked& t, PayloadSwitchEvent event, const std::string& why, TimeUs now) {
  const auto action = nextPayloadSwitch(t.state, event);
  if (!action) return;
  const bool was_needed = needed(t);
  t.state = action->to;
  const std::string& device = t.payload.device;
  if (action->command != PayloadSwitchAction::Command::None) {
    payload_cmd_t c{};
    c.device = device;
    c.on = action->command == PayloadSwitchAction::Command::SwitchOn;
    c.leg = static_cast<std::int16_t>(t.on_leg);
    orders_.commands.push_back(c);
    orders_.events.push_back(device + (c.on ? " on: " : " off: ") + why);
  }
  if (action->report_fault) {
    payload_fault_t f{};
    f.utime = now;
    f.device = device;
    f.needed = was_needed;
    f.reason = why;
    orders_.faults.push_back(f);
    orders_.events.push_back(device + " failed (" + why + ")" +
                             (was_needed ? ": the mission needs it" : ": the mission no longer needs it"));
  }
  if (event == PayloadSwitchEvent::Recovered) orders_.events.push_back(device + " recovered: " + why);
}

ChiefScientist::Orders ChiefScientist::tick(TimeUs now) {
  if (first_tick_ < 0) first_tick_ = now;
  for (Tracked& t : payloads_) {
    const std::string why = failure(t, now);
    if (!why.empty()) apply(t, PayloadSwitchEvent::Failed, why, now);
    else if (t.state == PayloadSwitchState::Failed) apply(t, PayloadSwitchEvent::Recovered, t.payload.scientist + " healthy again", now);

    if (t.state == PayloadSwitchState::On) {
      if (!missionActive()) apply(t, PayloadSwitchEvent::MissionEnded, "the mission is no longer running", now);
      else if (leg_ != t.on_leg) apply(t, PayloadSwitchEvent::LegEnded, "leg " + std::to_string(t.on_leg) + " ended", now);
      else if (t.duration_s >= 0 && toSeconds(now - t.on_since) >= t.duration_s)
        apply(t, PayloadSwitchEvent::DurationElapsed, "its " + seconds(t.duration_s) + " on leg " + std::to_string(t.on_leg) + " are over", now);
    }
    if (t.state == PayloadSwitchState::Off && t.served_leg != leg_)
      if (const mission_task_t* task = taskNow(t.payload.device)) {
        t.on_leg = leg_;
        t.served_leg = leg_;
        t.on_since = now;
        t.duration_s = task->duration_s;
        apply(t, PayloadSwitchEvent::LegBegan,
              "leg " + std::to_string(leg_) + (task->duration_s < 0 ? " (the whole leg)" : " (for " + seconds(task->duration_s) + ")"),
              now);
      }
  }
  Orders out;
  std::swap(out, orders_);
  return out;
}

}  // namespace starfish
