// Synchronous machine (issue 3): parameter conversion, initialisation, Jacobian, and the classic
// validations: open-circuit field step, steady-state torque-angle relation, undisturbed and
// small-disturbance single-machine-infinite-bus runs. Data: Kundur two-area machines
// (Kundur 1994 Example 12.6 via CRESYM colib and Dynawo, docs/data-sources.md: 900 MVA, 20 kV).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <map>

#include <Eigen/Dense>

#include "engine/held_value.hpp"
#include "test_exciter_governor_util.hpp"
#include "engine/jacobian_check.hpp"
#include "engine/simulator.hpp"
#include "grid/phasor_bus.hpp"
#include "machines/infinite_bus.hpp"
#include "machines/sync_machine.hpp"

using namespace tcsim;
using namespace tcsim::machines;
using cplx = std::complex<double>;

namespace {

constexpr double kSsys = 100.0, kF = 60.0, kWs = 2 * M_PI * kF;

std::string g3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

SyncMachineParams kundur(bool saturation) {
  SyncMachineParams p;  // defaults are the two-area data
  p.S_mva = 900;
  p.V_kv = 20;
  p.H_s = 6.5;
  if (saturation) {
    p.Asat = 0.015;
    p.Bsat = 9.6;
    p.psiT1_pu = 0.9;
  }
  return p;
}

// Machine at bus T behind x_e (machine base) from an infinite bus 1∠0; terminal |V| = vt and
// output p (machine base) fix the operating point.
struct Smib {
  engine::System sys;
  SyncMachine* gen = nullptr;
  engine::HeldValue *efd = nullptr, *pm = nullptr;
  cplx v_t, s_t;  // system base
  double x_e_mach;

  Smib(const SyncMachineParams& p, double p_mach, double vt, double x_e_mach_, Formulation form = Formulation::Phasor)
      : x_e_mach(x_e_mach_) {
    const double ratio = kSsys / p.S_mva;
    const double x_e = x_e_mach * ratio;  // system base
    const double p_sys = p_mach / ratio;
    const double theta = std::asin(p_sys * x_e / vt);
    v_t = std::polar(vt, theta);
    const cplx i = (v_t - 1.0) / cplx(0, x_e);
    s_t = v_t * std::conj(i);
    sys.emplace<grid::PhasorBus>("T", v_t);
    gen = &sys.emplace<SyncMachine>(
        "G1", p, SyncMachineSetup{.bus = "T", .s_system_mva = kSsys, .f_hz = kF, .formulation = form,
                                  .v_terminal = v_t, .s_terminal = s_t});
    sys.emplace<InfiniteBus>("inf", "T", cplx(1.0, 0.0), cplx(0, x_e));
    efd = &sys.emplace<engine::HeldValue>("exc", "G1", "gen.G1.efd");
    pm = &sys.emplace<engine::HeldValue>("gov", "G1", "gen.G1.pm");
    sys.finalise();
  }
};

struct Trace {
  std::vector<double> t;
  std::map<std::string, std::vector<double>> sig;
};

// A signal's value by name (the system's list also holds the buses' signals).
double signal(const engine::System& sys, const std::vector<double>& out, const std::string& name) {
  const auto& n = sys.signal_names();
  const auto it = std::find(n.begin(), n.end(), name);
  EXPECT_NE(it, n.end()) << name;
  return it == n.end() ? NAN : out[it - n.begin()];
}

engine::RunResult run(engine::System& sys, double t_end, Trace& tr, engine::SolverOptions opt = {}) {
  std::vector<double> y, yp;
  sys.initialise(y, yp);
  engine::Simulator sim(sys, opt);
  const auto& names = sys.signal_names();
  std::vector<double> out(names.size());
  engine::Observer obs{[&](double t, const double* yy, const double* yyp) {
                         sys.signals(t, yy, yyp, out.data());
                         tr.t.push_back(t);
                         for (size_t k = 0; k < names.size(); ++k) tr.sig[names[k]].push_back(out[k]);
                       },
                       nullptr};
  return sim.run(0.0, t_end, y, yp, obs);
}

// Frequency (Hz) of the complex eigenvalue pair between 0.3 and 3 Hz of the linearised DAE at its
// initial point: E ẏ + A y = 0 with E = dF/dy', A = dF/dy, reduced to the differential variables.
double electromechanical_mode_hz(engine::System& sys) {
  const Eigen::VectorXcd lam = machines::testing::reduced_eigenvalues(sys);
  double f = -1;
  for (const auto& l : lam)
    if (l.imag() > 2 * M_PI * 0.3 && l.imag() < 2 * M_PI * 3) f = l.imag() / (2 * M_PI);
  return f;
}

}  // namespace

