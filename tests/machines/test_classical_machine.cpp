// Classical machine (constant E' behind X'd, swing equation; Kundur 1994 §5.1, §12.3): initial
// point, Jacobian, and the SMIB swing frequency against the closed form of Kundur §12.3,
// ω_n = sqrt(ω_s K_s / 2H), K_s = E' E_B cos δ_0 / X_T.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include <Eigen/Dense>

#include "engine/held_value.hpp"
#include "test_exciter_governor_util.hpp"
#include "engine/jacobian_check.hpp"
#include "engine/simulator.hpp"
#include "grid/phasor_bus.hpp"
#include "machines/classical_machine.hpp"
#include "machines/infinite_bus.hpp"

using namespace tcsim;
using namespace tcsim::machines;
using cplx = std::complex<double>;

namespace {

constexpr double kSsys = 100.0, kF = 60.0, kWs = 2 * M_PI * kF;

ClassicalMachineParams params(double H = 3.5, double D = 0.0, double Ra = 0.0) {
  ClassicalMachineParams p;
  p.S_mva = 2220;  // the SMIB data of Kundur §12.3: 2220 MVA, 24 kV, X'd = 0.3, H = 3.5 s, X_E = 0.65
  p.V_kv = 24;
  p.H_s = H;
  p.D_pu = D;
  p.Xd_p_pu = 0.3;
  p.Ra_pu = Ra;
  return p;
}

// Machine at bus T (24 kV level) behind x_e (machine base) from an infinite bus 1∠0.
struct Smib {
  engine::System sys;
  ClassicalMachine* gen = nullptr;
  engine::HeldValue* pm = nullptr;
  cplx v_t, s_t;
  Smib(const ClassicalMachineParams& p, double p_mach, double vt, double x_e_mach, double bus_kv = 24) {
    const double ratio = kSsys / p.S_mva;
    const double kv = p.V_kv / bus_kv;
    const double x_e = x_e_mach * ratio * kv * kv;  // system base on the bus kV
    const double p_sys = p_mach / ratio;
    const double theta = std::asin(p_sys * x_e / vt);
    v_t = std::polar(vt, theta);
    s_t = v_t * std::conj((v_t - 1.0) / cplx(0, x_e));
    sys.emplace<grid::PhasorBus>("T", v_t);
    gen = &sys.emplace<ClassicalMachine>("G1", p,
                                         ClassicalMachineSetup{.bus = "T", .s_system_mva = kSsys, .f_hz = kF,
                                                               .bus_v_kv = bus_kv, .v_terminal = v_t, .s_terminal = s_t});
    sys.emplace<InfiniteBus>("inf", "T", cplx(1.0, 0.0), cplx(0, x_e));
    pm = &sys.emplace<engine::HeldValue>("gov", "G1", "gen.G1.pm");
    sys.finalise();
  }
};

// Eigenvalues of the linearised DAE with the algebraic variables eliminated.
Eigen::VectorXcd modes(engine::System& sys) {
  return machines::testing::reduced_eigenvalues(sys);
}

}  // namespace

TEST(ClassicalMachine, ResidualZeroAfterInitialisation) {
  for (double bus_kv : {24.0, 22.0}) {  // machine base = bus base, and a 24 kV machine on a 22 kV bus
    Smib m(params(3.5, 0.0, 0.003), 0.9, 1.0, 0.65, bus_kv);
    std::vector<double> y, yp;
    m.sys.initialise(y, yp);
    const auto rep = m.sys.residual_report(0, y.data(), yp.data());
    EXPECT_LT(rep.max_abs, 1e-10) << rep.str();
    const auto& names = m.sys.signal_names();
    std::vector<double> out(names.size());
    m.sys.signals(0, y.data(), yp.data(), out.data());
    auto sig = [&](const std::string& s) -> double {
      for (size_t k = 0; k < names.size(); ++k)
        if (names[k] == s) return out[k];
      ADD_FAILURE() << s;
      return NAN;
    };
    EXPECT_NEAR(sig("gen.G1.p_mw"), m.s_t.real() * kSsys, 1e-8);
    EXPECT_NEAR(sig("gen.G1.q_mvar"), m.s_t.imag() * kSsys, 1e-8);
    EXPECT_NEAR(sig("gen.G1.omega_pu"), 1.0, 0.0);
    EXPECT_NEAR(sig("gen.G1.vt_pu"), 1.0 * bus_kv / 24.0, 1e-12);  // |V| = 1 pu of the bus, on the machine's kV
    EXPECT_NEAR(m.gen->pm0(), 0.9 + 0.003 * std::norm(std::conj(m.s_t / m.v_t) * (kSsys / 2220.0) * (24.0 / bus_kv)), 1e-9);
  }
}

