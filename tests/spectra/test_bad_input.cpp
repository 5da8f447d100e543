// Records and spectra on the bad inputs a hostile-user probe found (docs/reliability.md): every one is made
// here, and each must give an InputError naming the file and line or the option, never a number.
#include <doctest/doctest.h>
#include <sys/stat.h>

#include <climits>
#include <cmath>
#include <string>

#include "slosh/common/io.hpp"
#include "slosh/spectra/record.hpp"
#include "slosh/spectra/spectrum.hpp"
#include "slosh/spectra/spectrum_io.hpp"
#include "temp_files.hpp"

namespace sp = slosh::spectra;
using slosh::test::TempDir;
using slosh::test::TempFile;

namespace {

std::string error_of(const std::filesystem::path& p, const sp::ReadOptions& o = {}) {
  try {
    sp::read_record(p, o);
  } catch (const slosh::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

/// A PEER AT2 file with the given NPTS/DT line and data lines.
std::string at2(const std::string& header_line, const std::string& data) {
  return "PEER NGA STRONG MOTION DATABASE RECORD\nTest, 1/1/2000, STA, 0\n"
         "ACCELERATION TIME SERIES IN UNITS OF G\n" +
         header_line + "\n" + data;
}

const std::string kData = "  1.0E-01 -2.0E-01  3.0E-01  4.0E-01\n";

slosh::TimeSeries record(double dt, std::size_t n) {
  slosh::TimeSeries a;
  a.dt = dt;
  for (std::size_t i = 0; i < n; ++i) a.values.push_back(std::sin(0.3 * static_cast<double>(i)));
  return a;
}

std::string spectrum_error(const slosh::TimeSeries& a, const sp::SpectrumOptions& o) {
  try {
    sp::response_spectrum(a, o);
  } catch (const slosh::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("records: a value beyond a double (1e999) is an error at its line, not Inf") {
  TempFile f("inf.AT2", at2("NPTS=      4, DT=   0.005 SEC", "  1.0E-01 1e999  3.0E-01  4.0E-01\n"));
  CHECK(error_of(f.path) == f.path.string() + ":5: value '1e999' is not a finite number");
  // Also in the first row of a CSV, where a non-numeric line would be taken for the column header.
  TempFile c("inf.csv", "time,acc (g)\n0,1e999\n0.01,0.2\n");
  CHECK(error_of(c.path) == c.path.string() + ":2: value '1e999' is not a finite number");
  TempFile e("inf.esm",
             "NDATA: 2\nSAMPLING_INTERVAL_S: 0.01\nUNITS: g\n-1e999\n0.5\n");  // first data line
  CHECK(error_of(e.path) == e.path.string() + ":4: value '-1e999' is not a finite number");
}

TEST_CASE("records: DT is read whole, Fortran D exponents included, and must be positive") {
  TempFile d("d.AT2", at2("NPTS=  4, DT= .2000D-01 SEC", kData));
  CHECK(sp::read_record(d.path).accel.dt == 0.02);
  TempFile two("dd.AT2", at2("NPTS=  4, DT= 0.02.5 SEC", kData));
  CHECK(error_of(two.path) == two.path.string() + ":4: DT = '0.02.5' is not a number");
  TempFile zero("d0.AT2", at2("NPTS=  4, DT= 0 SEC", kData));
  CHECK(error_of(zero.path) == zero.path.string() + ":4: DT = 0 s: the sample interval must be positive");
  TempFile neg("dn.AT2", at2("NPTS=  4, DT= -0.01 SEC", kData));
  CHECK(error_of(neg.path).find(":4: DT = -0.01 s: the sample interval must be positive") !=
        std::string::npos);
  TempFile huge("dh.AT2", at2("NPTS=  4, DT= 1e300 SEC", kData));
  CHECK(error_of(huge.path).find(":4: DT = 1e+300 s is outside the sample intervals accepted") !=
        std::string::npos);
  TempFile esm("dt0.esm", "NDATA: 2\nSAMPLING_INTERVAL_S: 0\nUNITS: g\n1\n2\n");
  CHECK(error_of(esm.path) ==
        esm.path.string() + ":2: SAMPLING_INTERVAL_S = 0 s: the sample interval must be positive");
  TempFile csv("dt0.txt", "# units: g\n# dt: 0\n0.1\n0.2\n");
  CHECK(error_of(csv.path) == csv.path.string() + ":2: dt: 0 s must be positive");
  sp::ReadOptions o;
  o.dt = 0.0;
  CHECK(error_of(csv.path, o).find("--dt: the sample interval = 0 s is outside") == 0);
}

TEST_CASE("records: NPTS and NDATA are checked against the file before anything is allocated") {
  TempFile big("n.AT2", at2("NPTS= 1000000000000, DT= 0.01 SEC", kData));
  CHECK(error_of(big.path) ==
        big.path.string() + ":4: NPTS = 1000000000000 but the rest of the file can hold at most 19 values");
  TempFile over("n2.AT2", at2("NPTS= 100000000000000000000000000, DT= 0.01 SEC", kData));
  CHECK(error_of(over.path).find(":4: NPTS = 100000000000000000000000000 but") != std::string::npos);
  TempFile esm("n.esm", "NDATA: 99999999999999999999\nSAMPLING_INTERVAL_S: 0.01\nUNITS: g\n1\n2\n");
  CHECK(error_of(esm.path).find(":1: NDATA = 99999999999999999999 but") != std::string::npos);
  TempFile frac("f.esm", "NDATA: 2.5\nSAMPLING_INTERVAL_S: 0.01\nUNITS: g\n1\n2\n");
  CHECK(error_of(frac.path).find(":1: NDATA = '2.5' is not a whole number") != std::string::npos);
}

TEST_CASE("records: only regular files are read, a FIFO, a folder and /dev/zero are refused at once") {
  TempDir d("bad-record-files");
  const auto fifo = d / "record.fifo";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  CHECK(error_of(fifo) == fifo.string() + ": not a regular file but a FIFO");  // opening it would block
  CHECK(error_of(d.path) == d.path.string() + ": not a regular file but a directory");
  CHECK(error_of("/dev/zero") == "/dev/zero: not a regular file but a device");
  CHECK(error_of(d / "absent.AT2") == (d / "absent.AT2").string() + ": no such file");
  const auto sparse = d / "huge.AT2";  // a sparse file larger than any record: refused by its size
  slosh::write_text_atomic(sparse, "x");
  std::filesystem::resize_file(sparse, sp::kMaxRecordBytes + 1);
  CHECK(error_of(sparse).find("bytes is larger than the") != std::string::npos);
}

TEST_CASE("spectra: periods outside the record's range are refused with the range") {
  const auto a = record(0.02, 2000);
  const auto r = sp::period_range(a);
  CHECK(r.min == doctest::Approx(0.002));  // dt / 10: 100 sub-steps per sample
  CHECK(r.max == doctest::Approx(400.0));  // 2e4 dt
  for (double t : {1e-6, 1e-9, 1e-20, 1e-100, 1e-300, 1e9}) {
    sp::SpectrumOptions o;
    o.periods = {t};
    const std::string e = spectrum_error(a, o);
    CHECK_MESSAGE(e.find("is outside the range this record supports, 0.002 to 400 s") != std::string::npos,
                  e);
  }
  sp::SpectrumOptions ok;
  ok.periods = {0.002, 0.01, 400.0};  // the limits themselves are inside
  CHECK(sp::response_spectrum(a, ok).size() == 3);
  // A record so long that 100 sub-steps would exceed kMaxSubsampled samples gets a higher floor.
  const auto longer = record(0.02, sp::kMaxSubsampled / 10);
  CHECK(sp::period_range(longer).max_substeps == 10);
  CHECK(sp::period_range(longer).min == doctest::Approx(0.02));
}

TEST_CASE("spectra: sub-step counts saturate instead of overflowing, counts are capped") {
  CHECK(sp::substeps_for(1e-300, 0.01) == INT_MAX);
  CHECK(sp::substeps_for(1e-20, 0.01) == INT_MAX);
  CHECK(sp::substeps_for(0.001, 0.01) == 100);
  auto err = [](const std::string& spec) {
    try {
      sp::parse_periods(spec);
    } catch (const slosh::InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  CHECK(err("0.01:10:100000000") ==
        "--periods 0.01:10:100000000: count 100000000 is more than the 10000 periods accepted");
  CHECK(err("1e999").find("'1e999' is not a number") != std::string::npos);
  CHECK(err("@/dev/zero") == "--periods @FILE: /dev/zero: not a regular file but a device");
  // A name too long for the file system (found by fuzz_periods: std::filesystem threw, not InputError).
  CHECK(err("@" + std::string(5000, 'x')).find("cannot be read: File name too long") != std::string::npos);
  std::string many;
  for (int i = 1; i <= 10001; ++i) many += (i > 1 ? "," : "") + std::to_string(i);
  CHECK(err(many).find("10001 periods, more than the 10000 accepted") != std::string::npos);
  std::string dampings = "0";
  for (int i = 0; i < 100; ++i) dampings += ",0.01";
  CHECK_THROWS_AS(sp::parse_dampings(dampings), slosh::InputError);  // 101 ratios
}

TEST_CASE("spectra: the fft method refuses a zero pad beyond its memory bound") {
  const auto a = record(0.01, 1000);
  sp::SpectrumOptions o;
  o.periods = {100.0};
  o.dampings = {1e-6};  // pad ln(100)/(zeta w) = 7e7 s
  o.method = sp::SpectrumMethod::Fft;
  CHECK(spectrum_error(a, o).find("the fft method at damping 1e-06 and period 100 s needs") !=
        std::string::npos);
}

TEST_CASE("records: a data line of separators only is an error at its line (found by fuzz_record_text)") {
  TempFile f("sep.csv", "# units: g\n# dt: 0.01\n0.0 1.0\n0.01 2.0\n;\n");
  CHECK(error_of(f.path) == f.path.string() + ":5: no values on this line (only separators)");
  TempFile g("sep1.txt", "# units: g\n# dt: 0.01\n,\n");  // before any data: not taken for a column header
  CHECK(error_of(g.path) == g.path.string() + ":3: no values on this line (only separators)");
}