// ---------------------------------------------------------------- parameters

TEST(SyncMachineParams, ExactConversionRoundTrips) {
  // Kundur two-area data, and Kundur's Example 3.1/4.1 machine (555 MVA, 24 kV).
  SyncMachineParams ex41 = kundur(false);
  ex41.Xd_pu = 1.81, ex41.Xq_pu = 1.76, ex41.Xl_pu = 0.16, ex41.Xd_p_pu = 0.3, ex41.Xq_p_pu = 0.65;
  ex41.Xd_pp_pu = 0.23, ex41.Xq_pp_pu = 0.25, ex41.Td0_p_s = 8.0, ex41.Tq0_p_s = 1.0;
  ex41.Td0_pp_s = 0.03, ex41.Tq0_pp_s = 0.07;
  for (const auto& p : {kundur(false), ex41}) {
    const auto f = to_fundamental(p, kF);
    const auto s = to_standard(f);
    auto rel = [](double a, double b) { return std::fabs(a - b) / std::fabs(b); };
    EXPECT_LT(rel(s.Xd, p.Xd_pu), 1e-12);
    EXPECT_LT(rel(s.Xd_p, p.Xd_p_pu), 1e-10);
    EXPECT_LT(rel(s.Xd_pp, p.Xd_pp_pu), 1e-10);
    EXPECT_LT(rel(s.Td0_p_s, p.Td0_p_s), 1e-10);
    EXPECT_LT(rel(s.Td0_pp_s, p.Td0_pp_s), 1e-10);
    EXPECT_LT(rel(s.Xq, p.Xq_pu), 1e-12);
    EXPECT_LT(rel(s.Xq_p, p.Xq_p_pu), 1e-10);
    EXPECT_LT(rel(s.Xq_pp, p.Xq_pp_pu), 1e-10);
    EXPECT_LT(rel(s.Tq0_p_s, p.Tq0_p_s), 1e-10);
    EXPECT_LT(rel(s.Tq0_pp_s, p.Tq0_pp_s), 1e-10);
    // Kundur eq. 4.15: X''d = Xd T'd T''d / (T'd0 T''d0) holds for the exact constants.
    EXPECT_LT(rel(s.Xd * s.Td_p_s * s.Td_pp_s / (s.Td0_p_s * s.Td0_pp_s), p.Xd_pp_pu), 1e-10);

    // Independent of T1..T6: the equivalent circuit's L_d(jw) against L_d N/D from the data.
    for (double w : {0.1, 1.0, 10.0, 100.0}) {  // rad/s
      const cplx s_pu(0, w / f.omega_base);     // per-unit-time Laplace variable
      auto ladder = [&](double a, double L1, double R1, double L2, double R2) {
        return f.L_l + 1.0 / (1.0 / a + 1.0 / (L1 + R1 / s_pu) + 1.0 / (L2 + R2 / s_pu));
      };
      const cplx jw(0, w);
      const double Tdp = p.Xd_p_pu * p.Td0_p_s / p.Xd_pu, Tdpp = p.Xd_pp_pu * p.Td0_pp_s / p.Xd_p_pu;
      const cplx Ld = p.Xd_pu * (1.0 + jw * Tdp) * (1.0 + jw * Tdpp) /
                      ((1.0 + jw * p.Td0_p_s) * (1.0 + jw * p.Td0_pp_s));
      EXPECT_LT(std::abs(ladder(f.L_adu, f.L_fd, f.R_fd, f.L_1d, f.R_1d) - Ld), 1e-10 * std::abs(Ld));
    }
  }
  // Exact vs classical (Kundur eq. 4.16 ff.) for the two-area machine, for the record: the
  // classical R_fd = (L_ad + L_fd)/T'd0 with L_fd from X'd = Xl + Lad Lfd/(Lad + Lfd).
  const auto f = to_fundamental(kundur(false), kF);
  const double Lad = 1.6, Lfd_cl = Lad * 0.1 / (Lad - 0.1), Rfd_cl = (Lad + Lfd_cl) / (kWs * 8.0);
  RecordProperty("L_fd_exact", g3(f.L_fd));
  RecordProperty("R_fd_exact", g3(f.R_fd));
  EXPECT_NEAR(f.L_fd / Lfd_cl, 1.0, 0.10);  // the classical approximation is off by a few percent
  EXPECT_NEAR(f.R_fd / Rfd_cl, 1.0, 0.10);
  std::printf("two-area machine: L_fd %.5f (classical %.5f), R_fd %.6f (classical %.6f), L_1d %.5f R_1d %.5f, L_1q %.5f R_1q %.5f, L_2q %.5f R_2q %.5f\n", f.L_fd, Lfd_cl, f.R_fd, Rfd_cl, f.L_1d, f.R_1d, f.L_1q, f.R_1q, f.L_2q, f.R_2q);
}

