#pragma once
#include <string>
#include <vector>

#include "common/bus.hpp"
#include "common/inbox.hpp"

namespace starfish::test {

// Collects every message of type M published on a channel of an in-memory bus.
template <class M>
class Capture {
 public:
  Capture(MessageBus& bus, const std::string& channel) : inbox_(bus) {
    inbox_.on<M>(channel, [this](const M& m) { messages_.push_back(m); });
  }
  const std::vector<M>& messages() {
    inbox_.drain();
    return messages_;
  }

 private:
  Inbox inbox_;
  std::vector<M> messages_;
};

struct CommandResult {
  int exit_code;
  std::string output;  // stdout and stderr together
};

// Runs a shell command line and returns its exit code and output.
CommandResult runCommand(const std::string& command_line);

inline std::string sourcePath(const std::string& relative) { return std::string(STARFISH_SOURCE_DIR) + "/" + relative; }
inline std::string starfishBinary() { return STARFISH_BINARY; }

}  // namespace starfish::test

#include <doctest/doctest.h>

#include "common/state_machine.hpp"

namespace doctest {
template <>
struct StringMaker<starfish::State> {
  static String convert(starfish::State s) { return String(std::string(starfish::nameOf(s)).c_str()); }
};
template <>
struct StringMaker<starfish::Event> {
  static String convert(starfish::Event e) { return String(std::string(starfish::nameOf(e)).c_str()); }
};
}  // namespace doctest
