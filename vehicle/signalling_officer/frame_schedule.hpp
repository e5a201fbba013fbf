#pragma once
#include <cstddef>
#include <deque>
#include <optional>

#include "ccl/frame.hpp"
#include "common/slot_clock.hpp"
#include "common/time.hpp"

namespace starfish {

// Shares the vehicle's transmit slots between its frames (docs/acoustic.md, "Frame schedule"):
// one frame a slot, chosen when the slot comes, so a status or path frame is never stale:
//   1. an MDAT_ERROR answering a command (a refusal), so the sender knows before the echo;
//   2. the status, at once after a command was handled (its echo is the acknowledgement);
//   3. the script report of a mission just started, so it follows the START's echo in the next
//      slot (docs/acoustic.md, "Script check");
//   4. any other MDAT_ERROR (an abort's reason, a safety action), oldest first, at most two in a
//      row while a status or path is due;
//   5. an obstacle or target batch, each sent twice in different slots, taking turns with 6;
//   6. the status or the path, whichever is the more overdue for its period.
// A slot with nothing due stays silent, for the mothership.
class FrameSchedule {
 public:
  struct Settings {
    double frame_period_s = 14;   // the vehicle's slots: one every period (the modem's TDMA cycle)...
    double slot_offset_s = 0;     // ...starting this far into it (the TDMA cycle's vehicle slot)
    double status_period_s = 10;  // MDAT_STATUS_STARFISH at least this often
    double path_period_s = 30;    // MDAT_CURRENT_PATH at least this often
  };
  enum class Kind { Status, Path };
  struct Choice {
    std::optional<ccl::Frame> frame;  // a queued error or report
    std::optional<Kind> kind;         // else a frame to build now from the latest state
  };
  static constexpr std::size_t kQueueLimit = 8;  // per queue; the oldest goes when full

  explicit FrameSchedule(Settings settings)
      : settings_(settings), slots_(fromSeconds(settings.frame_period_s), fromSeconds(settings.slot_offset_s)) {}
  // `answers_command`: a refusal, sent before the echo that acknowledges the command.
  void queueError(const ccl::Frame& frame, bool answers_command);
  void queueReport(const ccl::Frame& frame);
  // One at a time: a newer report replaces one not yet sent. At most one comes per START (or its
  // repeat), so it cannot starve the rest.
  void queueScriptReport(const ccl::Frame& frame) { script_report_ = frame; }
  void statusSoon() { status_soon_ = true; }
  // Due: what this slot carries; nullopt between slots or when nothing is due.
  std::optional<Choice> next(TimeUs now);
  std::size_t dropped() const { return dropped_; }

 private:
  struct Report {
    ccl::Frame frame;
    int sends_left;
  };
  Settings settings_;
  SlotClock slots_;
  std::deque<ccl::Frame> refusals_, errors_;
  std::deque<Report> reports_;
  std::optional<ccl::Frame> script_report_;
  static constexpr int kErrorsInARow = 2;
  bool status_soon_ = false, last_was_report_ = false;
  int errors_in_a_row_ = 0;
  std::optional<TimeUs> last_status_, last_path_;
  std::size_t dropped_ = 0;
};

}  // namespace starfish
