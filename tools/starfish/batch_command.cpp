// `starfish batch`: randomised missions by the thousand, their statistics, and a comparison of two
// batches on the same seeds (docs/batch.md).
#include <QApplication>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "batch_pool.hpp"
#include "build_commit.hpp"
#include "commands.hpp"
#include "common/diagnostics.hpp"
#include "common/hash.hpp"
#include "common/xml_input.hpp"
#include "finite_range.hpp"
#include "signals.hpp"
#include "tools/batch/batch_directory.hpp"
#include "tools/batch/batch_report.hpp"

namespace starfish::cli {
namespace {
namespace fs = std::filesystem;

constexpr int kExitInterrupted = 130;  // 128 + SIGINT: the shell's convention, docs/batch.md

struct BatchOptions {
  std::string spec, out, dir_a, dir_b;
  int runs = 0;  // 0: the spec's
  int jobs = 1;
  int index = -1;  // batch case
};

// The starfish that flies the cases: this one.
std::string selfBinary() {
  std::error_code e;
  const fs::path self = fs::read_symlink("/proc/self/exe", e);
  return e ? "starfish" : self.string();
}

// Of the executable's bytes: a batch resumed by another build is refused (batch_directory.hpp).
std::uint64_t binaryHash() {
  std::ifstream in("/proc/self/exe", std::ios::binary);
  Fnv1a hash;
  std::vector<char> chunk(1 << 20);
  while (in.read(chunk.data(), static_cast<std::streamsize>(chunk.size())) || in.gcount() > 0)
    hash.add(chunk.data(), static_cast<std::size_t>(in.gcount()));
  return hash.value();
}

std::optional<batch::BatchSpec> loadSpecOrReport(const std::string& path) {
  Diagnostics d;
  auto spec = batch::loadBatchSpec(path, d);
  for (const Diagnostic& item : d.all()) std::cerr << item.str() << "\n";
  return spec;
}

// The spec's cases, 0 .. runs - 1, and the directory claimed for them; nullopt after saying why.
std::optional<std::vector<batch::BatchCase>> prepare(const BatchOptions& o, const batch::BatchSpec& spec) {
  const int runs = o.runs > 0 ? o.runs : spec.runs;
  batch::Manifest manifest{o.spec, spec.hash, STARFISH_BUILD_COMMIT, binaryHash(), runs, spec.seed};
  if (const std::string refused = batch::claimDirectory(o.out, manifest); !refused.empty()) {
    std::cerr << "starfish batch: " << refused << "\n";
    return std::nullopt;
  }
  std::vector<batch::BatchCase> cases;
  for (int i = 0; i < runs; ++i) cases.push_back(batch::makeCase(spec, i));
  return cases;
}

int finishRuns(const std::string& dir) {
  std::string error;
  const auto records = batch::readCaseRecords(dir, error);
  if (!error.empty() || !batch::writeRunsJsonl(dir, records, error)) {
    std::cerr << "starfish batch: " << error << "\n";
    return 1;
  }
  return 0;
}

int runBatch(const BatchOptions& o, bool one_case) {
  const auto spec = loadSpecOrReport(o.spec);
  if (!spec) return kExitBadInput;
  if (one_case && o.index >= (o.runs > 0 ? o.runs : spec->runs)) {
    std::cerr << "starfish batch case: --index " << o.index << " is beyond the batch's " << (o.runs > 0 ? o.runs : spec->runs) << " cases\n";
    return kExitBadInput;
  }
  auto cases = prepare(o, *spec);
  if (!cases) return kExitBadInput;
  if (one_case) cases = std::vector<batch::BatchCase>{(*cases)[static_cast<std::size_t>(o.index)]};
  installStopSignalHandlers();
  PoolSettings settings{selfBinary(), o.out, one_case ? 1 : o.jobs, spec->case_timeout_s, true, !one_case && isatty(STDERR_FILENO)};
  const PoolResult result = runCases(*cases, settings);
  if (!result.error.empty()) {
    std::cerr << "starfish batch: " << result.error << "\n";
    return 1;
  }
  if (result.interrupted) {
    std::cerr << "starfish batch: interrupted: " << result.finished << " case(s) finished and kept, the unfinished discarded; run it again "
              << "to fly the rest\n";
    return kExitInterrupted;
  }
  if (one_case) return 0;
  std::cout << "starfish batch: " << result.finished << " case(s) flown, " << result.failed << " failed; " << o.out << "/runs.jsonl\n";
  return finishRuns(o.out);
}

// One line per case (`starfish batch case`), for GNU parallel or a Slurm job array, and the job
// array's script.
int planBatch(const BatchOptions& o) {
  const auto spec = loadSpecOrReport(o.spec);
  if (!spec) return kExitBadInput;
  const auto cases = prepare(o, *spec);
  if (!cases) return kExitBadInput;
  const fs::path dir(o.out);
  const std::string self = selfBinary(), spec_file = fs::absolute(o.spec).string(), out = fs::absolute(dir).string();
  std::ofstream commands(dir / "commands.txt");
  for (const batch::BatchCase& c : *cases)
    commands << self << " batch case " << spec_file << " --out " << out << " --index " << c.index
             << (o.runs > 0 ? " --runs " + std::to_string(o.runs) : "") << "\n";
  std::ofstream slurm(dir / "slurm.sh");
  slurm << "#!/usr/bin/env bash\n"
        << "# A Slurm job array of the batch's cases (docs/batch.md): sbatch " << out << "/slurm.sh\n"
        << "#SBATCH --job-name=starfish-batch\n"
        << "#SBATCH --array=0-" << cases->size() - 1 << "\n"
        << "#SBATCH --output=" << out << "/logs/slurm-%A_%a.txt\n"
        << "set -euo pipefail\n"
        << "line=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " << out << "/commands.txt)\n"
        << "eval \"$line\"\n";
  if (!commands.flush() || !slurm.flush()) {
    std::cerr << "starfish batch plan: " << out << ": cannot write commands.txt and slurm.sh\n";
    return 1;
  }
  fs::permissions(dir / "slurm.sh", fs::perms::owner_exec, fs::perm_options::add);
  std::cout << "starfish batch plan: " << cases->size() << " cases: " << out << "/commands.txt (e.g. parallel --sshlogin : < commands.txt), "
            << out << "/slurm.sh (sbatch); then starfish batch report " << out << "\n";
  return 0;
}

int reportBatch(const BatchOptions& o) {
  std::string error;
  const auto records = batch::readCaseRecords(o.dir_a, error);
  if (!error.empty()) {
    std::cerr << "starfish batch report: " << error << "\n";
    return kExitBadInput;
  }
  if (records.empty()) {
    std::cerr << "starfish batch report: " << o.dir_a << ": no case has finished\n";
    return kExitBadInput;
  }
  if (!batch::writeRunsJsonl(o.dir_a, records, error)) {
    std::cerr << "starfish batch report: " << error << "\n";
    return 1;
  }
  const std::string out = o.out.empty() ? (fs::path(o.dir_a) / "report").string() : o.out;
  // The plots are drawn by QtCharts offscreen, as `starfish report`'s: no display is needed.
  qputenv("QT_QPA_PLATFORM", "offscreen");
  int argc = 1;
  char name[] = "starfish";
  char* argv[] = {name, nullptr};
  QApplication app(argc, argv);
  return batch::writeReport(records, out, std::cout, std::cerr) ? 0 : 1;
}

int compareBatches(const BatchOptions& o) {
  std::string error_a, error_b;
  const auto a = batch::readCaseRecords(o.dir_a, error_a), b = batch::readCaseRecords(o.dir_b, error_b);
  if (!error_a.empty() || !error_b.empty()) {
    std::cerr << "starfish batch compare: " << (error_a.empty() ? error_b : error_a) << "\n";
    return kExitBadInput;
  }
  return batch::writeComparison(a, b, o.dir_a, o.dir_b, std::cout, std::cerr) ? 0 : kExitBadInput;
}

}  // namespace

void addBatchCommand(CLI::App& app, Runner& run) {
  auto o = std::make_shared<BatchOptions>();
  CLI::App* batch = app.add_subcommand("batch", "randomised missions by the thousand: run, plan, report, compare (docs/batch.md)");
  batch->require_subcommand(1);
  const auto spec_and_out = [&](CLI::App* command) {
    command->add_option("SPEC", o->spec, "the batch spec (XML, docs/batch.md)")->required()->check(CLI::ExistingFile);
    command->add_option("--out", o->out, "the batch directory: its cases, logs and runs.jsonl")->required();
    command->add_option("--runs", o->runs, "cases 0 .. N-1 instead of the spec's count")->check(FiniteRange(1, 1'000'000));
  };
  CLI::App* run_command = batch->add_subcommand("run", "fly every case not yet flown, J at a time; SIGINT keeps what finished");
  spec_and_out(run_command);
  run_command->add_option("--jobs", o->jobs, "workers, one process per case")->check(FiniteRange(1, 256));
  run_command->callback([&run, o] { run = [o] { return runBatch(*o, false); }; });
  CLI::App* case_command = batch->add_subcommand("case", "fly one case into the batch directory (the command batch plan writes)");
  spec_and_out(case_command);
  case_command->add_option("--index", o->index, "the case's index")->required()->check(FiniteRange(0, 999'999));
  case_command->callback([&run, o] { run = [o] { return runBatch(*o, true); }; });
  CLI::App* plan = batch->add_subcommand("plan", "one command line per case, for GNU parallel or a Slurm job array");
  spec_and_out(plan);
  plan->callback([&run, o] { run = [o] { return planBatch(*o); }; });
  CLI::App* report = batch->add_subcommand("report", "success rate, outcomes, distributions and plots of a batch");
  report->add_option("DIR", o->dir_a, "the batch directory")->required()->check(CLI::ExistingDirectory);
  report->add_option("--out", o->out, "where the report goes (default DIR/report)");
  report->callback([&run, o] { run = [o] { return reportBatch(*o); }; });
  CLI::App* compare = batch->add_subcommand("compare", "two batches on the same seeds: paired outcomes and McNemar's test");
  compare->add_option("DIR_A", o->dir_a, "the first batch directory")->required()->check(CLI::ExistingDirectory);
  compare->add_option("DIR_B", o->dir_b, "the second")->required()->check(CLI::ExistingDirectory);
  compare->callback([&run, o] { run = [o] { return compareBatches(*o); }; });
}

}  // namespace starfish::cli
