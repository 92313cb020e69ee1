// Single machine on an infinite bus (issue 3, "Eigenvalue analysis" tests): tcsim's eigenvalue of
// the detailed 7th-order machine (phasor mode) against the hand-derived classical
// electromechanical mode, and against a time simulation of the same case.
//
// Lives in its own test directory because it needs tcsim_machines, which test_analysis (linked
// with tcsim_analysis only, the layer rule) does not link; a directory without a layer library
// links tcsim_core (tests/CMakeLists.txt).
//
// Classical model (Kundur §12.3, Example 12.2): constant E' behind X'_d, R_a and saliency
// neglected, no damper or field-flux dynamics, ω = 1 in the network, infinite bus V∠0:
//   P_e = E' V sin δ' / X,  X = X'_d + X_e,  K_s = dP_e/dδ' = E' V cos δ'_0 / X,
//   2H/ω_s Δδ'' = −K_s Δδ'   =>   ω_n = sqrt(ω_s K_s / 2H)  (rad/s),
// with E'∠δ'_0 = V_t + (R_a + jX'_d) I from the power-flow point (everything on the machine base).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "analysis/modal.hpp"
#include "analysis/prony.hpp"
#include "engine/held_value.hpp"
#include "engine/simulator.hpp"
#include "grid/phasor_bus.hpp"
#include "machines/infinite_bus.hpp"
#include "machines/sync_machine.hpp"

using namespace tcsim;
using namespace tcsim::machines;
using cplx = std::complex<double>;

namespace {

constexpr double kSsys = 100.0, kF = 60.0, kWs = 2 * M_PI * kF;

// Machine at bus T behind X_e (machine base) from the infinite bus 1∠0, output p (machine base) at
// terminal voltage |V_t| = vt; constant field voltage and mechanical power (HeldValue).
struct Smib {
  engine::System sys;
  SyncMachine* gen = nullptr;
  engine::HeldValue* pm = nullptr;
  cplx v_t, i_mach;  // terminal voltage (system base = machine base in kV here), machine-base current
  Smib(const SyncMachineParams& p, double p_mach, double vt, double x_e_mach) {
    const double ratio = kSsys / p.S_mva;
    const double x_e = x_e_mach * ratio;  // system base
    const double theta = std::asin(p_mach / ratio * x_e / vt);
    v_t = std::polar(vt, theta);
    const cplx i_sys = (v_t - 1.0) / cplx(0, x_e);
    i_mach = i_sys * ratio;
    sys.emplace<grid::PhasorBus>("T", v_t);
    gen = &sys.emplace<SyncMachine>("G1", p,
                                    SyncMachineSetup{.bus = "T", .s_system_mva = kSsys, .f_hz = kF,
                                                     .v_terminal = v_t, .s_terminal = v_t * std::conj(i_sys)});
    sys.emplace<InfiniteBus>("inf", "T", cplx(1.0, 0.0), cplx(0, x_e));
    sys.emplace<engine::HeldValue>("exc", "G1", "gen.G1.efd");
    pm = &sys.emplace<engine::HeldValue>("gov", "G1", "gen.G1.pm");
    sys.finalise();
  }
  // Classical ω_n (rad/s).
  double classical_wn(const SyncMachineParams& p, double x_e_mach) const {
    const cplx Ep = v_t + cplx(p.Ra_pu, p.Xd_p_pu) * i_mach;  // infinite bus at angle 0
    const double Ks = std::abs(Ep) * 1.0 * std::cos(std::arg(Ep)) / (p.Xd_p_pu + x_e_mach);
    return std::sqrt(kWs * Ks / (2 * p.H_s));
  }
};

SyncMachineParams kundur_machine() {
  SyncMachineParams p;  // defaults: Kundur two-area machine (Example 12.6), 900 MVA, 20 kV, H = 6.5
  p.S_mva = 900;
  p.V_kv = 20;
  p.H_s = 6.5;
  return p;
}

// The electromechanical mode: the oscillatory pair in which the rotor angle participates most.
const analysis::Mode& electromechanical(const analysis::ModalResult& r, int delta_state) {
  const analysis::Mode* best = nullptr;
  double pbest = -1;
  for (size_t i = 0; i < r.modes.size(); ++i)
    if (r.modes[i].imag > 0 && r.participation(delta_state, static_cast<Eigen::Index>(i)) > pbest) {
      pbest = r.participation(delta_state, static_cast<Eigen::Index>(i));
      best = &r.modes[i];
    }
  return *best;
}

struct SmibModes {
  analysis::ModalResult r;
  int delta = -1, omega = -1;
};

SmibModes analyse(Smib& m) {
  std::vector<double> y, yp;
  m.sys.initialise(y, yp);
  const auto lin = analysis::linearise(m.sys, 0.0, y, {.equilibrium_tol = 1e-8});
  SmibModes s{analysis::modal_analysis(lin)};
  for (size_t k = 0; k < lin.states.size(); ++k) {
    if (lin.states[k] == "gen.G1.delta") s.delta = static_cast<int>(k);
    if (lin.states[k] == "gen.G1.omega") s.omega = static_cast<int>(k);
  }
  return s;
}

}  // namespace

