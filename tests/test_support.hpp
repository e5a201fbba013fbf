#pragma once
#include <filesystem>
#include <sys/types.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/bus.hpp"
#include "common/container.hpp"
#include "common/diagnostics.hpp"
#include "common/inbox.hpp"
#include "tools/headless/headless_run.hpp"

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

// Runs `command + extra` for each case {extra, expected}: each must exit 2 with one line of output
// that contains `expected` (bad input's rule).
void checkOneLineRefusals(const std::string& command, const std::vector<std::pair<std::string, std::string>>& cases);

// A headless mission of tests/scenarios/NAME.args (docs/scenarios.md), run from the source tree
// with `extra` arguments added, and the JSON summary it printed.
struct Scenario {
  int exit_code;
  nlohmann::json summary;
};
Scenario runScenario(const std::string& name, const std::string& extra = "");

// `starfish sim missions/default.xml --mission 1 --chart missions/charts/terrain-15m.grid`.
HeadlessOptions defaultMission();

// The whole text of a file ("" when it cannot be read).
std::string fileText(const std::string& path);

// Tests on a machine that may be busy wait for what they need to have happened, never a fixed time:
// the limits below are caps on a wait that ends as soon as its event comes (docs/robustness.md,
// "Tests on a busy machine").
constexpr double kEventCap_s = 120;
// Waits (at most `seconds`) until `path` holds `text`; whether it came.
bool waitForText(const std::string& path, const std::string& text, double seconds = kEventCap_s);
// The same wait as a shell command for a runCommand line (`text` holds no single quote).
std::string shellWaitForText(const std::string& path, const std::string& text, double seconds = kEventCap_s);
// `starfish ARGUMENTS...` as a child process, its stderr to `errors` and its stdout to /dev/null.
pid_t startStarfish(const std::vector<std::string>& arguments, const std::string& errors);
// The exit status of a child `pid` (128 + N for signal N), waited for at most `seconds`; nullopt,
// and the process killed, when it had not ended by then.
std::optional<int> exitWithin(pid_t pid, double seconds = kEventCap_s);

// The most memory this process has held so far (its peak resident set), in KiB.
long peakMemoryKiB();

// An LCM URL of this build's own: the port is the build's base plus `offset` (0..199; a test that
// uses lanes takes offset .. offset + 3). The base comes from STARFISH_TEST_PORT_BASE when set, else
// from the build directory's path (tests/CMakeLists.txt), so two checkouts testing on one host at
// once do not hear each other.
std::string lcmUrl(int offset);
// `text` in single quotes, for a shell command line (`text` holds no single quote).
std::string shellQuoted(const std::string& text);
// Every diagnostic as its one-line text, `FILE:LINE: message`.
std::vector<std::string> linesOf(const Diagnostics& diagnostics);
// The containers of a vehicle configuration given as XML text (file name "v.xml"), built with
// every vehicle component and the simulator registered; problems go to `diagnostics`.
std::vector<std::unique_ptr<Container>> buildVehicle(const std::string& xml, MessageBus& bus, Diagnostics& diagnostics);

inline std::string sourcePath(const std::string& relative) { return std::string(STARFISH_SOURCE_DIR) + "/" + relative; }
inline std::string starfishBinary() { return STARFISH_BINARY; }

// The exit code of a run in which every test case that ran was skipped; CTest's SKIP_RETURN_CODE
// (cmake/doctest_ctest.cmake) reports such a suite as skipped.
constexpr int kSkipExitCode = 77;

// Records that the running test case is skipped (test_main.cpp); use through SKIP_TEST_CASE.
void markSkipped();

// A fresh, empty directory of its own under the system temporary directory (mkdtemp), removed
// with everything in it when the object goes. Tests write their files here, never to fixed paths.
class TempDir {
 public:
  explicit TempDir(const std::string& tag = "test");
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace starfish::test

#include <doctest/doctest.h>

// Ends the running test case as skipped, with the reason in the output. A CTest suite whose every
// test case is skipped is reported skipped.
#define SKIP_TEST_CASE(reason)                   \
  do {                                           \
    MESSAGE("SKIPPED: " << reason);              \
    ::starfish::test::markSkipped();             \
    return;                                      \
  } while (false)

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
