// Binary checkpoint: magic, dimension, physics fingerprint, scalars, bookkeeping, particle arrays. The
// packing state: magic, dimension, packing key, the relaxation's record, the liquid's positions and ids.
#include "checkpoint.hpp"

#include <cstring>
#include <fstream>
#include <vector>

#include "slosh/common/io.hpp"

namespace slosh::solver::detail {

namespace {
constexpr char kMagic[8] = {'S', 'L', 'O', 'S', 'H', 'C', 'P', '4'};
constexpr char kPackingMagic[8] = {'S', 'L', 'O', 'S', 'H', 'P', 'K', '1'};

template <class T>
void put(std::ostream& o, const T& v) {
  o.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
void put_array(std::ostream& o, const std::vector<T>& v, std::size_t n) {
  o.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
}

/// The head of both files: an 8-byte magic, the dimension and a length-prefixed text (the checkpoint's
/// physics fingerprint, the packing state's key).
void put_head(std::ostream& o, const char (&magic)[8], std::uint32_t dim, const std::string& text) {
  o.write(magic, 8);
  put(o, dim);
  put(o, static_cast<std::uint64_t>(text.size()));
  o.write(text.data(), static_cast<std::streamsize>(text.size()));
}

struct Reader {
  std::ifstream in;
  std::filesystem::path path;
  std::string what = "checkpoint";
  template <class T>
  T get() {
    T v{};
    in.read(reinterpret_cast<char*>(&v), sizeof(T));
    if (!in) throw InputError(where(path.string(), 0, what + " is truncated or damaged"));
    return v;
  }
  template <class T>
  void get_array(std::vector<T>& v, std::size_t n) {
    in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
    if (!in) throw InputError(where(path.string(), 0, what + " is truncated or damaged"));
  }
  /// Whether the file starts with `magic` (false also when it is shorter).
  bool has_magic(const char (&magic)[8]) {
    char m[8];
    in.read(m, 8);
    return in && std::memcmp(m, magic, 8) == 0;
  }
  /// put_head's text; a short read leaves `in` failed for the caller to report.
  std::string get_text() {
    std::string t(get<std::uint64_t>(), '\0');
    in.read(t.data(), static_cast<std::streamsize>(t.size()));
    return t;
  }
};
}  // namespace

template <int D>
void save_checkpoint(const std::filesystem::path& path, const Sim<D>& s, const Bookkeeping& bk,
                     const std::string& fingerprint) {
  write_file_atomic(
      path,
      [&](std::ostream& o) {
        put_head(o, kMagic, D, fingerprint);
        put(o, s.t), put(o, s.dt), put(o, s.step), put(o, s.thermal), put(o, s.bad_since);
        put(o, s.roof_window), put(o, s.shear_window);
        const Relaxation& rx = s.relaxation;
        put(o, std::uint8_t{rx.applied}), put(o, std::uint8_t{rx.converged}), put(o, std::uint8_t{rx.read});
        put(o, rx.iterations);
        put(o, rx.residual);
        put(o, bk);
        put(o, static_cast<std::uint64_t>(s.f.n)), put(o, static_cast<std::uint64_t>(s.bd.n));
        for (int d = 0; d < D; ++d) put_array(o, s.f.x[d], s.f.n), put_array(o, s.f.v[d], s.f.n);
        if (s.cfg.track_displacement)
          for (int d = 0; d < D; ++d) put_array(o, s.f.xi[d], s.f.n);
        put_array(o, s.f.rho, s.f.n);
        put_array(o, s.f.id, s.f.n);
        put_array(o, s.bd.rho, s.bd.n);
        if (s.p.verlet) {  // the state at n - 1
          for (int d = 0; d < D; ++d) put_array(o, s.f.v_n[d], s.f.n);
          put_array(o, s.f.rho_n, s.f.n);
          put_array(o, s.bd.rho_n, s.bd.n);
        }
      },
      true);
}

template <int D>
void load_checkpoint(const std::filesystem::path& path, Sim<D>& s, Bookkeeping& bk,
                     const std::string& fingerprint) {
  Reader r{std::ifstream(path, std::ios::binary), path};
  if (!r.in) throw InputError(where(path.string(), 0, "--resume: no checkpoint to resume from"));
  if (!r.has_magic(kMagic))
    throw InputError(where(path.string(), 0, "not a slosh checkpoint of this version"));
  if (r.get<std::uint32_t>() != static_cast<std::uint32_t>(D))
    throw InputError(where(path.string(), 0, "checkpoint has a different dimension"));
  const std::string fp = r.get_text();
  if (!r.in || fp != fingerprint)
    throw InputError(
        where(path.string(), 0,
              "checkpoint is from a run with different physics or motion (change only --duration, "
              "--threads, --vtk-dt, --pressure-times or --checkpoint-minutes when resuming)"));
  s.t = r.get<double>(), s.dt = r.get<double>(), s.step = r.get<std::uint64_t>();
  s.thermal = r.get<double>(), s.bad_since = r.get<double>();
  s.roof_window = r.get<ForceWindow>(), s.shear_window = r.get<ForceWindow>();
  s.relaxation.applied = r.get<std::uint8_t>() != 0, s.relaxation.converged = r.get<std::uint8_t>() != 0;
  s.relaxation.read = r.get<std::uint8_t>() != 0;
  s.relaxation.iterations = r.get<int>(), s.relaxation.residual = r.get<double>();
  bk = r.get<Bookkeeping>();
  const auto nf = r.get<std::uint64_t>(), nb = r.get<std::uint64_t>();
  if (nf != s.f.n || nb != s.bd.n)
    throw InputError(where(path.string(), 0, "checkpoint particle counts differ"));
  for (int d = 0; d < D; ++d) r.get_array(s.f.x[d], nf), r.get_array(s.f.v[d], nf);
  if (s.cfg.track_displacement)
    for (int d = 0; d < D; ++d) r.get_array(s.f.xi[d], nf);
  r.get_array(s.f.rho, nf);
  r.get_array(s.f.id, nf);
  r.get_array(s.bd.rho, nb);
  if (s.p.verlet) {
    for (int d = 0; d < D; ++d) r.get_array(s.f.v_n[d], nf);
    r.get_array(s.f.rho_n, nf);
    r.get_array(s.bd.rho_n, nb);
  }
}

template <int D>
void save_packing(const std::filesystem::path& path, const Sim<D>& s, const std::string& key) {
  write_file_atomic(
      path,
      [&](std::ostream& o) {
        put_head(o, kPackingMagic, D, key);
        const Relaxation& rx = s.relaxation;
        put(o, std::uint8_t{rx.converged}), put(o, rx.iterations), put(o, rx.residual);
        put(o, static_cast<std::uint64_t>(s.f.n));
        for (int d = 0; d < D; ++d) put_array(o, s.f.x[d], s.f.n);
        put_array(o, s.f.id, s.f.n);
      },
      true);
}

template <int D>
bool load_packing(const std::filesystem::path& path, Sim<D>& s, const std::string& key) {
  Reader r{std::ifstream(path, std::ios::binary), path, "packing state"};
  if (!r.in) return false;
  if (!r.has_magic(kPackingMagic))
    throw InputError(where(path.string(), 0, "not a slosh packing state of this version"));
  if (r.get<std::uint32_t>() != static_cast<std::uint32_t>(D)) return false;
  const std::string k = r.get_text();
  if (!r.in) throw InputError(where(path.string(), 0, "packing state is truncated or damaged"));
  if (k != key) return false;
  Relaxation rx;
  rx.applied = true, rx.read = true;
  rx.converged = r.get<std::uint8_t>() != 0, rx.iterations = r.get<int>(), rx.residual = r.get<double>();
  if (r.get<std::uint64_t>() != s.f.n)
    throw InputError(where(path.string(), 0, "packing state's particle count differs from this run's"));
  for (int d = 0; d < D; ++d) r.get_array(s.f.x[d], s.f.n);
  r.get_array(s.f.id, s.f.n);
  if (r.in.peek() != std::char_traits<char>::eof())
    throw InputError(where(path.string(), 0, "packing state has trailing bytes"));
  std::vector<bool> seen(s.f.n, false);  // the ids must be this run's liquid, each once
  for (std::size_t i = 0; i < s.f.n; ++i) {
    if (s.f.id[i] >= s.f.n || seen[s.f.id[i]])
      throw InputError(where(path.string(), 0, "packing state's particle ids are damaged"));
    seen[s.f.id[i]] = true;
  }
  s.relaxation = rx;
  return true;
}

template void save_packing<2>(const std::filesystem::path&, const Sim<2>&, const std::string&);
template void save_packing<3>(const std::filesystem::path&, const Sim<3>&, const std::string&);
template bool load_packing<2>(const std::filesystem::path&, Sim<2>&, const std::string&);
template bool load_packing<3>(const std::filesystem::path&, Sim<3>&, const std::string&);

template void save_checkpoint<2>(const std::filesystem::path&, const Sim<2>&, const Bookkeeping&,
                                 const std::string&);
template void save_checkpoint<3>(const std::filesystem::path&, const Sim<3>&, const Bookkeeping&,
                                 const std::string&);
template void load_checkpoint<2>(const std::filesystem::path&, Sim<2>&, Bookkeeping&, const std::string&);
template void load_checkpoint<3>(const std::filesystem::path&, Sim<3>&, Bookkeeping&, const std::string&);

}  // namespace slosh::solver::detail
