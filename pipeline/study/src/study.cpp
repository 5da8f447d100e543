// Study files: TOML -> Study, presets, command-line overrides, validation.
#include "slosh/pipeline/study.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "settings.hpp"
#include "slosh/common/error.hpp"
#include "slosh/common/io.hpp"
#include "slosh/common/units.hpp"
#include "slosh/solver/config_fields.hpp"

namespace slosh::pipeline {
using detail::at;

namespace {

const std::set<std::string> kSections = {"study",    "tank",   "fills",   "motion",  "processing",
                                         "analytic", "solver", "periods", "outputs", "presets"};

SynthRecipe parse_synth(const toml::node& n, const std::string& where) {
  const auto* t = n.as_table();
  if (!t)
    throw InputError(where + ": expected a table, e.g. { magnitude = 6.0, distance_km = 10, seed = 1 }");
  SynthRecipe r;
  for (const auto& [k, v] : *t) detail::set_synth_field(r, std::string(k.str()), v, where);
  return r;
}

void parse_tanks(Study& s, const toml::node& n, const std::filesystem::path& file) {
  const auto* arr = n.as_array();
  if (!arr) throw InputError(at(file, n.source()) + ": 'tank' must be an array of tables ([[tank]])");
  for (const auto& item : *arr) {
    const auto* t = item.as_table();
    const std::string w0 = at(file, item.source());
    if (!t) throw InputError(w0 + ": [[tank]] entries must be tables");
    TankSpec ts;
    ts.line = item.source().begin.line;
    for (const auto& [k, v] : *t) {
      const std::string key(k.str());
      const std::string w = at(file, k.source()) + ": tank." + key;
      if (key == "name")
        ts.name = detail::as_string(v, w);
      else if (key == "label")
        ts.label = detail::as_string(v, w);
      else if (key == "spec") {
        ts.spec = detail::as_string(v, w);
        try {
          ts.tank = Tank::parse(ts.spec);
        } catch (const InputError& e) {
          throw InputError(w + ": " + e.what());
        }
      } else {
        throw InputError(
            fmt::format("{}: unknown key '{}' in [[tank]] (name, label, spec)", at(file, k.source()), key));
      }
    }
    if (ts.name.empty() || ts.spec.empty()) throw InputError(w0 + ": [[tank]] needs name and spec");
    if (ts.label.empty()) ts.label = ts.name;
    s.tanks.push_back(ts);
  }
}

void set_motion_field(MotionSpec& m, const std::string& key, const toml::node& v, const std::string& w) {
  if (key == "name")
    m.name = detail::as_string(v, w);
  else if (key == "label")
    m.label = detail::as_string(v, w);
  else if (key == "file")
    m.file = detail::as_string(v, w);
  else if (key == "units")
    m.units = detail::as_string(v, w);
  else if (key == "note")
    m.note = detail::as_string(v, w);
  else if (key == "synth")
    m.synth = parse_synth(v, w);
  else if (key == "fallback") {
    const auto* t = v.as_table();
    if (!t || !t->contains("synth") || t->size() != 1)
      throw InputError(w + ": expected fallback = { synth = { ... } }");
    m.fallback = parse_synth(*t->get("synth"), w + ".synth");
  } else {
    throw InputError(fmt::format(
        "{}: unknown key '{}' in [[motion]] (name, label, file, units, synth, fallback, note)", w, key));
  }
}

void parse_motions(Study& s, const toml::node& n, const std::filesystem::path& file) {
  const auto* arr = n.as_array();
  if (!arr) throw InputError(at(file, n.source()) + ": 'motion' must be an array of tables ([[motion]])");
  for (const auto& item : *arr) {
    const auto* t = item.as_table();
    if (!t) throw InputError(at(file, item.source()) + ": [[motion]] entries must be tables");
    MotionSpec m;
    m.line = item.source().begin.line;
    for (const auto& [k, v] : *t) {
      const std::string key(k.str());
      set_motion_field(m, key, v,
                       at(file, k.source()) + (key == "synth" || key == "fallback" ? ": motion." + key : ""));
    }
    if (m.label.empty()) m.label = m.name;
    s.motions.push_back(m);
  }
}

// A [section] of scalar settings: every key must be registered.
void parse_section(Study& s, const std::string& section, const toml::node& n,
                   const std::filesystem::path& file, const std::string& origin_prefix = "") {
  const auto* t = n.as_table();
  if (!t)
    throw InputError(fmt::format("{}: '{}' must be a table ([{}])", at(file, n.source()), section, section));
  for (const auto& [k, v] : *t) {
    const std::string key = section + "." + std::string(k.str());
    const auto* f = detail::find_field(key);
    if (!f)
      throw InputError(fmt::format("{}: unknown key '{}' in [{}{}]", at(file, k.source()), k.str(),
                                   origin_prefix, section));
    f->set(s, v, at(file, k.source()) + ": " + key);
    s.origins[key] = at(file, k.source());
    if (!origin_prefix.empty())
      s.applied.push_back(
          fmt::format("{} = {} ({}, [{}{}])", key, f->get(s), at(file, k.source()), origin_prefix, section));
  }
}

void parse_file_presets(Study& s, const toml::table& presets, const std::filesystem::path& file,
                        const std::string& wanted) {
  for (const auto& [name, node] : presets) {
    const auto* t = node.as_table();
    if (!t)
      throw InputError(at(file, name.source()) + ": [presets." + std::string(name.str()) +
                       "] must be a table");
    for (const auto& [sec, sub] : *t) {
      const std::string section(sec.str());
      if (section == "notes") {
        s.preset_notes[std::string(name.str())] = detail::as_string(sub, at(file, sec.source()) + ": notes");
        continue;
      }
      if (!kSections.count(section) || section == "tank" || section == "motion" || section == "presets")
        throw InputError(
            fmt::format("{}: unknown key '{}' in [presets.{}]", at(file, sec.source()), section, name.str()));
      Study scratch = s;  // every preset is checked, only the wanted one is applied
      parse_section(name.str() == wanted ? s : scratch, section, sub, file,
                    "presets." + std::string(name.str()) + ".");
    }
  }
}

/// The built-in preset, then the file's [presets.NAME] on top. A preset given on the command line
/// overrides the file's values; the default preset only fills in what the file leaves unset.
void apply_presets(Study& s, const toml::table* file_presets, const std::filesystem::path& file,
                   const StudyOptions& options) {
  const bool explicit_preset = options.preset.has_value();
  bool known = false;
  for (const auto& p : builtin_presets()) {
    if (p.name != s.preset) continue;
    known = true;
    for (const auto& [key, value] : p.settings) {
      const auto it = s.origins.find(key);
      if (!explicit_preset && it != s.origins.end()) {
        s.applied.push_back(
            fmt::format("{} = {} ({}; kept over preset {}'s {}: give --preset {} to apply it)", key,
                        detail::find_field(key)->get(s), it->second, p.name, value, p.name));
        continue;
      }
      apply_override(s, key + "=" + value, "preset " + p.name);
    }
  }
  if (file_presets) {
    if (file_presets->contains(s.preset)) known = true;
    parse_file_presets(s, *file_presets, file, s.preset);
  }
  if (!known) {
    std::string names;
    for (const auto& p : builtin_presets()) names += (names.empty() ? "" : ", ") + p.name;
    if (file_presets)
      for (const auto& [name, node] : *file_presets) names += ", " + std::string(name.str());
    throw InputError(fmt::format("unknown preset '{}' (known: {})", s.preset, names));
  }
}

/// The settings of solver.formulation that no layer (file, preset, --set) gave explicitly.
void apply_formulation(Study& s) {
  auto& c = s.solver.config;
  const auto given = [&](std::string_view f) { return s.origins.count("solver." + std::string(f)) > 0; };
  for (const auto& a : solver::apply_formulation(c, given))
    s.applied.push_back(fmt::format("solver.{} = {} (formulation {})", a.field, a.value, c.formulation));
}

}  // namespace

Study parse_study_text(const std::string& text, const std::filesystem::path& file,
                       const StudyOptions& options) {
  toml::table root;
  try {
    root = toml::parse(text, file.string());
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}: {}", at(file, e.source()), e.description()));
  }
  Study s;
  s.file = file;
  s.preset = options.preset.value_or(kDefaultPreset);
  const toml::table* file_presets = nullptr;
  for (const auto& [k, v] : root) {
    const std::string key(k.str());
    if (!kSections.count(key))
      throw InputError(
          fmt::format("{}: unknown key '{}' at top level (sections: study, tank, fills, motion, processing, "
                      "analytic, solver, periods, outputs, presets)",
                      at(file, k.source()), key));
    if (key == "tank")
      parse_tanks(s, v, file);
    else if (key == "motion")
      parse_motions(s, v, file);
    else if (key == "presets") {
      file_presets = v.as_table();
      if (!file_presets) throw InputError(at(file, k.source()) + ": 'presets' must be a table");
    } else {
      parse_section(s, key, v, file);
    }
  }
  // The file as written must be valid on its own: a value a preset replaces is still checked.
  s.validate();
  apply_presets(s, file_presets, file, options);
  for (const auto& o : options.overrides) apply_override(s, o, "--set");
  apply_formulation(s);
  s.validate();
  return s;
}

