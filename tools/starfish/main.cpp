#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <iostream>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Starfish C2: command and control for small modular AUVs"};
  app.require_subcommand(1);
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose, "log every component transition");
  starfish::cli::Runner run;
  starfish::cli::addMissionCommand(app, run);
  starfish::cli::addRunnerCommands(app, run);
  starfish::cli::addSimCommand(app, run);
  starfish::cli::addDescribeCommand(app, run);
  starfish::cli::addLogCommand(app, run);
  starfish::cli::addCclCommand(app, run);
  starfish::cli::addModemCommand(app, run);
  starfish::cli::addOperatorCommand(app, run);
  starfish::cli::addReportCommand(app, run);
  starfish::cli::addBatchCommand(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "starfish: " << e.what() << " (see starfish --help)\n";
    return starfish::cli::kExitBadInput;
  }
  // The log goes to stderr: stdout carries a command's result (`sim --json`, `ccl decode`).
  spdlog::set_default_logger(spdlog::stderr_color_mt("starfish"));
  spdlog::set_pattern("%^%l%$ %v");
  spdlog::set_level(verbose ? spdlog::level::info : spdlog::level::warn);
  try {
    return run ? run() : starfish::cli::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "starfish: " << e.what() << "\n";
    return 1;
  }
}
