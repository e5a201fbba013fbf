#include "network_recorder.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <thread>

#include "child_process.hpp"
#include "common/log_set.hpp"

namespace starfish::cli {
namespace {
// lcm-logger opens its file before LCM: a bad URL or a network it cannot join ends it within a
// few milliseconds, so a logger alive after this has started.
constexpr auto kStartGrace = std::chrono::milliseconds(500);
constexpr auto kStopWait = std::chrono::seconds(5);
}  // namespace

std::string NetworkRecorder::defaultStem() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char name[32];
  std::strftime(name, sizeof name, "%Y%m%d-%H%M%S", &utc);
  return (std::filesystem::path("logs") / name).string();
}

NetworkRecorder::NetworkRecorder(const std::string& url, const std::string& stem, const std::string& network)
    : url_(url), file_((stem.empty() ? defaultStem() : stem) + "-" + network + ".lcm") {
  namespace fs = std::filesystem;
  const fs::path folder = fs::path(file_).parent_path();
  std::error_code error;
  if (!folder.empty()) fs::create_directories(folder, error);
  if (error) throw BadStem("--log: cannot create the folder " + folder.string() + ": " + error.message());
  if (std::error_code error; fs::exists(file_, error)) throw BadStem("--log: " + file_ + " exists: give another stem");
  std::string why;
  pid_ = spawnChild({"lcm-logger", {"lcm-logger", "-q", file_}, {{"LCM_DEFAULT_URL", url_}}, true, "", ""}, why);
  if (pid_ < 0) throw std::runtime_error("--log: " + why + " (lcm-logger comes with Debian's liblcm-bin)");
  for (auto waited = std::chrono::milliseconds(0); waited < kStartGrace; waited += std::chrono::milliseconds(20)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (const auto end = died()) {
      if (fs::exists(file_, error) && fs::file_size(file_, error) == 0) fs::remove(file_, error);  // it left an empty file
      throw std::runtime_error("--log: " + description() + " " + *end + " at start");
    }
  }
}

NetworkRecorder::~NetworkRecorder() {
  if (!status_) stop();
}

std::string NetworkRecorder::description() const {
  return "lcm-logger (pid " + std::to_string(pid_) + ") recording " + url_ + " to " + file_;
}

bool NetworkRecorder::reaped(pid_t pid, int status) {
  if (pid != pid_) return false;
  status_ = status;
  return true;
}

std::optional<std::string> NetworkRecorder::died() {
  int status = 0;
  if (!status_ && waitpid(pid_, &status, WNOHANG) == pid_) status_ = status;
  if (!status_) return std::nullopt;
  return howEnded(*status_);
}

std::string NetworkRecorder::stop() {
  if (!status_) {
    kill(pid_, SIGINT);
    const auto deadline = std::chrono::steady_clock::now() + kStopWait;
    while (!died() && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (!status_) {
      kill(pid_, SIGKILL);
      int status = 0;
      waitpid(pid_, &status, 0);
      status_ = status;
      return description() + " did not stop on SIGINT within 5 s: killed (the file may end on a cut record)";
    }
  }
  if (WIFEXITED(*status_) && WEXITSTATUS(*status_) == 0) return "";
  return description() + " " + howEnded(*status_);
}

std::string NetworkRecorder::keepWholeEvents() {
  std::error_code error;
  const auto size = std::filesystem::file_size(file_, error);
  if (error) return "";  // never written: the logger's own end said why
  const long whole = LogSet::wholeEventBytes(file_);
  if (whole < 0 || static_cast<std::uintmax_t>(whole) >= size) return "";
  if (truncate(file_.c_str(), whole) != 0) return file_ + " ends on a cut event after byte " + std::to_string(whole);
  return file_ + " ended on a cut event: cut back to its last whole one (" + std::to_string(whole) + " of " +
         std::to_string(size) + " bytes kept)";
}

}  // namespace starfish::cli
