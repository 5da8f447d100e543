// Subcommands of slosh::spectra: spectrum, fas, record info, motion synth.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "slosh/common/gnuplot.hpp"
#include "slosh/common/io.hpp"
#include "slosh/spectra/fas.hpp"
#include "slosh/spectra/metrics.hpp"
#include "slosh/spectra/processing.hpp"
#include "slosh/spectra/record.hpp"
#include "slosh/spectra/spectrum_io.hpp"
#include "slosh/spectra/synth.hpp"

namespace slosh::app {

namespace {

namespace sp = slosh::spectra;

/// --units / --dt shared by every command that reads a record.
struct RecordArgs {
  std::string units;
  double dt = 0.0;
  CLI::Option* dt_option = nullptr;
  void add(CLI::App* c) {
    c->add_option("--units", units, "units of the file's values when the header has none (g, m/s2, cm/s2)");
    dt_option = c->add_option("--dt", dt, "sample interval in s (needed for one-column files)");
  }
  sp::ReadOptions options() const {
    sp::ReadOptions o;
    if (!units.empty()) {
      try {
        o.units = parse_accel_unit(units);
      } catch (const InputError& e) {
        throw InputError(fmt::format("--units {}: {}", units, e.what()));
      }
    }
    if (dt_option->count() > 0) o.dt = dt;  // checked by the reader: --dt 0 is an error, not "absent"
    return o;
  }
};

/// The file behind a --periods @FILE, as an input path.
std::string periods_file(const std::string& spec) {
  return !spec.empty() && spec[0] == '@' ? spec.substr(1) : "";
}

std::string units_note(const sp::Record& r) {
  return fmt::format("{} ({}), converted to m/s2", to_string(r.file_units),
                     r.units_from_header ? "from the header" : "from --units");
}

struct SpectrumArgs {
  RecordArgs rec;
  std::string record, rotd, damping = "0.05", periods, scale_pga, mode = "linear-substep", method = "nj", out,
                            plot;
};

void run_spectrum(const SpectrumArgs& a) {
  check_output_files({{"RECORD", a.record}, {"--rotd", a.rotd}, {"--periods", periods_file(a.periods)}},
                     {{"--out", a.out}, {"--plot", a.plot}});
  const double pga = a.scale_pga.empty() ? 0.0 : target_pga(a.scale_pga);
  sp::SpectrumOptions so;
  so.dampings = sp::parse_dampings(a.damping);
  so.periods = a.periods.empty() ? sp::default_periods() : sp::parse_periods(a.periods);
  so.short_period = sp::parse_short_period_mode(a.mode);
  so.method = sp::parse_spectrum_method(a.method);
  auto r1 = sp::read_record(a.record, a.rec.options());
  so.validate(r1.accel, fmt::format("--periods {} for {}",
                                    a.periods.empty() ? "0.01:20:100 (the default)" : a.periods, a.record));
  sp::SpectrumCsvMeta meta;
  meta.record = a.record;
  meta.format = to_string(r1.format);
  meta.units = units_note(r1);
  meta.mode = fmt::format("short-period {}, method {}", to_string(so.short_period), to_string(so.method));
  meta.synthetic = r1.synthetic;
  std::optional<sp::Record> r2;
  double factor = 1.0;
  if (!a.scale_pga.empty()) {
    if (!(r1.accel.peak_abs() > 0.0))
      throw InputError(where(a.record, 0, "the record is all zeros; --scale-pga cannot scale it"));
    factor = sp::scale_to_pga(r1.accel, pga);
    meta.scale = fmt::format("PGA scaled to {} (factor {:.6g}{})", a.scale_pga, factor,
                             a.rotd.empty() ? "" : ", both components");
  }
  if (!a.rotd.empty()) {
    r2 = sp::read_record(a.rotd, a.rec.options());
    for (double& v : r2->accel.values) v *= factor;
    meta.record += " + " + a.rotd + " (RotD)";
  }
  const auto pts = sp::response_spectrum(r1.accel, so);
  std::vector<sp::RotDPoint> rd;
  if (r2) rd = sp::rotd_spectrum(r1.accel, r2->accel, so);
  if (a.out.empty())
    std::cout << sp::spectrum_csv(pts, rd, meta);
  else
    sp::write_spectrum_csv(a.out, pts, rd, meta);
  if (!a.plot.empty()) {
    std::string title = std::filesystem::path(a.record).filename().string();
    if (!meta.scale.empty()) title += ", " + meta.scale;
    if (r1.synthetic) title += " (synthetic)";
    sp::plot_spectrum_png(a.plot, pts, title);
  }
}

void add_spectrum(CLI::App& app) {
  auto a = std::make_shared<SpectrumArgs>();
  auto* c = app.add_subcommand("spectrum", "elastic response spectra (SD, SV, SA, PSV, PSA) of a record");
  c->footer(
      "Example:\n  slosh spectrum kobe.AT2 --damping 0.005,0.05 --scale-pga 0.6g --out k.csv --plot k.png\n"
      "  slosh spectrum h1.AT2 --rotd h2.AT2 --periods 0.01:10:50\n"
      "Output CSV (stdout without --out): '#' metadata lines, then\n"
      "  damping,period_s,sd_m,sv_m_s,sa_m_s2,psv_m_s,psa_m_s2,psa_g[,rotd50_psa_g,rotd100_psa_g]\n"
      "SA is the peak absolute acceleration, PSA = w^2 SD. Default periods: 0.01:20:100 (log).");
  c->add_option("RECORD", a->record, "record file (PEER AT2, SMC, ESM, two-column, one-column)")->required();
  c->add_option("--rotd", a->rotd, "second horizontal component: adds RotD50/RotD100 of PSA");
  c->add_option("--damping", a->damping, "damping ratios, comma list (default 0.05)");
  c->add_option("--periods", a->periods, "periods: 'a,b,c', 'start:stop:count' (log) or '@file'");
  c->add_option("--scale-pga", a->scale_pga, "scale the record to this PGA first (0.6g, 5.886, 300gal)");
  c->add_option("--short-period", a->mode, "none | linear-substep (default, PEER) | fft-resample");
  c->add_option("--method", a->method, "nj (default) | fft (zero-padded frequency-domain cross-check)");
  a->rec.add(c);
  c->add_option("--out", a->out, "CSV file to write (atomically); default stdout");
  c->add_option("--plot", a->plot, "PNG file: SA and SD against period (gnuplot)");
  c->callback([a] { run_spectrum(*a); });
}

struct FasArgs {
  RecordArgs rec;
  std::string record, out, plot;
  double smooth = 0.0;
};

void run_fas(const FasArgs& a) {
  check_output_files({{"RECORD", a.record}}, {{"--out", a.out}, {"--plot", a.plot}});
  if (!(a.smooth >= 0.0) || !std::isfinite(a.smooth))
    throw InputError(
        fmt::format("--smooth {}: the Konno-Ohmachi bandwidth must be >= 0 (0 = none)", a.smooth));
  const auto r = sp::read_record(a.record, a.rec.options());
  const auto s = sp::fourier_amplitude(r.accel);
  std::vector<double> sm;
  if (a.smooth > 0) sm = sp::konno_ohmachi(s.freq, s.amp, a.smooth, s.freq);
  std::string text = fmt::format(
      "# slosh Fourier amplitude spectrum |dt * DFT(a)|, a in m/s2 -> amplitude in m/s\n"
      "# record: {}\n# format: {}\n# units: {}\n# smoothing: {}\n",
      a.record, to_string(r.format), units_note(r),
      a.smooth > 0 ? fmt::format("Konno-Ohmachi b = {}", a.smooth) : std::string("none"));
  text += a.smooth > 0 ? "freq_hz,fas_m_s,fas_smoothed_m_s\n" : "freq_hz,fas_m_s\n";
  for (std::size_t k = 0; k < s.freq.size(); ++k)
    text += a.smooth > 0 ? fmt::format("{:.8g},{:.8g},{:.8g}\n", s.freq[k], s.amp[k], sm[k])
                         : fmt::format("{:.8g},{:.8g}\n", s.freq[k], s.amp[k]);
  if (a.out.empty())
    std::cout << text;
  else
    write_text_atomic(a.out, text);
  if (!a.plot.empty()) {
    plot::Figure fig;
    fig.title = std::filesystem::path(a.record).filename().string();
    plot::Panel p{"Fourier amplitude spectrum", "Frequency f (Hz)", "FAS (m/s)", true, true, {}};
    p.series.push_back({"FAS", s.freq, s.amp, "lines"});
    if (a.smooth > 0)
      p.series.push_back({fmt::format("Konno-Ohmachi b = {}", a.smooth), s.freq, sm, "lines"});
    fig.panels = {p};
    plot::write_png(fig, a.plot);
  }
}

void add_fas(CLI::App& app) {
  auto a = std::make_shared<FasArgs>();
  auto* c =
      app.add_subcommand("fas", "Fourier amplitude spectrum of a record (optionally Konno-Ohmachi smoothed)");
  c->footer("Example:\n  slosh fas kobe.AT2 --smooth 40 --out kobe_fas.csv --plot kobe_fas.png");
  c->add_option("RECORD", a->record, "record file")->required();
  c->add_option("--smooth", a->smooth, "Konno-Ohmachi bandwidth b (typical 40); default no smoothing");
  a->rec.add(c);
  c->add_option("--out", a->out, "CSV file (atomic); default stdout");
  c->add_option("--plot", a->plot, "PNG file (gnuplot)");
  c->callback([a] { run_fas(*a); });
}

struct InfoArgs {
  RecordArgs rec;
  std::string record;
  bool json = false;
};

void run_info(const InfoArgs& a) {
  const auto r = sp::read_record(a.record, a.rec.options());
  const auto m = sp::record_metrics(r.accel);
  nlohmann::ordered_json j;
  j["file"] = a.record;
  j["format"] = to_string(r.format);
  j["description"] = r.description;
  j["synthetic"] = r.synthetic;
  j["units_in_file"] = std::string(to_string(r.file_units));
  j["units_source"] = r.units_from_header ? "header" : "--units";
  j["npts"] = m.npts;
  j["dt_s"] = m.dt;
  j["duration_s"] = m.duration;
  j["pga_m_s2"] = m.pga;
  j["pga_g"] = m.pga / kGravity;
  j["pga_time_s"] = m.pga_time;
  j["pgv_m_s"] = m.pgv;
  j["pgd_m"] = m.pgd;
  j["arias_intensity_m_s"] = m.arias;
  j["d5_75_s"] = m.d5_75;
  j["d5_95_s"] = m.d5_95;
  j["cav_m_s"] = m.cav;
  j["housner_intensity_m"] = m.housner;
  j["predominant_period_s"] = m.predominant_period;
  j["mean_period_s"] = m.mean_period;
  j["integration"] = m.baseline_note;
  if (a.json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  for (const auto& [k, v] : j.items())
    std::cout << k << ": " << (v.is_string() ? v.get<std::string>() : v.dump()) << "\n";
}

void add_record(CLI::App& app) {
  auto* rec = app.add_subcommand("record", "ground-motion record tools");
  rec->require_subcommand(1);
  auto a = std::make_shared<InfoArgs>();
  auto* c = rec->add_subcommand("info", "format, sampling, units and intensity measures of a record");
  c->footer(
      "Example:\n  slosh record info ../shared/records/kobe_1995_KJMA_000.AT2 --json\n"
      "  slosh record info sylmar.dat --units m/s2");
  c->add_option("RECORD", a->record, "record file")->required();
  c->add_flag("--json", a->json, "print JSON instead of 'key: value' lines");
  a->rec.add(c);
  c->callback([a] { run_info(*a); });
}

struct SynthArgs {
  sp::SynthParams p;
  std::string out;
};

void add_motion(CLI::App& app) {
  auto* mo = app.add_subcommand("motion", "ground-motion generation");
  mo->require_subcommand(1);
  auto a = std::make_shared<SynthArgs>();
  auto* c = mo->add_subcommand("synth", "stochastic point-source synthetic accelerogram (Boore 2003)");
  c->footer(
      "Example:\n  slosh motion synth --magnitude 6.0 --distance 10 --seed 1 --dt 0.01 --out "
      "ston_synthetic.csv\n"
      "The file is a two-column CSV (time s, acceleration m/s2) whose '#' header says synthetic and gives\n"
      "every parameter; the same parameters and seed always give the same file.");
  c->add_option("--magnitude", a->p.magnitude, "moment magnitude M")->required();
  c->add_option("--distance", a->p.distance_km, "hypocentral distance R, km (<= 70)")->required();
  c->add_option("--stress-drop", a->p.stress_drop_bar, "stress parameter, bar (default 100)");
  c->add_option("--kappa", a->p.kappa, "kappa_0, s (default 0.04)");
  c->add_option("--seed", a->p.seed, "random seed (default 1)");
  c->add_option("--dt", a->p.dt, "sample interval, s (default 0.01)");
  c->add_option("--duration", a->p.duration, "record length, s (default max(4 + 4 Td, 20 s))");
  c->add_option("--out", a->out, "output CSV")->required();
  c->callback([a] {
    check_output_files({}, {{"--out", a->out}});
    const auto ts = sp::synthesize(a->p);
    auto meta = sp::synth_meta(a->p);
    meta.comments.push_back(
        fmt::format("made by: slosh motion synth --magnitude {} --distance {} --stress-drop {} "
                    "--kappa {} --seed {} --dt {}{} --out {}",
                    a->p.magnitude, a->p.distance_km, a->p.stress_drop_bar, a->p.kappa, a->p.seed, a->p.dt,
                    a->p.duration > 0 ? fmt::format(" --duration {}", a->p.duration) : "",
                    std::filesystem::path(a->out).filename().string()));
    sp::write_motion_csv(a->out, ts, meta);
  });
}

}  // namespace

void add_spectra_commands(CLI::App& app) {
  add_spectrum(app);
  add_fas(app);
  add_record(app);
  add_motion(app);
}

}  // namespace slosh::app
