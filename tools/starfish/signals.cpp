#include "signals.hpp"

#include <csignal>

namespace starfish::cli {
namespace {
std::atomic<bool> stop_flag{false};
extern "C" void onStopSignal(int) { stop_flag.store(true); }
}  // namespace

std::atomic<bool>& stopRequested() { return stop_flag; }

void installStopSignalHandlers() {
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

}  // namespace starfish::cli
