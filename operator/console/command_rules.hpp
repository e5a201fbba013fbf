#pragma once
#include <optional>
#include <string>

#include "ccl/command.hpp"
#include "ccl/status.hpp"

namespace starfish {

// What the console knows when it decides whether a command makes sense now.
struct CommandContext {
  std::optional<ccl::Status::Mode> mode;  // the last status frame's; none before the first
  bool script_loaded = false;             // --mission FILE, or loaded from the menu
  bool mission_in_script = false;         // the chosen mission number is one of the script's
  std::optional<int> pending_sends;       // the same command already queued: sends so far
  int max_sends = 6;
};

// Why `code` makes no sense now, for the disabled button's tooltip; "" when it may be sent. One
// table of the vehicle modes each command is for (the Captain's rules, docs/captain.md), tested row
// by row in tests/test_console_rules.cpp.
std::string whyNot(ccl::Command::Code code, const CommandContext& context);

}  // namespace starfish
