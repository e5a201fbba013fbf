#pragma once
#include <deque>
#include <functional>
#include <optional>
#include <string>

#include "ccl/command.hpp"
#include "common/time.hpp"

namespace starfish {

// The operator's commands in flight (shared CCL.md, MDAT_COMMAND byte 1): each gets the next
// message ID, 1..255 wrapping, and is sent again every retry_s until the vehicle's status echoes
// its ID (acknowledged) or an MDAT_ERROR names it (refused); after max_sends it has failed.
class CommandQueue {
 public:
  struct Settings {
    double retry_s = 28;  // two TDMA cycles: the echo comes back within one (docs/acoustic.md)
    int max_sends = 6;    // the first send and five retries
  };
  enum class Outcome { Pending, Acknowledged, Refused, Failed };
  struct Entry {
    int id = 0;
    ccl::Command command;
    TimeUs queued = 0;
    std::optional<TimeUs> last_sent, answered;
    int sends = 0;
    Outcome outcome = Outcome::Pending;
    std::string reason;  // a refusal's, or why it failed
    bool operator==(const Entry&) const = default;
  };
  // Called with an entry each time it changes (queued, sent, answered, failed) and when.
  using Observer = std::function<void(const Entry& entry, TimeUs at)>;
  static constexpr std::size_t kHistory = 256;  // answered entries kept for the console and the summary

  explicit CommandQueue(Settings settings) : settings_(settings) {}
  // Queues the command under the next ID, which it returns.
  int add(ccl::Command command, TimeUs now);
  // The vehicle's last handled ID, seen before this side sent anything: numbering continues after
  // it, so a new operator program is not mistaken for a repeat of an earlier one's command.
  void continueAfter(int echoed_id);
  // What this transmit slot carries: EMERGENCY first, then the oldest command due (never sent, or
  // unanswered for retry_s). Marks it sent. Commands out of sends fail here.
  std::optional<ccl::Command> due(TimeUs now);
  void onEcho(int id, TimeUs now);
  void onRefusal(int id, const std::string& reason, TimeUs now);
  const std::deque<Entry>& entries() const { return entries_; }
  const Entry* find(int id) const;
  bool idle() const;  // nothing pending
  void observe(Observer observer) { observer_ = std::move(observer); }

 private:
  Entry* pending(int id);
  void changed(const Entry& entry, TimeUs at) const {
    if (observer_) observer_(entry, at);
  }

  Settings settings_;
  std::deque<Entry> entries_;
  int next_id_ = 1;
  bool numbered_ = false;  // an ID was given out: continueAfter() no longer applies
  Observer observer_;
};

const char* nameOf(CommandQueue::Outcome outcome);  // "pending", "acknowledged", "refused", "failed"

}  // namespace starfish
