// The doctest main of every test binary. ctest runs one TEST_CASE per process (doctest_discover_tests), so a
// case that did not run must say so through the exit code, never pass:
// - a case decorated `* doctest::skip()` (known failing, or too slow for the suite) is listed anyway
//   (--list-test-cases runs with --no-skip), and running it alone exits 77: ctest reports it "Skipped";
//   `--no-skip` runs it;
// - a case that skips itself at run time (missing ../shared data, a CPU feature) calls
//   slosh::test::skip_case() (skip.hpp), which also exits 77.
// Decorate a known failing case `* doctest::may_fail() * doctest::skip()`: skipped by default, and when run
// with --no-skip its failure is reported ("failed as expected") without failing the binary.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstdio>
#include <cstring>

namespace {

// The run's statistics, read after Context::run() (doctest offers them only to reporters).
struct RanCases : doctest::IReporter {
  static inline unsigned passing_filters = 0;  // set once per process by test_run_end
  explicit RanCases(const doctest::ContextOptions&) {}
  void report_query(const doctest::QueryData&) override {}
  void test_run_start() override {}
  void test_run_end(const doctest::TestRunStats& s) override {
    passing_filters = s.numTestCasesPassingFilters;
  }
  void test_case_start(const doctest::TestCaseData&) override {}
  void test_case_reenter(const doctest::TestCaseData&) override {}
  void test_case_end(const doctest::CurrentTestCaseStats&) override {}
  void test_case_exception(const doctest::TestCaseException&) override {}
  void subcase_start(const doctest::SubcaseSignature&) override {}
  void subcase_end() override {}
  void log_assert(const doctest::AssertData&) override {}
  void log_message(const doctest::MessageData&) override {}
  void test_case_skipped(const doctest::TestCaseData&) override {}
};
REGISTER_LISTENER("slosh_ran_cases", 1, RanCases);

bool has_arg(int argc, char** argv, const char* prefix) {
  for (int i = 1; i < argc; ++i)
    if (std::strncmp(argv[i], prefix, std::strlen(prefix)) == 0) return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  doctest::Context ctx(argc, argv);
  const bool listing = has_arg(argc, argv, "--list-test-cases") || has_arg(argc, argv, "-ltc");
  if (listing) ctx.setOption("no-skip", true);  // ctest registers the skipped cases too
  const int rc = ctx.run();
  if (ctx.shouldExit() || listing) return rc;
  if (rc == 0 && RanCases::passing_filters == 0 && has_arg(argc, argv, "--test-case")) {
    std::printf("SKIPPED: the selected test case is decorated doctest::skip (run with --no-skip)\n");
    return 77;
  }
  return rc;
}