TEST(SyncMachineParams, InconsistentDataNamesTheKeys) {
  auto p = kundur(false);
  p.Xd_p_pu = 2.0;
  try {
    validate(p);
    FAIL();
  } catch (const MachineDataError& e) {
    EXPECT_NE(std::string(e.what()).find("Xd_pu > Xd_p_pu"), std::string::npos) << e.what();
  }
  p = kundur(false);
  p.Td0_pp_s = 9.0;
  EXPECT_THROW(validate(p), MachineDataError);
  p = kundur(false);
  p.Xq_pp_pu = 0.1;  // below Xl
  EXPECT_THROW(SyncMachine("G", p, {.bus = "T"}), MachineDataError);
}

// ---------------------------------------------------------------- initialisation

TEST(SyncMachine, ResidualZeroAfterInitialisation) {
  for (bool sat : {false, true}) {
    for (auto form : {Formulation::Phasor, Formulation::Emt}) {
      Smib m(kundur(sat), 700.0 / 900.0, 1.03, 0.3, form);
      std::vector<double> y, yp;
      m.sys.initialise(y, yp);
      const auto rep = m.sys.residual_report(0, y.data(), yp.data());
      EXPECT_LT(rep.max_abs, 1e-8) << "saturation " << sat << "\n" << rep.str();
      RecordProperty(std::string("init_residual_sat") + (sat ? "1" : "0") + (form == Formulation::Phasor ? "_phasor" : "_emt"),
                     g3(rep.max_abs));
      EXPECT_EQ(m.gen->saturated(), sat);  // ψ_at ≈ 1.1 > ψT1 = 0.9: the saturated branch is exercised
      // The power flow point is reproduced at the terminal.
      std::vector<double> out(m.sys.signal_names().size());
      m.sys.signals(0, y.data(), yp.data(), out.data());
      EXPECT_NEAR(signal(m.sys, out, "gen.G1.p_mw"), m.s_t.real() * kSsys, 1e-8);
      EXPECT_NEAR(signal(m.sys, out, "gen.G1.q_mvar"), m.s_t.imag() * kSsys, 1e-8);
      // ifd (exciter base) = E_fd in steady state
      EXPECT_NEAR(signal(m.sys, out, "gen.G1.ifd_pu"), m.gen->efd0(), 1e-12);
    }
  }
  // Saturation needs more field for the same terminal point.
  Smib a(kundur(false), 0.7, 1.03, 0.3), b(kundur(true), 0.7, 1.03, 0.3);
  std::vector<double> y, yp;
  a.sys.initialise(y, yp);
  b.sys.initialise(y, yp);
  EXPECT_GT(b.gen->efd0(), a.gen->efd0() * 1.02);  // 1.878 vs 1.812 at this point
}

TEST(SyncMachine, BusVoltageBaseDifferentFromRating) {
  // A 20 kV machine on a 22 kV-base bus: v_machine = v_bus / k_v, i_bus = i_machine S/S_sys / k_v.
  const auto p = kundur(true);
  engine::System sys;
  const cplx v0 = std::polar(0.95, 0.2), s0(6.0, 1.5);
  sys.emplace<grid::PhasorBus>("T", v0);
  auto& gen = sys.emplace<SyncMachine>("G1", p,
                                       SyncMachineSetup{.bus = "T", .s_system_mva = kSsys, .f_hz = kF, .bus_v_kv = 22.0,
                                                        .v_terminal = v0, .s_terminal = s0});
  // Load the bus with exactly the generated power as a constant impedance, so F = 0 is exact.
  sys.emplace<InfiniteBus>("load", "T", cplx(0, 0), std::norm(v0) / std::conj(s0));
  sys.emplace<engine::HeldValue>("exc", "G1", "gen.G1.efd");
  sys.emplace<engine::HeldValue>("gov", "G1", "gen.G1.pm");
  sys.finalise();
  std::vector<double> y, yp;
  sys.initialise(y, yp);
  EXPECT_LT(sys.residual_report(0, y.data(), yp.data()).max_abs, 1e-8);
  std::vector<double> out(sys.signal_names().size());
  sys.signals(0, y.data(), yp.data(), out.data());
  EXPECT_NEAR(signal(sys, out, "gen.G1.p_mw"), 600.0, 1e-7);
  EXPECT_NEAR(signal(sys, out, "gen.G1.q_mvar"), 150.0, 1e-7);
  EXPECT_NEAR(signal(sys, out, "gen.G1.vt_pu"), 0.95 * 22.0 / 20.0, 1e-12);  // on the machine's own base
  // P_m = P_terminal + R_a I², all on the machine base.
  const double i_mach = std::abs(s0) * (kSsys / p.S_mva) / (0.95 * 22.0 / 20.0);
  EXPECT_NEAR(gen.pm0(), 600.0 / 900.0 + p.Ra_pu * i_mach * i_mach, 1e-12);
}

