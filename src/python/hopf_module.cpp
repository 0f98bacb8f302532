// The Python module `hopf`: the flutter library (src/flutter) called from Python, one process or under
// mpirun (every rank runs the script; each function is collective and returns the same dict on every
// rank). Functions take a case file and keyword overrides, and return dicts of numbers and NumPy arrays.
//   import hopf
//   p = hopf.point("cases/naca0012_light.toml", level="coarse", mach=0.5)   # p["ubar"], p["omega"], ...
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <mpi.h>

#include <cmath>
#include <optional>
#include <string>

#include "blocks/error.hpp"
#include "io/case_file.hpp"
#include "io/grid_setup.hpp"
#include "src/flutter/flutter.hpp"
#include "src/discretisation/global_state.hpp"
#include "src/discretisation/loads.hpp"

namespace py = pybind11;
using namespace hopf;

namespace {

// The case file with the keyword overrides a caller gave, each checked as its case-file key is.
Case load(const std::string& path, const Overrides& o) {
  Case c = read_case(path);
  apply_overrides(c, o);
  return c;
}
Case load(const std::string& path, const std::optional<std::string>& level, const std::optional<double>& mach,
          const std::optional<double>& alpha = std::nullopt) {
  Overrides o;
  o.level = level, o.mach = mach, o.alpha_deg = alpha;
  return load(path, o);
}

// The deflected equilibrium a model at incidence is linearised about (none where symmetric).
void add_equilibrium(py::dict& d, const CoupledModel& m, double alpha_inf_deg) {
  d["alpha_inf_deg"] = alpha_inf_deg;
  d["system"] = m.symmetric ? "symmetric" : "general";
  if (m.symmetric) return;
  d["equilibrium_h"] = m.ws0[kH], d["equilibrium_alpha_deg"] = m.ws0[kAlpha] * 180 / M_PI;
  d["equilibrium_incidence_deg"] = alpha_inf_deg + m.ws0[kAlpha] * 180 / M_PI;
  d["equilibrium_static_margin"] = m.static_margin;
}

py::array_t<double> array(const std::vector<double>& v) { return py::array_t<double>(v.size(), v.data()); }

py::array_t<double> array(const std::vector<double>& v, size_t rows, size_t cols) {
  py::array_t<double> a({rows, cols});
  std::copy(v.begin(), v.begin() + std::min(v.size(), rows * cols), a.mutable_data());
  return a;
}

// The same data on every rank: what rank 0 gathered, broadcast.
std::vector<double> everywhere(const Comm& comm, std::vector<double> v) {
  std::vector<double> n{double(v.size())};
  comm.broadcast(n);
  v.resize(size_t(n[0]));
  comm.broadcast(v);
  return v;
}

CoupledModel model_of(const Case& c, const Comm& comm, bool progress) {
  return build_model(model_params(c), make_layout(case_grid(c), comm, c.partition), comm, progress);
}

py::dict mesh(const std::string& path, std::optional<std::string> level) {
  const Case c = load(path, level, std::nullopt);
  const std::vector<Block> grid = case_grid(c);
  py::list blocks;
  int cells = 0;
  for (const Block& b : grid) {
    blocks.append(py::dict(py::arg("x") = array(b.x, size_t(b.nj), size_t(b.ni)),
                           py::arg("y") = array(b.y, size_t(b.nj), size_t(b.ni))));
    cells += b.cells();
  }
  return py::dict(py::arg("level") = c.level, py::arg("cells") = cells, py::arg("blocks") = blocks);
}

py::dict steady(const std::string& path, std::optional<std::string> level, std::optional<double> mach,
                std::optional<double> alpha, bool progress) {
  Overrides o;
  o.level = level, o.mach = mach, o.alpha_deg = alpha;
  const Case c = load(path, o);
  const Comm comm;
  const auto layout = make_layout(case_grid(c), comm, c.partition);
  Euler E(*layout, comm, flow_config(c.flow, c.solver));
  Field w = E.make_field();
  E.fill(w, E.config().inf);
  const SteadyResult r = solve_steady(E, w, c.solver, [&](const SteadyStep& s, double r0) {
    if (progress && comm.root()) print_steady_step(s, r0);
  });
  const Loads L = compute_loads(E, w, c.flow.alpha_deg * M_PI / 180.0, c.structure.x_ea, c.structure.y_ea);
  const std::vector<double> state = everywhere(comm, gather_state(E, w));
  return py::dict(py::arg("mach") = c.flow.mach, py::arg("alpha_deg") = c.flow.alpha_deg, py::arg("cells") = layout->cells(),
                  py::arg("converged") = r.converged, py::arg("reason") = r.reason, py::arg("steps") = r.steps,
                  py::arg("residual_drop_orders") = r.drop_orders(), py::arg("CL") = L.CL, py::arg("CD") = L.CD,
                  py::arg("CM") = L.CM, py::arg("state") = array(state, state.size() / 4, 4));
}

// A point's first Lyapunov coefficient and what comes with it (the keys of hopf point --lyapunov).
py::dict criticality_dict(double l1, double sensitivity, const std::string& criticality, double dreal, double pitch,
                          double plunge) {
  return py::dict(py::arg("lyapunov_l1") = l1, py::arg("lyapunov_step_sensitivity") = sensitivity,
                  py::arg("criticality") = criticality, py::arg("dreal_dubar") = dreal,
                  py::arg("lco_pitch_amplitude_coefficient") = pitch, py::arg("lco_plunge_amplitude_coefficient") = plunge);
}

py::dict point(const std::string& path, std::optional<std::string> level, std::optional<double> mach,
               std::optional<double> alpha, bool progress, bool lyapunov) {
  const Case c = load(path, level, mach, alpha);
  const Comm comm;
  SequencedPoint seq;  // hopf.sequenced (point_grids): from the points of coarser grids, as hopf point
  if (const std::vector<std::vector<Block>> grids = point_grids(c); grids.size() > 1) {
    std::vector<std::shared_ptr<const Layout>> levels;
    for (const std::vector<Block>& g : grids) levels.push_back(make_layout(g, comm, c.partition));
    seq = solve_point_sequenced(model_params(c), levels, comm, progress);
  } else {
    seq.model = model_of(c, comm, progress);
    seq.point = solve_point(seq.model, progress);
  }
  CoupledModel& m = seq.model;
  const HopfPoint& p = seq.point;
  const std::vector<double> P1 = everywhere(comm, m.gather(p.state.P1)), P2 = everywhere(comm, m.gather(p.state.P2));
  std::vector<double> history;
  for (const HopfStep& h : p.newton.history) history.push_back(h.residual);
  const size_t nf = size_t(4) * m.cells();
  std::vector<double> mode;  // (h, hdot, alpha, alphadot) x (real, imaginary)
  for (size_t k = 0; k < 4; ++k) mode.insert(mode.end(), {P1[nf + k], P2[nf + k]});
  py::dict l1;
  if (lyapunov && p.converged()) {
    const Criticality cr = criticality(m, p.state.mu, p.state.omega);
    l1 = criticality_dict(cr.lyapunov.l1, cr.lyapunov.step_sensitivity, cr.lyapunov.criticality, cr.lyapunov.dlambda_dubar.real(),
                          cr.pitch_amplitude_coefficient, cr.plunge_amplitude_coefficient);
  }
  py::dict out(py::arg("mach") = c.flow.mach, py::arg("level") = c.level, py::arg("cells") = m.cells(),
                  py::arg("ubar") = p.state.mu, py::arg("omega") = p.state.omega,
                  py::arg("omega_over_omega_alpha") = p.omega_over_omega_alpha(),
                  py::arg("flutter_speed_index") = p.state.mu / std::sqrt(c.structure.mu_s),
                  py::arg("converged") = p.converged(), py::arg("reason") = p.newton.reason,
                  py::arg("newton_iterations") = p.newton.iterations, py::arg("residual_history") = array(history),
                  py::arg("structural_mode") = array(mode, 4, 2), py::arg("mode_real") = array(P1, P1.size() / 4, 4),
                  py::arg("mode_imag") = array(P2, P2.size() / 4, 4), py::arg("steady_wall_s") = m.steady.wall_s,
                  py::arg("hopf_wall_s") = p.newton.wall_s, py::arg("sequenced") = seq.sequenced,
                  py::arg("sequence_warning") = seq.jump);
  for (auto item : l1) out[item.first] = item.second;
  add_equilibrium(out, m, c.flow.alpha_deg);
  return out;
}

py::dict static_of(const std::string& path, double ubar, std::optional<std::string> level, std::optional<double> mach,
                   std::optional<double> alpha, bool progress) {
  const Case c = load(path, level, mach, alpha);
  check_value("ubar", ubar, positive("must be a positive number"));
  const Comm comm;
  CoupledModel m = static_model(model_params(c), make_layout(case_grid(c), comm, c.partition), comm, ubar, progress);
  const StaticResult& s = m.statics;
  std::vector<double> h, a, res;
  for (const StaticStep& k : s.history) h.push_back(k.h), a.push_back(k.alpha * 180 / M_PI), res.push_back(k.structure_residual);
  const std::vector<double> state = everywhere(comm, m.gather_w0());
  return py::dict(py::arg("mach") = c.flow.mach, py::arg("alpha_inf_deg") = c.flow.alpha_deg, py::arg("ubar") = s.ubar,
                  py::arg("converged") = s.converged, py::arg("symmetric") = m.symmetric, py::arg("h") = s.ws[kH],
                  py::arg("alpha_deg") = s.ws[kAlpha] * 180 / M_PI,
                  py::arg("incidence_deg") = c.flow.alpha_deg + s.ws[kAlpha] * 180 / M_PI, py::arg("CL") = s.cl,
                  py::arg("CD") = s.cd, py::arg("CM") = s.cm, py::arg("structure_residual") = s.structure_residual,
                  py::arg("dcl_dalpha") = s.dcl_dalpha, py::arg("dcm_dalpha") = s.dcm_dalpha,
                  py::arg("divergence_ubar") = s.divergence_ubar, py::arg("static_margin") = s.margin, py::arg("history_h") = array(h),
                  py::arg("history_alpha_deg") = array(a), py::arg("history_structure_residual") = array(res),
                  py::arg("state") = array(state, state.size() / 4, 4), py::arg("wall_s") = s.wall_s);
}

py::dict spectrum_of(const std::string& path, double ubar, std::optional<std::string> level, std::optional<double> mach,
                     std::optional<double> alpha, int count, std::optional<double> shift) {
  const Case c = load(path, level, mach, alpha);
  check_value("ubar", ubar, positive("must be a positive number"));
  check_value("count", count, at_least(1));
  if (shift) check_value("shift", *shift, positive("must be a positive number"));
  const Comm comm;
  EquilibriumStart eq;  // at incidence: about the static equilibrium at ubar
  eq.ubar = ubar;
  CoupledModel m = build_model(model_params(c), make_layout(case_grid(c), comm, c.partition), comm, false, nullptr, eq);
  const Spectrum s = spectrum(m, ubar, count, shift ? *shift : (c.hopf.omega_start > 0 ? c.hopf.omega_start : 0.5));
  py::array_t<std::complex<double>> ev(s.eigenvalues.size());
  for (size_t k = 0; k < s.eigenvalues.size(); ++k) ev.mutable_data()[k] = {s.eigenvalues[k].first, s.eigenvalues[k].second};
  py::dict out(py::arg("ubar") = ubar, py::arg("eigenvalues") = ev, py::arg("method") = s.method,
               py::arg("unknowns") = s.unknowns);
  add_equilibrium(out, m, c.flow.alpha_deg);
  return out;
}

// ubar: a list of values or "LO:HI:N".
py::dict vg(const std::string& path, py::object ubar, std::optional<std::string> level, std::optional<double> mach, int modes,
            bool progress, std::optional<double> alpha) {
  const Case c = load(path, level, mach, alpha);
  const std::vector<double> u =
      py::isinstance<py::str>(ubar) ? parse_range(ubar.cast<std::string>(), "ubar") : ubar.cast<std::vector<double>>();
  for (double x : u) check_value("ubar", x, positive("must be a positive number"));
  check_value("modes", modes, at_least(1));
  const Comm comm;
  CoupledModel m = static_model(model_params(c), make_layout(case_grid(c), comm, c.partition), comm, u.front(), false);
  const VgDiagram d = damping_diagram(m, u, modes, progress);
  const size_t nu = u.size(), nm = d.modes.size();
  py::array_t<std::complex<double>> ev({nm, nu});
  py::array_t<double> g({nm, nu}), w({nm, nu}), pitch({nm, nu});
  for (size_t k = 0; k < nm; ++k)
    for (size_t j = 0; j < nu; ++j) {
      const VgSample& s = d.modes[k].samples[j];
      ev.mutable_at(k, j) = s.lambda, g.mutable_at(k, j) = s.damping(), w.mutable_at(k, j) = s.frequency_ratio();
      pitch.mutable_at(k, j) = s.pitch_fraction;
    }
  py::list crossings;
  for (const VgCrossing& x : d.crossings)
    crossings.append(py::dict(py::arg("mode") = x.mode < 0 ? py::object(py::none()) : py::object(py::int_(x.mode + 1)),
                              py::arg("kind") = x.mode < 0 ? "static divergence" : "hopf", py::arg("ubar") = x.ubar,
                              py::arg("omega") = x.omega, py::arg("destabilising") = x.destabilising));
  py::dict out(py::arg("ubar") = array(u), py::arg("eigenvalues") = ev, py::arg("damping") = g,
               py::arg("omega_over_omega_alpha") = w, py::arg("pitch_fraction") = pitch, py::arg("crossings") = crossings,
               py::arg("min_overlap") = d.min_overlap, py::arg("alpha_inf_deg") = c.flow.alpha_deg,
               py::arg("system") = m.symmetric ? "symmetric" : "general");
  if (!m.symmetric) {
    std::vector<double> a;
    for (double x : d.equilibrium_alpha) a.push_back(x * 180 / M_PI);
    out["equilibrium_alpha_deg"] = array(a);
    out["static_margin"] = array(d.static_margin);
  }
  return out;
}

// hopf sweep --levels: every Mach number on each level, the Richardson extrapolate and the GCI band.
py::dict sweep_levels(const std::string& path, const std::vector<std::string>& levels, py::object mach) {
  check_level_list(levels, "hopf.sweep_levels: levels");
  Overrides o;
  if (py::isinstance<py::str>(mach)) o.mach_list = mach.cast<std::string>();
  Case c = load(path, o);
  if (!mach.is_none() && !o.mach_list) c.sweep.mach = mach.cast<std::vector<double>>(), check_mach_list(c.sweep.mach);
  const Comm comm;
  std::vector<std::shared_ptr<const Layout>> layouts;
  for (const std::string& l : levels) {
    Case cl = c;
    cl.level = l;
    layouts.push_back(make_layout(case_grid(cl), comm, c.partition));
  }
  const LevelSweeps s = run_level_sweeps(model_params(c), c.sweep, levels, layouts, comm);
  const std::vector<ConvergencePoint> table = convergence_table(s);
  std::vector<double> M, U, W, ext, order, gci, low, high;
  py::list kind;
  for (const ConvergencePoint& p : table) {
    M.push_back(p.mach);
    U.insert(U.end(), p.ubar.begin(), p.ubar.end()), W.insert(W.end(), p.omega.begin(), p.omega.end());
    ext.push_back(p.ubar_band.extrapolated), order.push_back(p.ubar_band.observed_order), gci.push_back(p.ubar_band.gci);
    low.push_back(p.ubar_band.low), high.push_back(p.ubar_band.high), kind.append(p.ubar_band.kind);
  }
  return py::dict(py::arg("levels") = levels, py::arg("mach") = array(M), py::arg("ubar") = array(U, M.size(), levels.size()),
                  py::arg("omega") = array(W, M.size(), levels.size()), py::arg("ubar_extrapolated") = array(ext),
                  py::arg("observed_order") = array(order), py::arg("gci") = array(gci), py::arg("ubar_low") = array(low),
                  py::arg("ubar_high") = array(high), py::arg("convergence") = kind);
}

py::dict sweep(const std::string& path, std::optional<std::string> level, py::object mach, std::optional<double> alpha,
               bool lyapunov) {
  Overrides o;
  o.level = level, o.alpha_deg = alpha;
  if (py::isinstance<py::str>(mach)) o.mach_list = mach.cast<std::string>();
  Case c = load(path, o);
  if (!mach.is_none() && !o.mach_list) c.sweep.mach = mach.cast<std::vector<double>>(), check_mach_list(c.sweep.mach);
  c.sweep.lyapunov = c.sweep.lyapunov || lyapunov;
  const Comm comm;
  const std::vector<SweepPoint> pts = by_mach(run_sweep(model_params(c), c.sweep, make_layout(case_grid(c), comm, c.partition), comm));
  std::vector<double> M, U, W;
  py::list list;
  std::vector<bool> converged;
  for (const SweepPoint& p : pts) {
    M.push_back(p.mach), U.push_back(p.ubar), W.push_back(p.omega), converged.push_back(p.converged);
    py::dict d(py::arg("mach") = p.mach, py::arg("ubar") = p.ubar, py::arg("omega") = p.omega,
               py::arg("converged") = p.converged, py::arg("inserted") = p.inserted, py::arg("reason") = p.reason,
               py::arg("newton_iterations") = p.newton_iterations, py::arg("wall_s") = p.wall_s);
    if (p.has_lyapunov)
      for (auto item : criticality_dict(p.lyapunov_l1, p.lyapunov_step_sensitivity, p.criticality(), p.dreal_dubar,
                                        p.lco_pitch_amplitude_coefficient, p.lco_plunge_amplitude_coefficient))
        d[item.first] = item.second;
    if (p.equilibrium.size() == 4) {
      d["equilibrium_h"] = p.equilibrium[kH], d["equilibrium_alpha_deg"] = p.equilibrium[kAlpha] * 180 / M_PI;
      d["equilibrium_static_margin"] = p.static_margin;
    }
    list.append(d);
  }
  return py::dict(py::arg("level") = c.level, py::arg("mu_s") = c.structure.mu_s, py::arg("mach") = array(M),
                  py::arg("ubar") = array(U), py::arg("omega") = array(W),
                  py::arg("converged") = py::module_::import("numpy").attr("array")(converged, "bool"), py::arg("points") = list);
}

py::dict trace(const std::string& path, double mach_from, double mach_to, std::optional<std::string> level,
               std::optional<double> alpha, bool progress) {
  Overrides o;
  o.level = level, o.alpha_deg = alpha;
  const Case c = load(path, o);
  check_value("mach_from", mach_from, open(0.0, 1.0, "must be a Mach number in (0, 1)"));
  check_value("mach_to", mach_to, open(0.0, 1.0, "must be a Mach number in (0, 1)"));
  if (mach_from == mach_to) throw InputError("mach_from and mach_to are both " + std::to_string(mach_to) + ": nothing to trace");
  const Comm comm;
  TraceParams tp = c.trace;
  tp.stations = c.sweep.mach;
  const FlutterTrace t = run_trace(model_params(c), tp, mach_from, mach_to, make_layout(case_grid(c), comm, c.partition), comm,
                                   {}, {}, progress);
  std::vector<double> M, U, W, S;
  std::vector<bool> station;
  for (const SweepPoint& p : t.points)
    M.push_back(p.mach), U.push_back(p.ubar), W.push_back(p.omega), S.push_back(p.arclength), station.push_back(p.trace_station);
  py::list folds;
  for (const CurveFold& f : t.folds)
    folds.append(py::dict(py::arg("mach") = f.nu, py::arg("ubar") = f.mu, py::arg("omega") = f.omega,
                          py::arg("located") = f.located, py::arg("turns_back") = f.maximum, py::arg("solves") = f.solves));
  return py::dict(py::arg("level") = c.level, py::arg("mach") = array(M), py::arg("ubar") = array(U), py::arg("omega") = array(W),
                  py::arg("arclength") = array(S), py::arg("station") = py::module_::import("numpy").attr("array")(station, "bool"),
                  py::arg("folds") = folds, py::arg("reached_end") = t.reached_end, py::arg("reason") = t.reason,
                  py::arg("wall_s") = t.wall_s);
}

py::dict march(const std::string& path, double ubar, std::optional<std::string> level, std::optional<double> mach,
               std::optional<double> alpha, std::optional<int> cycles, std::optional<double> dt, bool progress) {
  Overrides o;
  o.level = level, o.mach = mach, o.alpha_deg = alpha, o.cycles = cycles, o.dt = dt;
  const Case c = load(path, o);
  check_value("ubar", ubar, positive("must be a positive number"));
  const Comm comm;
  const int per_cycle = steps_per_cycle(c.march, c.march.period_omega > 0 ? c.march.period_omega : c.hopf.omega_start);
  CoupledModel m = model_of(c, comm, false);
  const Response r = respond(m, c.march, ubar, per_cycle, c.march.cycles, progress);
  std::vector<double> t, h, a, cl, cm;
  for (const MarchSample& s : r.run.history) t.push_back(s.t), h.push_back(s.h), a.push_back(s.alpha), cl.push_back(s.CL), cm.push_back(s.CM);
  return py::dict(py::arg("ubar") = ubar, py::arg("ok") = r.ok(), py::arg("reason") = r.run.ok ? r.fit.reason : r.run.reason,
                  py::arg("growth_rate") = r.fit.growth_rate, py::arg("frequency") = r.fit.frequency,
                  py::arg("decays") = r.decays(), py::arg("t") = array(t), py::arg("h") = array(h), py::arg("alpha") = array(a),
                  py::arg("CL") = array(cl), py::arg("CM") = array(cm));
}

}  // namespace

