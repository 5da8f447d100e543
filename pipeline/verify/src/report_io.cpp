// verify.json (schema in verify.hpp) and the self-contained verify.html.
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "internal.hpp"
#include "slosh/common/error.hpp"
#include "slosh/common/io.hpp"
#include "slosh/pipeline/html.hpp"
#include "slosh/pipeline/verify.hpp"

namespace slosh::pipeline::verify {

using html::base64;
using html::html_escape;

namespace {

Status parse_status(const std::string& s) {
  for (Status x : {Status::Pass, Status::Fail, Status::Skipped, Status::Info})
    if (to_string(x) == s) return x;
  if (s == "passed") return Status::Pass;
  if (s == "failed") return Status::Fail;
  throw InputError(fmt::format("verify.json: unknown status '{}'", s));
}

std::string case_status_text(Status s) {
  return s == Status::Pass ? "passed" : s == Status::Fail ? "failed" : "skipped";
}

json row_json(const Row& r) {
  json j = row_fields(r);
  j["case"] = r.case_id;
  j["status"] = to_string(r.status);
  return j;
}

}  // namespace

json to_json(const VerifyReport& rep) {
  json cases = json::array(), rows = json::array();
  std::size_t n[4] = {0, 0, 0, 0};
  for (const auto& c : rep.cases) {
    cases.push_back({{"id", c.id},
                     {"group", c.group},
                     {"title", c.title},
                     {"status", case_status_text(c.status)},
                     {"error", c.error},
                     {"seconds", c.seconds},
                     {"plot", c.plot},
                     {"settings", c.settings},
                     {"notes", c.notes}});
    for (const auto& r : c.rows) {
      rows.push_back(row_json(r));
      ++n[static_cast<int>(r.status)];
    }
  }
  json summary = {{"cases", rep.cases.size()},
                  {"passed", rep.count(Status::Pass)},
                  {"failed", rep.count(Status::Fail)},
                  {"skipped", rep.count(Status::Skipped)},
                  {"rows", rows.size()},
                  {"rows_passed", n[static_cast<int>(Status::Pass)]},
                  {"rows_failed", n[static_cast<int>(Status::Fail)]},
                  {"rows_skipped", n[static_cast<int>(Status::Skipped)]},
                  {"rows_info", n[static_cast<int>(Status::Info)]}};
  return {{"schema", "slosh-verify/1"},
          {"slosh_version", SLOSH_VERSION},
          {"created", rep.created},
          {"level", to_string(rep.level)},
          {"only", rep.only},
          {"threads", rep.threads},
          {"seconds", rep.seconds},
          {"shared_dir", rep.shared_dir.string()},
          {"shared_present", rep.shared_present},
          {"ok", rep.ok()},
          {"summary", summary},
          {"cases", cases},
          {"rows", rows}};
}

VerifyReport report_from_json(const json& j) {
  if (!j.is_object() || j.value("schema", "") != "slosh-verify/1")
    throw InputError("verify.json: not a slosh-verify/1 document");
  VerifyReport rep;
  rep.level = parse_level(j.at("level").get<std::string>());
  rep.only = j.value("only", "");
  rep.created = j.value("created", "");
  rep.threads = j.value("threads", 0);
  rep.seconds = j.value("seconds", 0.0);
  rep.shared_dir = j.value("shared_dir", "");
  rep.shared_present = j.value("shared_present", false);
  std::map<std::string, std::size_t> index;
  for (const auto& c : j.at("cases")) {
    CaseResult cr;
    cr.id = c.at("id").get<std::string>();
    cr.group = c.value("group", "");
    cr.title = c.value("title", "");
    cr.status = parse_status(c.at("status").get<std::string>());
    cr.error = c.value("error", "");
    cr.seconds = c.value("seconds", 0.0);
    cr.plot = c.value("plot", "");
    cr.settings = c.value("settings", json::object());
    cr.notes = c.value("notes", std::vector<std::string>{});
    index[cr.id] = rep.cases.size();
    rep.cases.push_back(std::move(cr));
  }
  for (const auto& r : j.at("rows")) {
    Row row = row_from_fields(r);
    row.case_id = r.at("case").get<std::string>();
    row.status = parse_status(r.at("status").get<std::string>());
    const auto it = index.find(row.case_id);
    if (it == index.end())
      throw InputError(fmt::format("verify.json: row of unknown case '{}'", row.case_id));
    rep.cases[it->second].rows.push_back(std::move(row));
  }
  return rep;
}

namespace {

std::string cell(double v) {
  if (!std::isfinite(v)) return "&ndash;";
  return fmt::format("{:.6g}", v);
}

std::string rows_table(const std::vector<Row>& rows, bool with_case) {
  std::string o = "<table><tr>";
  if (with_case) o += "<th>case</th>";
  o += "<th>quantity</th><th>measured</th><th>expected</th><th>check</th><th>tolerance</th><th>units</th>"
       "<th>source</th><th>status</th></tr>\n";
  for (const auto& r : rows) {
    o += fmt::format("<tr class=\"{}\">", to_string(r.status));
    if (with_case) o += fmt::format("<td><a href=\"#{0}\">{0}</a></td>", html_escape(r.case_id));
    o += fmt::format(
        "<td>{}{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
        html_escape(r.quantity), r.note.empty() ? "" : "<br><small>" + html_escape(r.note) + "</small>",
        cell(r.measured), cell(r.expected), to_string(r.check),
        r.check == Check::Rel || r.check == Check::Abs ? cell(r.tolerance) : "", html_escape(r.units),
        html_escape(r.source), to_string(r.status));
  }
  return o + "</table>\n";
}

}  // namespace

std::string to_html(const VerifyReport& rep, const std::filesystem::path& out_dir) {
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>slosh verify " << to_string(rep.level)
    << "</"
       "title>\n<style>body{font-family:sans-serif;margin:2em;max-width:1400px}table{border-collapse:"
       "collapse;"
       "margin:0.5em 0}td,th{border:1px solid #ccc;padding:2px 6px;font-size:90%;vertical-align:top}"
       "tr.pass td:last-child{background:#cfc}tr.fail td:last-child{background:#f99}tr.skipped td:last-child{"
       "background:#ddd}tr.info td:last-child{background:#eef}img{max-width:100%}h2{margin-top:2em}"
       ".passed{color:#070}.failed{color:#b00}.skipped{color:#666}</style></head><body>\n";
  o << "<h1>slosh verify: level " << to_string(rep.level) << "</h1>\n<p>" << html_escape(summary_line(rep))
    << "<br>created " << html_escape(rep.created) << ", slosh " << SLOSH_VERSION << ", threads "
    << rep.threads << ", shared data " << html_escape(rep.shared_dir.string())
    << (rep.shared_present ? "" : " (absent: its cases are skipped)")
    << (rep.only.empty() ? "" : ", only " + html_escape(rep.only)) << "</p>\n";
  o << "<h2>Cases</h2><table><tr><th>case</th><th>title</th><th>status</th><th>seconds</th><th>error</th></"
       "tr>\n";
  for (const auto& c : rep.cases)
    o << fmt::format(
        "<tr><td><a href=\"#{0}\">{0}</a></td><td>{1}</td><td class=\"{2}\">{2}</td><td>{3:.1f}</td>"
        "<td>{4}</td></tr>\n",
        html_escape(c.id), html_escape(c.title), case_status_text(c.status), c.seconds, html_escape(c.error));
  o << "</table>\n";
  for (const auto& c : rep.cases) {
    o << fmt::format("<h2 id=\"{0}\">{0}: {1} <span class=\"{2}\">({2})</span></h2>\n", html_escape(c.id),
                     html_escape(c.title), case_status_text(c.status));
    if (!c.error.empty()) o << "<p><b>" << html_escape(c.error) << "</b></p>\n";
    if (!c.rows.empty()) o << rows_table(c.rows, false);
    for (const auto& n : c.notes) o << "<p>" << html_escape(n) << "</p>\n";
    if (!c.settings.empty())
      o << "<details><summary>settings</summary><pre>" << html_escape(c.settings.dump(1))
        << "</pre></details>\n";
    if (!c.plot.empty() && std::filesystem::exists(out_dir / c.plot)) {
      o << "<p><img alt=\"" << html_escape(c.id) << "\" src=\"data:image/png;base64,"
        << base64(read_text_file(out_dir / c.plot)) << "\"></p>\n";
    } else if (c.status != Status::Skipped) {
      o << "<p><i>no plot</i></p>\n";
    }
  }
  o << "</body></html>\n";
  return o.str();
}

}  // namespace slosh::pipeline::verify
