#include "test_support.hpp"

#include "common/component_registry.hpp"
#include "sim/simulator_component.hpp"
#include "vehicle/components.hpp"

#include <signal.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <thread>

namespace starfish::test {

void checkOneLineRefusals(const std::string& command, const std::vector<std::pair<std::string, std::string>>& cases) {
  for (const auto& [extra, expected] : cases) {
    const std::string& arguments = extra;  // clang 14 cannot capture a structured binding
    CAPTURE(arguments);
    const auto r = runCommand(command + extra);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find(expected) != std::string::npos);
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  }
}

Scenario runScenario(const std::string& name, const std::string& extra) {
  std::ifstream in(sourcePath("tests/scenarios/" + name + ".args"));
  REQUIRE(in.good());
  std::stringstream args;
  args << in.rdbuf();
  std::string line = args.str();
  line.erase(line.find_last_not_of(" \n") + 1);
  const auto result =
      runCommand("{ cd " + sourcePath("") + " && " + starfishBinary() + " sim " + line + extra + " --json 2>/dev/null; }");
  Scenario s{result.exit_code, nlohmann::json::parse(result.output, nullptr, false)};
  REQUIRE_FALSE(s.summary.is_discarded());
  INFO(name << ": " << s.summary["outcome"] << " " << s.summary["abort_reason"]);
  return s;
}

std::string fileText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> linesOf(const Diagnostics& diagnostics) {
  std::vector<std::string> lines;
  for (const auto& item : diagnostics.all()) lines.push_back(item.str());
  return lines;
}

std::vector<std::unique_ptr<Container>> buildVehicle(const std::string& xml, MessageBus& bus, Diagnostics& diagnostics) {
  auto config = parseVehicleConfig(xml, "v.xml", diagnostics);
  if (!config) return {};
  ComponentRegistry registry;
  registerVehicleComponents(registry);
  sim::registerSimComponents(registry);
  return registry.build(*config, bus, diagnostics);
}

CommandResult runCommand(const std::string& command_line) {
  CommandResult result{-1, ""};
  FILE* pipe = popen((command_line + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

bool waitForText(const std::string& path, const std::string& text, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (fileText(path).find(text) == std::string::npos) {
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return true;
}

std::string shellWaitForText(const std::string& path, const std::string& text, double seconds) {
  return "for i in $(seq " + std::to_string(static_cast<int>(seconds * 10)) + "); do grep -qF -- '" + text + "' " + path +
         " 2>/dev/null && break; sleep 0.1; done";
}

pid_t startStarfish(const std::vector<std::string>& arguments, const std::string& errors) {
  std::fflush(nullptr);  // or the child's freopen writes out this process's buffered output again
  const pid_t child = fork();
  if (child == 0) {
    if (!std::freopen(errors.c_str(), "w", stderr) || !std::freopen("/dev/null", "w", stdout)) _exit(127);
    std::vector<std::string> args{"starfish"};
    args.insert(args.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(starfishBinary().c_str(), argv.data());
    _exit(127);
  }
  return child;
}

std::optional<int> exitWithin(pid_t pid, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int status = 0;
  while (std::chrono::steady_clock::now() < end) {
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return std::nullopt;
}

long peakMemoryKiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

std::string lcmUrl(int offset) {
  const char* chosen = std::getenv("STARFISH_TEST_PORT_BASE");
  const int base = chosen && *chosen ? std::atoi(chosen) : STARFISH_TEST_PORT_BASE;
  return "udpm://239.255.76.67:" + std::to_string(base + offset) + "?ttl=0";
}

std::string shellQuoted(const std::string& text) {
  std::string quoted = "'";  // appended, not a literal plus a string: GCC 12's false -Wrestrict (its bug 105651)
  quoted += text;
  quoted += "'";
  return quoted;
}

TempDir::TempDir(const std::string& tag) {
  std::string pattern = (std::filesystem::temp_directory_path() / ("starfish-" + tag + "-XXXXXX")).string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("cannot make a temporary directory " + pattern);
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

HeadlessOptions defaultMission() {
  HeadlessOptions o;
  o.mission_file = sourcePath("missions/default.xml");
  o.config_file = sourcePath("vehicle/config/starfish.xml");
  o.chart_file = sourcePath("missions/charts/terrain-15m.grid");
  return o;
}

}  // namespace starfish::test