TEST(SmibModes, NearClassicalMachineMatchesClassicalFormula) {
  // Make the detailed machine satisfy the classical assumptions as far as its structure allows:
  // no saliency in the transient reactance (X'_q = X'_d, X_q = X_d), R_a = 0, D = 0, and field/
  // q-axis transient fluxes that cannot move within a swing period (T'_d0 = T'_q0 = 1000 s), so E'
  // behind X'_d is constant. The damper windings remain (T''_0 of tens of ms: at 1-2 Hz they sit
  // near their transient limit), so the residual gap is their effect.
  auto p = kundur_machine();
  p.Ra_pu = 0;
  p.Xq_pu = p.Xd_pu;
  p.Xq_p_pu = p.Xd_p_pu;
  p.Xq_pp_pu = p.Xd_pp_pu;
  p.Td0_p_s = p.Tq0_p_s = 1000;
  const double x_e = 0.3, p0 = 700.0 / 900.0;
  Smib m(p, p0, 1.03, x_e);
  const auto s = analyse(m);
  ASSERT_GE(s.delta, 0);
  // Phasor mode: δ, ω and the four rotor fluxes are the states; the stator and mutual fluxes,
  // ψ_0 and the bus voltage are eliminated.
  EXPECT_EQ(s.r.states.size(), 6u);
  const auto& em = electromechanical(s.r, s.delta);
  const double wn = m.classical_wn(p, x_e);
  const double wn_eig = std::abs(em.lambda);
  std::printf("near-classical SMIB: eigenvalue %.4f%+.4fj (|λ| %.4f rad/s, %.4f Hz, %.2f %%), classical ω_n %.4f rad/s (%.4f Hz)\n",
              em.real, em.imag, wn_eig, em.freq_hz, em.damping_pct, wn, wn / (2 * M_PI));
  EXPECT_NEAR(wn_eig / wn, 1.0, 0.005);  // measured 0.24 %
  // δ and ω dominate the mode, and it is damped (dampers) but lightly.
  ASSERT_GE(em.dominant.size(), 2u);
  const std::string top2 = s.r.states[em.dominant[0].state] + "," + s.r.states[em.dominant[1].state];
  EXPECT_TRUE(top2 == "gen.G1.delta,gen.G1.omega" || top2 == "gen.G1.omega,gen.G1.delta") << top2;
  EXPECT_GT(em.damping_pct, 0);
  EXPECT_LT(em.damping_pct, 20);
}

TEST(SmibModes, KundurMachineEigenvalueVsClassicalAndSimulation) {
  // Kundur two-area machine data as is (salient transient reactances, T'_d0 = 8 s, R_a = 0.0025).
  // The classical formula now only estimates the mode (it ignores field-flux variation, the
  // q-axis transient reactance and the dampers); the linearisation must agree with a
  // small-disturbance time simulation of the same model.
  const auto p = kundur_machine();
  const double x_e = 0.3, p0 = 700.0 / 900.0;
  Smib m(p, p0, 1.03, x_e);
  const auto s = analyse(m);
  const auto& em = electromechanical(s.r, s.delta);
  const double wn = m.classical_wn(p, x_e);
  const std::string summary = analysis::mode_summary(s.r);
  std::printf("Kundur-machine SMIB: eigenvalue %.4f%+.4fj (%.4f Hz, %.2f %%), classical %.4f Hz\n%s", em.real, em.imag,
              em.freq_hz, em.damping_pct, wn / (2 * M_PI), summary.c_str());
  EXPECT_NEAR(std::abs(em.lambda) / wn, 1.0, 0.10);  // measured 7 % (1.032 vs 1.111 Hz)

  // Time simulation: Pm step of 0.01 pu at 0.1 s, Prony on Δω over [0.1, 10.1] s.
  m.pm->add_step(0.1, 0.01);
  std::vector<double> y, yp;
  m.sys.initialise(y, yp);
  const int iw = m.gen->var_index(SyncMachine::omega);
  std::vector<double> t, w;
  engine::Simulator sim(m.sys, {.rtol = 1e-9, .atol = 1e-11, .record_dt = 0.01});
  const auto run = sim.run(0.0, 10.1, y, yp,
                           {[&](double tt, const double* yy, const double*) {
                              t.push_back(tt);
                              w.push_back(yy[iw] - 1.0);
                            },
                            nullptr});
  ASSERT_TRUE(run.ok) << run.message;
  const auto fit = analysis::prony(analysis::resample_uniform(t, w, 0.1, 10.1, 0.01));
  const analysis::PronyMode* pm = nullptr;
  for (const auto& md : fit.modes)
    if (md.freq_hz > 0.3 && (!pm || md.energy > pm->energy)) pm = &md;
  ASSERT_NE(pm, nullptr);
  std::printf("  Prony of simulated Δω: %.4f Hz, %.2f %% (order %d, SNR %.1f dB)\n", pm->freq_hz, pm->damping_pct,
              fit.order, fit.snr_db);
  EXPECT_NEAR(pm->freq_hz / em.freq_hz, 1.0, 0.005);
  EXPECT_NEAR(pm->damping_pct, em.damping_pct, 0.3);
}