// ---------------------------------------------------------------- Jacobian

TEST(SyncMachine, JacobianMatchesFiniteDifferences) {
  for (auto form : {Formulation::Phasor, Formulation::Emt}) {
    Smib m(kundur(true), 0.7, 1.03, 0.3, form);
    std::vector<double> y, yp;
    m.sys.initialise(y, yp);
    // Away from equilibrium: every state nudged, speed off nominal, derivatives non-zero.
    for (int k = 0; k < m.sys.size(); ++k) {
      y[k] *= 1.0 + 0.03 * std::sin(1.7 * k + 0.3);
      yp[k] = 0.1 * std::cos(0.9 * k);
    }
    y[m.gen->var_index(SyncMachine::omega)] = 1.013;
    ASSERT_TRUE(m.gen->saturated());
    const auto chk = engine::check_jacobian(m.sys, 0.2, y, yp, 17.0);
    EXPECT_LT(chk.max_rel_error, 1e-6) << chk.str(m.sys);
    EXPECT_EQ(chk.missing_entries, 0);

    // Which speed terms stay: phasor mode has no ω in the stator EMFs, EMT has ω ψ.
    const auto J = engine::dense_jacobian(m.sys, 0.2, y, yp, 1.0, 0.0);
    const int n = m.sys.size();
    const int row = m.gen->var_index(SyncMachine::psi_d), col = m.gen->var_index(SyncMachine::omega);
    const double dfd_dw = J[static_cast<size_t>(row) * n + col];  // row-major
    if (form == Formulation::Phasor)
      EXPECT_EQ(dfd_dw, 0.0);
    else
      EXPECT_NEAR(std::fabs(dfd_dw), std::fabs(y[m.gen->var_index(SyncMachine::psi_q)]), 1e-12);
  }
}

TEST(SyncMachine, JacobianInFlatSaturationMode) {
  // Open circuit right at ψ_at = ψT1: the power-flow point is Linear; move the field flux into
  // the flat segment (|m| between ψT1 and ψT1 + Asat) and let settle_modes pick the mode.
  auto p = kundur(true);
  for (bool round : {true, false}) {  // both branches of K_flat (round rotor, salient pole)
    p.saturate_q = round;
    engine::System sys;
    const cplx v0(0.9, 0.0), z(1e4, 0.0);
    sys.emplace<grid::PhasorBus>("T", v0);
    auto& gen = sys.emplace<SyncMachine>("G1", p,
                                         SyncMachineSetup{.bus = "T", .s_system_mva = kSsys, .f_hz = kF,
                                                          .v_terminal = v0 * 0.999999,  // just below ψT1: Linear
                                                          .s_terminal = 1e-4});
    sys.emplace<InfiniteBus>("load", "T", cplx(0, 0), z);
    sys.emplace<engine::HeldValue>("exc", "G1", "gen.G1.efd");
    sys.emplace<engine::HeldValue>("gov", "G1", "gen.G1.pm");
    sys.finalise();
    std::vector<double> y, yp;
    sys.initialise(y, yp);
    ASSERT_EQ(gen.sat_mode(), SyncMachine::SatMode::Linear);
    y[gen.var_index(SyncMachine::psi_fd)] += 0.5 * p.Asat * gen.fundamental().L_fd / gen.fundamental().L_adu;
    y[gen.var_index(SyncMachine::psi_ad)] += 0.5 * p.Asat;  // rough; settle_modes only needs the side
    EXPECT_TRUE(gen.settle_modes(0, y.data(), yp.data()));
    ASSERT_EQ(gen.sat_mode(), SyncMachine::SatMode::Flat);
    for (int k = 0; k < sys.size(); ++k) yp[k] = 0.05 * std::cos(1.3 * k);
    const auto chk = engine::check_jacobian(sys, 0.0, y, yp, 11.0);
    EXPECT_LT(chk.max_rel_error, 1e-6) << chk.str(sys);
    EXPECT_EQ(chk.missing_entries, 0);
  }
}

// ---------------------------------------------------------------- time-domain validations

