#pragma once
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "common/bus.hpp"

namespace starfish {

// Writes every message of an in-process bus to an LCM log file, in the stock event format that
// lcm-logplayer and lcm::LogFile read. Events are encoded straight into a buffer written out a
// megabyte at a time: the stock writer's several small writes per event cost a headless run a
// quarter of its time; now about a tenth (docs/simulator.md, "Recording").
// The file always ends on a whole event: each write-out is one write(2) of whole events with no
// stdio buffer behind it, so a process killed between two ends its log on the last one; a write
// that fails (disk full) is cut back to the last whole event, and nothing more is written.
class LogRecorder {
 public:
  // Throws std::runtime_error naming the file when it cannot be created.
  explicit LogRecorder(const std::string& path);
  ~LogRecorder();
  LogRecorder(const LogRecorder&) = delete;
  LogRecorder& operator=(const LogRecorder&) = delete;
  void record(const std::string& channel, const AnyMessage& message);
  // Writes out what is buffered; false (and writeError() says why) when the file refused it.
  bool flush();
  std::int64_t events() const { return events_; }
  const std::string& path() const { return path_; }
  const std::string& writeError() const { return write_error_; }

 private:
  void writeOut();
  void write(const std::uint8_t* bytes, std::size_t size);

  std::string path_;
  int fd_ = -1;
  std::uint64_t whole_bytes_ = 0;  // the file's length: whole events only
  std::unique_ptr<std::uint8_t[]> buffer_;  // not a vector: growing one zero-fills what is then overwritten
  std::size_t used_ = 0;
  std::mutex mutex_;
  std::int64_t events_ = 0;
  std::string write_error_;
};

}  // namespace starfish
