#include "io/checkpoint.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "blocks/error.hpp"
#include "io/h5.hpp"

namespace hopf {
namespace {

// Test hook (fault injection): HOPF_KILL_DURING_CHECKPOINT=N kills the process with SIGKILL half way
// through writing the N-th checkpoint of this process, to prove that the previous file survives.
void maybe_die(int count) {
  const char* k = std::getenv("HOPF_KILL_DURING_CHECKPOINT");
  if (k && std::atoi(k) == count) ::kill(::getpid(), SIGKILL);
}

herr_t silent(hid_t, void*) { return 0; }

const char* const kFormat = "hopf sweep checkpoint 2";

// A point's first Lyapunov coefficient and what comes with it (dataset "lyapunov", sweep.lyapunov).
std::vector<double> lyapunov_numbers(const SweepPoint& p) {
  return {p.lyapunov_l1, p.lyapunov_step_sensitivity, p.dreal_dubar, p.lco_pitch_amplitude_coefficient,
          p.lco_plunge_amplitude_coefficient, p.lyapunov_wall_s};
}

// FNV-1a over a point's numbers: a flipped byte in the state or the eigenvector is found on reading
// even where HDF5's own structure is intact.
std::string checksum(const SweepPoint& p) {
  uint64_t h = 1469598103934665603ull;
  auto add = [&](const double* v, size_t n) {
    const auto* b = reinterpret_cast<const unsigned char*>(v);
    for (size_t k = 0; k < n * sizeof(double); ++k) h = (h ^ b[k]) * 1099511628211ull;
  };
  const double head[3] = {p.mach, p.ubar, p.omega};
  add(head, 3);
  for (const std::vector<double>* v : {&p.P1, &p.P2, &p.state}) add(v->data(), v->size());
  if (p.has_lyapunov) {
    const std::vector<double> l = lyapunov_numbers(p);
    add(l.data(), l.size());
  }
  add(p.equilibrium.data(), p.equilibrium.size());  // at incidence
  if (std::isfinite(p.arclength)) {                 // hopf trace
    const double t[3] = {p.arclength, p.trace_next_step, p.trace_station ? 1.0 : 0.0};
    add(t, 3);
  }
  if (p.no_onset) {  // (absent from files written before it was kept: their checksums unchanged)
    const double one = 1.0;
    add(&one, 1);
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

}  // namespace

void write_checkpoint(const std::string& path, const Checkpoint& c) {
  static int count = 0;
  ++count;
  const std::string tmp = path + ".tmp";
  {
    h5::Handle file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    if (!file.ok()) throw InternalError("checkpoint '" + tmp + "': cannot create it");
    h5::write_attr(file, "format", std::string(kFormat));
    h5::write_attr(file, "points", double(c.points.size()));
    {
      h5::Handle s(H5Gcreate2(file, "settings", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
      for (const auto& [k, v] : c.settings) h5::write_attr(s, k, v);
    }
    if (!c.folds.empty()) {
      std::vector<double> f;
      for (const CurveFold& x : c.folds)
        f.insert(f.end(), {x.nu, x.mu, x.omega, x.located ? 1.0 : 0.0, double(x.solves), x.vertex_change, x.maximum ? 1.0 : 0.0,
                           double(x.near_point)});
      h5::write(file, "folds", f, {hsize_t(c.folds.size()), 8});
    }
    for (size_t n = 0; n < c.points.size(); ++n) {
      const SweepPoint& p = c.points[n];
      char name[32];
      std::snprintf(name, sizeof name, "point_%04zu", n);
      h5::Handle g(H5Gcreate2(file, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
      h5::write_attr(g, "mach", p.mach);
      h5::write_attr(g, "ubar", p.ubar);
      h5::write_attr(g, "omega", p.omega);
      h5::write_attr(g, "wall_s", p.wall_s);
      h5::write_attr(g, "steady_wall_s", p.steady_wall_s);
      h5::write_attr(g, "hopf_wall_s", p.hopf_wall_s);
      h5::write_attr(g, "converged", p.converged ? 1.0 : 0.0);
      h5::write_attr(g, "inserted", p.inserted ? 1.0 : 0.0);
      h5::write_attr(g, "newton_iterations", double(p.newton_iterations));
      h5::write_attr(g, "reason", p.reason);
      if (p.no_onset) h5::write_attr(g, "no_onset", 1.0);
      h5::write_attr(g, "checksum", checksum(p));
      if (!p.P1.empty()) {
        h5::write(g, "P1", p.P1, {hsize_t(p.P1.size())});
        h5::write(g, "P2", p.P2, {hsize_t(p.P2.size())});
        h5::write(g, "state", p.state, {hsize_t(p.state.size())});
      }
      if (p.has_lyapunov) h5::write(g, "lyapunov", lyapunov_numbers(p), {6});
      if (!p.equilibrium.empty()) h5::write(g, "equilibrium", p.equilibrium, {4});
      if (std::isfinite(p.static_margin)) h5::write(g, "static_margin", std::vector<double>{p.static_margin}, {1});
      if (std::isfinite(p.arclength))
        h5::write(g, "trace", std::vector<double>{p.arclength, p.trace_next_step, p.trace_station ? 1.0 : 0.0}, {3});
      if (!p.residual_history.empty()) h5::write(g, "residual_history", p.residual_history, {hsize_t(p.residual_history.size())});
      if (n + 1 == c.points.size()) maybe_die(count);
    }
    if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0) throw InternalError("checkpoint '" + tmp + "': flush failed");
  }
  const int fd = ::open(tmp.c_str(), O_RDONLY);
  if (fd >= 0) ::fsync(fd), ::close(fd);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw InternalError("checkpoint: cannot rename '" + tmp + "' to '" + path + "'");
}

Checkpoint read_checkpoint(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError("checkpoint '" + path + "': no such file (nothing to restart from)");
  H5Eset_auto2(H5E_DEFAULT, silent, nullptr);  // our own messages instead of HDF5's stack dumps
  h5::Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.ok()) throw InputError("checkpoint '" + path + "': not a readable HDF5 file (truncated or corrupt)");
  Checkpoint c;
  const std::string format = h5::read_attr_string(file, "format", path);
  if (format != kFormat)
    throw InputError("checkpoint '" + path + "': format '" + format + "' is not '" + kFormat + "' (not this version's sweep checkpoint)");
  const int n = int(h5::read_attr(file, "points", path));
  {
    h5::Handle s(H5Gopen2(file, "settings", H5P_DEFAULT), H5Gclose);
    if (!s.ok()) throw InputError("checkpoint '" + path + "': no settings group (corrupt)");
    H5O_info_t info;
    H5Oget_info2(s, &info, H5O_INFO_NUM_ATTRS);
    for (hsize_t k = 0; k < info.num_attrs; ++k) {
      char name[256];
      H5Aget_name_by_idx(s, ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name, H5P_DEFAULT);
      c.settings[name] = h5::read_attr_string(s, name, path);
    }
  }
  if (H5Lexists(file, "folds", H5P_DEFAULT) > 0) {
    const std::vector<double> f = h5::read(file, "folds", path);
    if (f.size() % 8 != 0) throw InputError("checkpoint '" + path + "': 'folds' holds " + std::to_string(f.size()) + " numbers, not 8 per fold (corrupt)");
    for (size_t k = 0; k < f.size(); k += 8) {
      CurveFold x;
      x.nu = f[k], x.mu = f[k + 1], x.omega = f[k + 2], x.located = f[k + 3] != 0, x.solves = int(f[k + 4]);
      x.vertex_change = f[k + 5], x.maximum = f[k + 6] != 0, x.near_point = size_t(f[k + 7]);
      x.reason = x.located ? "located" : "not located (from the checkpoint)";
      c.folds.push_back(x);
    }
  }
  for (int k = 0; k < n; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "point_%04d", k);
    h5::Handle g(H5Gopen2(file, name, H5P_DEFAULT), H5Gclose);
    if (!g.ok()) throw InputError("checkpoint '" + path + "': point " + std::to_string(k) + " is missing (corrupt)");
    SweepPoint p;
    p.mach = h5::read_attr(g, "mach", path);
    p.ubar = h5::read_attr(g, "ubar", path);
    p.omega = h5::read_attr(g, "omega", path);
    p.wall_s = h5::read_attr(g, "wall_s", path);
    p.steady_wall_s = h5::read_attr(g, "steady_wall_s", path);
    p.hopf_wall_s = h5::read_attr(g, "hopf_wall_s", path);
    p.converged = h5::read_attr(g, "converged", path) != 0.0;
    p.inserted = h5::read_attr(g, "inserted", path) != 0.0;
    p.newton_iterations = int(h5::read_attr(g, "newton_iterations", path));
    p.reason = h5::read_attr_string(g, "reason", path);
    p.no_onset = H5Aexists(g, "no_onset") > 0 && h5::read_attr(g, "no_onset", path) != 0.0;
    if (H5Lexists(g, "P1", H5P_DEFAULT) > 0) {
      p.P1 = h5::read(g, "P1", path);
      p.P2 = h5::read(g, "P2", path);
      p.state = h5::read(g, "state", path);
    }
    if (H5Lexists(g, "residual_history", H5P_DEFAULT) > 0) p.residual_history = h5::read(g, "residual_history", path);
    if (H5Lexists(g, "equilibrium", H5P_DEFAULT) > 0) {
      p.equilibrium = h5::read(g, "equilibrium", path);
      if (p.equilibrium.size() != 4)
        throw InputError("checkpoint '" + path + "': point " + std::to_string(k) + ": 'equilibrium' holds " +
                    std::to_string(p.equilibrium.size()) + " numbers, not 4");
    }
    if (H5Lexists(g, "static_margin", H5P_DEFAULT) > 0) {
      const std::vector<double> s = h5::read(g, "static_margin", path);
      if (s.size() != 1) throw InputError("checkpoint '" + path + "': point " + std::to_string(k) + ": 'static_margin' holds " +
                                     std::to_string(s.size()) + " numbers, not 1");
      p.static_margin = s[0];
    }
    if (H5Lexists(g, "trace", H5P_DEFAULT) > 0) {
      const std::vector<double> t = h5::read(g, "trace", path);
      if (t.size() != 3) throw InputError("checkpoint '" + path + "': point " + std::to_string(k) + ": 'trace' holds " +
                                     std::to_string(t.size()) + " numbers, not 3 (corrupt)");
      p.arclength = t[0], p.trace_next_step = t[1], p.trace_station = t[2] != 0;
    }
    if (H5Lexists(g, "lyapunov", H5P_DEFAULT) > 0) {
      const std::vector<double> l = h5::read(g, "lyapunov", path);
      if (l.size() != 6) throw InputError("checkpoint '" + path + "': point " + std::to_string(k) + ": 'lyapunov' holds " +
                                     std::to_string(l.size()) + " numbers, not 6 (corrupt)");
      p.has_lyapunov = true;
      p.lyapunov_l1 = l[0], p.lyapunov_step_sensitivity = l[1], p.dreal_dubar = l[2];
      p.lco_pitch_amplitude_coefficient = l[3], p.lco_plunge_amplitude_coefficient = l[4], p.lyapunov_wall_s = l[5];
    }
    if (h5::read_attr_string(g, "checksum", path) != checksum(p))
      throw InputError("checkpoint '" + path + "': point " + std::to_string(k) + " (M = " + std::to_string(p.mach) +
                  ") fails its checksum (corrupt)");
    c.points.push_back(std::move(p));
  }
  return c;
}

}  // namespace hopf