TEST(SyncMachine, UndisturbedSmibStaysFlat) {
  Smib m(kundur(true), 700.0 / 900.0, 1.03, 0.3);
  Trace tr;
  const auto res = run(m.sys, 10.0, tr, {.rtol = 1e-8, .atol = 1e-10, .record_dt = 0.05});
  ASSERT_TRUE(res.ok) << res.message;
  const auto& d = tr.sig["gen.G1.delta_deg"];
  const auto& w = tr.sig["gen.G1.omega_pu"];
  double dd = 0, dw = 0;
  for (size_t k = 0; k < d.size(); ++k) {
    dd = std::max(dd, std::fabs(d[k] - d[0]));
    dw = std::max(dw, std::fabs(w[k] - 1.0));
  }
  RecordProperty("max_ddelta_deg", g3(dd));
  RecordProperty("max_domega_pu", g3(dw));
  EXPECT_LT(dd, 1e-4);
  EXPECT_LT(dw, 1e-8);
}

// A machine on an open bus: only a 1e4 pu (system base) shunt resistance, i.e. a 1e-4 pu load,
// keeps the bus equations solvable; held field voltage (stepped by the tests) and Pm.
struct OpenCircuit {
  engine::System sys;
  SyncMachine* gen = nullptr;
  engine::HeldValue* efd = nullptr;
  OpenCircuit(const SyncMachineParams& p, double v_terminal) {
    const cplx v0(v_terminal, 0.0), z(1e4, 0.0);
    sys.emplace<grid::PhasorBus>("T", v0);
    gen = &sys.emplace<SyncMachine>("G1", p,
                                    SyncMachineSetup{.bus = "T", .s_system_mva = kSsys, .f_hz = kF,
                                                     .v_terminal = v0, .s_terminal = std::norm(v0) / std::conj(z)});
    sys.emplace<InfiniteBus>("load", "T", cplx(0, 0), z);
    efd = &sys.emplace<engine::HeldValue>("exc", "G1", "gen.G1.efd");
    sys.emplace<engine::HeldValue>("gov", "G1", "gen.G1.pm");
    sys.finalise();
  }
};

TEST(SyncMachine, OpenCircuitFieldStepFollowsTd0) {
  // No saturation.
  const auto p = kundur(false);
  OpenCircuit oc(p, 1.0);
  auto& sys = oc.sys;
  auto& gen = *oc.gen;
  auto& efd = *oc.efd;
  const double t_s = 0.1, dE = 0.1;
  efd.add_step(t_s, dE);
  Trace tr;
  const auto res = run(sys, t_s + 24.0, tr, {.rtol = 1e-9, .atol = 1e-11, .record_dt = 0.01});
  ASSERT_TRUE(res.ok) << res.message;
  EXPECT_NEAR(gen.efd0(), 1.0, 1e-4);  // E_fd = 1 gives 1 pu on the air-gap line (open circuit)

  // Exact open-circuit transfer ΔV/ΔE_fd = (1 + sT_kd)/((1 + sT'd0)(1 + sT''d0)), T_kd = L_1d/R_1d
  // (Kundur §4.2, G(s)); our conversion makes T'd0, T''d0 its exact poles.
  const auto& f = gen.fundamental();
  const double T1 = p.Td0_p_s, T2 = p.Td0_pp_s, Tk = f.L_1d / (f.R_1d * f.omega_base);
  const double A = (T1 - Tk) / (T1 - T2), B = (T2 - Tk) / (T2 - T1);
  const auto& vt = tr.sig["gen.G1.vt_pu"];
  const double v_start = vt[0];
  double err = 0, t63 = -1;
  for (size_t k = 0; k < tr.t.size(); ++k) {
    if (tr.t[k] <= t_s) continue;
    const double tau = tr.t[k] - t_s;
    const double rise = (vt[k] - v_start) / dE;
    err = std::max(err, std::fabs(rise - (1 - A * std::exp(-tau / T1) - B * std::exp(-tau / T2))));
    if (t63 < 0 && rise >= 1 - std::exp(-1.0)) t63 = tau;
  }
  RecordProperty("max_err_vs_closed_form", g3(err));
  RecordProperty("T_kd_s", g3(Tk));
  EXPECT_LT(err, 1e-6);  // measured 4e-8: the 1e-4 pu load is the only departure
  // The 63 % rise time is T'd0 up to the subtransient term: |t63 − T'd0| < T''d0.
  EXPECT_NEAR(t63, T1, T2) << "T_kd = " << Tk << " s, A = " << A;
  RecordProperty("t63_s", g3(t63));
}

