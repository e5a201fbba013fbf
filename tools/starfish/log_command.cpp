#include <algorithm>
#include <iostream>
#include <lcm/lcm-cpp.hpp>
#include <map>

#include "commands.hpp"
#include "common/message.hpp"
#include "common/message_set.hpp"

namespace starfish::cli {
namespace {

struct LogCheckOptions {
  std::string file;
};

// Reads an LCM log and says whether this starfish can read every message in it: by the header's
// message-set version where Starfish wrote the log, by each message's fingerprint always (an
// `lcm-logger` recording has no header).
int runLogCheck(const LogCheckOptions& options) {
  lcm::LogFile log(options.file, "r");
  if (!log.good()) {
    std::cerr << options.file << ": cannot open the log\n";
    return kExitBadInput;
  }
  std::map<std::string, std::int64_t> counts;
  std::map<std::string, std::int64_t> unknown;
  std::int64_t events = 0;
  bool header_seen = false;
  for (const lcm::LogEvent* e = log.readNextEvent(); e; e = log.readNextEvent(), ++events) {
    if (e->channel == kLogHeaderChannel) {
      log_header_t header;
      if (header.decode(e->data, 0, e->datalen) < 0) {
        std::cerr << options.file << ": event " << events << ": the log header does not decode (written by a "
                  << "message set older than version " << kMessageSetVersion << ")\n";
        return kExitBadInput;
      }
      if (header.message_set_version != kMessageSetVersion) {
        std::cerr << options.file << ": written with message set version " << header.message_set_version
                  << "; this starfish reads version " << kMessageSetVersion << "\n";
        return kExitBadInput;
      }
      header_seen = true;
      continue;
    }
    (findMessageType(fingerprintOf(e->data, static_cast<std::size_t>(std::max(e->datalen, 0)))) ? counts : unknown)[e->channel]++;
  }
  if (events == 0) {
    std::cerr << options.file << ": no LCM log events (empty, or not an LCM log)\n";
    return kExitBadInput;
  }
  if (!unknown.empty()) {
    std::string channels;
    for (const auto& [channel, n] : unknown) channels += (channels.empty() ? "" : ", ") + channel + " (" + std::to_string(n) + ")";
    std::cerr << options.file << ": messages of types this starfish does not know (message set version "
              << kMessageSetVersion << ") on " << channels << "\n";
    return kExitBadInput;
  }
  std::cout << options.file << ": " << events << " events, message set version "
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
  check->add_option("file", options->file, "LCM log file")->required();
  check->callback([&run, options] { run = [options] { return runLogCheck(*options); }; });
}

}  // namespace starfish::cli
