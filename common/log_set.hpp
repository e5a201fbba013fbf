#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace starfish {

// One event of a recorded log, copied out of its file.
struct RecordedEvent {
  std::int64_t utime = 0;
  std::string channel;
  std::vector<std::uint8_t> data;
  std::size_t file = 0;  // which of LogSet::files() holds it
};

// A recording read as one stream of events, whichever form it has (docs/simulator.md, "Recording"):
// - one log, e.g. `starfish sim --log X.lcm` (both networks in one file): its events;
// - the two files of `starfish launch --log STEM` and `starfish modem --log STEM`, named by the
//   stem or by either file: STEM-vehicle.lcm and STEM-mothership.lcm merged in timestamp order
//   (ties: the vehicle's first), each file's events in the order recorded (lcm-logger's receive
//   stamps can step back a few milliseconds within a file). A stem needs both files; a file named itself is read with its
//   other half when that exists, alone when not (a launch recorded without a modem).
// Reads as it goes, one event per file held at a time, so a log of any length costs the same memory.
class LogSet {
 public:
  // The files `path` names, in the order above; empty, with `error` naming the file, when one is
  // missing.
  static std::vector<std::string> filesOf(const std::string& path, std::string& error);
  // Null, with `error` naming the file, when one is missing, cannot be opened, or does not begin
  // with an LCM event.
  static std::unique_ptr<LogSet> open(const std::string& path, std::string& error);
  // The bytes of one log file up to the end of its last whole event: its size when it is whole,
  // less when it ends on a cut event (a logger killed mid-write); -1 when it is no log.
  static long wholeEventBytes(const std::string& file);
  ~LogSet();

  const std::vector<std::string>& files() const { return files_; }
  // The next event in timestamp order; false at the end, or when a file turns out broken or cut
  // off (error() then names it and the byte).
  bool next(RecordedEvent& event);
  const std::string& error() const { return error_; }

 private:
  struct Reader;
  LogSet() = default;

  std::vector<std::string> files_;
  std::vector<std::unique_ptr<Reader>> readers_;
  std::string error_;
};

}  // namespace starfish
