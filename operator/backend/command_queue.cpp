#include "command_queue.hpp"

#include <algorithm>

#include "common/numbers.hpp"

namespace starfish {
namespace {
constexpr int kHighestId = 255;
int after(int id) { return id % kHighestId + 1; }
}  // namespace

const char* nameOf(CommandQueue::Outcome outcome) {
  switch (outcome) {
    case CommandQueue::Outcome::Acknowledged: return "acknowledged";
    case CommandQueue::Outcome::Refused: return "refused";
    case CommandQueue::Outcome::Failed: return "failed";
    default: return "pending";
  }
}

int CommandQueue::add(ccl::Command command, TimeUs now) {
  numbered_ = true;
  command.message_id = next_id_;
  next_id_ = after(next_id_);
  Entry entry;
  entry.id = command.message_id;
  entry.command = command;
  entry.queued = now;
  entries_.push_back(entry);
  // Keep the answered history bounded; pending entries are never dropped.
  while (entries_.size() > kHistory && entries_.front().outcome != Outcome::Pending) entries_.pop_front();
  changed(entries_.back(), now);
  return command.message_id;
}

void CommandQueue::continueAfter(int echoed_id) {
  if (!numbered_ && echoed_id >= 1 && echoed_id <= kHighestId) next_id_ = after(echoed_id);
}

CommandQueue::Entry* CommandQueue::pending(int id) {
  for (Entry& e : entries_)
    if (e.id == id && e.outcome == Outcome::Pending && e.sends > 0) return &e;
  return nullptr;
}

const CommandQueue::Entry* CommandQueue::find(int id) const {
  for (auto e = entries_.rbegin(); e != entries_.rend(); ++e)
    if (e->id == id) return &*e;
  return nullptr;
}

bool CommandQueue::idle() const {
  return std::ranges::none_of(entries_, [](const Entry& e) { return e.outcome == Outcome::Pending; });
}

std::optional<ccl::Command> CommandQueue::due(TimeUs now) {
  const TimeUs retry = fromSeconds(settings_.retry_s);
  Entry* chosen = nullptr;
  for (Entry& e : entries_) {
    if (e.outcome != Outcome::Pending || (e.last_sent && now - *e.last_sent < retry)) continue;
    if (e.sends >= settings_.max_sends) {
      e.outcome = Outcome::Failed;
      e.reason = "no acknowledgement after " + std::to_string(e.sends) + " sends (" +
                 formatRounded(toSeconds(now - e.queued), 0) + " s)";
      changed(e, now);
      continue;
    }
    const bool emergency = e.command.code == ccl::Command::Code::Emergency;
    if (!chosen || (emergency && chosen->command.code != ccl::Command::Code::Emergency)) chosen = &e;
  }
  if (!chosen) return std::nullopt;
  chosen->last_sent = now;
  ++chosen->sends;
  changed(*chosen, now);
  return chosen->command;
}

void CommandQueue::onEcho(int id, TimeUs now) {
  if (Entry* e = pending(id)) {
    e->outcome = Outcome::Acknowledged;
    e->answered = now;
    changed(*e, now);
  }
}

// A refusal may come after the echo (its MDAT_ERROR in a later slot, or a planner's refusal of a
// MODIFY_PATH): it turns an acknowledged command refused.
void CommandQueue::onRefusal(int id, const std::string& reason, TimeUs now) {
  for (auto e = entries_.rbegin(); e != entries_.rend(); ++e) {
    if (e->id != id || e->sends == 0 || e->outcome == Outcome::Failed) continue;
    if (e->outcome == Outcome::Pending) e->answered = now;
    e->outcome = Outcome::Refused;
    e->reason = reason;
    changed(*e, now);
    return;
  }
}

}  // namespace starfish