TEST(ClassicalMachine, JacobianMatchesFiniteDifferences) {
  Smib m(params(3.5, 2.0, 0.003), 0.9, 1.0, 0.65);
  std::vector<double> y, yp;
  m.sys.initialise(y, yp);
  // Away from equilibrium so every term is exercised.
  for (size_t k = 0; k < y.size(); ++k) y[k] += 0.01 * std::sin(1.0 + k), yp[k] += 0.02 * std::cos(2.0 + k);
  const auto chk = engine::check_jacobian(m.sys, 0.3, y, yp, 13.0);
  EXPECT_LT(chk.max_rel_error, 1e-6) << chk.str(m.sys);
  EXPECT_EQ(chk.missing_entries, 0);
}

TEST(ClassicalMachine, SmibSwingFrequencyMatchesClosedForm) {
  // Kundur §12.3 (SMIB, classical model): ω_n = sqrt(ω_s K_s / 2H), K_s = E' E_B cos δ_0 / X_T,
  // X_T = X'd + X_e. With D = 0 the only damping is the P_m/ω term (≈ P_m/(4H ω_n) relative).
  const auto p = params(3.5);
  Smib m(p, 0.9, 1.0, 0.65);
  const auto lam = modes(m.sys);
  std::vector<double> y, yp;
  m.sys.initialise(y, yp);
  const double Ks = m.gen->e_mag() * 1.0 * std::cos(m.gen->delta0()) / (p.Xd_p_pu + 0.65);
  const double wn = std::sqrt(kWs * Ks / (2 * p.H_s));
  double wd = -1;
  for (const auto& l : lam)
    if (l.imag() > 1.0) wd = std::abs(l);
  ASSERT_GT(wd, 0);
  RecordProperty("omega_n_closed_form", std::to_string(wn));
  RecordProperty("omega_n_linearised", std::to_string(wd));
  EXPECT_NEAR(wd / wn, 1.0, 1e-6);  // |λ| = ω_n exactly: the P_m/ω term only damps

  // Time domain: a small P_m step, period of the speed oscillation.
  m.pm->add_step(0.1, 0.005);
  engine::Simulator sim(m.sys, {.rtol = 1e-9, .atol = 1e-11, .record_dt = 0.001});
  const auto& names = m.sys.signal_names();
  std::vector<double> out(names.size());
  size_t iw = 0;
  while (names[iw] != "gen.G1.omega_pu") ++iw;
  std::vector<double> t, w;
  engine::Observer obs{[&](double tt, const double* yy, const double* yyp) {
                         m.sys.signals(tt, yy, yyp, out.data());
                         t.push_back(tt);
                         w.push_back(out[iw] - 1.0);
                       },
                       nullptr};
  const auto res = sim.run(0.0, 5.1, y, yp, obs);
  ASSERT_TRUE(res.ok) << res.message;
  std::vector<double> up;  // upward zero crossings of Δω after the step
  for (size_t k = 1; k < t.size(); ++k)
    if (t[k] > 0.15 && w[k - 1] < 0 && w[k] >= 0) up.push_back(t[k - 1] - w[k - 1] / (w[k] - w[k - 1]) * (t[k] - t[k - 1]));
  ASSERT_GE(up.size(), 3u);
  const double f_meas = (up.size() - 1) / (up.back() - up.front());
  EXPECT_NEAR(2 * M_PI * f_meas / wn, 1.0, 0.01);
}

TEST(ClassicalMachine, RejectsBadData) {
  auto p = params();
  p.H_s = 0;
  EXPECT_THROW(ClassicalMachine("G", p, ClassicalMachineSetup{.bus = "T"}), std::invalid_argument);
}
