#include "common/scheduler.hpp"

namespace starfish {

void LockstepScheduler::add(Tickable& member, TimeUs first_tick) { entries_.push_back({&member, first_tick}); }

TimeUs LockstepScheduler::runUntil(TimeUs end, const std::function<bool()>& keep_going) {
  while (!entries_.empty()) {
    Entry* due = &entries_.front();
    for (Entry& entry : entries_)
      if (entry.next_due < due->next_due) due = &entry;
    if (due->next_due > end) break;
    now_ = due->next_due;
    due->member->tick(now_);
    due->next_due += due->member->period();
    if (keep_going && !keep_going()) break;
  }
  return now_;
}

}  // namespace starfish