TEST(SyncMachine, OpenCircuitSaturationCurve) {
  // From 0.85 pu (below ψT1 = 0.9) a field step drives the air-gap flux across the threshold (a
  // root event switches the saturation mode). At open circuit ψ_at = V_t and E_fd = L_adu i_fd =
  // V_t / K_sd = V_t + ψ_I(V_t): the final voltage lies on Kundur's open-circuit curve.
  const auto p = kundur(true);
  OpenCircuit oc(p, 0.85);
  auto& sys = oc.sys;
  auto& gen = *oc.gen;
  auto& efd = *oc.efd;
  const double dE = 0.2;
  efd.add_step(0.1, dE);    // up through Linear -> Flat -> Exp
  efd.add_step(80.0, -dE);  // and back down Exp -> Flat -> Linear
  Trace tr;
  const auto res = run(sys, 160.0, tr, {.rtol = 1e-9, .atol = 1e-11, .record_dt = 0.5});
  ASSERT_TRUE(res.ok) << res.message;
  EXPECT_GE(res.stats.root_events, 4);  // 4 switches (+ boundary touches at the restarts)
  EXPECT_EQ(gen.sat_mode(), SyncMachine::SatMode::Linear);
  const double E = gen.efd0() + dE;
  double v = 1.0;  // Newton on v + Asat exp(Bsat (v - ψT1)) = E
  for (int it = 0; it < 50; ++it) {
    const double s = p.Asat * std::exp(p.Bsat * (v - p.psiT1_pu));
    v -= (v + s - E) / (1 + p.Bsat * s);
  }
  const auto& vt = tr.sig["gen.G1.vt_pu"];
  size_t k80 = 0;
  while (tr.t[k80 + 1] < 80.0) ++k80;
  EXPECT_NEAR(vt[k80], v, 1e-5) << "E_fd " << E;
  EXPECT_LT(v, E - 0.01);  // visibly below the air-gap line
  EXPECT_NEAR(vt.back(), 0.85, 1e-5);
}

TEST(SyncMachine, SteadyStateTorqueAngle) {
  // Ra = 0, no saturation, constant E_fd: steady state after a pm step must satisfy
  //   P = E_q V sin δ / (Xd + Xe) + V² (Xd − Xq) sin 2δ / (2 (Xd + Xe)(Xq + Xe))   (salient form)
  // with E_q = E_fd (the unsaturated field EMF) and V = 1 the infinite bus; Xq = Xd gives the
  // round-rotor P = E V sin δ / X.  D only speeds up settling (no steady-state effect); the slowest
  // mode is the field-flux drift from the transient to the steady-state angle (time constant
  // 5-12 s at these loadings, longest near the steady-state limit), hence the 150 s run.
  for (bool round_rotor : {true, false}) {
    auto p = kundur(false);
    p.Ra_pu = 0;
    p.D_pu = 20;
    if (round_rotor) p.Xq_pu = p.Xd_pu;
    const double Xe = 0.3;
    for (double p0 : {0.2, 0.5, 0.8}) {
      Smib m(p, p0, 1.0, Xe);
      m.pm->add_step(0.1, 0.05);
      Trace tr;
      const auto res = run(m.sys, 150.0, tr, {.rtol = 1e-9, .atol = 1e-11, .record_dt = 0.5});
      ASSERT_TRUE(res.ok) << res.message;
      const double E = m.gen->efd0();
      const double X_d = p.Xd_pu + Xe, X_q = p.Xq_pu + Xe;
      auto P = [&](double d) {
        return E * std::sin(d) / X_d + (p.Xd_pu - p.Xq_pu) * std::sin(2 * d) / (2 * X_d * X_q);
      };
      EXPECT_NEAR(P(m.gen->delta0()), p0, 1e-10);  // initial point
      const double d_end = tr.sig["gen.G1.delta_deg"].back() * M_PI / 180.0;
      EXPECT_NEAR(P(d_end), p0 + 0.05, 1e-6) << "round " << round_rotor << " p0 " << p0;
      EXPECT_NEAR(tr.sig["gen.G1.pe_pu"].back(), p0 + 0.05, 1e-6);
    }
  }
}

