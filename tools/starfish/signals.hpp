#pragma once
#include <atomic>

namespace starfish::cli {

// SIGINT/SIGTERM raise this flag instead of killing the process, so runners stop cleanly.
std::atomic<bool>& stopRequested();
void installStopSignalHandlers();

}  // namespace starfish::cli
