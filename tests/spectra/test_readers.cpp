// Record readers on small files generated here: every header style, SMC touching values, ESM, text
// columns, line endings, and malformed variants (errors must name the file and line).
#include <doctest/doctest.h>
#include <unistd.h>

#include <string>

#include "slosh/common/io.hpp"
#include "slosh/spectra/record.hpp"
#include "temp_files.hpp"

namespace sp = slosh::spectra;

namespace {

using slosh::test::TempFile;

std::string eol(std::string text, const std::string& e) {
  std::string out;
  for (char c : text) out += c == '\n' ? e : std::string(1, c);
  return out;
}

/// The InputError message of read_record, or "" if it did not throw.
std::string error_of(const std::filesystem::path& p, const sp::ReadOptions& o = {}) {
  try {
    sp::read_record(p, o);
  } catch (const slosh::InputError& e) {
    return e.what();
  }
  return {};
}

const std::string kAt2New =
    "PEER NGA STRONG MOTION DATABASE RECORD\nTest, 1/1/2000, STA, 0\nACCELERATION TIME SERIES IN UNITS OF G\n"
    "NPTS=      7, DT=   0.005 SEC\n  1.0E-01 -2.0E-01  3.0E-01  4.0E-01  5.0E-01\n -6.0E-01  7.0E-01\n";

}  // namespace

TEST_CASE("PEER AT2: the three header styles give the same record") {
  const std::string body = "  1.0E-01 -2.0E-01  3.0E-01  4.0E-01  5.0E-01\n -6.0E-01  7.0E-01\n";
  const std::string h = "PEER\nTest\nACCELERATION TIME HISTORY IN UNITS OF G\n";
  TempFile a("new.AT2", kAt2New), b("old.AT2", h + "NPTS=  7, DT= .00500 SEC\n" + body),
      c("nga1.AT2", h + "7 0.00500 NPTS, DT\n" + body);
  for (const auto* f : {&a, &b, &c}) {
    const auto r = sp::read_record(f->path);
    CHECK(r.format == sp::RecordFormat::PeerAt2);
    CHECK(r.file_units == slosh::AccelUnit::G);
    CHECK(r.units_from_header);
    CHECK(r.accel.dt == doctest::Approx(0.005));
    REQUIRE(r.accel.size() == 7);
    CHECK(r.accel.values[1] == doctest::Approx(-0.2 * slosh::kGravity));
    CHECK(r.accel.values[6] == doctest::Approx(0.7 * slosh::kGravity));
  }
  CHECK(sp::read_record(a.path).description == "Test, 1/1/2000, STA, 0");
}

TEST_CASE("El Centro 4-line style (8F10.5) is detected and read") {
  TempFile f(
      "ec.AT2",
      "Data for El Centro\n9 points at 0.02 sec\nThe units are (g)\nNPTS=  9, DT= .02000 SEC\n"
      "   0.00630   0.00364   0.00099   0.00428   0.00758   0.01087   0.00682   0.00277\n  -0.00128\n");
  const auto r = sp::read_record(f.path);
  CHECK(r.format == sp::RecordFormat::ElCentro4Line);
  CHECK(r.file_units == slosh::AccelUnit::G);
  CHECK(r.accel.size() == 9);
  CHECK(r.accel.values[8] == doctest::Approx(-0.00128 * slosh::kGravity));
}

TEST_CASE("CRLF and CR CR LF line ends read exactly like LF") {
  TempFile lf("lf.AT2", kAt2New), crlf("crlf.AT2", eol(kAt2New, "\r\n")),
      crcrlf("crcrlf.AT2", eol(kAt2New, "\r\r\n"));
  const auto ref = sp::read_record(lf.path).accel.values;
  CHECK(sp::read_record(crlf.path).accel.values == ref);
  CHECK(sp::read_record(crcrlf.path).accel.values == ref);
}

