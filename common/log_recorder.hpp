#pragma once
#include <memory>
#include <mutex>
#include <string>

#include "common/bus.hpp"

namespace lcm {
class LogFile;
}

namespace starfish {

// Writes every message of an in-process bus to an LCM log file (readable by lcm-logplayer).
class LogRecorder {
 public:
  // Throws std::runtime_error naming the file when it cannot be created.
  explicit LogRecorder(const std::string& path);
  ~LogRecorder();
  void record(const std::string& channel, const AnyMessage& message);
  void flush();
  std::int64_t events() const { return events_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::unique_ptr<lcm::LogFile> file_;
  std::mutex mutex_;
  std::int64_t events_ = 0;
};

}  // namespace starfish
