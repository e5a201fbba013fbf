#pragma once
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "tools/headless/headless_run.hpp"

namespace starfish::cli {

// What `starfish sim` was asked to do, once its arguments are parsed and checked.
struct SimArguments {
  HeadlessOptions run;
  bool json = false;  // the summary, and any error, as JSON on stdout
};

// The outcome of parsing: the arguments, or the exit code the command ends with instead (2 for
// bad input, the message on `err`; 0 after --help, printed on `out`).
struct ParsedSimArguments {
  std::optional<SimArguments> arguments;
  int exit_code = 0;
};

// Parses and checks `starfish sim`'s arguments (those after "sim") into the run's options:
// builds the CLI11 command, translates every option (each number finite and in range), and
// loads nothing — no mission, chart or configuration is read. Pure apart from finding the
// default configuration's path (data_dir.hpp); the fuzz target calls it.
ParsedSimArguments parseSimArguments(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err);

}  // namespace starfish::cli
