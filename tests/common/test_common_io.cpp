#include <doctest/doctest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "slosh/common/io.hpp"
#include "slosh/common/parallel.hpp"
#include "temp_files.hpp"

TEST_CASE("split_lines: LF, CRLF, CR CR LF and lone CR") {
  using slosh::split_lines;
  const std::vector<std::string> want{"a", "b", "c"};
  CHECK(split_lines("a\nb\nc\n") == want);
  CHECK(split_lines("a\r\nb\r\nc\r\n") == want);
  CHECK(split_lines("a\r\r\nb\r\r\nc") == want);
  CHECK(split_lines("a\rb\rc\r") == want);
}

TEST_CASE("write_file_atomic: a failing writer leaves the old file intact") {
  namespace fs = std::filesystem;
  const fs::path p = slosh::test::fresh_path("atomic-test.txt");
  slosh::write_text_atomic(p, "good\n");
  CHECK_THROWS(slosh::write_file_atomic(p, [](std::ostream&) { throw slosh::IoError("boom"); }));
  CHECK(slosh::read_text_file(p) == "good\n");
  fs::remove(p);
}

TEST_CASE("parallel_for: the same blocks, each index once, for 1, 2, 3 and 8 threads") {
  // A reduction done per block and combined in block order is thread-count independent only if the block
  // boundaries are: record them, and a float sum per block whose order-dependent rounding would show a
  // different split. Expected blocks from the contract: [k grain, min((k + 1) grain, n)).
  constexpr std::size_t n = 1000, grain = 7;
  std::vector<std::pair<std::size_t, std::size_t>> want;
  for (std::size_t lo = 0; lo < n; lo += grain) want.emplace_back(lo, std::min(lo + grain, n));
  std::vector<float> want_sums;
  for (const auto& [lo, hi] : want) {
    float s = 0.0f;
    for (std::size_t i = lo; i < hi; ++i) s += 1.0f / static_cast<float>(i + 1);
    want_sums.push_back(s);
  }
  for (int threads : {1, 2, 3, 8}) {
    CAPTURE(threads);
    std::vector<int> hits(n, 0);
    std::vector<std::pair<std::size_t, std::size_t>> blocks(want.size(), {0, 0});
    std::vector<float> sums(want.size(), 0.0f);
    slosh::with_threads(threads, [&] {
      slosh::parallel_for(n, grain, [&](std::size_t lo, std::size_t hi) {
        const std::size_t k = lo / grain;
        blocks[k] = {lo, hi};
        for (std::size_t i = lo; i < hi; ++i) {
          hits[i] += 1;
          sums[k] += 1.0f / static_cast<float>(i + 1);
        }
      });
    });
    CHECK(blocks == want);
    CHECK(sums == want_sums);
    CHECK(std::count(hits.begin(), hits.end(), 1) == static_cast<long>(n));
  }
}

TEST_CASE(
    "write_file_atomic: a folder as the target is a clear error, and a throwing writer leaves no temp") {
  namespace fs = std::filesystem;
  const fs::path d = slosh::test::fresh_path("atomic-dir");
  fs::create_directories(d);
  try {
    slosh::write_text_atomic(d.string() + "/", "x");
    FAIL("no error");
  } catch (const slosh::IoError& e) {
    CHECK(std::string(e.what()).find("is a folder, not a file name") != std::string::npos);
  }
  CHECK_THROWS_AS(slosh::write_text_atomic(d, "x"), slosh::IoError);
  CHECK_THROWS(slosh::write_file_atomic(d / "a.txt", [](std::ostream&) { throw slosh::IoError("boom"); }));
  CHECK(fs::is_empty(d));  // neither a.txt nor its a.txt.tmp.PID
  fs::remove_all(d);
}

TEST_CASE("read_text_file refuses what is not a regular file before opening it") {
  CHECK_THROWS_WITH_AS(slosh::read_text_file("/dev/zero"), "/dev/zero: not a regular file but a device",
                       slosh::InputError);
  CHECK_THROWS_WITH_AS(slosh::read_text_file("/"), "/: not a regular file but a directory",
                       slosh::InputError);
}
