#include "frame_schedule.hpp"

#include <cmath>
#include <utility>

namespace starfish {
namespace {
template <class Queue, class Item>
void pushBounded(Queue& queue, Item item, std::size_t& dropped) {
  if (queue.size() == FrameSchedule::kQueueLimit) {
    queue.pop_front();
    ++dropped;
  }
  queue.push_back(std::move(item));
}
}  // namespace

void FrameSchedule::queueError(const ccl::Frame& frame, bool answers_command) {
  pushBounded(answers_command ? refusals_ : errors_, frame, dropped_);
}

// Acoustic frames get lost: each batch goes twice, the repeat in a later slot (shared CCL.md).
void FrameSchedule::queueReport(const ccl::Frame& frame) { pushBounded(reports_, Report{frame, 2}, dropped_); }

std::optional<FrameSchedule::Choice> FrameSchedule::next(TimeUs now) {
  if (!slots_.due(now)) return std::nullopt;
  const auto take = [](std::deque<ccl::Frame>& queue) {
    Choice c{queue.front(), std::nullopt};
    queue.pop_front();
    return c;
  };
  const auto status_now = [&] {
    status_soon_ = false;
    last_status_ = now;
    return Choice{std::nullopt, Kind::Status};
  };
  // At most one refusal a cycle comes (one command a mothership slot): it cannot starve the rest.
  if (!refusals_.empty()) return take(refusals_);
  if (status_soon_) return status_now();
  if (script_report_) return Choice{std::exchange(script_report_, std::nullopt), std::nullopt};
  // How overdue each periodic frame is, in periods; never sent counts as due.
  const auto overdue = [now](const std::optional<TimeUs>& last, double period_s) {
    return last ? toSeconds(now - *last) / period_s : INFINITY;
  };
  const double status = overdue(last_status_, settings_.status_period_s);
  const double path = overdue(last_path_, settings_.path_period_s);
  // A small tolerance: a slot a tick early for its period still carries the frame.
  constexpr double kDue = 0.95;
  const bool periodic_due = status >= kDue || path >= kDue;
  // Notices first, but after two in a row a due status or path gets its slot: a stream of abort
  // and safety notices cannot starve the status.
  if (!errors_.empty() && !(periodic_due && errors_in_a_row_ >= kErrorsInARow)) {
    ++errors_in_a_row_;
    return take(errors_);
  }
  errors_in_a_row_ = 0;
  // Reports take turns with the status and path, so a burst of them cannot starve either.
  if (!reports_.empty() && !(periodic_due && last_was_report_)) {
    Report r = reports_.front();
    reports_.pop_front();
    if (--r.sends_left > 0) reports_.push_back(r);
    last_was_report_ = true;
    return Choice{r.frame, std::nullopt};
  }
  last_was_report_ = false;
  if (!periodic_due) return std::nullopt;
  if (status >= path) return status_now();
  last_path_ = now;
  return Choice{std::nullopt, Kind::Path};
}

}  // namespace starfish
