#pragma once
#include <string>
#include <vector>

#include "tools/batch/batch_case.hpp"

namespace starfish::cli {

// A local pool of workers for `starfish batch run` and `batch case` (docs/batch.md): one
// `starfish sim` process per case, at most `jobs` at once. A case whose process dies of a signal
// is a CRASH, one still running at `case_timeout_s` of wall time a HANG; neither stops the batch.
// A failing case is flown again with --log into DIR/logs/ID.lcm (the sim is deterministic, so
// the log is of the same flight; the record says if the class differed). Each case's record goes
// to DIR/cases/ID.json as it ends. SIGINT or SIGTERM stops the workers and discards the cases
// they had not finished, which a later run then flies.
struct PoolSettings {
  std::string binary;  // the starfish that flies the cases
  std::string dir;
  int jobs = 1;
  double case_timeout_s = 600;
  bool keep_failure_logs = true;
  bool progress = false;  // a progress bar with an ETA on stderr
};

struct PoolResult {
  int finished = 0, failed = 0;
  bool interrupted = false;
  std::string error;  // a record that could not be written, a process that could not be started
};

PoolResult runCases(const std::vector<batch::BatchCase>& cases, const PoolSettings& settings);

}  // namespace starfish::cli