TEST(SyncMachine, SmallDisturbanceFrequencyMatchesClassicalEstimate) {
  const auto p = kundur(true);
  const double p0 = 700.0 / 900.0, Xe = 0.3;
  Smib m(p, p0, 1.03, Xe);
  m.pm->add_step(0.1, 0.01);
  Trace tr;
  const auto res = run(m.sys, 10.1, tr, {.rtol = 1e-9, .atol = 1e-11, .record_dt = 0.002});
  ASSERT_TRUE(res.ok) << res.message;

  // Phasor-mode speed terms: the air-gap power is T_e (ω = 1 in the stator), which is the
  // terminal power plus R_a I² even while ω ≠ 1.
  {
    const size_t k = tr.t.size() / 3;
    const double pt = tr.sig["gen.G1.p_mw"][k] / p.S_mva;
    ASSERT_GT(std::fabs(tr.sig["gen.G1.omega_pu"][k] - 1.0), 1e-6);
    EXPECT_LT(std::fabs(tr.sig["gen.G1.pe_pu"][k] - pt), 0.01 * pt);  // R_a I² ≈ 0.25 % of P
  }

  // Measured: mean period between upward zero crossings of the accelerating power P_m − P_e
  // (= 2H dω/dt, nearly free of the slow field-flux drift that offsets ω itself by ~1e-5).
  const auto& pe = tr.sig["gen.G1.pe_pu"];
  const double pm1 = m.gen->pm0() + 0.01;
  std::vector<double> up;
  for (size_t k = 1; k < tr.t.size(); ++k) {
    const double a0 = pm1 - pe[k - 1], a1 = pm1 - pe[k];
    if (tr.t[k] > 0.2 && a0 < 0 && a1 >= 0) up.push_back(tr.t[k - 1] - a0 / (a1 - a0) * (tr.t[k] - tr.t[k - 1]));
  }
  ASSERT_GE(up.size(), 4u);
  const double f_meas = (up.size() - 1) / (up.back() - up.front());

  // Classical: E' behind X'd, K_s = E' V cos δ' / (X'd + Xe), ω_n = sqrt(ω_s K_s / 2H).
  const double ratio = kSsys / p.S_mva;
  const cplx v = m.v_t, i = std::conj(m.s_t / m.v_t) * ratio;  // machine base current (k_v = 1)
  const cplx Ep = v + cplx(p.Ra_pu, p.Xd_p_pu) * i;
  const double Ks = std::abs(Ep) * 1.0 * std::cos(std::arg(Ep)) / (p.Xd_p_pu + Xe);
  const double f_cl = std::sqrt(kWs * Ks / (2 * p.H_s)) / (2 * M_PI);
  RecordProperty("f_measured_hz", g3(f_meas));
  RecordProperty("f_classical_hz", g3(f_cl));
  // The linearised detailed model (the engine's own Jacobians, algebraic variables eliminated)
  // must agree with the simulation; the classical estimate differs by what it leaves out.
  const double f_eig = electromechanical_mode_hz(m.sys);
  std::printf("SMIB electromechanical mode: simulated %.4f Hz, linearised %.4f Hz, classical %.4f Hz (Ks = %.4f)\n",
              f_meas, f_eig, f_cl, Ks);
  EXPECT_NEAR(f_meas / f_eig, 1.0, 0.002);
  EXPECT_LT(f_meas, f_cl);
  EXPECT_NEAR(f_meas / f_cl, 1.0, 0.10);

  // Where the gap comes from: the same linearisation with the classical model's assumptions
  // put back one at a time (no saturation; X'q = X'd, i.e. no transient saliency).
  auto variant = [&](bool sat, bool iso) {
    auto q = kundur(sat);
    if (iso) q.Xq_p_pu = q.Xd_p_pu, q.Tq0_p_s = 1e3 * q.Tq0_pp_s;  // q-axis flux held like d
    Smib v(q, p0, 1.03, Xe);
    return electromechanical_mode_hz(v.sys);
  };
  const double f_nosat = variant(false, false), f_iso = variant(false, true);
  std::printf("  without saturation %.4f Hz; and with X'q = X'd, T'q0 long %.4f Hz\n", f_nosat, f_iso);
  EXPECT_LT(std::fabs(f_iso - f_cl), std::fabs(f_meas - f_cl));
}

// ---------------------------------------------------------------- book options (issue 8)

