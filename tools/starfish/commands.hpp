#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace starfish::cli {

// Each sub-command adds itself to the app and sets `run` to what executes it; run returns the exit code.
using Runner = std::function<int()>;

void addMissionCommand(CLI::App& app, Runner& run);
void addRunnerCommands(CLI::App& app, Runner& run);
void addSimCommand(CLI::App& app, Runner& run);
void addDescribeCommand(CLI::App& app, Runner& run);
void addLogCommand(CLI::App& app, Runner& run);
void addCclCommand(CLI::App& app, Runner& run);
void addModemCommand(CLI::App& app, Runner& run);
void addOperatorCommand(CLI::App& app, Runner& run);
void addReportCommand(CLI::App& app, Runner& run);
void addBatchCommand(CLI::App& app, Runner& run);


constexpr int kExitBadInput = 2;
// `starfish container` exits with this when one of its components was ordered to RESTART;
// `starfish launch` then starts the container again (EX_TEMPFAIL).
constexpr int kExitRestart = 75;
// `starfish container` stopped by SIGINT/SIGTERM rather than at its --duration: launch tells an
// exit it did not ask for from the end of a run by it (128 + SIGTERM, the shell's convention).
constexpr int kExitStoppedBySignal = 143;

}  // namespace starfish::cli
