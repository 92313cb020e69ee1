// The thyristor-level TCSC as a series device of the three-phase EMT network
// (tcsc::add_emt_tcsc): source - line - TCSC - line - source, generators as ideal sources behind
// their impedance. Started from the power flow it holds its steady state with the valves
// switching every half cycle (start-up transient measured); its fundamental power equals the
// phasor run of the same network with the phasor model (TcscPhasor); a step of the supplementary
// input dkB is followed with the PI's closed-loop time constant, as in the phasor twin; exact
// Jacobian with the valves in different modes.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>

#include "../grid/spec_builders.hpp"
#include "engine/held_value.hpp"
#include "engine/jacobian_check.hpp"
#include "engine/simulator.hpp"
#include "grid/emt_network.hpp"
#include "grid/phasor_branch.hpp"
#include "grid/phasor_bus.hpp"
#include "grid/power_flow.hpp"
#include "machines/infinite_bus.hpp"
#include "tcsc/tcsc_emt_boost.hpp"
#include "tcsc/tcsc_emt_branch.hpp"
#include "tcsc/tcsc_phasor.hpp"

using namespace tcsim;
using cplx = std::complex<double>;

namespace {

constexpr double kF = 60.0, kPeriod = 1.0 / kF;

// 230 kV: G1 (slack) at 1 - L12 - 2 = TCSC = 3 - L34 - 4 at G2, which absorbs 400 MW; the paper's
// module (C = 87.76 uF, L = 12.8 mH, kB_ref = 1.75: X = 52.9 ohm = 0.1 pu). Lines with charging,
// so every node has a capacitance (L34 long enough for several pi sections).
io::CaseSpec two_source_case() {
  using namespace grid::test;
  io::CaseSpec s;
  s.base.f_hz = kF;
  s.buses = {bus("1"), bus("2"), bus("3"), bus("4")};
  s.lines = {line("L12", "1", "2", 0.005, 0.05, 0.10), line("L34", "3", "4", 0.01, 0.15, 0.30)};
  s.generators = {generator("G1", "1", 0, 1.0, true), generator("G2", "4", -400, 1.0)};
  tcsc::TcscSpec t;
  t.id = "T";
  t.from = "2";
  t.to = "3";
  t.c_uf = 87.76;
  t.l_mh = 12.8;
  t.kb_ref = 1.75;
  s.tcscs = {t};
  return s;
}

// Ra + j X2 of a 900 MVA machine (0.025 + j0.25 on its base), on the system base.
const cplx kZsource = cplx{0.025, 0.25} * (100.0 / 900.0);

struct Series {
  std::vector<double> t;
  std::vector<std::vector<double>> x;
  engine::RunResult result;
  double wall_s = 0;
};

int signal_index(const engine::System& sys, const std::string& name) {
  const auto& n = sys.signal_names();
  for (std::size_t k = 0; k < n.size(); ++k)
    if (n[k] == name) return static_cast<int>(k);
  ADD_FAILURE() << "no signal " << name;
  return 0;
}

// Initialises, makes the start consistent (the TCSC's harmonics: tcsc_emt_branch.hpp) and runs.
Series run(engine::System& sys, double t_end, double record_dt,
           const std::vector<std::string>& names, double rtol, double atol) {
  std::vector<double> y(sys.size()), yp(sys.size());
  sys.initialise(y, yp);
  engine::SolverOptions o;
  o.rtol = rtol;
  o.atol = atol;
  o.warm_restarts = true;  // as the CLI runs cases (app/case_run.cpp)
  o.record_dt = record_dt;
  engine::Simulator sim(sys, o);
  Series s;
  const std::string err = tcsc::make_emt_start_consistent(sys, 0.0, y, yp);
  EXPECT_TRUE(err.empty()) << err;
  EXPECT_LT(sys.residual_report(0.0, y.data(), yp.data(), 1).max_abs, 1e-10);
  std::vector<int> idx;
  for (const auto& n : names) idx.push_back(signal_index(sys, n));
  s.x.resize(names.size());
  std::vector<double> out(sys.signal_names().size());
  engine::Observer obs;
  obs.record = [&](double t, const double* yy, const double* yyp) {
    // One sample per instant: the record grid, and events' post-jump values.
    if (!s.t.empty() && std::fabs(t - s.t.back()) < 1e-12) {
      s.t.pop_back();
      for (auto& v : s.x) v.pop_back();
    }
    sys.signals(t, yy, yyp, out.data());
    s.t.push_back(t);
    for (std::size_t k = 0; k < idx.size(); ++k) s.x[k].push_back(out[idx[k]]);
  };
  const auto start = std::chrono::steady_clock::now();
  s.result = sim.run(0.0, t_end, y, yp, obs);
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

// Mean of signal k over [t1, t1 + T) (trapezoidal on the recorded instants).
double cycle_mean(const Series& s, int k, double t1, double T = kPeriod) {
  double acc = 0, prev_t = NAN, prev_x = 0;
  for (std::size_t j = 0; j < s.t.size(); ++j) {
    const double t = s.t[j];
    if (t < t1 - 1e-12) continue;
    if (t > t1 + T + 1e-12) break;
    if (!std::isnan(prev_t)) acc += 0.5 * (s.x[k][j] + prev_x) * (t - prev_t);
    prev_t = t, prev_x = s.x[k][j];
  }
  return acc / T;
}

double value_at(const Series& s, int k, double t) {
  for (std::size_t j = 0; j < s.t.size(); ++j)
    if (s.t[j] >= t - 1e-12) return s.x[k][j];
  return s.x[k].back();
}

// The EMT network with the module and a held dkB input (steps for the tests).
struct EmtRig {
  io::CaseSpec spec = two_source_case();
  grid::Network net, eq;
  grid::PowerFlowResult pf;
  engine::System sys;
  tcsc::EmtTcscParts tc;
  engine::HeldValue* dkb = nullptr;
  explicit EmtRig(const tcsc::EmtTcscOptions& opt = {}, const grid::EmtNetworkParams& np = {}) {
    net = grid::build_network(spec);
    for (auto& g : net.generators) g.z2 = kZsource;
    eq = grid::emt_equivalent_network(spec, net);
    pf = grid::solve_power_flow(eq);
    grid::add_emt_network(spec, net, pf, sys, np);
    dkb = &sys.emplace<engine::HeldValue>("ctrl", "pod", "ctrl.pod.u");
    tc = tcsc::add_emt_tcsc(sys, spec.tcscs[0], 230.0, 100.0, kF, "ctrl.pod.u", opt);
    sys.finalise();
  }
  // The power flow's P into the module at bus 2, MW.
  double pf_p_mw() const {
    for (const auto& b : pf.branches)
      if (b.id == "T") return b.p_from_mw;
    ADD_FAILURE() << "no TCSC branch in the power flow";
    return 0;
  }
};

// The phasor twin: the same equivalent network (lines as their EMT chains' pi), the sources as
// infinite buses behind the same impedance and EMF, the module as TcscPhasor.
struct PhasorRig {
  engine::System sys;
  engine::HeldValue* dkb = nullptr;
  explicit PhasorRig(const EmtRig& e) {
    const double S = 100.0;
    for (std::size_t b = 0; b < e.eq.buses.size(); ++b)
      sys.emplace<grid::PhasorBus>(e.eq.buses[b].id, e.pf.v[b]);
    for (const auto& br : e.eq.branches)
      if (br.kind == grid::Branch::Kind::Line)
        sys.emplace<grid::PhasorBranch>(br, e.eq.buses[br.from].id, e.eq.buses[br.to].id, S);
    for (const auto& g : e.net.generators) {
      for (const auto& r : e.pf.generators) {
        if (r.id != g.id) continue;
        const cplx v = e.pf.v[g.bus], i = std::conj(cplx{r.p_mw, r.q_mvar} / S / v);
        sys.emplace<machines::InfiniteBus>(g.id, e.eq.buses[g.bus].id, v + kZsource * i, kZsource);
      }
    }
    sys.emplace<tcsc::TcscPhasor>(e.spec.tcscs[0], "2", "3", kF, 230.0 * 230.0 / S, S,
                                  "ctrl.pod.u");
    dkb = &sys.emplace<engine::HeldValue>("ctrl", "pod", "ctrl.pod.u");
    sys.finalise();
  }
};

}  // namespace

TEST(TcscEmtNetwork, HoldsItsSteadyStateWithTheValvesSwitching) {
  EmtRig rig;
  const std::vector<std::string> names = {"tcsc.T.kb", "tcsc.T.alpha_deg", "tcsc.T.p_mw",
                                          "pll.T.freq_hz"};
  const double t_end = 1.0, t_settled = 0.25;
  const auto s = run(rig.sys, t_end, kPeriod / 64, names, 1e-6, 1e-8);
  ASSERT_TRUE(s.result.ok) << s.result.message;
  const double alpha0 = 180.0 - rig.tc.branch->circuit().beta_for_kb(1.75) * 180 / M_PI;
  const double p0 = rig.pf_p_mw(), alpha_end = s.x[1].back();
  // Start-up (t < t_settled) and settled deviations: kB from its reference, alpha from its
  // closed-form start and (settled) from its final value, cycle-mean P from the power flow.
  double dkb[2] = {}, dalpha[2] = {}, dp[2] = {};
  double df = 0;
  for (std::size_t j = 0; j < s.t.size(); ++j) {
    const int late = s.t[j] >= t_settled;
    if (late) df = std::max(df, std::fabs(s.x[3][j] - kF));
    dkb[late] = std::max(dkb[late], std::fabs(s.x[0][j] - 1.75));
    dalpha[late] = std::max(dalpha[late], std::fabs(s.x[1][j] - (late ? alpha_end : alpha0)));
  }
  for (double t1 = 0; t1 + kPeriod <= t_end + 1e-9; t1 += kPeriod) {
    const int late = t1 >= t_settled;
    dp[late] = std::max(dp[late], std::fabs(cycle_mean(s, 2, t1) - p0));
  }
  const auto& st = s.result.stats;
  const double cycles = t_end * kF;
  std::printf("PLL frequency within %.4f Hz of 60 Hz after %.2f s\n", df, t_settled);
  std::printf(
      "EMT TCSC network, %.1f s, P(power flow) %.3f MW. Before / after %.2f s: |kB - 1.75| "
      "%.2e / %.2e, |alpha - alpha0| %.3f deg / |alpha - alpha(end)| %.4f deg, cycle-mean |P - "
      "P_pf| %.3f / %.3f MW; alpha(end) - alpha0 = %.4f deg\n"
      "  %ld steps (%.0f per cycle), %ld root events (%.1f per cycle), %ld reinits, %ld "
      "consistency solves, %.2f s wall (%.0f us per event incl. its steps)\n",
      t_end, p0, t_settled, dkb[0], dkb[1], dalpha[0], dalpha[1], dp[0], dp[1], alpha_end - alpha0,
      st.steps, st.steps / cycles, st.root_events, st.root_events / cycles, st.reinits,
      st.consistency_solves, s.wall_s, 1e6 * s.wall_s / std::max(1L, st.root_events));
  // Restarts: three phases x (gate pulse + current zero) x 2 half cycles, and two DFT banks,
  // per cycle; the six capacitor-voltage zeros (the firing guard's reference) stop IDA only.
  // Every one of them is warm: IDA keeps its order through the valves' switching.
  EXPECT_NEAR(st.warm_restarts / cycles, 14.0, 0.2);
  EXPECT_EQ(st.reinits, 0);
  EXPECT_NEAR(st.root_events / cycles, 20.0, 0.2);
  // What is left of the start-up transient (rtol 1e-6; measured 9.3e-3, 0.094 deg, 0.76 MW,
  // largest over the first cycles): the periodic start leaves the harmonics of the rest of the
  // network to build up (tcsc_emt_branch.hpp). Starting the capacitor at the sinusoidal node
  // difference instead (start_periodic_capacitor = false) was measured at 1.7e-2 and 3.7 MW.
  EXPECT_LT(dkb[0], 1e-2);
  EXPECT_LT(dalpha[0], 0.1);
  EXPECT_LT(dp[0], 1.0);
  // Settled: flat (measured 5.6e-4, 0.002 deg, 0.068 MW; the PI's integrator still unwinds the
  // start with the loop's time constant of 0.8 s, see the step test). alpha settles 0.008 deg
  // above the closed form's: with the harmonics the line current has in the network the
  // measured fundamental boost is not exactly X(beta)/X_C, which assumes a sinusoidal current.
  EXPECT_LT(dkb[1], 1e-3);
  EXPECT_LT(dalpha[1], 0.005);
  EXPECT_LT(dp[1] / p0, 2e-4);
  // The PLL's frequency ripples with the harmonics of the line current (measured 0.068 Hz).
  EXPECT_LT(df, 0.1);
}

TEST(TcscEmtNetwork, FundamentalPowerEqualsThePhasorTwin) {
  EmtRig rig;
  PhasorRig ph(rig);
  const auto e = run(rig.sys, 0.5, kPeriod / 128, {"tcsc.T.p_mw", "tcsc.T.p_to_mw"}, 1e-7, 1e-9);
  ASSERT_TRUE(e.result.ok) << e.result.message;
  const auto p =
      run(ph.sys, 0.5, 0.01, {"tcsc.T.p_mw", "tcsc.T.p_to_mw", "tcsc.T.kb"}, 1e-8, 1e-10);
  ASSERT_TRUE(p.result.ok) << p.result.message;
  const double p_emt = cycle_mean(e, 0, 0.5 - kPeriod), p_ph = p.x[0].back();
  const double pto_emt = cycle_mean(e, 1, 0.5 - kPeriod), pto_ph = p.x[1].back();
  std::printf(
      "P into the module: EMT %.4f MW (to end %.4f), phasor twin %.4f MW (%.4f), power "
      "flow %.4f MW\n",
      p_emt, pto_emt, p_ph, pto_ph, rig.pf_p_mw());
  // The phasor twin holds the power flow (its module at kB_ref X_C).
  EXPECT_NEAR(p_ph, rig.pf_p_mw(), 1e-6 * std::fabs(p_ph));
  // The EMT module's PI holds its measured fundamental kB at kB_ref, which is the twin's X (the
  // closed form), so the fundamental flows agree up to the harmonic power, the one-phase
  // measurement and what is left of the start: measured 1.3e-4 at 0.5 s, most of it the PI's
  // integrator still unwinding the start-up transient (tau = 0.8 s).
  EXPECT_NEAR(p_emt / p_ph - 1, 0.0, 5e-4);
  EXPECT_NEAR(pto_emt / pto_ph - 1, 0.0, 5e-4);
  // A lossless module: what enters leaves.
  EXPECT_NEAR(p_emt + pto_emt, 0.0, 1e-3 * std::fabs(p_emt));
}

TEST(TcscEmtNetwork, JacobianIsExactWithTheValvesInEveryMode) {
  // Starting instants over half a cycle put each phase's valve blocked, forward and reverse.
  int seen[3] = {0, 0, 0};
  for (int k = 0; k < 12; ++k) {
    const double t0 = k * kPeriod / 24;
    EmtRig rig({}, {});
    std::vector<double> y(rig.sys.size()), yp(rig.sys.size());
    rig.sys.initialise(y, yp, t0);
    for (int p = 0; p < 3; ++p) ++seen[static_cast<int>(rig.tc.branch->valve(p).mode())];
    const auto chk = engine::check_jacobian(rig.sys, t0, y, yp);
    EXPECT_LT(chk.max_rel_error, 1e-6) << chk.str(rig.sys);
    EXPECT_EQ(chk.missing_entries, 0);
    // The one-pass Jacobian with a weight per column (the warm restart's matrix) is the two
    // partial Jacobians combined column by column, for the network's linear terms, the
    // machines' and the TCSC's blocks alike.
    const int n = rig.sys.size(), nnz = rig.sys.nnz();
    std::vector<double> a(n), b(n), jy(nnz), jyp(nnz), by_col(nnz), scratch;
    for (int j = 0; j < n; ++j) a[j] = 1.0 + 0.25 * (j % 3), b[j] = 0.5 * (j % 4);
    rig.sys.jacobian(t0, y.data(), yp.data(), 1.0, 0.0, jy.data());
    rig.sys.jacobian(t0, y.data(), yp.data(), 0.0, 1.0, jyp.data());
    rig.sys.jacobian_by_column(t0, y.data(), yp.data(), a.data(), b.data(), by_col.data(), scratch);
    double worst = 0;
    for (int c = 0; c < n; ++c)
      for (int e = rig.sys.col_ptr()[c]; e < rig.sys.col_ptr()[c + 1]; ++e) {
        const double want = a[c] * jy[e] + b[c] * jyp[e];
        worst = std::max(worst, std::fabs(by_col[e] - want) / (1.0 + std::fabs(want)));
      }
    EXPECT_LT(worst, 1e-14);
  }
  for (int m = 0; m < 3; ++m) EXPECT_GT(seen[m], 0) << "valve mode " << m;
}

TEST(TcscEmtNetwork, BoostFollowsADkbStepWithThePiTimeConstantLikeThePhasorTwin) {
  // dkB = +0.1 at t_s. Quasi-static loop: kB follows alpha at once (the DFT's cycle of delay and
  // the phasor lags neglected against the PI), kB = kB(beta), beta = beta0 + s (Kp e + xi), s = 1
  // degree, Tc xi' = e = kB_ref + dkB - kB. Linearised with g = dkB/dbeta (per degree) e jumps
  // to d/(1 + g Kp), the proportional part, and decays with tau = Tc (1 + g Kp)/g; the
  // reference below keeps kB(beta) nonlinear (g grows by a third from kB = 1.75 to 1.85).
  const double d = 0.1, t_s = 0.3, t_end = t_s + 1.5;
  EmtRig rig;
  PhasorRig ph(rig);
  rig.dkb->add_step(t_s, d);
  ph.dkb->add_step(t_s, d);
  const auto e = run(rig.sys, t_end, kPeriod / 32, {"tcsc.T.kb", "tcsc.T.alpha_deg"}, 1e-6, 1e-8);
  ASSERT_TRUE(e.result.ok) << e.result.message;
  const auto p = run(ph.sys, t_end, 1e-3, {"tcsc.T.kb_m", "tcsc.T.alpha_deg"}, 1e-8, 1e-10);
  ASSERT_TRUE(p.result.ok) << p.result.message;
  const tcsc::TcscCircuit& c = rig.tc.branch->circuit();
  const tcsc::BoostControlParams pi;  // the case's defaults: Kp = 10, Tc = 0.05 s
  const double beta0 = c.beta_for_kb(1.75), deg = M_PI / 180, h = 1e-6;
  const double g = (c.kb(beta0 + h) - c.kb(beta0 - h)) / (2 * h) * deg;
  const double tau = pi.Tc * (1 + g * pi.Kp) / g;
  // e given xi: e = 1.75 + d - kB(beta0 + deg (Kp e + xi)), decreasing in e: bisection.
  auto error_at = [&](double xi) {
    double lo = 0, hi = d;
    for (int k = 0; k < 60; ++k) {
      const double m = 0.5 * (lo + hi);
      (1.75 + d - c.kb(beta0 + deg * (pi.Kp * m + xi)) > m ? lo : hi) = m;
    }
    return 0.5 * (lo + hi);
  };
  std::printf(
      "g = %.4f per deg at kB = 1.75: tau = %.3f s (linearised), jump to e = %.4f (%.4f "
      "quasi-static)\n",
      g, tau, d / (1 + g * pi.Kp), error_at(0.0));
  std::printf("   t - t_s   e(EMT)    e(phasor)  quasi-static\n");
  double xi = 0, t_qs = 0;
  const double dt_qs = 1e-4;
  for (double dt : {0.05, 0.1, 0.2, 0.4, 0.8, 1.2}) {
    for (; t_qs < dt - 1e-12; t_qs += dt_qs) xi += dt_qs * error_at(xi) / pi.Tc;  // Euler
    const double eq = error_at(xi), e_jump = error_at(0.0);
    const double ee = 1.75 + d - value_at(e, 0, t_s + dt);
    const double ep = 1.75 + d - value_at(p, 0, t_s + dt);
    std::printf("   %.2f     %.5f   %.5f    %.5f\n", dt, ee, ep, eq);
    if (dt >= 0.1) {
      // Past the first cycles (the DFT's delay, the phasor's lags), both follow the quasi-static
      // loop within 5 % of the error at the jump, and each other (measured: EMT 3 %, phasor
      // 1 %; the EMT run carries its start-up offset of 5e-4 in kB, 1.3 %).
      EXPECT_NEAR(ee, eq, 0.05 * e_jump) << "EMT at t_s + " << dt;
      EXPECT_NEAR(ep, eq, 0.05 * e_jump) << "phasor at t_s + " << dt;
      EXPECT_NEAR(ee, ep, 0.05 * e_jump) << "EMT against phasor at t_s + " << dt;
    }
  }
}

TEST(TcscEmtNetwork, AFiringOrderJumpingPastTheAngleFiresAtOnce) {
  // dkB = +0.5 moves the order by Kp * 0.5 = 5 degrees at once, to the limit alpha_min = 148
  // degrees (beta 28 -> 32 degrees). Stepped when phase a is at 30 degrees before its voltage
  // zero, its gate pulse at -32 degrees lies behind: the valve fires at the step (late, still
  // forward biased) instead of skipping the half cycle.
  EmtRig rig;
  std::vector<double> y(rig.sys.size()), yp(rig.sys.size());
  rig.sys.initialise(y, yp);
  const double w = 2 * M_PI * kF, phi0 = y[rig.sys.layout().find("pll.T.phi")];
  const double lead = 30 * M_PI / 180;
  const double k = std::ceil((w * 0.3 + phi0 + lead) / M_PI);
  const double t_s = (k * M_PI - lead - phi0) / w, t_zero = t_s + lead / w;
  rig.dkb->add_step(t_s, 0.5);
  const auto s = run(rig.sys, t_zero + 0.25 * kPeriod, kPeriod / 720,
                     {"tcsc.T.valvea", "tcsc.T.alpha_deg", "pll.T.phase_deg"}, 1e-6, 1e-8);
  ASSERT_TRUE(s.result.ok) << s.result.message;
  // The PLL still where the start put it (so the step did land 30 degrees before the zero).
  const double drift = std::remainder(value_at(s, 2, t_s) * M_PI / 180 - phi0, 2 * M_PI);
  EXPECT_LT(std::fabs(drift), 0.5 * M_PI / 180);
  EXPECT_EQ(value_at(s, 0, t_s - kPeriod / 720), 0.0) << "blocked before the step";
  EXPECT_NEAR(value_at(s, 1, t_s + kPeriod / 720), 148.0, 1e-6) << "order on its limit";
  EXPECT_NE(value_at(s, 0, t_s + kPeriod / 720), 0.0) << "fired at the step";
  EXPECT_NE(value_at(s, 0, t_zero), 0.0) << "conducting through the voltage zero";
}

TEST(TcscEmtNetwork, RecoversFromABoltedFaultAtAnyNode) {
  // Bolted three-phase-to-ground faults for 3 cycles (as three-area case A's at bus 7, the
  // module's node) at each node: the valves keep switching through them; after the fault the
  // PLL is back at 60 Hz and the boost returns to its reference with the PI's slow loop. Without
  // the minimum-firing-angle guard (tcsc_emt_branch.hpp) three of these four runs latch up at
  // alpha_min with the module inductive (measured kB -2.5 ... -0.4, the PLL at 43-90 Hz).
  for (const char* bus : {"1", "2", "3", "4"}) {
    EmtRig probe;
    io::CaseSpec spec = probe.spec;
    io::DisturbanceSpec f;
    f.id = "F", f.type = "bus_fault", f.bus = bus, f.t_s = 0.1, f.phases = "abcg";
    f.duration_cycles = 3;
    spec.disturbances = {f};
    grid::Network net = grid::build_network(spec);
    for (auto& g : net.generators) g.z2 = kZsource;
    const auto pf = grid::solve_power_flow(grid::emt_equivalent_network(spec, net));
    engine::System sys;
    grid::add_emt_network(spec, net, pf, sys);
    tcsc::add_emt_tcsc(sys, spec.tcscs[0], 230.0, 100.0, kF);
    sys.finalise();
    const auto s = run(sys, 3.0, kPeriod / 32, {"tcsc.T.kb", "pll.T.freq_hz"}, 1e-6, 1e-8);
    ASSERT_TRUE(s.result.ok) << s.result.message;
    double df = 0;
    for (std::size_t j = 0; j < s.t.size(); ++j)
      if (s.t[j] > 1.0) df = std::max(df, std::fabs(s.x[1][j] - kF));
    const double e2 = std::fabs(value_at(s, 0, 2.0) - 1.75), e3 = std::fabs(s.x[0].back() - 1.75);
    std::printf(
        "fault at bus %s: |kB - 1.75| %.4f at 2 s, %.4f at 3 s; PLL within %.3f Hz of 60 "
        "after 1 s\n",
        bus, e2, e3, df);
    EXPECT_LT(df, 0.1) << bus;  // measured 0.066 Hz: the ripple of the harmonics
    EXPECT_LT(e3, e2) << bus;   // still recovering (measured 0.21 -> 0.07 for the slowest)
    EXPECT_LT(e3, 0.1) << bus;
  }
}

TEST(TcscEmtNetwork, RejectsWhatThePhasorModelRejects) {
  // The same data checks as TcscPhasor (initial_firing_angle): firing limits inside the
  // resonance (144.04 degrees for the paper's module), kB_ref outside the firing limits.
  EmtRig rig;
  tcsc::TcscSpec bad = rig.spec.tcscs[0];
  bad.control.alpha_min_deg = 140;
  engine::System sys;
  EXPECT_THROW(tcsc::add_emt_tcsc(sys, bad, 230, 100, kF), std::invalid_argument);
  bad = rig.spec.tcscs[0];
  bad.kb_ref = 3.5;  // needs alpha = 146.6 degrees < alpha_min = 148
  try {
    tcsc::add_emt_tcsc(sys, bad, 230, 100, kF);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("kb_ref = 3.5 needs alpha"), std::string::npos)
        << e.what();
  }
}