TEST_CASE("malformed AT2: NPTS mismatch, truncation and non-numeric tokens name file and line") {
  std::string more = kAt2New;
  more.replace(more.find("7, DT"), 1, "8");
  TempFile mismatch("mm.AT2", more);
  const auto m = error_of(mismatch.path);
  CHECK(m.find(mismatch.path.string() + ":4") != std::string::npos);
  CHECK(m.find("NPTS = 8") != std::string::npos);

  TempFile trunc("tr.AT2", kAt2New.substr(0, kAt2New.size() - 10));  // cut inside the last line
  CHECK(error_of(trunc.path).find("NPTS = 7 but the file holds 6 values") != std::string::npos);

  std::string bad = kAt2New;
  bad.replace(bad.find("7.0E-01"), 7, "7.0X-01");
  TempFile nonnum("nn.AT2", bad);
  const auto e = error_of(nonnum.path);
  CHECK(e.find(nonnum.path.string() + ":6: non-numeric token '7.0X-01'") != std::string::npos);
}

namespace {
/// A minimal SMC file: 11 text lines, 6x8 ints, 10x5 reals, comments, then values that touch.
std::string smc_text(int npts_declared, const std::string& data) {
  std::string s = "0 UNKNOWN\n";
  for (int i = 0; i < 10; ++i) s += "*\n";
  for (int l = 0; l < 6; ++l) {
    for (int k = 0; k < 8; ++k) {
      const int idx = 8 * l + k;  // 0-based: 15 = comment lines, 16 = npts
      const int v = idx == 15 ? 2 : idx == 16 ? npts_declared : -32768;
      s += fmt::format("{:10d}", v);
    }
    s += "\n";
  }
  for (int l = 0; l < 10; ++l) {
    for (int k = 0; k < 5; ++k) s += (5 * l + k == 1) ? "  0.5000000E+02" : "  0.1700000E+39";
    s += "\n";
  }
  return s + "|comment\n| Data values scaled by the factor  0.981E+03\n" + data;
}
}  // namespace

TEST_CASE("USGS SMC: header layout, cm/s2, values that touch (E-02-5.798...)") {
  TempFile f("a.smc", smc_text(7,
                               " 9.5746585E-04 4.5568822E-03 2.7620741E-03 7.4581211E-03 5.5136122E-03\n"
                               " 1.1365572E-02-5.7981615E-03\n"));
  const auto r = sp::read_record(f.path);
  CHECK(r.format == sp::RecordFormat::Smc);
  CHECK(r.file_units == slosh::AccelUnit::CmPerS2);
  CHECK(r.accel.dt == doctest::Approx(0.02));
  REQUIRE(r.accel.size() == 7);
  CHECK(r.accel.values[5] == doctest::Approx(1.1365572e-2 * 0.01));
  CHECK(r.accel.values[6] == doctest::Approx(-5.7981615e-3 * 0.01));
  TempFile g("b.smc", smc_text(8, " 1.0E+00 2.0E+00\n"));
  CHECK(error_of(g.path).find("holds 2 values") != std::string::npos);
}

TEST_CASE("ESM / ISESD ASCII: KEY: value header, one value per line") {
  const std::string head =
      "EVENT_NAME: TEST\nEVENT_ID: X\nSTATION_CODE: STA\nSTREAM: HNE\nNDATA: 4\nSAMPLING_INTERVAL_S: 0.010\n"
      "UNITS: cm/s^2\nUSER1:\n";
  TempFile f("esm.txt", head + "1.5\n-2.5\n3.0\n0.25\n");
  const auto r = sp::read_record(f.path);
  CHECK(r.format == sp::RecordFormat::Esm);
  CHECK(r.file_units == slosh::AccelUnit::CmPerS2);
  CHECK(r.accel.dt == doctest::Approx(0.01));
  CHECK(r.accel.values == std::vector<double>{0.015, -0.025, 0.03, 0.0025});
  CHECK(r.description == "TEST STA HNE");
  TempFile short_file("esm2.txt", head + "1.5\n-2.5\n3.0\n");
  CHECK(error_of(short_file.path).find(":5: header declares NDATA = 4 but the file holds 3") !=
        std::string::npos);
  TempFile two("esm3.txt", head + "1.5\n-2.5 1\n3.0\n0.1\n");
  CHECK(error_of(two.path).find(":10: expected one value per line") != std::string::npos);
}

