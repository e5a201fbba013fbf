#include "batch_pool.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <thread>

#include "child_process.hpp"
#include "common/diagnostics.hpp"
#include "common/xml_input.hpp"
#include "signals.hpp"
#include "tools/batch/batch_directory.hpp"
#include "tools/batch/case_outcome.hpp"

namespace starfish::cli {
namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// A failing case's second flight, with its log, is stopped with SIGTERM at the limit, on which
// the sim ends the run whole; if it is hung past this too, SIGKILL.
constexpr double kLogFlightGrace_s = 10;
constexpr std::size_t kStderrKept = 2000;  // the tail of a case's stderr kept in its record

struct Flight {
  batch::ProcessEnd end;
  nlohmann::json summary;
  double wall_s = 0;
  std::string stderr_tail;
};

struct Running {
  const batch::BatchCase* c = nullptr;
  pid_t pid = -1;
  Clock::time_point started;
  bool logging = false;  // the failing case's second flight, with --log
  bool stopping = false;  // SIGTERM or SIGKILL sent at the limit
  Clock::time_point stopped_at;
  std::optional<Flight> first;
  std::string out, err;  // where the process writes its stdout and stderr
};

// A failing case's log, relative to the batch directory (so that a directory moved or compared
// with another says the same), and where it is.
std::string logName(const std::string& id) { return "logs/" + id + ".lcm"; }
std::string logPath(const std::string& dir, const std::string& id) { return (fs::path(dir) / logName(id)).string(); }

// To the process group the case's sim leads, and to the sim itself should it not lead one yet.
void signalFlight(pid_t pid, int signal) {
  kill(-pid, signal);
  kill(pid, signal);
}

std::vector<std::string> flightArguments(const batch::BatchCase& c, bool logging, const std::string& dir) {
  std::vector<std::string> args = c.sim_arguments;
  if (logging) args.insert(args.end(), {"--log", logPath(dir, c.id)});
  return args;
}

std::string fileText(const std::string& path, std::size_t keep_tail) {
  Diagnostics ignored;
  std::string text = readInputFile(path, ignored, 64u << 20).value_or("");
  if (keep_tail > 0 && text.size() > keep_tail) text = "..." + text.substr(text.size() - keep_tail);
  return text;
}

nlohmann::json recordOf(const batch::BatchCase& c, const Flight& flight, const PoolSettings& s) {
  nlohmann::json exit = flight.end.signal != 0 ? nlohmann::json{{"signal", flight.end.signal}}
                                               : nlohmann::json{{"code", flight.end.exit_code}};
  if (flight.end.timed_out) exit = {{"timed_out_s", s.case_timeout_s}};
  return {{"id", c.id},
          {"index", c.index},
          {"seed", c.seed},
          {"class", batch::nameOf(batch::classify(flight.end, flight.summary))},
          {"parameters", c.parameters},
          {"notes", c.notes},
          {"command", batch::commandLine(s.binary, c.sim_arguments)},
          {"exit", exit},
          {"wall_time_s", flight.wall_s},
          {"summary", flight.summary},
          {"stderr", flight.stderr_tail}};
}

// A text progress bar with the cases done, failed and an ETA from this call's pace.
void showProgress(int done, int failed, int total, int running, Clock::time_point since, int done_since) {
  const double elapsed = std::chrono::duration<double>(Clock::now() - since).count();
  const double eta = done_since > 0 ? elapsed / done_since * (total - done) : 0;
  constexpr int kWidth = 30;
  const int filled = total > 0 ? kWidth * done / total : kWidth;
  std::cerr << "\r[" << std::string(static_cast<std::size_t>(filled), '#') << std::string(static_cast<std::size_t>(kWidth - filled), '.')
            << "] " << done << "/" << total << " cases, " << failed << " failed, " << running << " running";
  if (done_since > 0) std::cerr << ", ETA " << static_cast<int>(eta) / 60 << "m" << static_cast<int>(eta) % 60 << "s";
  std::cerr << "   " << std::flush;
}

}  // namespace

