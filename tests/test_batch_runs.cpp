// `starfish batch` flying cases (docs/batch.md): run, interrupt and resume, plan with GNU parallel
// and a Slurm array run by hand, report and compare; and CI's batch against its baseline. Left out
// of the sanitizer stage with the other suites that fly whole missions.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "test_support.hpp"
#include "tools/batch/batch_directory.hpp"
#include "tools/batch/case_outcome.hpp"

using namespace starfish;
using namespace starfish::batch;

namespace {

std::string shortSpec() { return test::sourcePath("tests/data/batch/short.xml"); }

// Each record without what the machine's speed decides, for comparing two batches' cases.
std::vector<nlohmann::json> withoutWallTimes(std::vector<nlohmann::json> records) {
  for (auto& r : records) {
    r.erase("wall_time_s");
    if (r["summary"].is_object()) r["summary"].erase("wall_time_s"), r["summary"].erase("real_time_factor");
  }
  return records;
}

std::vector<nlohmann::json> records(const std::string& dir) {
  std::string error;
  auto list = readCaseRecords(dir, error);
  INFO(error);
  CHECK(error.empty());
  return withoutWallTimes(list);
}

std::string batchLine(const std::string& verb, const std::string& dir, const std::string& extra = "") {
  return test::starfishBinary() + " batch " + verb + " " + shortSpec() + " --out " + dir + extra;
}

}  // namespace