TEST_CASE("two-column text/CSV: uniform dt, units from header or --units, error naming the line") {
  TempFile csv("a.csv", "time,acc (g)\n0,0\n0.02,0.1\n0.04,-0.2\n0.06,0.05\n");
  const auto r = sp::read_record(csv.path);
  CHECK(r.format == sp::RecordFormat::TwoColumn);
  CHECK(r.file_units == slosh::AccelUnit::G);
  CHECK(r.accel.dt == doctest::Approx(0.02));
  CHECK(r.accel.size() == 4);

  TempFile bare("b.dat", "0.0 1.0\n0.02 2.0\n0.04 3.0\n");
  CHECK(error_of(bare.path).find("pass --units") != std::string::npos);
  sp::ReadOptions o;
  o.units = slosh::AccelUnit::MPerS2;
  CHECK(sp::read_record(bare.path, o).accel.values == std::vector<double>{1.0, 2.0, 3.0});
  o.dt = 0.05;
  CHECK(error_of(bare.path, o).find("disagrees") != std::string::npos);

  TempFile gap("c.dat", "0.0 1.0\n0.02 2.0\n0.05 3.0\n0.06 3.0\n0.08 1\n");
  o.dt.reset();
  CHECK(error_of(gap.path, o).find(gap.path.string() + ":3: time 0.05 s breaks the uniform sampling") !=
        std::string::npos);
  TempFile junk("d.dat", "0.0 1.0\n0.02 abc\n");
  CHECK(error_of(junk.path, o).find(":2: non-numeric token 'abc'") != std::string::npos);
}

TEST_CASE("one column needs --dt") {
  TempFile f("one.txt", "0.1\n0.2\n-0.3\n");
  sp::ReadOptions o;
  o.units = slosh::AccelUnit::G;
  CHECK(error_of(f.path, o).find("--dt") != std::string::npos);
  o.dt = 0.01;
  const auto r = sp::read_record(f.path, o);
  CHECK(r.format == sp::RecordFormat::OneColumn);
  CHECK(r.accel.dt == 0.01);
  CHECK(r.accel.size() == 3);
}

TEST_CASE("write_motion_csv is read back by read_record (units, dt, synthetic flag)") {
  slosh::TimeSeries ts;
  ts.dt = 0.01;
  ts.values = {0.0, 1.25, -2.5, 0.125, 3.0e-7};
  sp::MotionFileMeta meta;
  meta.source = "test";
  meta.synthetic = true;
  meta.params = {{"seed", "7"}};
  const auto path = slosh::test::fresh_path("m.csv");
  sp::write_motion_csv(path, ts, meta);
  const auto r = sp::read_record(path);
  std::filesystem::remove(path);
  CHECK(r.format == sp::RecordFormat::TwoColumn);
  CHECK(r.synthetic);
  CHECK(r.units_from_header);
  CHECK(r.file_units == slosh::AccelUnit::MPerS2);
  CHECK(r.accel.dt == doctest::Approx(0.01).epsilon(1e-12));
  REQUIRE(r.accel.size() == ts.size());
  for (std::size_t i = 0; i < ts.size(); ++i)
    CHECK(r.accel.values[i] == doctest::Approx(ts.values[i]).epsilon(1e-9));
}

TEST_CASE("missing and empty files are input errors") {
  CHECK_THROWS_AS(sp::read_record("/nonexistent/x.AT2"), slosh::InputError);
  TempFile e("empty.txt", "");
  CHECK_THROWS_AS(sp::read_record(e.path), slosh::InputError);
}
