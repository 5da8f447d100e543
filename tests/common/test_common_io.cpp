#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "slosh/common/io.hpp"
#include "slosh/common/parallel.hpp"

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
  const fs::path p = fs::temp_directory_path() / "slosh_atomic_test.txt";
  slosh::write_text_atomic(p, "good\n");
  CHECK_THROWS(slosh::write_file_atomic(p, [](std::ostream&) { throw slosh::IoError("boom"); }));
  CHECK(slosh::read_text_file(p) == "good\n");
  fs::remove(p);
}

TEST_CASE("parallel_for: every index once, independent of the thread count") {
  for (int threads : {1, 2}) {
    std::vector<int> hits(1000, 0);
    slosh::with_threads(threads, [&] {
      slosh::parallel_for(hits.size(), 7, [&](std::size_t lo, std::size_t hi) {
        for (std::size_t i = lo; i < hi; ++i) hits[i] += 1;
      });
    });
    for (int h : hits) CHECK(h == 1);
  }
}

TEST_CASE(
    "write_file_atomic: a folder as the target is a clear error, and a throwing writer leaves no temp") {
  namespace fs = std::filesystem;
  const fs::path d = fs::temp_directory_path() / ("slosh_atomic_dir_" + std::to_string(::getpid()));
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
