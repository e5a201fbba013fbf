#include "captain.hpp"

#include <algorithm>
#include <utility>

#include "common/numbers.hpp"

namespace starfish {
namespace {
const char* kAbortNames[] = {"none", "immediate", "next point", "start", "destination"};
constexpr double kSurfacedDepthM = 0.5;
}

Captain::Captain(Settings settings, std::vector<std::string> supervised)
    : settings_(std::move(settings)), supervised_(std::move(supervised)) {
  state_.mode = mission_state_t::IDLE;
  state_.leg = -1;
}

void Captain::order(const std::string& target, Event event, const std::string& reason, int argument) {
  component_command_t c{};
  c.target = target;
  c.source = "Captain";
  c.event = static_cast<std::int8_t>(event);
  c.reason = reason;
  c.argument = argument;
  orders_.commands.push_back(c);
}

bool Captain::missionActive() const {
  return state_.mode == mission_state_t::RUNNING || state_.mode == mission_state_t::STATION_KEEPING;
}

bool Captain::transition(MissionEvent event, std::int8_t cause, const std::string& reason) {
  const auto to = nextMissionMode(state_.mode, event);
  if (!to) return false;
  state_.mode = *to;
  state_.cause = cause;
  state_.reason = reason;
  return true;
}

void Captain::onStatus(const std::string& component, State state, TimeUs now) {
  last_heard_[component] = now;
  silence_restarted_.erase(component);
  onStatus(component, state);
}

void Captain::onStatus(const std::string& component, State state) {
  const auto previous = states_.find(component);
  const bool known = previous != states_.end();
  const State from = known ? previous->second : State::Init;
  states_[component] = state;
  if (state != State::Stop) restart_ordered_.erase(component);
  if (known && from == state) return;
  const bool executor = component == settings_.path_executor;
  // IF the Path_Executor finished its abort manoeuvre THEN the vehicle is surfaced and stopped.
  if (executor && state == State::Standby && known && from == State::Abort &&
      transition(MissionEvent::AbortFinished, state_.cause, state_.reason))
    orders_.events.push_back("surfaced after abort (" + state_.reason + ")");
  // IF the Task_Planner or the Path_Executor left RUN for INIT or STANDBY unordered THEN it was
  // restarted (its process, under `starfish launch`): the mission's plan or progress is lost (rule 8e).
  if ((executor || component == settings_.task_planner) && known && from == State::Run &&
      (state == State::Init || state == State::Standby) && missionActive())
    mission_holders_restarted_.insert(component);
}

void Captain::reply(const operator_command_t& command, bool accepted, const std::string& reason) {
  operator_reply_t r{};
  r.utime = state_.utime;
  r.message_id = command.message_id;
  r.command = command.command;
  r.accepted = accepted;
  r.reason = reason;
  orders_.replies.push_back(r);
  last_reply_ = r;
}

std::string Captain::modeNow() const {
  return "mission " + std::to_string(state_.mission) + " is " + std::string(missionModeName(state_.mode));
}

// Every command is answered once (OPERATOR_REPLY): acted on, or refused with a reason short
// enough for an MDAT_ERROR.
void Captain::onOperator(const operator_command_t& command, TimeUs now) {
  if (command.message_id != 0 && command.message_id == state_.last_command_id) {
    // Acted on once; a repeat is answered again as the first time, when that answer was given.
    if (last_reply_ && last_reply_->message_id == command.message_id) orders_.replies.push_back(*last_reply_);
    return;
  }
  state_.last_command_id = command.message_id;
  const auto abort_by_operator = [&](std::int8_t mode) {
    if (abort(mode, mission_state_t::CAUSE_OPERATOR, "operator ABORT")) reply(command, true, "aborting");
    else reply(command, false, modeNow());
  };
  switch (command.command) {
    case operator_command_t::START:
      if (settings_.safety_officer.empty()) {
        // IF the vehicle has no Safety_Officer THEN refuse every START: nothing would protect it (rule 1b).
        orders_.events.push_back("START refused: this vehicle has no Safety_Officer");
        transition(MissionEvent::StartRefused, mission_state_t::CAUSE_START_REFUSED, "START refused: this vehicle has no Safety_Officer");
        reply(command, false, "no Safety_Officer");
      } else if (pending_start_ || !allows(MissionEvent::Start)) {
        const std::string why = pending_start_ ? "mission " + std::to_string(pending_start_->mission) + " is starting" : modeNow();
        orders_.events.push_back("START refused: " + why);
        reply(command, false, why);
      } else {
        // Answered when the mission starts, or when the wait for STANDBY gives up.
        pending_start_ = command;
        pending_since_ = now;
      }
      break;
    case operator_command_t::CONTINUE:
      // CONTINUE ends a station keeping; anywhere else it would mean nothing.
      if (state_.mode == mission_state_t::STATION_KEEPING) {
        mission_command_t m{};
        m.command = mission_command_t::CONTINUE;
        m.reason = "operator CONTINUE";
        orders_.mission.push_back(m);
        orders_.events.push_back("CONTINUE passed to " + settings_.path_executor);
        reply(command, true, "continuing");
      } else {
        orders_.events.push_back("CONTINUE refused: not keeping station");
        reply(command, false, "not keeping station");
      }
      break;
    case operator_command_t::ABORT_IMMEDIATE: abort_by_operator(mission_state_t::ABORT_IMMEDIATE); break;
    case operator_command_t::ABORT_NEXT_POINT: abort_by_operator(mission_state_t::ABORT_NEXT_POINT); break;
    case operator_command_t::ABORT_TO_START: abort_by_operator(mission_state_t::ABORT_START); break;
    case operator_command_t::ABORT_TO_DESTINATION: abort_by_operator(mission_state_t::ABORT_DESTINATION); break;
    case operator_command_t::STOP:
      if (transition(MissionEvent::Stop, mission_state_t::CAUSE_OPERATOR, "stopped by the operator")) {
        order(settings_.path_executor, Event::Stop, "operator STOP");
        order(settings_.task_planner, Event::Complete, "operator STOP");
        orders_.events.push_back("mission stopped by the operator");
        reply(command, true, "stopped");
      } else {
        reply(command, false, modeNow());
      }
      break;
    case operator_command_t::EMERGENCY:
      // The Safety_Officer's to act on, at once and without the Captain (docs/safety.md). IF it is
      // silent THEN nothing would: surface where the vehicle is instead (rule 8f).
      if (const auto heard = last_heard_.find(settings_.safety_officer);
          heard != last_heard_.end() && toSeconds(now - heard->second) > settings_.heartbeat_timeout_s) {
        orders_.events.push_back("operator EMERGENCY with the " + settings_.safety_officer + " silent: aborting instead");
        abort(mission_state_t::ABORT_IMMEDIATE, mission_state_t::CAUSE_SAFETY,
              "operator EMERGENCY, the " + settings_.safety_officer + " silent: surfacing instead");
        reply(command, true, "surfacing: Safety_Officer silent");
      } else {
        reply(command, true, "the Safety_Officer's");
      }
      break;
    case operator_command_t::MODIFY_PATH:
      // IF a mission runs THEN the Task_Planner replaces its points and replans (rule 9a).
      if (!missionActive()) {
        orders_.events.push_back("MODIFY_PATH refused: " + modeNow());
        reply(command, false, modeNow());
      } else {
        operator_command_t modification = command;
        modification.mission = state_.mission;
        orders_.path_modifications.push_back(modification);
        orders_.events.push_back("MODIFY_PATH from leg " + std::to_string(command.first_index) + " (" +
                                 std::to_string(command.waypoint_count) + " points) passed to " + settings_.task_planner);
        reply(command, true, "passed to the planner");
      }
      break;
    default:
      orders_.events.push_back("operator command " + std::to_string(command.command) + " is not the Captain's");
      reply(command, false, "unknown command " + std::to_string(command.command));
  }
}

void Captain::startMission(int mission, TimeUs now) {
  pending_start_.reset();
  state_.mission = static_cast<std::int16_t>(mission);
  state_.abort_mode = mission_state_t::ABORT_NONE;
  state_.leg = -1;
  executor_lost_abort_ = false;
  tasks_.reset();
  progress_.reset();
  start_position_ = position_;
  mission_started_ = now;
  transition(MissionEvent::Start, mission_state_t::CAUSE_NONE, "planning mission " + std::to_string(mission));
  order(settings_.task_planner, Event::Start, "mission " + std::to_string(mission), mission);
  orders_.events.push_back("mission " + std::to_string(mission) + " started");
}

void Captain::onPlan(const plan_status_t& plan, TimeUs now) {
  if (plan.mission != state_.mission || !missionActive()) return;
  if (plan.command_id != 0) {
    // The answer to a MODIFY_PATH: a refusal leaves the path flown as it was, and tells the operator.
    orders_.events.push_back(plan.ok ? "MODIFY_PATH flown: " + plan.reason : "MODIFY_PATH refused: " + plan.reason);
    if (!plan.ok) {
      operator_command_t refused{};
      refused.message_id = plan.command_id;
      refused.command = operator_command_t::MODIFY_PATH;
      // The ID already names the MODIFY_PATH: the 31 characters of the operator's MDAT_ERROR go to why.
      const std::string_view prefix = "MODIFY_PATH ";
      reply(refused, false, plan.reason.starts_with(prefix) ? plan.reason.substr(prefix.size()) : plan.reason);
    }
    return;
  }
  if (state_.mode != mission_state_t::RUNNING) return;
  if (plan.replan) {
    // IF the Path_Executor's replan round an obstacle fails THEN abort, naming it; a new path
    // goes to the Path_Executor without a new START (it is flying).
    if (!plan.ok) abort(mission_state_t::ABORT_IMMEDIATE, mission_state_t::CAUSE_OBSTACLE, "no way past the obstacle: " + plan.reason);
    else orders_.events.push_back("path replanned round the Chart Room's obstacles (" + plan.reason + ")");
    return;
  }
  if (!plan.ok) {
    // IF no feasible path THEN abort with the planner's reason; the vehicle never moved.
    order(settings_.task_planner, Event::Abort, plan.reason);
    transition(MissionEvent::PlanFailed, mission_state_t::CAUSE_NO_PATH, "no feasible path: " + plan.reason);
    state_.abort_mode = mission_state_t::ABORT_IMMEDIATE;
    orders_.events.push_back("mission aborted: no feasible path: " + plan.reason);
    return;
  }
  if (refuseUnattachedPayload()) return;
  mission_started_ = now;
  order(settings_.path_executor, Event::Start, "mission " + std::to_string(plan.mission), plan.mission);
  state_.reason = "following the path (" + plan.reason + ")";
}

// IF the Safety_Officer took the emergency action THEN mode EMERGENCY (its ballast and power cut
// need no order); IF it demands an abort THEN abort where the vehicle is (a depth or altitude
// breach climbs first: the abort surfaces before any transit).
void Captain::onSafety(const safety_action_t& action) {
  if (action.action == safety_action_t::RESTART) {
    // One restart for one silence: rule 8d may have restarted it already.
    const auto& failures = failures_[action.cause];
    if (!failures.empty() && toSeconds(state_.utime - failures.back()) < settings_.heartbeat_timeout_s) {
      orders_.events.push_back(action.cause + " already restarted (Safety_Officer: " + action.reason + ")");
      return;
    }
    if (last_heard_.contains(action.cause)) silence_restarted_[action.cause] = state_.utime;
    failed(action.cause, "named by the Safety_Officer (" + action.reason + ")", false, state_.utime);
    return;
  }
  if (action.action == safety_action_t::EMERGENCY) {
    if (transition(MissionEvent::Emergency, mission_state_t::CAUSE_SAFETY, "emergency: " + action.reason))
      orders_.events.push_back("EMERGENCY (Safety_Officer): " + action.reason);
    return;
  }
  if (missionActive()) {
    abort(mission_state_t::ABORT_IMMEDIATE, mission_state_t::CAUSE_SAFETY, "safety: " + action.reason);
  } else if (state_.mode == mission_state_t::ABORTING && state_.abort_mode != mission_state_t::ABORT_IMMEDIATE) {
    // IF a safety ABORT comes while an abort transits THEN surface where the vehicle is (rule 8b).
    mission_command_t m{};
    m.command = mission_command_t::ABORT;
    m.abort_mode = mission_state_t::ABORT_IMMEDIATE;
    m.reason = "safety: " + action.reason;
    orders_.mission.push_back(m);
    state_.abort_mode = mission_state_t::ABORT_IMMEDIATE;
    state_.cause = mission_state_t::CAUSE_SAFETY;
    state_.reason = m.reason;
    orders_.events.push_back("abort changed to immediate: " + m.reason);
  }
}

// IF a PAYLOAD_ON task names a device that is not among the vehicle's payload sections THEN
// refuse the mission before the vehicle moves (the Task_Planner, which sent the tasks before
// the plan's status, is aborted): mode FAULT, naming the payload.
bool Captain::refuseUnattachedPayload() {
  if (!tasks_ || tasks_->mission != state_.mission) return false;
  for (const mission_task_t& task : tasks_->tasks) {
    if (task.type != mission_task_t::PAYLOAD_ON || settings_.payloads.contains(task.device)) continue;
    const std::string reason = "START refused: leg " + std::to_string(task.leg) + " needs payload " + task.device +
                               ", which this vehicle does not carry";
    order(settings_.task_planner, Event::Abort, reason);
    transition(MissionEvent::StartRefused, mission_state_t::CAUSE_START_REFUSED, reason);
    orders_.events.push_back(reason);
    return true;
  }
  return false;
}

// IF a payload the mission still needs fails THEN abort (immediate), cause component failure:
// its legs would fly without the data they are for (thesis 3.3.2); IF the mission no longer
// needs it THEN go on without it.
void Captain::onPayloadFault(const payload_fault_t& fault) {
  if (fault.needed && missionActive()) {
    abort(mission_state_t::ABORT_IMMEDIATE, mission_state_t::CAUSE_COMPONENT_FAILURE,
          "payload " + fault.device + " failed: " + fault.reason);
    return;
  }
  orders_.events.push_back("payload " + fault.device + " failed (" + fault.reason + "); the mission goes on without it");
}

std::optional<std::pair<double, double>> Captain::abortTarget(std::int8_t mode) const {
  if (!tasks_ || tasks_->tasks.empty()) return std::nullopt;
  if (mode == mission_state_t::ABORT_START) return start_position_;
  if (mode == mission_state_t::ABORT_DESTINATION) return std::pair{tasks_->tasks.back().x_m, tasks_->tasks.back().y_m};
  if (mode == mission_state_t::ABORT_NEXT_POINT) {
    const int leg = progress_ ? progress_->leg : 0;
    for (const auto& t : tasks_->tasks)
      if (t.leg >= leg && (t.type == mission_task_t::STEER || t.type == mission_task_t::STATIONKEEPING))
        return std::pair{t.x_m, t.y_m};
  }
  return std::nullopt;
}

// The abort mode and its target go to the Path_Executor in one MISSION_COMMAND, which moves it
// into ABORT; only the Task_Planner gets a separate ABORT order.
bool Captain::abort(std::int8_t abort_mode, std::int8_t cause, const std::string& reason) {
  if (!allows(MissionEvent::Abort)) return false;
  mission_command_t m{};
  m.command = mission_command_t::ABORT;
  m.abort_mode = abort_mode;
  m.reason = reason;
  if (auto target = abortTarget(abort_mode)) {
    m.target_x_m = target->first;
    m.target_y_m = target->second;
  } else {
    m.abort_mode = mission_state_t::ABORT_IMMEDIATE;
  }
  orders_.mission.push_back(m);
  order(settings_.task_planner, Event::Abort, reason);
  state_.abort_mode = m.abort_mode;
  transition(MissionEvent::Abort, cause, reason);
  orders_.events.push_back(std::string("mission aborted (") + kAbortNames[m.abort_mode] + "): " + reason);
  return true;
}

// IF the acoustic link is lost AND the mission's LostLink rule says so THEN abort to the start
// (rule 15); the default rule flies on (docs/acoustic.md).
void Captain::onLink(const acoustic_link_t& link) {
  if (!link.lost || !missionActive() || !tasks_ || tasks_->mission != state_.mission ||
      tasks_->lost_link != mission_tasks_t::ABORT_TO_START)
    return;
  abort(mission_state_t::ABORT_START, mission_state_t::CAUSE_LINK_LOST,
        "acoustic link lost (nothing heard for " + formatRounded(link.silence_s, 0) + " s)");
}

// IF a component is in ERROR THEN reset it; IF it fails again soon THEN restart it; IF it keeps
// failing THEN abort the mission (thesis 3.3.1).
void Captain::superviseFailures(TimeUs now) {
  for (auto& [name, state] : states_) {
    if (state != State::Error) continue;
    state = State::Init;  // until its next status says otherwise
    failed(name, "in ERROR", true, now);
  }
}

// IF a component's heartbeat is missing for 2 s THEN restart it (a dead or hung one reads no
// RESET; under `starfish launch` the restart is a new process); IF it is still silent 10 s after
// THEN that is its next failure (rule 8d).
void Captain::superviseHeartbeats(TimeUs now) {
  std::vector<std::pair<std::string, TimeUs>> silent;
  for (const auto& [name, heard] : last_heard_) {
    const auto restarted = silence_restarted_.find(name);
    const TimeUs since = restarted == silence_restarted_.end() ? heard : restarted->second;
    const double wait = restarted == silence_restarted_.end() ? settings_.heartbeat_timeout_s : settings_.restart_wait_s;
    if (toSeconds(now - since) > wait) silent.emplace_back(name, heard);
  }
  for (const auto& [name, heard] : silent) {
    silence_restarted_[name] = now;
    failed(name, "silent for " + formatRounded(toSeconds(now - heard), 1) + " s", false, now);
    if (failures_[name].size() >= 3) last_heard_.erase(name);  // given up on until it is heard again
  }
}

void Captain::failed(const std::string& name, const std::string& why, bool resettable, TimeUs now) {
  auto& times = failures_[name];
  std::erase_if(times, [&](TimeUs t) { return toSeconds(now - t) > settings_.failure_window_s; });
  if (times.size() >= 3) return;  // already given up on within the window
  times.push_back(now);
  const bool reset = times.size() == 1 && resettable;
  if (times.size() >= 3) {
    orders_.events.push_back(name + " " + why + ": abort, its failure " + std::to_string(times.size()) + " in " +
                             formatNumber(settings_.failure_window_s) + " s");
    abort(mission_state_t::ABORT_IMMEDIATE, mission_state_t::CAUSE_COMPONENT_FAILURE, name + " keeps failing (" + why + ")");
    return;
  }
  order(name, reset ? Event::Reset : Event::Restart, reset ? "recovering from ERROR" : name + " " + why);
  orders_.events.push_back(name + " " + why + ": " + (reset ? "reset" : "restart"));
  if (!reset && missionActive() && (name == settings_.task_planner || name == settings_.path_executor))
    mission_holders_restarted_.insert(name);
}

// IF this Captain has started no mission and the Path_Executor is flying one (a Captain restarted
// in a new process under `starfish launch`) THEN take that mission over: its tasks are latched on
// MISSION_TASKS; its time-out counts from now, and an abort to the start surfaces where it is (rule 0).
void Captain::adoptRunningMission(TimeUs now) {
  if (state_.mode != mission_state_t::IDLE || state_.mission != 0 || pending_start_ || !tasks_ || !progress_) return;
  const auto executor = states_.find(settings_.path_executor);
  if (executor == states_.end() || executor->second != State::Run) return;
  state_.mission = tasks_->mission;
  mission_started_ = now;
  const std::string reason = "mission " + std::to_string(state_.mission) + " adopted: the " + settings_.path_executor +
                             " was flying it when this Captain started";
  transition(MissionEvent::Start, mission_state_t::CAUSE_NONE, reason);
  orders_.events.push_back(reason);
}

void Captain::restartStopped() {
  for (const auto& name : supervised_) {
    auto it = states_.find(name);
    if (it == states_.end() || it->second != State::Stop || restart_ordered_.contains(name)) continue;
    restart_ordered_.insert(name);
    order(name, Event::Restart, "stopped by the last mission; restarting for a new START");
    orders_.events.push_back(name + " in STOP: restart before the new mission");
  }
}

Captain::Orders Captain::tick(TimeUs now) {
  if (pending_start_) {
    restartStopped();
    std::string not_ready;
    for (const auto& name : supervised_) {
      auto it = states_.find(name);
      if (it == states_.end() || it->second != State::Standby)
        not_ready += (not_ready.empty() ? "" : ", ") + name + " " +
                     (it == states_.end() ? std::string("unknown") : std::string(nameOf(it->second)));
    }
    if (not_ready.empty()) {
      const operator_command_t start = *pending_start_;  // startMission clears it
      reply(start, true, "mission " + std::to_string(start.mission) + " starting");
      startMission(start.mission, now);
    } else if (toSeconds(now - pending_since_) > settings_.start_wait_s) {
      orders_.events.push_back("START refused: not in STANDBY: " + not_ready);
      transition(MissionEvent::StartRefused, mission_state_t::CAUSE_START_REFUSED, "START refused: not in STANDBY: " + not_ready);
      reply(*pending_start_, false, "not in STANDBY: " + not_ready);
      pending_start_.reset();
    }
  }
  adoptRunningMission(now);
  superviseFailures(now);
  superviseHeartbeats(now);
  // IF the Task_Planner or the Path_Executor was restarted mid-mission THEN abort: the mission's
  // plan and progress went with it (rule 8e; docs/captain.md).
  for (const std::string& name : std::exchange(mission_holders_restarted_, {})) {
    abort(mission_state_t::ABORT_IMMEDIATE, mission_state_t::CAUSE_COMPONENT_FAILURE, name + " restarted mid-mission");
    executor_lost_abort_ = executor_lost_abort_ || name == settings_.path_executor;
  }
  // IF the Path_Executor that would fly the abort was restarted (it waits in STANDBY, thruster off)
  // THEN the positively buoyant hull rises by itself: SURFACED once it is at the surface.
  if (executor_lost_abort_ && depth_ && *depth_ < kSurfacedDepthM &&
      transition(MissionEvent::AbortFinished, state_.cause, state_.reason)) {
    executor_lost_abort_ = false;
    orders_.events.push_back("surfaced on its buoyancy after abort (" + state_.reason + ")");
  }
  if (missionActive() && progress_) {
    state_.leg = progress_->leg;
    if (progress_->path_complete) {
      order(settings_.path_executor, Event::Complete, "mission complete");
      order(settings_.task_planner, Event::Complete, "mission complete");
      transition(MissionEvent::PathComplete, mission_state_t::CAUSE_PATH_COMPLETE, "all mission points reached");
      orders_.events.push_back("mission " + std::to_string(state_.mission) + " completed");
    } else if (progress_->blocked) {
      // IF ObstacleAvoidance has no safe manoeuvre THEN abort where the vehicle is (its thruster is stopped).
      abort(mission_state_t::ABORT_IMMEDIATE, mission_state_t::CAUSE_OBSTACLE, progress_->blocked_reason);
    } else if (progress_->no_progress) {
      // The Path_Executor names the cause from what it measured (docs/captain.md): never a guess.
      const std::string why = progress_->no_progress_reason.empty() ? "" : ": " + progress_->no_progress_reason;
      abort(mission_state_t::ABORT_IMMEDIATE, mission_state_t::CAUSE_NO_PROGRESS,
            "no progress towards waypoint " + std::to_string(progress_->waypoint) + why);
    } else if (progress_->behaviour == leg_progress_t::STATIONKEEPING) {
      transition(MissionEvent::KeepingBegan, state_.cause, state_.reason);
    } else {
      transition(MissionEvent::KeepingEnded, state_.cause, state_.reason);
    }
  }
  if (missionActive() && tasks_ && toSeconds(now - mission_started_) > tasks_->timeout_s)
    abort(mission_state_t::ABORT_IMMEDIATE, mission_state_t::CAUSE_TIMEOUT, "mission time-out");
  state_.utime = now;
  Orders out;
  std::swap(out, orders_);
  return out;
}

}  // namespace starfish
