// The doctest main, with two rules CTest relies on (issue 7):
//  - a run whose filters match no test case fails (exit 1), so a CTest suite named after a file
//    whose TEST_SUITE is misspelt cannot pass by running nothing;
//  - a run in which every test case that ran called test::skip() exits with kSkipExitCode, which
//    CTest's SKIP_RETURN_CODE reports as skipped (cmake/doctest_ctest.cmake).
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstdlib>
#include <iostream>

#include "test_support.hpp"

namespace {

struct RunRecord {
  bool ended = false;          // test_run_end was reported: a real run, not --help or --list-*
  unsigned executed = 0;       // test cases that started
  unsigned skipped = 0;        // of those, the ones that called test::skip()
  unsigned failed = 0;
  bool current_skipped = false;
};
RunRecord g_run;

// Listens to the run (listeners see every event whatever reporter is chosen).
struct RunListener : doctest::IReporter {
  explicit RunListener(const doctest::ContextOptions&) {}
  void report_query(const doctest::QueryData&) override {}
  void test_run_start() override {}
  void test_run_end(const doctest::TestRunStats& stats) override {
    g_run.ended = true;
    g_run.failed = stats.numTestCasesFailed;
  }
  void test_case_start(const doctest::TestCaseData&) override {
    ++g_run.executed;
    g_run.current_skipped = false;
  }
  void test_case_reenter(const doctest::TestCaseData&) override {}
  void test_case_end(const doctest::CurrentTestCaseStats&) override {
    if (g_run.current_skipped) ++g_run.skipped;
  }
  void test_case_exception(const doctest::TestCaseException&) override {}
  void subcase_start(const doctest::SubcaseSignature&) override {}
  void subcase_end() override {}
  void log_assert(const doctest::AssertData&) override {}
  void log_message(const doctest::MessageData&) override {}
  void test_case_skipped(const doctest::TestCaseData&) override {}
};

}  // namespace

DOCTEST_REGISTER_LISTENER("starfish_run_record", 1, RunListener);

namespace starfish::test {
void markSkipped() { g_run.current_skipped = true; }
}  // namespace starfish::test

int main(int argc, char** argv) {
  // What the tests start sees this run's settings only: no lanes, data folder or bus statistics
  // inherited from the shell, and a state folder (the command window) of the run's own, not the
  // user's, which a second checkout testing at the same time would share.
  for (const char* inherited : {"STARFISH_LCM_LANES", "STARFISH_DATA_DIR", "STARFISH_BUS_STATS"}) unsetenv(inherited);
  const starfish::test::TempDir state("state");
  setenv("STARFISH_STATE_DIR", state.path().c_str(), 1);
  doctest::Context context(argc, argv);
  const int result = context.run();
  if (context.shouldExit() || !g_run.ended || result != 0) return result;
  if (g_run.executed == 0) {
    std::cerr << "starfish_tests: no test case matches the filters (is the suite or test case name right?)\n";
    return 1;
  }
  if (g_run.skipped == g_run.executed && g_run.failed == 0) {
    std::cerr << "starfish_tests: SKIPPED: every test case that ran was skipped\n";
    return starfish::test::kSkipExitCode;
  }
  if (g_run.skipped > 0) std::cerr << "starfish_tests: " << g_run.skipped << " test case(s) skipped\n";
  return 0;
}
