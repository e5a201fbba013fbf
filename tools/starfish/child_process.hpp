#pragma once
#include <sys/types.h>

#include <string>
#include <utility>
#include <vector>

namespace starfish::cli {

// A program this process starts and supervises: launch's containers, the lcm-logger recorders.
struct ChildSpec {
  std::string program;            // a path, or a name looked up in PATH
  std::vector<std::string> args;  // argv, args[0] included
  std::vector<std::pair<std::string, std::string>> environment;  // set (or replaced) in the child only
  // In a process group of its own, a terminal's ^C reaches only the parent, which stops the
  // child when it is ready to (a recorder after the processes it records).
  bool own_process_group = false;
  // Where its standard output and error go ("": this process's): a file, created or emptied.
  std::string stdout_file, stderr_file;
};

// Forks and executes the child. It dies with this process, even by SIGKILL (the kernel sends it
// SIGTERM), and starts with SIGINT and SIGTERM at their defaults. Returns its pid; -1, with `error`
// saying why, when fork failed or the program could not be executed (not installed, say).
pid_t spawnChild(const ChildSpec& spec, std::string& error);

// "exited with status N" or "killed by signal N", from a waitpid status.
std::string howEnded(int status);

}  // namespace starfish::cli
