#include "src/flutter/criticality.hpp"

#include <chrono>

#include "src/flutter/spectrum.hpp"

namespace hopf {
namespace {

// The coupled residual about (w0, w_s = 0) along global directions; fluid and structure in the global
// layout of CoupledModel::gather.
class AirfoilNonlinearity : public HopfNonlinearity {
 public:
  AirfoilNonlinearity(CoupledModel& m, double ubar) : m_(m), ubar_(ubar) {}
  const Comm& comm() const override { return m_.comm(); }
  Eigen::SparseMatrix<double> jacobian() override { return coupled_jacobian(m_, ubar_); }
  int border() const override { return 4; }
  Eigen::VectorXcd dA_dubar(const Eigen::VectorXcd& x) const override {  // eq. (22): the structure's rows only
    Eigen::VectorXcd y = Eigen::VectorXcd::Zero(x.size());
    y.tail(4) = m_.problem->structure().A_mu(ubar_).cast<std::complex<double>>() * x.tail(4);
    return y;
  }
  // hopf.lyapunov_step along directions of unit max-norm: the conserved variables (free-stream density 1)
  // and the structure (radians, chords) alike.
  double step() const override { return m_.params.hopf.lyapunov_step; }
  std::vector<Eigen::VectorXd> residual_along(const Eigen::VectorXd& v, const std::vector<double>& t) override {
    Euler& E = *m_.euler;
    const int nc = m_.cells();
    std::vector<double> g(size_t(4) * nc + 4, 0.0);
    if (comm().root()) g.assign(v.data(), v.data() + v.size());
    const VectorXd x = m_.scatter(g);
    std::vector<double> xs(g.end() - 4, g.end());
    comm().broadcast(xs);
    Field u = E.make_field(), wf = E.make_field(), Rf = E.make_field();
    E.scatter(x.data(), u);
    std::vector<Eigen::VectorXd> out;
    for (double tk : t) {
      for (size_t s = 0; s < wf.slots() * 4; ++s) wf.data()[s] = m_.w0->data()[s] + tk * u.data()[s];
      const Eigen::Vector4d ws = tk * Eigen::Map<const Eigen::Vector4d>(xs.data());
      Eigen::Vector4d Rs;
      m_.problem->coupled_residual(wf, ws, ubar_, Rf, Rs);
      VectorXd local(m_.problem->a_size());
      E.gather(Rf, local.data());
      if (comm().root()) local.tail(4) = Rs;
      std::vector<double> G = m_.gather(local);
      if (comm().root()) out.push_back(Eigen::Map<Eigen::VectorXd>(G.data(), Eigen::Index(G.size())));
    }
    return out;
  }

 private:
  CoupledModel& m_;
  double ubar_;
};

}  // namespace

std::unique_ptr<HopfNonlinearity> airfoil_nonlinearity(CoupledModel& m, double ubar) {
  return std::make_unique<AirfoilNonlinearity>(m, ubar);
}

Criticality criticality(CoupledModel& m, double ubar, double omega) {
  require_symmetric(m, "the first Lyapunov coefficient");
  const auto t0 = std::chrono::steady_clock::now();
  AirfoilNonlinearity s(m, ubar);
  Criticality c;
  c.lyapunov = first_lyapunov(s, omega);
  std::vector<double> amp{0.0, 0.0};
  if (m.comm().root()) {
    const Eigen::Index n = c.lyapunov.amplitude_coefficient.size();
    amp = {c.lyapunov.amplitude_coefficient[n - 4 + kAlpha], c.lyapunov.amplitude_coefficient[n - 4 + kH]};
  }
  m.comm().broadcast(amp);
  c.pitch_amplitude_coefficient = amp[0], c.plunge_amplitude_coefficient = amp[1];
  c.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return c;
}

}  // namespace hopf