TEST(SyncMachineParams, ClassicalConversionIsKundursApproximations) {
  // Kundur §4.2, eqs. 4.16-4.23: T'd0 = T1, T''d0 = T3, L'd = L_l + L_ad L_fd / (L_ad + L_fd),
  // L''d = L_l + 1/(1/L_ad + 1/L_fd + 1/L_1d); the q axis likewise.
  SyncMachineParams p = kundur(false);
  p.parameter_conversion = "classical";
  const FundamentalParams f = to_fundamental(p, kF);
  const double wb = kWs;
  EXPECT_NEAR(f.L_adu, 1.6, 1e-12);
  EXPECT_NEAR(f.L_fd, 1.6 * 0.1 / 1.5, 1e-12);  // 0.1067 (exact: 0.1123)
  auto par = [](double a, double b) { return a * b / (a + b); };
  EXPECT_NEAR(f.L_l + par(f.L_adu, f.L_fd), p.Xd_p_pu, 1e-12);
  EXPECT_NEAR(f.L_l + 1 / (1 / f.L_adu + 1 / f.L_fd + 1 / f.L_1d), p.Xd_pp_pu, 1e-12);
  EXPECT_NEAR((f.L_adu + f.L_fd) / f.R_fd / wb, p.Td0_p_s, 1e-12);
  EXPECT_NEAR((f.L_1d + par(f.L_adu, f.L_fd)) / f.R_1d / wb, p.Td0_pp_s, 1e-12);
  EXPECT_NEAR(f.L_l + par(f.L_aqu, f.L_1q), p.Xq_p_pu, 1e-12);
  EXPECT_NEAR(f.L_l + 1 / (1 / f.L_aqu + 1 / f.L_1q + 1 / f.L_2q), p.Xq_pp_pu, 1e-12);
  EXPECT_NEAR((f.L_aqu + f.L_1q) / f.R_1q / wb, p.Tq0_p_s, 1e-12);
  EXPECT_NEAR((f.L_2q + par(f.L_aqu, f.L_1q)) / f.R_2q / wb, p.Tq0_pp_s, 1e-12);
  // The exact conversion of the same data differs, as the issue states (L_fd 0.1123).
  p.parameter_conversion = "exact";
  EXPECT_NEAR(to_fundamental(p, kF).L_fd, 0.1123, 5e-5);
}

TEST(SyncMachine, TorqueInputHoldsTheMechanicalTorqueNotThePower) {
  // Swing equation row at ω = 1.02: with mechanical input "power" T_m = P_m/ω, with "torque"
  // T_m = the port value itself (Kundur §12.5's small-signal model keeps T_m constant).
  auto omega_row = [](const char* input) {
    SyncMachineParams p = kundur(false);
    p.mechanical_input = input;
    Smib s(p, 0.8, 1.0, 0.3);
    std::vector<double> y, yp, F;
    s.sys.initialise(y, yp);
    const int w = s.gen->var_index(SyncMachine::omega);
    const double pm = y[s.gen->var_index(SyncMachine::pm)];
    y[w] = 1.02;
    F.assign(y.size(), 0.0);
    s.sys.residual(0, y.data(), yp.data(), F.data());
    return std::pair{F[w], pm};
  };
  const auto [f_power, pm] = omega_row("power");
  const auto [f_torque, pm_t] = omega_row("torque");
  EXPECT_NEAR(pm, pm_t, 1e-12);  // same operating point: at ω = 1 torque and power coincide
  EXPECT_NEAR(f_torque - f_power, pm / 1.02 - pm, 1e-12);  // F = 2H ω' - (T_m - T_e - D Δω)
}

TEST(SyncMachine, SalientPoleFlatSaturationStaysFiniteWhenTheQAxisFluxExceedsTheKnee) {
  // Salient pole (only L_ad saturates): on the flat segment K_sd = sqrt(psiT1^2 - m_q^2)/|m_d|,
  // which has no real value once the q-axis flux alone exceeds psiT1 (a Newton iterate can get
  // there). The residual must stay finite so that the solver can cut its step.
  SyncMachineParams p = kundur(true);
  p.saturate_q = false;
  Smib s(p, 0.9, 1.0, 0.3);
  std::vector<double> y, yp;
  s.sys.initialise(y, yp);
  const int dir = s.gen->sat_mode() == SyncMachine::SatMode::Linear ? +1 : -1;
  ASSERT_TRUE(s.gen->on_root(0, dir, 0.0, y.data(), yp.data()));  // Linear or Exp -> Flat
  ASSERT_EQ(s.gen->sat_mode(), SyncMachine::SatMode::Flat);
  for (auto v : {SyncMachine::psi_q, SyncMachine::psi_1q, SyncMachine::psi_2q, SyncMachine::psi_aq})
    y[s.gen->var_index(v)] *= 3.0;  // |m_q| well above psiT1 = 0.9
  std::vector<double> F(y.size()), g(2);
  s.sys.residual(0, y.data(), yp.data(), F.data());
  for (double f : F) EXPECT_TRUE(std::isfinite(f));
  s.gen->roots(0, y.data(), yp.data(), g.data());
  for (double gi : g) EXPECT_TRUE(std::isfinite(gi));
  const auto J = engine::dense_jacobian(s.sys, 0, y, yp, 1.0, 1.0);
  for (double j : J) EXPECT_TRUE(std::isfinite(j));
}
