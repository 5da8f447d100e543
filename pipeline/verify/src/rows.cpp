// Rows, their judgement, case status, table formatting (verify.hpp).
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "internal.hpp"
#include "slosh/common/error.hpp"
#include "slosh/pipeline/verify.hpp"

namespace slosh::pipeline::verify {

std::string to_string(Level l) { return l == Level::Quick ? "quick" : "full"; }

Level parse_level(const std::string& s) {
  if (s == "quick") return Level::Quick;
  if (s == "full") return Level::Full;
  throw InputError(fmt::format("--level: unknown level '{}' (quick or full)", s));
}

std::string to_string(Check c) {
  switch (c) {
    case Check::Rel:
      return "rel";
    case Check::Abs:
      return "abs";
    case Check::AtLeast:
      return "min";
    case Check::AtMost:
      return "max";
    case Check::Info:
      return "info";
  }
  return "?";
}

Check parse_check(const std::string& s) {
  for (Check c : {Check::Rel, Check::Abs, Check::AtLeast, Check::AtMost, Check::Info})
    if (to_string(c) == s) return c;
  throw InputError(fmt::format("unknown check '{}' (rel, abs, min, max or info)", s));
}

json row_fields(const Row& r) {
  return {{"quantity", r.quantity},
          {"measured", analysis::finite_or_null(r.measured)},
          {"expected", analysis::finite_or_null(r.expected)},
          {"tolerance", r.tolerance},
          {"check", to_string(r.check)},
          {"units", r.units},
          {"source", r.source},
          {"note", r.note}};
}

Row row_from_fields(const json& j) {
  auto number = [](const json& v) { return v.is_number() ? v.get<double>() : kNaN; };
  Row r;
  r.quantity = j.value("quantity", "");
  r.measured = number(j.at("measured"));
  r.expected = number(j.at("expected"));
  r.tolerance = j.value("tolerance", 0.0);
  r.check = parse_check(j.at("check").get<std::string>());
  r.units = j.value("units", "");
  r.source = j.value("source", "");
  r.note = j.value("note", "");
  return r;
}

std::string to_string(Status s) {
  switch (s) {
    case Status::Pass:
      return "pass";
    case Status::Fail:
      return "fail";
    case Status::Skipped:
      return "skipped";
    case Status::Info:
      return "info";
  }
  return "?";
}

Status judge(const Row& r) {
  if (r.check == Check::Info) return Status::Info;
  if (!std::isfinite(r.measured) || !std::isfinite(r.expected)) return Status::Fail;
  const double d = std::abs(r.measured - r.expected);
  bool ok = false;
  switch (r.check) {
    case Check::Rel:
      ok = d <= r.tolerance * std::abs(r.expected);
      break;
    case Check::Abs:
      ok = d <= r.tolerance;
      break;
    case Check::AtLeast:
      ok = r.measured >= r.expected;
      break;
    case Check::AtMost:
      ok = r.measured <= r.expected;
      break;
    case Check::Info:
      break;
  }
  return ok ? Status::Pass : Status::Fail;
}

namespace {
Row make(std::string q, double m, double e, double tol, Check c, std::string units, std::string src) {
  Row r;
  r.quantity = std::move(q);
  r.measured = m;
  r.expected = e;
  r.tolerance = tol;
  r.check = c;
  r.units = std::move(units);
  r.source = std::move(src);
  r.status = judge(r);
  return r;
}
}  // namespace

Row rel_row(std::string q, double m, double e, double rtol, std::string u, std::string s) {
  return make(std::move(q), m, e, rtol, Check::Rel, std::move(u), std::move(s));
}
Row abs_row(std::string q, double m, double e, double atol, std::string u, std::string s) {
  return make(std::move(q), m, e, atol, Check::Abs, std::move(u), std::move(s));
}
Row min_row(std::string q, double m, double lo, std::string u, std::string s) {
  return make(std::move(q), m, lo, 0.0, Check::AtLeast, std::move(u), std::move(s));
}
Row max_row(std::string q, double m, double hi, std::string u, std::string s) {
  return make(std::move(q), m, hi, 0.0, Check::AtMost, std::move(u), std::move(s));
}
Row info_row(std::string q, double m, double ref, std::string u, std::string s) {
  return make(std::move(q), m, ref, 0.0, Check::Info, std::move(u), std::move(s));
}

Status case_status(const std::vector<Row>& rows, const std::string& error) {
  if (!error.empty()) return Status::Fail;
  bool judged = false;
  for (const auto& r : rows) {
    if (r.status == Status::Fail) return Status::Fail;
    if (r.status == Status::Pass) judged = true;
  }
  return judged ? Status::Pass : Status::Fail;
}

bool VerifyReport::ok() const {
  return std::none_of(cases.begin(), cases.end(),
                      [](const CaseResult& c) { return c.status == Status::Fail; });
}

std::size_t VerifyReport::count(Status s) const {
  return static_cast<std::size_t>(
      std::count_if(cases.begin(), cases.end(), [s](const CaseResult& c) { return c.status == s; }));
}

int exit_code(const VerifyReport& report) { return report.ok() ? 0 : 1; }

namespace {

std::string num(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "-" : (v > 0 ? "inf" : "-inf");
  if (v == 0.0) return "0";
  const double a = std::abs(v);
  if (a >= 1e-3 && a < 1e6) return fmt::format("{:.6g}", v);
  return fmt::format("{:.4e}", v);
}

std::string tol_text(const Row& r) {
  switch (r.check) {
    case Check::Rel:
      return "rel " + num(r.tolerance);
    case Check::Abs:
      return "abs " + num(r.tolerance);
    case Check::AtLeast:
      return ">= exp";
    case Check::AtMost:
      return "<= exp";
    case Check::Info:
      return "info";
  }
  return "";
}

std::string clip(const std::string& s, std::size_t n) {
  if (s.size() <= n) return s;
  return s.substr(0, n - 3) + "...";
}

}  // namespace

std::string format_row(const Row& r) {
  const std::string st = r.status == Status::Pass      ? "PASS"
                         : r.status == Status::Fail    ? "FAIL"
                         : r.status == Status::Skipped ? "SKIP"
                                                       : "info";
  const std::string units = r.units.empty() ? "" : " " + r.units;
  return fmt::format("  {:<4} {:<58} {:>13} {:>13} {:<12} {}", st, clip(r.quantity, 58),
                     num(r.measured) + units, num(r.expected), tol_text(r), r.source);
}

std::string summary_line(const VerifyReport& rep) {
  return fmt::format("verify {}: {} cases: {} passed, {} failed, {} skipped ({:.0f} s)", to_string(rep.level),
                     rep.cases.size(), rep.count(Status::Pass), rep.count(Status::Fail),
                     rep.count(Status::Skipped), rep.seconds);
}

std::string format_table(const VerifyReport& rep) {
  std::string out = fmt::format("  {:<4} {:<58} {:>13} {:>13} {:<12} {}\n", "", "quantity", "measured",
                                "expected", "tolerance", "source of the expected value");
  for (const auto& c : rep.cases) {
    const std::string st = c.status == Status::Pass   ? "passed"
                           : c.status == Status::Fail ? "FAILED"
                                                      : "skipped";
    out += fmt::format("{} [{}] {} ({:.1f} s)\n", c.id, st, c.title, c.seconds);
    if (!c.error.empty()) out += fmt::format("  ! {}\n", c.error);
    for (const auto& r : c.rows) out += format_row(r) + "\n";
  }
  return out + summary_line(rep) + "\n";
}

}  // namespace slosh::pipeline::verify
