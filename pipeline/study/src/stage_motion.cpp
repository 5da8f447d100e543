// Stages motion/NAME (read or synthesize, process, scale, write OUT/motions/NAME.csv) and spectrum/NAME
// (response spectra at the study damping, OUT/spectra/NAME.csv).
#include <cmath>

#include <fmt/format.h>

#include "slosh/common/error.hpp"
#include "slosh/common/io.hpp"
#include "slosh/common/parallel.hpp"
#include "slosh/common/units.hpp"
#include "slosh/spectra/metrics.hpp"
#include "slosh/spectra/processing.hpp"
#include "slosh/spectra/record.hpp"
#include "slosh/spectra/spectrum.hpp"
#include "slosh/spectra/spectrum_io.hpp"
#include "slosh/spectra/synth.hpp"
#include "stages.hpp"

namespace slosh::pipeline::detail {
namespace fs = std::filesystem;

namespace {

spectra::SynthParams to_params(const SynthRecipe& r) {
  spectra::SynthParams p;
  p.magnitude = r.magnitude;
  p.distance_km = r.distance_km;
  p.stress_drop_bar = r.stress_drop_bar;
  p.kappa = r.kappa_s;
  p.seed = r.seed;
  p.dt = r.dt;
  p.duration = r.duration;
  return p;
}

/// The record file of a motion: beside the study file, then in each --records dir; "" if not found.
fs::path find_record(const MotionSpec& m, const StageEnv& env) {
  std::vector<fs::path> tries;
  if (fs::path(m.file).is_absolute()) tries.push_back(m.file);
  if (!env.study.file.empty()) tries.push_back(env.study.file.parent_path() / m.file);
  for (const auto& d : env.records_dirs) tries.push_back(d / m.file);
  for (const auto& p : tries) {
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return fs::absolute(p);
  }
  return {};
}

std::string file_hash(const fs::path& p) { return fnv1a64_hex(read_text_file(p)); }

json process_motion(Context& c, const MotionSpec& m, const ProcessingSettings& ps, const json& in) {
  TimeSeries a;
  std::string source;
  const bool synthetic = in.at("synthetic").get<bool>();
  std::optional<SynthRecipe> recipe;
  double original_pga = 0.0;
  if (synthetic) {
    recipe = in.at("fallback").get<bool>() ? *m.fallback : *m.synth;
    if (in.at("fallback").get<bool>())
      c.warn(
          fmt::format("motion '{}': record file '{}' not found (beside the study file or in any --records "
                      "dir): using the SYNTHETIC FALLBACK {}",
                      m.name, m.file, recipe->describe()));
    a = spectra::synthesize(to_params(*recipe));
    source = recipe->describe();
  } else {
    spectra::ReadOptions ro;
    if (!m.units.empty()) ro.units = parse_accel_unit(m.units);
    const auto rec = spectra::read_record(in.at("path").get<std::string>(), ro);
    a = rec.accel;
    source = in.at("path").get<std::string>();
  }
  original_pga = a.peak_abs();
  spectra::remove_baseline(a, spectra::parse_baseline(ps.baseline));
  if (ps.filter_low_hz > 0 || ps.filter_high_hz > 0) {
    spectra::ButterworthOptions bo;
    bo.order = ps.filter_order;
    bo.f_low = ps.filter_low_hz;
    bo.f_high = ps.filter_high_hz;
    bo.validate(a.dt);
    spectra::butterworth(a, bo);
  }
  double factor = 1.0;
  if (ps.scale_pga != "none") factor = spectra::scale_to_pga(a, parse_acceleration(ps.scale_pga));
  const double t5 = spectra::arias_time(a, 0.05), t95 = spectra::arias_time(a, 0.95);
  spectra::MotionFileMeta meta;
  meta.source = synthetic ? "synthetic" : source;
  meta.synthetic = synthetic;
  if (recipe) meta = spectra::synth_meta(to_params(*recipe));
  meta.params.emplace_back("label", m.label);
  meta.params.emplace_back("baseline", ps.baseline);
  meta.params.emplace_back("scale_pga", ps.scale_pga);
  meta.params.emplace_back("scale_factor", fmt::format("{:.9g}", factor));
  if (in.at("fallback").get<bool>())
    meta.comments.push_back("SYNTHETIC FALLBACK: record file " + m.file + " was not found");
  const std::string rel = "motions/" + m.name + ".csv";
  spectra::write_motion_csv(c.path(rel), a, meta);
  return {{"files", {rel}},
          {"label", m.label},
          {"source", source},
          {"synthetic", synthetic},
          {"fallback", in.at("fallback")},
          {"recipe", recipe ? recipe->to_json() : json()},
          {"describe", synthetic ? recipe->describe() : "record " + fs::path(source).filename().string()},
          {"original_pga_m_s2", original_pga},
          {"scale_factor", factor},
          {"pga_m_s2", a.peak_abs()},
          {"dt", a.dt},
          {"npts", a.size()},
          {"duration", a.duration()},
          {"arias_t5", t5},
          {"arias_t95", t95},
          {"window_auto_start", std::max(0.0, std::floor((t5 - 1.0) / a.dt) * a.dt)}};
}

json run_spectrum(Context& c, const std::string& name, const ProcessingSettings& ps) {
  const auto& up = c.upstream("motion/" + name);
  const auto rec = spectra::read_record(c.out_dir() / up["files"][0].get<std::string>());
  spectra::SpectrumOptions so;
  so.periods = spectra::parse_periods(ps.spectrum_periods);
  so.dampings = {ps.spectrum_damping};
  so.validate();
  const auto pts =
      slosh::with_threads(c.threads(), [&] { return spectra::response_spectrum(rec.accel, so); });
  spectra::SpectrumCsvMeta meta;
  meta.record = up["source"].get<std::string>();
  meta.format = "slosh motion (processed)";
  meta.units = "m/s2";
  meta.scale = fmt::format("pga {} (factor {:.6g})", ps.scale_pga, up["scale_factor"].get<double>());
  meta.mode = "Nigam-Jennings, linear sub-steps";
  meta.synthetic = up["synthetic"].get<bool>();
  const std::string rel = "spectra/" + name + ".csv";
  spectra::write_spectrum_csv(c.path(rel), pts, {}, meta);
  // SA and SD nearest 2 s: the sloshing period of the study's tanks (paper: severity order at ~2 s).
  double best = 1e9, sa2 = 0, sd2 = 0, t2 = 0;
  for (const auto& p : pts)
    if (std::abs(p.period - 2.0) < best)
      best = std::abs(p.period - 2.0), sa2 = p.sa, sd2 = p.sd, t2 = p.period;
  return {{"files", {rel}}, {"period_near_2s", t2}, {"sa_near_2s_m_s2", sa2}, {"sd_near_2s_m", sd2}};
}

}  // namespace

void add_motion_tasks(TaskGraph& g, const StageEnv& env) {
  for (const auto& m : env.study.motions) {
    json in = {{"motion", {{"name", m.name}, {"label", m.label}, {"units", m.units}}},
               {"processing",
                {{"scale_pga", env.study.processing.scale_pga},
                 {"baseline", env.study.processing.baseline},
                 {"filter",
                  {env.study.processing.filter_low_hz, env.study.processing.filter_high_hz,
                   env.study.processing.filter_order}}}}};
    bool synthetic = m.synth.has_value(), fallback = false;
    if (!m.file.empty()) {
      const fs::path p = find_record(m, env);
      if (p.empty()) {
        if (!m.fallback) {
          std::string dirs = env.study.file.empty() ? "" : env.study.file.parent_path().string();
          for (const auto& d : env.records_dirs) dirs += ", " + d.string();
          throw InputError(
              fmt::format("motion '{}': record file '{}' not found in: {} (add --records DIR, or give "
                          "the motion a fallback = {{ synth = {{...}} }})",
                          m.name, m.file, dirs));
        }
        synthetic = fallback = true;
        in["synth"] = m.fallback->to_json();
      } else {
        in["path"] = p.string();
        in["file_fnv1a64"] = file_hash(p);
      }
    } else {
      in["synth"] = m.synth->to_json();
    }
    in["synthetic"] = synthetic;
    in["fallback"] = fallback;
    const MotionSpec spec = m;
    const ProcessingSettings ps = env.study.processing;
    g.add({.id = "motion/" + m.name,
           .kind = "motion",
           .inputs = in,
           .version = "1",
           .run = [spec, ps](Context& c) { return process_motion(c, spec, ps, c.inputs()); }});
    g.add({.id = "spectrum/" + m.name,
           .kind = "spectrum",
           .deps = {"motion/" + m.name},
           .inputs = {{"periods", ps.spectrum_periods}, {"damping", ps.spectrum_damping}},
           .version = "1",
           .run = [name = m.name, ps](Context& c) { return run_spectrum(c, name, ps); }});
  }
}

namespace {

/// The motion as the motion stage would start from it (before processing, which keeps dt and length).
TimeSeries preflight_series(const MotionSpec& m, const StageEnv& env, const std::string& w) {
  const fs::path p = m.file.empty() ? fs::path() : find_record(m, env);
  try {
    if (p.empty()) return spectra::synthesize(to_params(m.synth ? *m.synth : *m.fallback));
    spectra::ReadOptions ro;
    if (!m.units.empty()) ro.units = parse_accel_unit(m.units);
    return spectra::read_record(p, ro).accel;
  } catch (const InputError& e) {
    throw InputError(
        fmt::format("{}: {}{}", w, p.empty() ? (m.synth ? "synth: " : "fallback.synth: ") : "", e.what()));
  }
}

}  // namespace

void preflight_motions(const StageEnv& env) {
  const Study& st = env.study;
  const ProcessingSettings& ps = st.processing;
  for (const auto& m : st.motions) {
    const std::string w = fmt::format("{}:{}: [[motion]] '{}'", st.file.filename().string(), m.line, m.name);
    const TimeSeries a = preflight_series(m, env, w);
    if (ps.scale_pga != "none" && !(a.peak_abs() > 0.0))
      throw InputError(fmt::format("{}: the record is all zeros; {} cannot scale it", w,
                                   st.at_key("processing.scale_pga")));
    if (ps.filter_low_hz > 0 || ps.filter_high_hz > 0) {
      spectra::ButterworthOptions bo;
      bo.order = ps.filter_order;
      bo.f_low = ps.filter_low_hz;
      bo.f_high = ps.filter_high_hz;
      try {
        bo.validate(a.dt);
      } catch (const InputError& e) {
        throw InputError(fmt::format("{}: {} (motion '{}', dt = {} s)", st.at_key("processing.filter_low_hz"),
                                     e.what(), m.name, a.dt));
      }
    }
    spectra::SpectrumOptions so;
    so.periods = spectra::parse_periods(ps.spectrum_periods);
    so.dampings = {ps.spectrum_damping};
    so.validate(a, fmt::format("{} = \"{}\" for motion '{}'", st.at_key("processing.spectrum_periods"),
                               ps.spectrum_periods, m.name));
    if (st.solver.window_start != "auto" && !(std::stod(st.solver.window_start) < a.duration()))
      throw InputError(fmt::format("{}: {} s is past the end of motion '{}' ({} s long)",
                                   st.at_key("solver.window_start"), st.solver.window_start, m.name,
                                   a.duration()));
  }
}

}  // namespace slosh::pipeline::detail