Study parse_study(const std::filesystem::path& file, const StudyOptions& options) {
  // A study file is a few kB; 16 MiB bounds what a wrong path (a log, a record) can make us read.
  return parse_study_text(read_text_file(file, 16u << 20), file, options);
}

void apply_override(Study& s, const std::string& assignment, const std::string& origin) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(fmt::format("{}: '{}' is not KEY=VALUE (e.g. solver.dx=0.1)", origin, assignment));
  auto trim = [](std::string x) {
    while (!x.empty() && std::isspace(static_cast<unsigned char>(x.back()))) x.pop_back();
    while (!x.empty() && std::isspace(static_cast<unsigned char>(x.front()))) x.erase(x.begin());
    return x;
  };
  const std::string key = trim(assignment.substr(0, eq));
  const std::string value = trim(assignment.substr(eq + 1));
  // The value is TOML ("0.1", "[2.0, 2.85]", "true", "\"x\""); a bare word is taken as a string.
  toml::table holder;
  try {
    holder = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    try {
      (void)nlohmann::json(value).dump();  // nlohmann checks the UTF-8 a TOML file would have had to be
    } catch (const nlohmann::json::exception&) {
      throw InputError(fmt::format("{}: {}: the value is not valid UTF-8 text", origin, key));
    }
    holder = toml::table{{"v", value}};
  }
  const toml::node& node = *holder.get("v");
  const std::string where = fmt::format("{}: {}", origin, key);
  if (key.rfind("motion.", 0) == 0) {
    const auto dot = key.find('.', 7);
    if (dot == std::string::npos) throw InputError(where + ": expected motion.NAME.FIELD");
    const std::string name = key.substr(7, dot - 7), rest = key.substr(dot + 1);
    auto it =
        std::find_if(s.motions.begin(), s.motions.end(), [&](const MotionSpec& m) { return m.name == name; });
    if (it == s.motions.end()) throw InputError(where + ": no motion named '" + name + "'");
    if (rest.rfind("synth.", 0) == 0) {
      if (!it->synth) it->synth = SynthRecipe{};
      detail::set_synth_field(*it->synth, rest.substr(6), node, where);
    } else if (rest.rfind("fallback.synth.", 0) == 0) {
      if (!it->fallback) it->fallback = SynthRecipe{};
      detail::set_synth_field(*it->fallback, rest.substr(15), node, where);
    } else {
      set_motion_field(*it, rest, node, where);
    }
  } else if (key.rfind("tank.", 0) == 0 && key.size() > 10 && key.substr(key.size() - 5) == ".spec") {
    const std::string name = key.substr(5, key.size() - 10);
    auto it = std::find_if(s.tanks.begin(), s.tanks.end(), [&](const TankSpec& t) { return t.name == name; });
    if (it == s.tanks.end()) throw InputError(where + ": no tank named '" + name + "'");
    it->spec = detail::as_string(node, where);
    try {
      it->tank = Tank::parse(it->spec);
    } catch (const InputError& e) {
      throw InputError(where + ": " + e.what());
    }
  } else {
    const auto* f = detail::find_field(key);
    if (!f)
      throw InputError(fmt::format(
          "{}: unknown setting '{}' (keys: study.*, fills.cases, fills.periods, processing.*, analytic.*, "
          "solver.*, periods.*, outputs.plots, motion.NAME.*, tank.NAME.spec; see data/studies/paper.toml)",
          origin, key));
    const std::string before = f->get(s);
    f->set(s, node, where);
    const auto it = s.origins.find(key);
    const std::string was =
        f->get(s) == before
            ? "unchanged"
            : fmt::format("was {}{}", before, it == s.origins.end() ? " (default)" : ", " + it->second);
    s.origins[key] = origin;
    s.applied.push_back(fmt::format("{} = {} ({}; {})", key, f->get(s), origin, was));
    return;
  }
  s.origins[key] = origin;
  s.applied.push_back(fmt::format("{} = {} ({})", key, value, origin));
}

std::vector<std::pair<std::string, std::string>> list_settings(const Study& s) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& f : detail::fields()) out.emplace_back(f.key, f.get(s));
  return out;
}

}  // namespace slosh::pipeline
