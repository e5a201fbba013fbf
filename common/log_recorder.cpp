#include "common/log_recorder.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "common/message_set.hpp"

namespace starfish {
namespace {

constexpr std::size_t kWriteOutBytes = 1u << 20;
constexpr std::uint32_t kEventSync = 0xEDA1DA01;  // LCM's log event marker (lcm/eventlog.c)

void putBigEndian(std::uint8_t* out, std::uint64_t value, int bytes) {
  for (int i = bytes - 1; i >= 0; --i, value >>= 8) out[i] = static_cast<std::uint8_t>(value);
}

std::uint64_t readBigEndian32(const std::uint8_t* in) {
  return (std::uint64_t{in[0]} << 24) | (std::uint64_t{in[1]} << 16) | (std::uint64_t{in[2]} << 8) | in[3];
}

}  // namespace

LogRecorder::LogRecorder(const std::string& path)
    : path_(path), fd_(::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644)), buffer_(new std::uint8_t[kWriteOutBytes]) {
  if (fd_ < 0) throw std::runtime_error(path + ": cannot create log file");
  // The first event names the message set, so a later reader can refuse the log by version.
  record(kLogHeaderChannel, *AnyMessage::of(logHeader(0)));
}

LogRecorder::~LogRecorder() {
  flush();
  ::close(fd_);
}

// One event as lcm's eventlog writes it: sync word, event number, timestamp, channel length,
// data length (all big-endian), the channel, the data.
void LogRecorder::record(const std::string& channel, const AnyMessage& message) {
  const std::size_t data_size = message.encodedSize();
  const std::size_t size = 28 + channel.size() + data_size;
  std::lock_guard lock(mutex_);
  if (used_ + size > kWriteOutBytes) writeOut();
  std::vector<std::uint8_t> oversized;  // an event larger than the whole buffer goes out alone
  if (size > kWriteOutBytes) oversized.resize(size);
  std::uint8_t* out = oversized.empty() ? buffer_.get() + used_ : oversized.data();
  putBigEndian(out, kEventSync, 4);
  putBigEndian(out + 4, static_cast<std::uint64_t>(events_++), 8);
  putBigEndian(out + 12, static_cast<std::uint64_t>(message.utime()), 8);
  putBigEndian(out + 20, channel.size(), 4);
  putBigEndian(out + 24, data_size, 4);
  std::memcpy(out + 28, channel.data(), channel.size());
  message.encodeInto(out + 28 + channel.size());
  if (oversized.empty()) used_ += size;
  else write(oversized.data(), size);
}

void LogRecorder::write(const std::uint8_t* bytes, std::size_t size) {
  if (size == 0 || !write_error_.empty()) return;
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd_, bytes + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      write_error_ = path_ + ": " + std::strerror(n < 0 ? errno : ENOSPC);
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  if (write_error_.empty()) {
    whole_bytes_ += size;
    return;
  }
  // Keep the whole events of the part that went out, drop the cut one (a device has no length).
  std::size_t whole = 0;
  while (whole + 28 <= done) {
    const std::size_t event = 28 + readBigEndian32(bytes + whole + 20) + readBigEndian32(bytes + whole + 24);
    if (whole + event > done) break;
    whole += event;
  }
  [[maybe_unused]] const int cut = ::ftruncate(fd_, static_cast<off_t>(whole_bytes_ + whole));
}

void LogRecorder::writeOut() {
  write(buffer_.get(), used_);
  used_ = 0;
}

bool LogRecorder::flush() {
  std::lock_guard lock(mutex_);
  writeOut();
  return write_error_.empty();
}

}  // namespace starfish