TEST_SUITE("test_batch_runs") {
  TEST_CASE("batch run: every case recorded, runs.jsonl from the records; a directory of another spec is refused") {
    const test::TempDir dir("batch-run");
    const std::string out = dir.file("run");
    const auto r = test::runCommand(batchLine("run", out, " --jobs 2"));
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    const auto list = records(out);
    REQUIRE(list.size() == 6);
    for (const auto& record : list) {
      CHECK(record["command"].get<std::string>().find(" sim ") != std::string::npos);
      CHECK(parseCaseClass(record["class"].get<std::string>()).has_value());
      if (record["class"] != "SUCCESS") CHECK(std::filesystem::exists(out + "/" + record["log"].get<std::string>()));
    }
    const std::string runs = test::fileText(out + "/runs.jsonl");
    CHECK(std::count(runs.begin(), runs.end(), '\n') == 6);
    // A case's command, run by hand, flies the same flight.
    const auto again = test::runCommand(list[0]["command"].get<std::string>() + " 2>/dev/null");
    auto summary = nlohmann::json::parse(again.output, nullptr, false);
    REQUIRE(summary.is_object());
    summary.erase("wall_time_s");
    summary.erase("real_time_factor");
    CHECK(summary == list[0]["summary"]);
    // The same directory with another spec (one comment more, its mission named absolutely): refused, naming why.
    const std::string other = dir.file("other.xml");
    std::string text = test::fileText(shortSpec());
    text.replace(text.find("../../../missions/bench-short.xml"), 33, test::sourcePath("missions/bench-short.xml"));
    std::ofstream(other) << text << "<!-- changed -->\n";
    const auto refused = test::runCommand(test::starfishBinary() + " batch run " + other + " --out " + out);
    CHECK(refused.exit_code == 2);
    CHECK(refused.output.find("holds a batch of another spec") != std::string::npos);
  }

  TEST_CASE("a batch killed with SIGINT mid-case at --jobs 2, then run again, equals an uninterrupted run") {
    const test::TempDir dir("batch-resume");
    const std::string whole = dir.file("whole"), resumed = dir.file("resumed");
    REQUIRE(test::runCommand(batchLine("run", whole, " --jobs 2")).exit_code == 0);
    // SIGINT once two cases have their records and two more are in flight.
    const auto r = test::runCommand(batchLine("run", resumed, " --jobs 2") + " & pid=$!; for i in $(seq 1200); do [ $(ls " + resumed +
                                    "/cases/*.json 2>/dev/null | wc -l) -ge 2 ] && break; sleep 0.05; done; kill -INT $pid; wait $pid");
    CHECK(r.exit_code == 130);
    const std::size_t kept = records(resumed).size();
    CHECK(kept >= 2);
    CHECK(kept < 6);
    for (const auto& entry : std::filesystem::directory_iterator(resumed + "/cases"))
      CHECK_FALSE(entry.path().filename().string().starts_with("."));  // nothing half-written left
    REQUIRE(test::runCommand(batchLine("run", resumed, " --jobs 2")).exit_code == 0);
    CHECK(records(resumed) == records(whole));
  }

  TEST_CASE("batch plan: its commands under GNU parallel, and its Slurm array run by hand, give the batch") {
    const test::TempDir dir("batch-plan");
    const std::string whole = dir.file("whole"), planned = dir.file("planned"), slurm = dir.file("slurm");
    REQUIRE(test::runCommand(batchLine("run", whole, " --runs 3")).exit_code == 0);
    REQUIRE(test::runCommand(batchLine("plan", planned, " --runs 3")).exit_code == 0);
    const auto parallel = test::runCommand("parallel --will-cite --sshlogin : --jobs 2 < " + planned + "/commands.txt");
    INFO(parallel.output);
    CHECK(parallel.exit_code == 0);
    CHECK(records(planned) == records(whole));
    REQUIRE(test::runCommand(batchLine("plan", slurm, " --runs 3")).exit_code == 0);
    for (int task = 0; task < 3; ++task)
      CHECK(test::runCommand("SLURM_ARRAY_TASK_ID=" + std::to_string(task) + " bash " + slurm + "/slurm.sh").exit_code == 0);
    CHECK(records(slurm) == records(whole));
    // And the report collects them.
    const auto report = test::runCommand(test::starfishBinary() + " batch report " + planned);
    INFO(report.output);
    CHECK(report.exit_code == 0);
    CHECK(report.output.find("success (COMPLETED, no collision, no seabed contact): ") != std::string::npos);
    for (const char* file : {"report.txt", "report.json", "outcomes.png", "sim_time_s.png"})
      CHECK(std::filesystem::exists(planned + "/report/" + file));
    const auto compare = test::runCommand(test::starfishBinary() + " batch compare " + whole + " " + slurm);
    CHECK(compare.exit_code == 0);
    CHECK(compare.output.find("paired cases: 3\n") != std::string::npos);
    CHECK(compare.output.find("cases that changed class: 0\n") != std::string::npos);
  }
  TEST_CASE("the CI batch's every case ends as its baseline says") {
    const test::TempDir dir("batch-ci");
    const auto r = test::runCommand(test::starfishBinary() + " batch run " + test::sourcePath("missions/batch/ci.xml") + " --out " +
                                    dir.file("ci") + " --jobs 2");
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    std::string error;
    const auto records = readCaseRecords(dir.file("ci"), error);
    REQUIRE_MESSAGE(error.empty(), error);
    std::map<std::string, std::string> baseline;
    std::ifstream in(test::sourcePath("missions/batch/ci-baseline.txt"));
    for (std::string line; std::getline(in, line);)
      if (!line.empty() && line[0] != '#') baseline[line.substr(0, line.find(' '))] = line.substr(line.find(' ') + 1);
    REQUIRE(baseline.size() == records.size());
    std::string regressions, newly_passing;
    for (const auto& record : records) {
      const std::string id = record["id"], now = record["class"], then = baseline[id];
      const bool passed = then == "SUCCESS", passes = now == "SUCCESS";
      const std::string why = record["summary"].is_object() ? record["summary"].value("abort_reason", "") : record["exit"].dump();
      if (passed && !passes) regressions += "\n  " + id + ": " + now + " (" + why + "): " + record["command"].get<std::string>();
      if (!passed && passes) newly_passing += " " + id + " (was " + then + ")";
    }
    INFO("cases that passed in the baseline and fail now:" << regressions);
    CHECK(regressions.empty());
    INFO("cases that pass now and failed in the baseline, update it with tools/update-batch-baseline.sh:" << newly_passing);
    CHECK(newly_passing.empty());
  }
}