PYBIND11_MODULE(hopf, mod) {
  mod.doc() = "hopf: flutter boundaries as Hopf bifurcation points of the coupled Euler / pitch-plunge system";
  int ready = 0;
  MPI_Initialized(&ready);
  if (!ready) {  // a single process, or under mpirun: MPI is started here and ended at exit
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    py::module_::import("atexit").attr("register")(py::cpp_function([] {
      int done = 0;
      MPI_Finalized(&done);
      if (!done) MPI_Finalize();
    }));
  }
  // The error classes of blocks/error.hpp: hopf.Error and below it hopf.InputError (also a ValueError),
  // hopf.SolveError, hopf.Interrupted (also a KeyboardInterrupt) and hopf.InternalError.
  static PyObject* classes[4] = {};
  auto add = [&](const char* name, PyObject* bases) {
    PyObject* t = PyErr_NewException((std::string("hopf.") + name).c_str(), bases, nullptr);
    mod.add_object(name, py::handle(t));
    return t;
  };
  PyObject* error = add("Error", PyExc_Exception);
  classes[int(ErrorKind::input)] = add("InputError", py::make_tuple(py::handle(error), py::handle(PyExc_ValueError)).release().ptr());
  classes[int(ErrorKind::solve)] = add("SolveError", error);
  classes[int(ErrorKind::interrupted)] =
      add("Interrupted", py::make_tuple(py::handle(error), py::handle(PyExc_KeyboardInterrupt)).release().ptr());
  classes[int(ErrorKind::internal)] = add("InternalError", error);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      PyErr_SetString(classes[int(e.kind())], e.what());
    }
  });
  mod.def("rank", [] { return Comm().rank(); }, "this process's MPI rank");
  mod.def("size", [] { return Comm().size(); }, "the number of MPI ranks");
  mod.def("keys", &case_keys_markdown, "the case-file keys with defaults, ranges and meaning (Markdown)");
  mod.def("mesh", &mesh, "the grid at a level: blocks of point coordinates", py::arg("case"), py::arg("level") = py::none());
  mod.def("steady", &steady, "the steady Euler flow: loads and the state (cells x 4)", py::arg("case"),
          py::arg("level") = py::none(), py::arg("mach") = py::none(), py::arg("alpha") = py::none(), py::arg("progress") = false);
  mod.def("point", &point, "the Hopf (flutter) point at one Mach number (at incidence: the general system)", py::arg("case"),
          py::arg("level") = py::none(), py::arg("mach") = py::none(), py::arg("alpha") = py::none(),
          py::arg("progress") = false, py::arg("lyapunov") = false);
  mod.def("static", &static_of, "the static aeroelastic equilibrium at Ubar: deflection, loads, aerodynamic stiffness",
          py::arg("case"), py::arg("ubar"), py::arg("level") = py::none(), py::arg("mach") = py::none(),
          py::arg("alpha") = py::none(), py::arg("progress") = false);
  mod.def("spectrum", &spectrum_of, "eigenvalues of the coupled Jacobian at Ubar, largest real part first", py::arg("case"),
          py::arg("ubar"), py::arg("level") = py::none(), py::arg("mach") = py::none(), py::arg("alpha") = py::none(),
          py::arg("count") = 10,
          py::arg("shift") = py::none());
  mod.def("vg", &vg, "damping diagram: the modes' eigenvalues along Ubar (a list or 'LO:HI:N'), rows = modes",
          py::arg("case"), py::arg("ubar"), py::arg("level") = py::none(), py::arg("mach") = py::none(), py::arg("modes") = 2,
          py::arg("progress") = false, py::arg("alpha") = py::none());  // alpha last: positional calls keep their meaning
  mod.def("sweep", &sweep, "the flutter boundary over a Mach list (a list or '0.5:0.95:0.05'; default the case's)",
          py::arg("case"), py::arg("level") = py::none(), py::arg("mach") = py::none(), py::arg("alpha") = py::none(),
          py::arg("lyapunov") = false);
  mod.def("sweep_levels", &sweep_levels, "the flutter boundary on each grid level (coarsest first) with the Richardson "
          "extrapolate and the GCI band (hopf sweep --levels); ubar, omega: rows = Mach numbers, columns = levels",
          py::arg("case"), py::arg("levels"), py::arg("mach") = py::none());
  mod.def("trace", &trace, "the flutter boundary followed by arclength in (Mach, Ubar) from mach_from to mach_to: points in "
          "trace order (station: at a sweep.mach number), folds", py::arg("case"), py::arg("mach_from"), py::arg("mach_to"),
          py::arg("level") = py::none(), py::arg("alpha") = py::none(), py::arg("progress") = false);
  mod.def("march", &march, "a coupled time-marching response at Ubar: growth rate, frequency, histories", py::arg("case"),
          py::arg("ubar"), py::arg("level") = py::none(), py::arg("mach") = py::none(), py::arg("alpha") = py::none(),
          py::arg("cycles") = py::none(),
          py::arg("dt") = py::none(), py::arg("progress") = false);
}