PoolResult runCases(const std::vector<batch::BatchCase>& cases, const PoolSettings& s) {
  PoolResult result;
  std::map<pid_t, Running> running;
  std::size_t next = 0;
  const auto since = Clock::now();
  int done_before = 0;
  std::vector<const batch::BatchCase*> todo;
  for (const auto& c : cases) {
    if (batch::caseDone(s.dir, c.id)) ++done_before;
    else todo.push_back(&c);
  }
  const int total = static_cast<int>(cases.size());
  const auto start = [&](const batch::BatchCase& c, bool logging, std::optional<Flight> first) {
    Running r;
    r.c = &c;
    r.logging = logging;
    r.first = std::move(first);
    std::string hidden = ".";  // appended: GCC 12's false -Wrestrict on a literal plus a string
    hidden += c.id;
    r.out = (fs::path(s.dir) / "cases" / (hidden + ".out")).string();
    r.err = (fs::path(s.dir) / "cases" / (hidden + ".err")).string();
    std::vector<std::string> args{"starfish", "sim"};
    for (const std::string& a : flightArguments(c, logging, s.dir)) args.push_back(a);
    std::error_code ignored;
    if (logging) fs::remove(logPath(s.dir, c.id), ignored);
    r.started = Clock::now();
    // In a process group of its own: a terminal's ^C reaches only the batch, which stops it.
    r.pid = spawnChild({s.binary, args, {}, true, r.out, r.err}, result.error);
    if (r.pid > 0) running[r.pid] = std::move(r);
    return r.pid > 0;
  };
  // What a flight leaves besides its record; an unfinished one's log too.
  const auto discard = [&](const Running& r, bool unfinished) {
    std::error_code ignored;
    fs::remove(r.out, ignored);
    fs::remove(r.err, ignored);
    if (r.logging && unfinished) fs::remove(logPath(s.dir, r.c->id), ignored);
  };
  // Stops every flight still going and discards it: on SIGINT, or when the batch cannot go on.
  const auto stopAll = [&] {
    for (auto& [pid, r] : running) {
      signalFlight(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
      discard(r, true);
    }
    running.clear();
  };
  while ((next < todo.size() || !running.empty()) && result.error.empty()) {
    if (stopRequested().load()) {
      stopAll();
      result.interrupted = true;
      break;
    }
    while (static_cast<int>(running.size()) < s.jobs && next < todo.size() && start(*todo[next], false, std::nullopt)) ++next;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      for (auto& [id, r] : running) {
        const double age = std::chrono::duration<double>(Clock::now() - r.started).count();
        if (!r.stopping && age > s.case_timeout_s) {
          signalFlight(id, r.logging ? SIGTERM : SIGKILL);
          r.stopping = true;
          r.stopped_at = Clock::now();
        } else if (r.stopping && r.logging && std::chrono::duration<double>(Clock::now() - r.stopped_at).count() > kLogFlightGrace_s) {
          signalFlight(id, SIGKILL);
        }
      }
      if (s.progress) showProgress(done_before + result.finished, result.failed, total, static_cast<int>(running.size()), since, result.finished);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    auto found = running.find(pid);
    if (found == running.end()) continue;
    Running r = std::move(found->second);
    running.erase(found);
    Flight flight;
    flight.wall_s = std::chrono::duration<double>(Clock::now() - r.started).count();
    flight.end.timed_out = r.stopping;
    if (WIFSIGNALED(status)) flight.end.signal = WTERMSIG(status);
    else flight.end.exit_code = WEXITSTATUS(status);
    flight.summary = nlohmann::json::parse(fileText(r.out, 0), nullptr, false);
    if (flight.summary.is_discarded() || flight.summary.contains("errors")) flight.summary = nullptr;
    flight.stderr_tail = fileText(r.err, kStderrKept);
    discard(r, false);
    const batch::CaseClass flown = batch::classify(flight.end, flight.summary);
    // The same flight again, recorded; if it cannot start, the record goes without its log, saying why.
    std::string log_error;
    if (!r.logging && flown != batch::CaseClass::Success && s.keep_failure_logs) {
      if (start(*r.c, true, flight)) continue;
      log_error.swap(result.error);
    }
    nlohmann::json record = recordOf(*r.c, r.first ? *r.first : flight, s);
    if (!log_error.empty()) record["log_error"] = log_error;
    if (r.logging) {
      record["log"] = logName(r.c->id);
      const std::string again = batch::nameOf(flown);
      if (again != record["class"].get<std::string>()) record["log_flight_class"] = again;  // the sim was not deterministic
    }
    if (!batch::writeCaseRecord(s.dir, r.c->id, record, result.error)) break;
    ++result.finished;
    if (record["class"] != "SUCCESS") ++result.failed;
  }
  stopAll();  // nothing is left running, however the loop ended
  if (s.progress) std::cerr << "\n";
  return result;
}

}  // namespace starfish::cli
