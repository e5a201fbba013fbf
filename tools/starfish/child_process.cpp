#include "child_process.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>

extern char** environ;

namespace starfish::cli {
namespace {

// The parent's environment with the spec's variables set: built before fork, since the child of
// a threaded parent may only make async-signal-safe calls (setenv is not one).
std::vector<std::string> environmentOf(const ChildSpec& spec) {
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    const bool replaced = std::any_of(spec.environment.begin(), spec.environment.end(),
                                      [&](const auto& v) { return entry.starts_with(v.first + "="); });
    if (!replaced) env.push_back(entry);
  }
  for (const auto& [name, value] : spec.environment) env.push_back(name + "=" + value);
  return env;
}

std::vector<char*> pointersTo(std::vector<std::string>& strings) {
  std::vector<char*> pointers;
  for (auto& s : strings) pointers.push_back(s.data());
  pointers.push_back(nullptr);
  return pointers;
}

}  // namespace

pid_t spawnChild(const ChildSpec& spec, std::string& error) {
  std::vector<std::string> args = spec.args, env = environmentOf(spec);
  std::vector<char*> argv = pointersTo(args), envp = pointersTo(env);
  // Opened in the child (open and dup2 are async-signal-safe), from names made here.
  std::vector<std::pair<const char*, int>> redirects;
  if (!spec.stdout_file.empty()) redirects.emplace_back(spec.stdout_file.c_str(), STDOUT_FILENO);
  if (!spec.stderr_file.empty()) redirects.emplace_back(spec.stderr_file.c_str(), STDERR_FILENO);
  // The child reports a failed exec through this pipe; a successful one closes it (O_CLOEXEC).
  int exec_failed[2];
  if (pipe2(exec_failed, O_CLOEXEC) != 0) {
    error = std::string("pipe: ") + std::strerror(errno);
    return -1;
  }
  const pid_t parent = getpid();
  // SIGINT/SIGTERM wait, blocked, until the child has the parent's handlers replaced by the
  // defaults: a handler run in the child before exec would swallow the signal.
  sigset_t stops, before;
  sigemptyset(&stops);
  sigaddset(&stops, SIGINT);
  sigaddset(&stops, SIGTERM);
  sigprocmask(SIG_BLOCK, &stops, &before);
  const pid_t pid = fork();
  if (pid == 0) {
    close(exec_failed[0]);
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    sigprocmask(SIG_SETMASK, &before, nullptr);
    if (spec.own_process_group) setpgid(0, 0);
    for (const auto& [file, fd] : redirects) {
      const int opened = open(file, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
      if (opened < 0 || dup2(opened, fd) < 0) {
        const int why = errno;  // reported as a failed start, like a failed exec
        [[maybe_unused]] const auto written = write(exec_failed[1], &why, sizeof why);
        _exit(127);
      }
    }
    if (prctl(PR_SET_PDEATHSIG, SIGTERM) != 0 || getppid() != parent) _exit(1);
    execvpe(spec.program.c_str(), argv.data(), envp.data());
    const int why = errno;
    [[maybe_unused]] const auto written = write(exec_failed[1], &why, sizeof why);
    _exit(127);
  }
  const int fork_errno = errno;
  sigprocmask(SIG_SETMASK, &before, nullptr);
  close(exec_failed[1]);
  if (pid < 0) {
    close(exec_failed[0]);
    error = std::string("fork: ") + std::strerror(fork_errno);
    return -1;
  }
  int why = 0;
  ssize_t got;
  do got = read(exec_failed[0], &why, sizeof why);
  while (got < 0 && errno == EINTR);
  close(exec_failed[0]);
  if (got == static_cast<ssize_t>(sizeof why)) {
    waitpid(pid, nullptr, 0);
    error = "cannot run " + spec.program + ": " + std::strerror(why);
    return -1;
  }
  return pid;
}

std::string howEnded(int status) {
  if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status));
  return "exited with status " + std::to_string(WEXITSTATUS(status));
}

}  // namespace starfish::cli
