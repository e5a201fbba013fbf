#include "common/log_recorder.hpp"

#include "common/message_set.hpp"

#include <lcm/lcm-cpp.hpp>
#include <stdexcept>

namespace starfish {

LogRecorder::LogRecorder(const std::string& path) : path_(path), file_(std::make_unique<lcm::LogFile>(path, "w")) {
  if (!file_->good()) throw std::runtime_error(path + ": cannot create log file");
  // The first event names the message set, so a later reader can refuse the log by version.
  record(kLogHeaderChannel, *AnyMessage::of(logHeader(0)));
}

LogRecorder::~LogRecorder() { flush(); }

void LogRecorder::record(const std::string& channel, const AnyMessage& message) {
  std::vector<std::uint8_t> bytes = message.encode();
  std::lock_guard lock(mutex_);
  lcm::LogEvent event;
  event.eventnum = events_++;
  event.timestamp = message.utime();
  event.channel = channel;
  event.datalen = static_cast<std::int32_t>(bytes.size());
  event.data = bytes.data();
  file_->writeEvent(&event);
}

void LogRecorder::flush() {
  std::lock_guard lock(mutex_);
  if (FILE* fp = file_->getFilePtr()) std::fflush(fp);
}

}  // namespace starfish
