#include <algorithm>
#include <iostream>
#include <map>

#include "commands.hpp"
#include "common/log_set.hpp"
#include "common/message.hpp"
#include "common/message_set.hpp"

namespace starfish::cli {
namespace {

constexpr const char* kLcmSelfTestChannel = "LCM_SELF_TEST";

struct LogCheckOptions {
  std::string file;
};

// Reads a recording (one log, or the two files of one stem: common/log_set.hpp) and says whether
// this starfish can read every message in it: by the header's message-set version where Starfish
// wrote the log, by each message's fingerprint always (an `lcm-logger` recording has no header).
int runLogCheck(const LogCheckOptions& options) {
  std::string error;
  const std::unique_ptr<LogSet> log = LogSet::open(options.file, error);
  if (!log) {
    std::cerr << error << "\n";
    return kExitBadInput;
  }
  std::string name;
  for (const std::string& file : log->files()) name += (name.empty() ? "" : " + ") + file;
  std::map<std::string, std::int64_t> counts;
  std::map<std::string, std::int64_t> unknown;
  std::int64_t events = 0;
  bool header_seen = false;
  for (RecordedEvent e; log->next(e); ++events) {
    const std::string& file = log->files()[e.file];
    const int size = static_cast<int>(e.data.size());
    if (e.channel == kLogHeaderChannel) {
      log_header_t header;
      if (header.decode(e.data.data(), 0, size) < 0) {
        std::cerr << file << ": event " << events << ": the log header does not decode (written by a "
                  << "message set older than version " << kMessageSetVersion << ")\n";
        return kExitBadInput;
      }
      if (header.message_set_version != kMessageSetVersion) {
        std::cerr << file << ": written with message set version " << header.message_set_version
                  << "; this starfish reads version " << kMessageSetVersion << "\n";
        return kExitBadInput;
      }
      header_seen = true;
      continue;
    }
    // Each udpm LCM sends one datagram to itself on opening: lcm-logger records it, and it is no message.
    if (e.channel == kLcmSelfTestChannel) continue;
    (findMessageType(fingerprintOf(e.data.data(), e.data.size())) ? counts : unknown)[e.channel]++;
  }
  if (!log->error().empty()) {
    std::cerr << log->error() << "\n";
    return kExitBadInput;
  }
  if (events == 0) {
    std::cerr << name << ": no LCM log events (empty)\n";
    return kExitBadInput;
  }
  if (!unknown.empty()) {
    std::string channels;
    for (const auto& [channel, n] : unknown) channels += (channels.empty() ? "" : ", ") + channel + " (" + std::to_string(n) + ")";
    std::cerr << name << ": messages of types this starfish does not know (message set version "
              << kMessageSetVersion << ") on " << channels << "\n";
    return kExitBadInput;
  }
  std::cout << name << ": " << events << " events, message set version "
            << (header_seen ? std::to_string(kMessageSetVersion) : "unknown (no header); every fingerprint known")
            << "\n";
  for (const auto& [channel, n] : counts) std::cout << "  " << channel << " " << n << "\n";
  return 0;
}

}  // namespace

void addLogCommand(CLI::App& app, Runner& run) {
  auto options = std::make_shared<LogCheckOptions>();
  CLI::App* log = app.add_subcommand("log", "LCM logs");
  log->require_subcommand(1);
  CLI::App* check = log->add_subcommand("check", "say whether every message of a log is readable by this starfish");
  check->add_option("LOG", options->file, "LCM log file, or the stem (or either file) of a STEM-vehicle.lcm + STEM-mothership.lcm pair")
      ->required();
  check->callback([&run, options] { run = [options] { return runLogCheck(*options); }; });
}

}  // namespace starfish::cli
