#include "command_records.hpp"

#include <algorithm>

namespace starfish {
namespace {
using Outcome = CommandQueue::Outcome;
constexpr TimeUs kNone = -1;  // a time the entry does not have yet

std::int8_t outcomeCode(Outcome outcome) {
  switch (outcome) {
    case Outcome::Acknowledged: return command_record_t::ACKNOWLEDGED;
    case Outcome::Refused: return command_record_t::REFUSED;
    case Outcome::Failed: return command_record_t::FAILED;
    default: return command_record_t::PENDING;
  }
}

std::optional<Outcome> outcomeOf(std::int8_t code) {
  switch (code) {
    case command_record_t::PENDING: return Outcome::Pending;
    case command_record_t::ACKNOWLEDGED: return Outcome::Acknowledged;
    case command_record_t::REFUSED: return Outcome::Refused;
    case command_record_t::FAILED: return Outcome::Failed;
    default: return std::nullopt;
  }
}

std::optional<TimeUs> timeOf(std::int64_t utime) { return utime == kNone ? std::nullopt : std::optional<TimeUs>(utime); }
}  // namespace

command_record_t commandRecord(const CommandQueue::Entry& e, TimeUs at) {
  command_record_t r{};
  r.utime = at;
  r.message_id = static_cast<std::int16_t>(e.id);
  r.command = static_cast<std::int16_t>(e.command.code);
  r.mission = static_cast<std::int16_t>(e.command.mission);
  r.first_index = static_cast<std::int16_t>(e.command.first_index);
  for (const ccl::Waypoint& w : e.command.waypoints) {
    r.x_m.push_back(w.x);
    r.y_m.push_back(w.y);
    r.depth_m.push_back(w.depth);
  }
  r.waypoint_count = static_cast<std::int16_t>(e.command.waypoints.size());
  r.outcome = outcomeCode(e.outcome);
  r.reason = e.reason;
  r.queued_utime = e.queued;
  r.last_sent_utime = e.last_sent.value_or(kNone);
  r.answered_utime = e.answered.value_or(kNone);
  r.sends = static_cast<std::int16_t>(e.sends);
  return r;
}

std::optional<CommandQueue::Entry> entryOf(const command_record_t& r) {
  const auto outcome = outcomeOf(r.outcome);
  const auto points = static_cast<std::size_t>(std::max<int>(r.waypoint_count, 0));
  if (!outcome || r.message_id < 1 || r.message_id > 255 || r.x_m.size() != points || r.y_m.size() != points ||
      r.depth_m.size() != points)
    return std::nullopt;
  CommandQueue::Entry e;
  e.id = r.message_id;
  e.command.message_id = r.message_id;
  e.command.code = static_cast<ccl::Command::Code>(r.command);
  e.command.mission = r.mission;
  e.command.first_index = r.first_index;
  for (std::size_t k = 0; k < points; ++k) e.command.waypoints.push_back({r.x_m[k], r.y_m[k], r.depth_m[k]});
  e.queued = r.queued_utime;
  e.last_sent = timeOf(r.last_sent_utime);
  e.answered = timeOf(r.answered_utime);
  e.sends = r.sends;
  e.outcome = *outcome;
  e.reason = r.reason;
  return e;
}

bool CommandRecordReader::take(const command_record_t& record) {
  auto entry = entryOf(record);
  if (!entry) return false;
  const auto [known, added] = known_.try_emplace({entry->id, entry->queued}, Known{commands_.size(), record.utime});
  if (added) {
    commands_.push_back(std::move(*entry));
  } else if (record.utime >= known->second.changed) {  // an older record, read late, changes nothing
    known->second.changed = record.utime;
    commands_[known->second.index] = std::move(*entry);
  }
  return true;
}

std::vector<CommandQueue::Entry> commandsOf(const std::vector<command_record_t>& records) {
  CommandRecordReader reader;
  for (const command_record_t& r : records) reader.take(r);
  return reader.commands();
}

}  // namespace starfish
