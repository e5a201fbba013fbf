#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/channels.hpp"
#include "common/inbox.hpp"
#include "common/scheduler.hpp"
#include "operator/backend/command_records.hpp"
#include "sim/acoustic_modems.hpp"
#include "sim/mission_evaluator.hpp"

namespace starfish {

// What the acoustic link carried (`link` in the summary).
struct LinkSummary {
  struct Command {
    int id = 0;
    std::string name, outcome, reason;
    double sent_s = 0;                   // when the operator queued it
    std::optional<double> acted_s;       // when the Captain answered it on the vehicle: acted on or refused
    std::optional<double> answered_s;    // when the operator heard the echo or the refusal
    int sends = 0;
  };
  sim::AcousticModems::Direction to_mothership, to_vehicle;
  std::vector<Command> commands;
  std::optional<double> beacon_heard_s;  // when the mothership first heard the emergency beacon's MDAT_STATE
};

struct HeadlessResult {
  std::string outcome;      // COMPLETED, ABORTED, EMERGENCY, TIMEOUT, FAILED
  std::string abort_mode;   // none, immediate, next_point, start, destination, stop
  std::string abort_reason;
  std::string abort_cause;  // a code of docs/batch.md's table: none, operator, safety_limit, fault, ...
  double sim_time_s = 0;
  double wall_time_s = 0;
  sim::MissionEvaluator evaluation;
  std::string log_file;
  std::int64_t log_events = 0;
  LinkSummary link;
};

// What a run's summary is computed from: the messages on the vehicle's network and the
// mothership's, as `starfish sim` publishes them or as `starfish report` reads them back from its
// log, so the live summary and the report's agree by construction.
class RunObserver final : public Tickable {
 public:
  RunObserver(MessageBus& vehicle, const Channels& channels, MessageBus& mothership);
  void tick(TimeUs) override { drain(); }
  TimeUs period() const override { return 20'000; }
  const std::string& name() const override { return name_; }
  void drain();

  sim::MissionEvaluator& evaluation() { return evaluation_; }
  const sim::MissionEvaluator& evaluation() const { return evaluation_; }
  // The link's frame counts (from both modems' last MODEM_STATS), when the beacon was heard, and
  // the operator's commands (their MOTHERSHIP_COMMAND_RECORDs, with the Captain's OPERATOR_REPLY).
  LinkSummary link() const;
  // The simulator's last SIM_CLOCK: the run's end.
  TimeUs lastClock() const { return last_clock_; }
  // The simulator's "simulation limit of N s reached" event, when the run was cut short.
  std::optional<std::string> limitReached() const;

 private:
  Inbox vehicle_, mothership_;
  sim::MissionEvaluator evaluation_;
  std::vector<std::pair<int, TimeUs>> replies_;  // the Captain's answers: ID and time, latched repeats dropped
  std::optional<modem_stats_t> vehicle_modem_, mothership_modem_;
  std::optional<TimeUs> beacon_heard_;
  CommandRecordReader commands_;
  TimeUs last_clock_ = 0;
  std::string name_ = "evaluator";
};

// The outcome, abort mode, reason and cause of a run from where its mission ended.
void decideOutcome(const RunObserver& observer, HeadlessResult& result);
// The abort_cause of a run the physics engine ended (docs/batch.md).
inline constexpr const char* kPhysicsCause = "physics";
// The simulator's event when a run reaches its time limit.
std::string limitEvent(double limit_s);

}  // namespace starfish
