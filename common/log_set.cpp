#include "common/log_set.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <lcm/lcm-cpp.hpp>
#include <optional>

namespace starfish {
namespace fs = std::filesystem;
namespace {
constexpr const char* kHalves[] = {"-vehicle.lcm", "-mothership.lcm"};
constexpr long kEventHeaderBytes = 28;  // sync word, event number, utime, channel and data lengths
constexpr unsigned char kSyncWord[] = {0xED, 0xA1, 0xDA, 0x01};  // how every event begins
}  // namespace

// One file, one event ahead. lcm::LogFile stops quietly, as at the end, at an event cut off or
// one not followed by another's sync word (Debian's 1.3.1), and would skip bytes that are not an
// event until the next sync word (upstream's): the file position before and after each event
// tells all of these apart from a good log.
struct LogSet::Reader {
  std::string path;
  std::size_t index = 0;
  std::unique_ptr<lcm::LogFile> log;
  long size = 0;
  std::optional<RecordedEvent> head;

  long whole_bytes = 0;  // the end of the last whole event read

  // Null, with `error` naming the file, when it cannot be opened or does not begin with an event.
  static std::unique_ptr<Reader> open(const std::string& file, std::size_t index, std::string& error) {
    auto reader = std::make_unique<Reader>();
    reader->path = file;
    reader->index = index;
    errno = 0;
    reader->log = std::make_unique<lcm::LogFile>(file, "r");
    if (!reader->log->good()) {
      error = file + ": cannot open the log" + (errno != 0 ? std::string(" (") + std::strerror(errno) + ")" : "");
      return nullptr;
    }
    std::error_code size_error;
    reader->size = static_cast<long>(fs::file_size(file, size_error));
    unsigned char start[sizeof kSyncWord] = {};
    std::FILE* f = reader->log->getFilePtr();
    const bool begins_with_event = std::fread(start, 1, sizeof start, f) == sizeof start && std::memcmp(start, kSyncWord, sizeof start) == 0;
    std::rewind(f);
    if (reader->size > 0 && !begins_with_event) {
      error = file + ": not an LCM log (it does not begin with an event)";
      return nullptr;
    }
    return reader;
  }

  // Reads the next event into head (empty at the end); "" or the problem, naming file and byte.
  std::string advance() {
    head.reset();
    std::FILE* file = log->getFilePtr();
    const long before = std::ftell(file);
    const lcm::LogEvent* e = log->readNextEvent();
    if (e == nullptr)
      return before >= size ? "" : path + ": an event cut off or broken at or just after byte " + std::to_string(before);
    const long end = before + kEventHeaderBytes + static_cast<long>(e->channel.size()) + e->datalen;
    // LCM reads on for the next sync word, and keeps what it read when fewer than its 4 bytes are
    // left: a file cut just after this event's end. Back to the end, where the next read finds the cut.
    const long after = std::ftell(file);
    if (after != end && !(after == size && size - end < static_cast<long>(sizeof kSyncWord) && std::fseek(file, end, SEEK_SET) == 0))
      return path + ": bytes that are no LCM event at byte " + std::to_string(before);
    const auto* bytes = static_cast<const std::uint8_t*>(e->data);
    head = RecordedEvent{e->timestamp, e->channel, {bytes, bytes + e->datalen}, index};
    whole_bytes = end;
    return "";
  }
};

LogSet::~LogSet() = default;

std::vector<std::string> LogSet::filesOf(const std::string& path, std::string& error) {
  const auto missing = [&](const std::string& file, const std::string& why) {
    error = file + ": " + why;
    return std::vector<std::string>{};
  };
  for (const char* half : kHalves) {
    if (!path.ends_with(half)) continue;
    if (std::error_code e; !fs::exists(path, e)) return missing(path, "no such file");
    const std::string stem = path.substr(0, path.size() - std::strlen(half));
    std::vector<std::string> files;
    for (const char* each : kHalves)
      if (std::error_code e; stem + each == path || fs::exists(stem + each, e)) files.push_back(stem + each);
    return files;
  }
  // The error_code forms: a name the system refuses (too long) is no log, not an exception.
  std::error_code error_code;
  if (fs::exists(path, error_code)) {
    if (fs::is_directory(path, error_code)) return missing(path, "a folder, not a log");
    // A device or a pipe has no end to read to (/dev/zero): a log is a file.
    if (!fs::is_regular_file(path, error_code)) return missing(path, "not a regular file, so not a log");
    return {path};
  }
  if (path.ends_with(".lcm")) return missing(path, "no such file");
  std::vector<std::string> files;
  for (const char* half : kHalves) {
    if (std::error_code e; !fs::exists(path + half, e))
      return missing(path + half, std::string("no such file (the stem ") + path + " names " + path + kHalves[0] + " and " +
                                      path + kHalves[1] + ")");
    files.push_back(path + half);
  }
  return files;
}

std::unique_ptr<LogSet> LogSet::open(const std::string& path, std::string& error) {
  std::unique_ptr<LogSet> set(new LogSet);
  set->files_ = filesOf(path, error);
  if (set->files_.empty()) return nullptr;
  for (const std::string& file : set->files_) {
    auto reader = Reader::open(file, set->readers_.size(), error);
    if (!reader) return nullptr;
    if (const std::string problem = reader->advance(); !problem.empty()) {
      error = problem;
      return nullptr;
    }
    set->readers_.push_back(std::move(reader));
  }
  return set;
}

long LogSet::wholeEventBytes(const std::string& file) {
  std::string error;
  const auto reader = Reader::open(file, 0, error);
  if (!reader) return -1;
  while (reader->advance().empty() && reader->head) continue;
  return reader->whole_bytes;
}

bool LogSet::next(RecordedEvent& event) {
  if (!error_.empty()) return false;
  Reader* earliest = nullptr;
  for (const auto& reader : readers_)
    if (reader->head && (!earliest || reader->head->utime < earliest->head->utime)) earliest = reader.get();
  if (!earliest) return false;
  event = std::move(*earliest->head);
  error_ = earliest->advance();
  return true;
}

}  // namespace starfish
