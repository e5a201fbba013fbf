#pragma once
#include <sys/types.h>

#include <optional>
#include <stdexcept>
#include <string>

namespace starfish::cli {

// `--log [STEM]` of `starfish launch` and `starfish modem`: one LCM network recorded by the stock
// `lcm-logger`, run as a child process, into STEM-NETWORK.lcm (docs/simulator.md, "Recording").
// The logger is in a process group of its own, so a terminal's ^C stops the processes it records
// first; stop() then ends it with SIGINT, on which it closes the file on a whole record.
class NetworkRecorder {
 public:
  // Thrown for a stem that cannot be used (its folder cannot be created, the file exists): bad input.
  struct BadStem : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
  };

  // logs/YYYYMMDD-HHMMSS, the time now in UTC, under the current directory.
  static std::string defaultStem();

  // Records `url` into STEM-`network`.lcm (a default stem when `stem` is empty), creating the
  // stem's folder. Throws BadStem, or std::runtime_error naming lcm-logger when it cannot be run
  // or exits at once (its own message, on stderr, says why).
  NetworkRecorder(const std::string& url, const std::string& stem, const std::string& network);
  ~NetworkRecorder();
  NetworkRecorder(const NetworkRecorder&) = delete;
  NetworkRecorder& operator=(const NetworkRecorder&) = delete;

  const std::string& file() const { return file_; }
  pid_t pid() const { return pid_; }
  // "lcm-logger (pid N) recording URL to FILE", for messages.
  std::string description() const;
  // For a parent that reaps every child itself (launch's waitpid(-1)): true when `pid` was the
  // logger's, whose end is then kept for died().
  bool reaped(pid_t pid, int status);
  // How the logger ended when it has (checked without waiting), for the one error line.
  std::optional<std::string> died();
  // SIGINT, then waits for the logger (SIGKILL after 5 s); "" when it ended cleanly, else why not.
  std::string stop();
  // After stop(): a file that ends on a cut event (the logger killed mid-write, or a full disk,
  // which lcm-logger only complains about) is cut back to its last whole event, so that it reads.
  // "" when it was whole, else what was done, for the one error line.
  std::string keepWholeEvents();

 private:
  std::string url_, file_;
  pid_t pid_ = -1;
  std::optional<int> status_;  // once it has ended
};

}  // namespace starfish::cli
