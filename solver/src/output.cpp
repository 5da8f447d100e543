// Output files of a run (docs/solver.md section 3). Whole files are written atomically (temp + rename).
#include "output.hpp"

#include <cstring>
#include <sstream>

#include "slosh/common/io.hpp"
#include "slosh/solver/config_fields.hpp"

namespace slosh::solver::detail {

namespace {
std::string per_width(const SimulationConfig& c, const char* unit) {
  return c.dim == 2 ? fmt::format("{}/m (2D: per metre of width)", unit) : std::string(unit);
}
}  // namespace

std::string probes_header(const SimulationConfig& c, const TankModel& m) {
  std::ostringstream o;
  o << "# slosh " << SLOSH_VERSION << " SPH probes (docs/solver.md section 3)\n";
  o << "# tank " << c.tank.spec() << ", fill " << c.fill << " m, dim " << c.dim << ", dx " << c.dx
    << " m, motion " << c.excitation.label << ", start " << c.start << " s\n";
  o << fmt::format(
      "# particle tank: inner half length x {} m, half width y {} m, roof {} m, still depth {} m, "
      "freeboard {} m\n",
      m.half_x, m.half_y, m.height, m.depth, m.height - m.depth);
  o << fmt::format(
      "# probe lines: x = +{0} m and x = -{0} m, y = 0 ({2} m inside the walls normal to x, h = {1} m; "
      "cylinder: theta = 0 and pi); outer lines x = +/-{3} m ({4} m inside)\n",
      m.probe_x, c.smoothing_length(), m.half_x - m.probe_x, m.probe_x_outer, m.half_x - m.probe_x_outer);
  o << "# velocities and kinetic energy are relative to the tank (solved in the tank frame)\n";
  o << "# t_s: time s; ag_m_s2: ground acceleration m/s^2 along +x; eta_pos_m/eta_neg_m: free-surface "
       "elevation above the still level on the +x/-x probe line, m\n";
  o << "# ke_J_per_kg: kinetic energy per unit liquid mass J/kg; roof_force_N: vertical force of the liquid "
       "on the roof at t, positive upward, "
    << per_width(c, "N") << "\n";
  o << "# base_shear_N: x force of the liquid on the tank at t, " << per_width(c, "N")
    << "; base_moment_Nm: moment about the y axis at the base centre (z Fx - x Fz, base pressure included), "
    << per_width(c, "N m") << "\n";
  o << "# mass_kg: liquid mass inside the tank, " << per_width(c, "kg") << "; dt_s: time step s\n";
  o << "# eta_*_outer_m: elevation on the outer lines; eta_wall_*_m: extrapolated to the wall through both "
       "lines: the tank-frame tilt -(ag/g) x removed, eta_w + c s^2 fitted (s: distance from the wall; the "
       "sloshing modes have d eta/dx = 0 at a wall), the tilt at the wall added back, m\n";
  o << "# roof_force_peak_N, base_shear_peak_N: max upward roof force and max |base shear| over every time "
       "step of the interval ending at t (and the sample at t); roof_impulse_Ns, base_shear_impulse_Ns: "
       "sum of F dt over those steps, "
    << per_width(c, "N s") << "\n";
  o << "t_s,ag_m_s2,eta_pos_m,eta_neg_m,ke_J_per_kg,roof_force_N,base_shear_N,base_moment_Nm,mass_kg,dt_s,"
       "eta_pos_outer_m,eta_neg_outer_m,eta_wall_pos_m,eta_wall_neg_m,roof_force_peak_N,roof_impulse_Ns,"
       "base_shear_peak_N,base_shear_impulse_Ns\n";
  return o.str();
}

std::string probe_line(const ProbeRow& r) {
  return fmt::format(
      "{:.6f},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.6e},{:.9e},{:.9e},{:.9e},{:.9e},{:."
      "9e},"
      "{:.9e},{:.9e},{:.9e}\n",
      r.t, r.ag, r.eta_pos, r.eta_neg, r.ke, r.roof, r.shear, r.moment, r.mass, r.dt, r.eta_pos_outer,
      r.eta_neg_outer, r.eta_wall_pos, r.eta_wall_neg, r.roof_peak, r.roof_impulse, r.shear_peak,
      r.shear_impulse);
}

std::string health_header(const SimulationConfig& c) {
  std::ostringstream o;
  o << "# slosh SPH health (docs/solver.md section 3): particles beyond the inner surface (must stay 0), max "
       "speed "
       "relative to the tank m/s, liquid density range kg/m^3,\n";
  o << "# max displacement from the initial position m (-1 when not tracked), vertical force on the bottom "
    << per_width(c, "N") << ", thermal energy " << per_width(c, "J") << "\n";
  o << "t_s,outside,max_speed_m_s,rho_min_kg_m3,rho_max_kg_m3,max_disp_m,bottom_force_N,thermal_J\n";
  return o.str();
}

std::string health_line(double t, const HealthRow& h) {
  return fmt::format("{:.6f},{},{:.6e},{:.9e},{:.9e},{:.6e},{:.9e},{:.9e}\n", t, h.outside, h.max_speed,
                     h.rho_min, h.rho_max, h.max_disp, h.bottom_force, h.thermal);
}

std::string series_header(const SimulationConfig& c, const TankModel& m) {
  std::ostringstream o;
  o << fmt::format(
      "# wall pressure Pa on the lines x = +/-{} m, y = 0 (one h inside the walls), Shepard-interpolated; "
      "column pos_zZ is x > 0 at height Z m\n",
      m.pressure_x);
  (void)c;
  o << "t_s";
  for (int k = 0; k < m.pressure_points; ++k) o << fmt::format(",pos_z{:.4f}", (k + 0.5) * m.dx);
  for (int k = 0; k < m.pressure_points; ++k) o << fmt::format(",neg_z{:.4f}", (k + 0.5) * m.dx);
  o << "\n";
  return o.str();
}

std::string series_line(double t, const Profile& p) {
  std::string s = fmt::format("{:.6f}", t);
  for (double v : p.p_pos) s += fmt::format(",{:.6e}", v);
  for (double v : p.p_neg) s += fmt::format(",{:.6e}", v);
  return s + "\n";
}

void write_profile(const std::filesystem::path& path, double t, const SimulationConfig& c, const TankModel& m,
                   const Profile& p) {
  write_file_atomic(path, [&](std::ostream& o) {
    o << fmt::format(
        "# wall pressure at t = {:.6f} s (the first step end at or after the requested time), tank {}, fill "
        "{} m; lines x = +/-{} m, y = 0 (one h "
        "inside the walls); Shepard-interpolated from the liquid\n",
        t, c.tank.spec(), c.fill, m.pressure_x);
    o << "# z_m height m; p_pos_Pa/p_neg_Pa total pressure Pa at the +x/-x wall; frac_*: liquid fraction "
         "sum (m/rho) W (below ~0.5: above the surface)\n";
    o << "z_m,p_pos_Pa,p_neg_Pa,frac_pos,frac_neg\n";
    for (std::size_t k = 0; k < p.z.size(); ++k)
      o << fmt::format("{:.6f},{:.6e},{:.6e},{:.4f},{:.4f}\n", p.z[k], p.p_pos[k], p.p_neg[k], p.frac_pos[k],
                       p.frac_neg[k]);
  });
}

template <int D>
Snapshot snapshot(const Sim<D>& s) {
  Snapshot o;
  const std::size_t n = s.f.n + s.bd.n;
  o.xyz.reserve(3 * n), o.vel.reserve(3 * n);
  auto put3 = [](std::vector<float>& v, double x, double y, double z) {
    v.push_back(static_cast<float>(x)), v.push_back(static_cast<float>(y)),
        v.push_back(static_cast<float>(z));
  };
  for (std::size_t i = 0; i < s.f.n; ++i) {
    const double y = D == 3 ? s.f.x[1][i] : 0.0, vy = D == 3 ? s.f.v[1][i] : 0.0;
    put3(o.xyz, s.f.x[0][i], y, s.f.x[D - 1][i]);
    put3(o.vel, s.f.v[0][i], vy, s.f.v[D - 1][i]);
    o.pressure.push_back(static_cast<float>(s.pressure(s.f.rho[i])));
    o.density.push_back(static_cast<float>(s.f.rho[i]));
    o.type.push_back(0);
    o.id.push_back(s.f.id[i]);
  }
  for (std::size_t i = 0; i < s.bd.n; ++i) {
    put3(o.xyz, s.bd.x[0][i], D == 3 ? s.bd.x[1][i] : 0.0, s.bd.x[D - 1][i]);
    put3(o.vel, 0.0, 0.0, 0.0);
    o.pressure.push_back(static_cast<float>(s.pressure(s.bd.rho[i])));
    o.density.push_back(static_cast<float>(s.bd.rho[i]));
    o.type.push_back(static_cast<std::uint8_t>(1 + s.bd.type[i]));
    o.id.push_back(s.bd.id[i]);
  }
  return o;
}
template Snapshot snapshot<2>(const Sim<2>&);
template Snapshot snapshot<3>(const Sim<3>&);

void write_vtp(const std::filesystem::path& path, const Snapshot& s) {
  const std::size_t n = s.type.size();
  struct Arr {
    const char *name, *type;
    int comps;
    const void* data;
    std::size_t bytes;
  };
  const Arr point{"Points", "Float32", 3, s.xyz.data(), s.xyz.size() * 4};
  const std::vector<Arr> data{{"velocity", "Float32", 3, s.vel.data(), s.vel.size() * 4},
                              {"pressure", "Float32", 1, s.pressure.data(), s.pressure.size() * 4},
                              {"density", "Float32", 1, s.density.data(), s.density.size() * 4},
                              {"type", "UInt8", 1, s.type.data(), s.type.size()},
                              {"id", "UInt32", 1, s.id.data(), s.id.size() * 4}};
  write_file_atomic(
      path,
      [&](std::ostream& o) {
        std::size_t off = 0;
        auto tag = [&](const Arr& a) {
          o << fmt::format(
              "<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"appended\" "
              "offset=\"{}\"/>\n",
              a.type, a.name, a.comps, off);
          off += 4 + a.bytes;
        };
        o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" "
             "byte_order=\"LittleEndian\" "
             "header_type=\"UInt32\">\n<PolyData>\n";
        o << fmt::format(
            "<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" "
            "NumberOfPolys=\"0\">\n",
            n);
        o << "<PointData Scalars=\"pressure\" Vectors=\"velocity\">\n";
        for (const auto& a : data) tag(a);
        o << "</PointData>\n<Points>\n";
        tag(point);
        o << "</Points>\n</Piece>\n</PolyData>\n<AppendedData encoding=\"raw\">\n_";
        auto raw = [&](const Arr& a) {
          const auto len = static_cast<std::uint32_t>(a.bytes);
          o.write(reinterpret_cast<const char*>(&len), 4);
          o.write(static_cast<const char*>(a.data), static_cast<std::streamsize>(a.bytes));
        };
        for (const auto& a : data) raw(a);
        raw(point);
        o << "\n</AppendedData>\n</VTKFile>\n";
      },
      true);
}

void write_pvd(const std::filesystem::path& path, const std::vector<std::pair<double, std::string>>& files) {
  write_file_atomic(path, [&](std::ostream& o) {
    o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
    for (const auto& [t, f] : files) o << fmt::format("<DataSet timestep=\"{:.6f}\" file=\"{}\"/>\n", t, f);
    o << "</Collection>\n</VTKFile>\n";
  });
}

std::string physics_fingerprint(const SimulationConfig& c) {
  nlohmann::json j = c.result_json();
  for (const auto& f : config_fields())
    if (f.affects == Affects::ResumableResult) j.erase(std::string(f.json));
  return j.dump();
}

}  // namespace slosh::solver::detail
