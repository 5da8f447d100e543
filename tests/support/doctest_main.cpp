// The doctest main of every test binary. ctest runs one TEST_CASE per process (doctest_discover_tests), so a
// case that did not run must say so through the exit code, never pass:
// - a case decorated `* doctest::skip()` (known failing, or too slow for the suite) is listed anyway
//   (--list-test-cases runs with --no-skip), and running it alone exits 77: ctest reports it "Skipped";
//   `--no-skip` runs it;
// - a case that skips itself at run time (missing ../shared data, a CPU feature) calls
//   slosh::test::skip_case() (skip.hpp), which exits 77, or 1 if a check of the case had already failed;
// - a --test-case filter that matches no case at all (a renamed case) is an error, exit 1.
// Decorate a known failing case `* doctest::may_fail() * doctest::skip()`: skipped by default, and when run
// with --no-skip its failure is reported ("failed as expected") without failing the binary.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstdio>
#include <cstring>
#include <sstream>
#include <vector>

#include "skip.hpp"

namespace {

// doctest offers a run's statistics only to reporters: this listener keeps the two the main needs. Static
// because doctest constructs its listeners itself; one test process runs one Context at a time.
struct RanCases : doctest::IReporter {
  static inline unsigned passing_filters = 0;  ///< of the last run or query
  static inline bool any_failed = false;       ///< a failed assertion so far in this process
  explicit RanCases(const doctest::ContextOptions&) {}
  void report_query(const doctest::QueryData& q) override {
    if (q.run_stats) passing_filters = q.run_stats->numTestCasesPassingFilters;
  }
  void test_run_start() override {}
  void test_run_end(const doctest::TestRunStats& s) override {
    passing_filters = s.numTestCasesPassingFilters;
  }
  void test_case_start(const doctest::TestCaseData&) override {}
  void test_case_reenter(const doctest::TestCaseData&) override {}
  void test_case_end(const doctest::CurrentTestCaseStats&) override {}
  void test_case_exception(const doctest::TestCaseException&) override { any_failed = true; }
  void subcase_start(const doctest::SubcaseSignature&) override {}
  void subcase_end() override {}
  void log_assert(const doctest::AssertData& a) override { any_failed = any_failed || a.m_failed; }
  void log_message(const doctest::MessageData&) override {}
  void test_case_skipped(const doctest::TestCaseData&) override {}
};
REGISTER_LISTENER("slosh_ran_cases", 1, RanCases);

bool has_arg(int argc, char** argv, const char* prefix) {
  for (int i = 1; i < argc; ++i)
    if (std::strncmp(argv[i], prefix, std::strlen(prefix)) == 0) return true;
  return false;
}

bool filters_by_name(int argc, char** argv) {
  return has_arg(argc, argv, "--test-case=") || has_arg(argc, argv, "-tc=") ||
         has_arg(argc, argv, "--dt-test-case=") || has_arg(argc, argv, "--dt-tc=");
}

// The number of cases the command line's filters select when skip decorations are ignored. --count goes on
// the command line: it is a bare flag, and Context::setOption("count", true) passes "-count=true", which
// doctest 2.4 ignores (the query then ran the skipped case).
unsigned selected_ignoring_skip(int argc, char** argv) {
  std::vector<const char*> args(argv, argv + argc);
  args.push_back("--no-skip");
  args.push_back("--count");
  doctest::Context q(static_cast<int>(args.size()), args.data());
  std::ostringstream quiet;
  q.setCout(&quiet);
  q.run();
  return RanCases::passing_filters;
}

}  // namespace

namespace slosh::test {
bool any_check_failed() { return RanCases::any_failed; }
}  // namespace slosh::test

int main(int argc, char** argv) {
  const bool listing = has_arg(argc, argv, "--list-test-cases") || has_arg(argc, argv, "-ltc");
  int rc = 0;
  {
    doctest::Context ctx(argc, argv);
    if (listing) ctx.setOption("no-skip", true);  // ctest registers the skipped cases too
    rc = ctx.run();
    if (ctx.shouldExit() || listing) return rc;
  }
  if (rc != 0 || RanCases::passing_filters != 0 || !filters_by_name(argc, argv)) return rc;
  if (selected_ignoring_skip(argc, argv) == 0) {
    std::printf("ERROR: no test case matches the --test-case filter\n");
    return 1;
  }
  std::printf("SKIPPED: the selected test case is decorated doctest::skip (run with --no-skip)\n");
  return 77;
}
