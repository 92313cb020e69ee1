// TCSC module: the closed-form reactance X(beta) against an independent time-domain periodic
// solution of the circuit and against PSAT's susceptance form; the phasor model's boost control
// (PI holds kB after a dkB step, dkB and firing-order limits engage and release without wind-up)
// and its exact Jacobian in every mode.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "engine/held_value.hpp"
#include "engine/jacobian_check.hpp"
#include "engine/simulator.hpp"
#include "grid/phasor_bus.hpp"
#include "machines/infinite_bus.hpp"
#include "tcsc/tcsc_circuit.hpp"
#include "tcsc/tcsc_phasor.hpp"

using namespace tcsim;
using tcsc::TcscCircuit;

namespace {

const TcscCircuit kPaper{87.76e-6, 12.8e-3, 60.0};  // Rai, Gokaraju & Faried 2013, appendix

// Fundamental-frequency apparent reactance from the circuit itself. Line current i = cos(wt)
// (1 A peak); the capacitor voltage v and thyristor current iT obey C v' = i - iT and, while a
// valve conducts, L iT' = v. Conduction intervals of half-width beta are centred on the
// capacitor-voltage zero crossings at wt = 0, pi (the line-current peaks). The periodic solution
// is half-wave antisymmetric, so v(-beta) = v0 must map to v(pi - beta) = -v0: the map is affine in
// v0 (fixed switching instants), two RK4 shots find it. X is then -Im of the fundamental of v over
// i (v lags i by 90 degrees when capacitive) - no closed form involved.
double x_from_waveform(const TcscCircuit& c, double beta) {
  const double w = c.omega(), C = c.c_f, L = c.l_h;
  const int n = 36000;  // RK4 steps per half period: beta in steps of 0.005 deg lands on a step edge
  const double h = M_PI / w / n;
  auto shoot = [&](double v0, double* fund_sin, double* fund_cos) {
    double v = v0, iT = 0, t = -beta / w;
    double a1 = 0, b1 = 0;
    auto deriv = [&](double tt, double vv, double ii, double& dv, double& di) {
      const bool on = w * tt < beta;  // [-beta, beta]: conducting; then blocked until pi - beta
      dv = (std::cos(w * tt) - (on ? ii : 0.0)) / C;
      di = on ? vv / L : 0.0;
    };
    for (int k = 0; k < n; ++k) {
      double k1v, k1i, k2v, k2i, k3v, k3i, k4v, k4i;
      const double tm = t + h / 2;
      deriv(t, v, iT, k1v, k1i);
      deriv(tm, v + h / 2 * k1v, iT + h / 2 * k1i, k2v, k2i);
      deriv(tm, v + h / 2 * k2v, iT + h / 2 * k2i, k3v, k3i);
      deriv(t + h, v + h * k3v, iT + h * k3i, k4v, k4i);
      const double v_new = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
      double i_new = iT + h / 6 * (k1i + 2 * k2i + 2 * k3i + k4i);
      if (w * t < beta && w * (t + h) >= beta) i_new = 0;  // turn-off at the current zero
      // Trapezoidal Fourier sums over the half period (half-wave symmetry doubles them).
      a1 += h / 2 * (v * std::sin(w * t) + v_new * std::sin(w * (t + h)));
      b1 += h / 2 * (v * std::cos(w * t) + v_new * std::cos(w * (t + h)));
      v = v_new, iT = i_new, t += h;
    }
    if (fund_sin) *fund_sin = a1 * 2 / (M_PI / w);
    if (fund_cos) *fund_cos = b1 * 2 / (M_PI / w);
    return v;  // v(pi - beta)
  };
  const double e0 = shoot(0.0, nullptr, nullptr) + 0.0, e1 = shoot(1.0, nullptr, nullptr) + 1.0;
  const double v0 = -e0 / (e1 - e0);  // v_end + v0 = 0
  double s1 = 0, c1 = 0;
  shoot(v0, &s1, &c1);
  // i = cos wt; a capacitive V = -jX I has the waveform X sin(wt).
  EXPECT_NEAR(c1, 0.0, 1e-6 * std::fabs(s1)) << "no resistive part in a lossless circuit";
  return s1;
}

}  // namespace

TEST(TcscCircuit, PaperDataConstants) {
  // X_C = 1/(2 pi 60 * 87.76 uF), X_L = 2 pi 60 * 12.8 mH, resonance at lambda beta = pi/2.
  EXPECT_NEAR(kPaper.xc_ohm(), 30.225, 1e-3);
  EXPECT_NEAR(kPaper.xl_ohm(), 4.8255, 1e-3);
  EXPECT_NEAR(kPaper.alpha_resonance() * 180 / M_PI, 144.04, 0.01);
}

TEST(TcscCircuit, ClosedFormMatchesTheCircuitWaveform) {
  for (double beta_deg : {5.0, 15.0, 22.5, 28.0, 33.0}) {
    const double beta = beta_deg * M_PI / 180;
    const double x_wave = x_from_waveform(kPaper, beta);
    EXPECT_NEAR(kPaper.x_ohm(beta), x_wave, 2e-5 * std::fabs(x_wave)) << "beta = " << beta_deg;
  }
  EXPECT_DOUBLE_EQ(kPaper.x_ohm(0.0), kPaper.xc_ohm());
}

TEST(TcscCircuit, ClosedFormMatchesPsatSusceptance) {
  // PSAT manual (F. Milano, PSAT 2.1.8, TCSC firing-angle model): series susceptance b(alpha) of
  // a module with x_C, k = sqrt(x_C/x_L), capacitive negative, so X = -1/b.
  const double xc = kPaper.xc_ohm(), k = kPaper.lambda();
  for (double alpha_deg : {178.0, 165.0, 152.0, 147.0, 130.0}) {
    const double a = alpha_deg * M_PI / 180, ck = std::cos(k * (M_PI - a)), sk = std::sin(k * (M_PI - a));
    const double k2 = k * k, k3 = k2 * k, k4 = k2 * k2;
    const double den = xc * (M_PI * k4 * ck - M_PI * ck - 2 * k4 * a * ck + 2 * a * k2 * ck - k4 * std::sin(2 * a) * ck +
                             k2 * std::sin(2 * a) * ck - 4 * k3 * std::cos(a) * std::cos(a) * sk -
                             4 * k2 * std::cos(a) * std::sin(a) * ck);
    const double b = M_PI * (k4 - 2 * k2 + 1) * ck / den;
    EXPECT_NEAR(kPaper.x_ohm(M_PI - a), -1.0 / b, 1e-9 * std::fabs(1.0 / b)) << "alpha = " << alpha_deg;
  }
}

TEST(TcscCircuit, BoostSetPointOfThePaper) {
  // kB_ref = 1.75 (paper appendix): beta about 28 deg, alpha about 152 deg.
  const double beta = kPaper.beta_for_kb(1.75);
  EXPECT_NEAR(kPaper.kb(beta), 1.75, 1e-12);
  EXPECT_NEAR(beta * 180 / M_PI, 28.0, 0.1);
  EXPECT_NEAR(x_from_waveform(kPaper, beta) / kPaper.xc_ohm(), 1.75, 1e-4);
  EXPECT_THROW(kPaper.beta_for_kb(0.9), std::invalid_argument);
}

// --- phasor model ------------------------------------------------------------------------------

namespace {

// Bus A (1.0 at 10 deg) and bus B (1.0 at 0) held by stiff sources, the module between them,
// dkB from a held value with timed steps.
struct Rig {
  engine::System sys;
  tcsc::TcscPhasor* tc = nullptr;
  engine::HeldValue* dkb = nullptr;
  explicit Rig(tcsc::BoostControlParams p = {}) {
    const std::complex<double> va = std::polar(1.0, 10 * M_PI / 180), vb = 1.0;
    sys.emplace<grid::PhasorBus>("A", va);
    sys.emplace<grid::PhasorBus>("B", vb);
    sys.emplace<machines::InfiniteBus>("a", "A", va, std::complex<double>(0, 1e-3));
    sys.emplace<machines::InfiniteBus>("b", "B", vb, std::complex<double>(0, 1e-3));
    tcsc::TcscSpec s;
    s.id = "T";
    s.c_uf = 87.76, s.l_mh = 12.8, s.kb_ref = 1.75, s.control = p;
    tc = &sys.emplace<tcsc::TcscPhasor>(s, "A", "B", 60.0, 230.0 * 230.0 / 100.0, 100.0, "ctrl.t.u");
    dkb = &sys.emplace<engine::HeldValue>("ctrl", "t", "ctrl.t.u");
    sys.finalise();
  }
  struct Out {
    std::vector<double> t, kb, alpha;
    engine::RunResult res;
    std::vector<double> y, yp;
  };
  Out run(double t_end) {
    Out o;
    sys.initialise(o.y, o.yp);
    engine::SolverOptions so;
    so.record_dt = 0.005;
    engine::Simulator sim(sys, so);
    // The stiff sources and the module share the bus rows: solve the network once at t = 0.
    const std::string err = sim.make_consistent(0.0, o.y, o.yp);
    EXPECT_TRUE(err.empty()) << err;
    const int kb = sys.layout().find("tcsc.T.kb_m"), al = sys.layout().find("tcsc.T.alpha");
    const TcscCircuit c = tc->circuit();
    o.res = sim.run(0.0, t_end, o.y, o.yp, {.record = [&](double t, const double* y, const double*) {
                                           o.t.push_back(t);
                                           o.kb.push_back(c.kb(M_PI - y[al]));
                                           o.alpha.push_back(y[al]);
                                           (void)kb;
                                         }});
    return o;
  }
};

double at(const Rig::Out& o, const std::vector<double>& v, double t) {
  for (std::size_t k = 0; k < o.t.size(); ++k)
    if (o.t[k] >= t - 1e-9) return v[k];
  return v.back();
}

}  // namespace

TEST(TcscPhasor, InitialisesAtTheBoostSetPointAndHoldsIt) {
  Rig r;
  auto o = r.run(2.0);
  ASSERT_TRUE(o.res.ok) << o.res.message;
  for (double k : o.kb) EXPECT_NEAR(k, 1.75, 1e-9);
  // The power through the module is the series-reactance formula |Va||Vb| sin(d)/X with the
  // module's X = -kB X_C: a series capacitor carries power from the lagging to the leading bus.
  std::vector<std::string> names;
  r.tc->signal_names(names);
  std::vector<double> sig(names.size());
  r.tc->signals(2.0, o.y.data(), o.yp.data(), sig.data());
  const double x_pu = 1.75 * kPaper.xc_ohm() / (230.0 * 230.0 / 100.0);
  EXPECT_EQ(names[6], "tcsc.T.p_mw");
  // Sources are stiff (1e-3 pu) but not ideal: compare with the bus voltages actually there.
  const std::complex<double> va(o.y[r.sys.layout().find("bus.A.vr")], o.y[r.sys.layout().find("bus.A.vi")]);
  const std::complex<double> vb(o.y[r.sys.layout().find("bus.B.vr")], o.y[r.sys.layout().find("bus.B.vi")]);
  EXPECT_NEAR(sig[6], -100 * std::abs(va) * std::abs(vb) * std::sin(std::arg(va) - std::arg(vb)) / x_pu, 1e-9);
  EXPECT_NEAR(sig[5], 1.75 * kPaper.xc_ohm(), 1e-9);
}

TEST(TcscPhasor, PiHoldsBoostAtReferenceAfterDkbStep) {
  Rig r;
  r.dkb->add_step(0.2, 0.2);
  auto o = r.run(12.0);
  ASSERT_TRUE(o.res.ok) << o.res.message;
  EXPECT_NEAR(at(o, o.kb, 0.19), 1.75, 1e-9);
  EXPECT_NEAR(o.kb.back(), 1.95, 1e-5);  // integral action: no steady-state error
  EXPECT_NEAR(o.alpha.back(), M_PI - kPaper.beta_for_kb(1.95), 1e-5);
  EXPECT_EQ(r.tc->control().order_mode(), engine::Lim::Free);
  // The response is not instantaneous: the lags and the PI take time.
  EXPECT_LT(at(o, o.kb, 0.205), 1.90);
}

TEST(TcscPhasor, DkbLimitEngages) {
  tcsc::BoostControlParams p;
  p.dkb_max = 0.3;
  Rig r(p);
  r.dkb->add_step(0.2, 0.5);
  auto o = r.run(12.0);
  ASSERT_TRUE(o.res.ok) << o.res.message;
  EXPECT_EQ(r.tc->control().dkb_mode(), engine::Lim::High);
  EXPECT_NEAR(o.kb.back(), 2.05, 1e-5);
}

TEST(TcscPhasor, FiringOrderLimitHoldsWithoutWindup) {
  tcsc::BoostControlParams p;
  p.alpha_min_deg = 150.0;  // kB(150 deg) = 2.17: the order saturates before kB_ref + 0.5
  p.dkb_max = 1.0;
  Rig r(p);
  r.dkb->add_step(0.2, 0.8);
  r.dkb->add_step(2.0, -0.8);
  auto o = r.run(14.0);
  ASSERT_TRUE(o.res.ok) << o.res.message;
  const double kb_lim = kPaper.kb((180.0 - 150.0) * M_PI / 180);
  EXPECT_NEAR(at(o, o.kb, 1.9), kb_lim, 1e-5);
  EXPECT_NEAR(at(o, o.alpha, 1.9), 150.0 * M_PI / 180, 1e-7);
  // Released as soon as the demand drops: off the limit within a few tenths of a second and near
  // kB_ref. A wound-up integrator (1.8 s of e = 0.37 at 20 deg/s per unit: 13 deg) would hold the
  // order on the limit for about 1.5 s after the release.
  EXPECT_LT(at(o, o.kb, 2.3), kb_lim - 0.2);
  EXPECT_NEAR(at(o, o.kb, 2.6), 1.75, 0.05);
  EXPECT_NEAR(o.kb.back(), 1.75, 1e-5);
  EXPECT_EQ(r.tc->control().order_mode(), engine::Lim::Free);
}

TEST(TcscPhasor, JacobianExactInEveryMode) {
  // Free; dkB clamped high; firing order clamped at alpha_min; and at alpha_max (dkB low).
  struct Case {
    double dkb, xi;
    engine::Lim dkb_mode, order_mode;
  };
  tcsc::BoostControlParams p;
  p.alpha_min_deg = 150.0;
  p.dkb_max = 1.0, p.dkb_min = -1.0;
  // alpha_order = 152 deg - (Kp e + xi) deg: 150.7 (free), 141.7 (below 150), 192 (above 180).
  for (auto c : {Case{0.1, 0.3, engine::Lim::Free, engine::Lim::Free}, Case{1.5, 0.3, engine::Lim::High, engine::Lim::Low},
                 Case{-1.5, -30.0, engine::Lim::Low, engine::Lim::High}}) {
    Rig r(p);
    std::vector<double> y, yp;
    r.sys.initialise(y, yp);
    y[r.sys.layout().find("ctrl.t.u")] = c.dkb;
    y[r.sys.layout().find("tcsc.T.alpha")] -= 0.01;  // off the equilibrium
    y[r.sys.layout().find("tcsc.T.xi")] = c.xi;
    for (int pass = 0; pass < 3; ++pass) r.sys.settle_modes(0.0, y.data(), yp.data());
    EXPECT_EQ(r.tc->control().dkb_mode(), c.dkb_mode);
    EXPECT_EQ(r.tc->control().order_mode(), c.order_mode);
    const auto chk = engine::check_jacobian(r.sys, 0.0, y, yp);
    EXPECT_LT(chk.max_rel_error, 1e-6) << chk.str(r.sys);
    EXPECT_EQ(chk.missing_entries, 0);
  }
}

TEST(TcscPhasor, RejectsFiringLimitsInsideTheResonance) {
  tcsc::TcscSpec s;
  s.id = "T", s.c_uf = 87.76, s.l_mh = 12.8, s.kb_ref = 1.75;
  s.control.alpha_min_deg = 143.0;
  EXPECT_THROW(tcsc::TcscPhasor(s, "A", "B", 60, 529, 100), std::invalid_argument);
  s.control.alpha_min_deg = 148.0;
  s.kb_ref = 3.5;  // needs alpha < 148
  EXPECT_THROW(tcsc::TcscPhasor(s, "A", "B", 60, 529, 100), std::invalid_argument);
}

TEST(TcscPhasor, PersistentDemandAtTheOrderLimitDoesNotChatter) {
  // dkB exactly at its own limit and a boost demand the firing-order limit cannot meet: the order
  // rests on alpha_min with a bounded number of mode changes (a frozen integrator would slide
  // along the limit in ever shorter releases), and the module returns to kB_ref afterwards.
  tcsc::BoostControlParams p;
  p.alpha_min_deg = 150.0;  // kB(150 deg) = 2.18 < 1.75 + 0.5
  p.dkb_max = 0.5;
  Rig r(p);
  r.dkb->add_step(0.2, 0.5);
  r.dkb->add_step(1.5, -0.5);
  auto o = r.run(8.0);
  ASSERT_TRUE(o.res.ok) << o.res.message;
  EXPECT_LE(o.res.stats.root_events, 6);
  EXPECT_NEAR(at(o, o.kb, 1.45), kPaper.kb((180.0 - 150.0) * M_PI / 180), 1e-4);
  EXPECT_NEAR(at(o, o.alpha, 1.45), 150.0 * M_PI / 180, 1e-4);
  EXPECT_NEAR(o.kb.back(), 1.75, 1e-4);
}

// Both boost-control clamps restart without the consistency solve
// (TcscPhasor::root_keeps_consistency): at a consistent point on the limit the two modes agree,
// for the dkB clamp (its input equals the limit) and for the firing order (the back-calculation
// term (Tc/Tt)(y_sat - y) is zero where the order equals the limit). A first rig finds the values
// right after a dkB step; a second puts the limits there; firing each root leaves the residual
// zero to rounding.
TEST(TcscPhasor, ClampsEngageWithTheResidualZero) {
  auto point_after_step = [](Rig& r, std::vector<double>& y, std::vector<double>& yp) {
    r.sys.initialise(y, yp);
    engine::Simulator sim(r.sys, {.rtol = 1e-12, .atol = 1e-14});
    EXPECT_EQ(sim.make_consistent(0.0, y, yp), "");
    r.dkb->add_step(0.2, 0.2);
    EXPECT_TRUE(r.sys.on_time_event(0.2, y.data(), yp.data()));
    EXPECT_EQ(sim.make_consistent(0.2, y, yp), "");
  };
  auto first_root = [](const Rig& r) {
    int i = 0;
    while (r.sys.components()[r.sys.root_owner(i)].get() != r.tc) ++i;
    return i;
  };
  tcsc::BoostControlParams p;
  double alpha_free = 0;
  {
    Rig a(p);
    std::vector<double> y, yp;
    point_after_step(a, y, yp);
    std::vector<double> g(a.sys.num_roots());
    a.sys.roots(0.2, y.data(), yp.data(), g.data());
    // Root [3]: alpha_order_free - alpha_min + band, free.
    const double a_min = p.alpha_min_deg * M_PI / 180;
    alpha_free = g[first_root(a) + 3] + a_min - engine::StaticClamp::band(a_min);
  }
  p.dkb_max = 0.2;
  p.alpha_min_deg = alpha_free * 180 / M_PI;
  ASSERT_LT(p.alpha_min_deg, 180.0 - 5);  // the step advanced the firing by degrees
  Rig r(p);
  std::vector<double> y, yp;
  point_after_step(r, y, yp);
  ASSERT_EQ(r.tc->control().dkb_mode(), engine::Lim::Free);
  ASSERT_EQ(r.tc->control().order_mode(), engine::Lim::Free);
  const double before = r.sys.residual_report(0.2, y.data(), yp.data(), 1).max_abs;
  ASSERT_LT(before, 1e-12);
  const int k = first_root(r);
  ASSERT_TRUE(r.sys.on_root(k, +1, 0.2, y.data(), yp.data()));      // dkB on its upper limit
  ASSERT_TRUE(r.sys.on_root(k + 3, -1, 0.2, y.data(), yp.data()));  // order on alpha_min
  EXPECT_EQ(r.tc->control().dkb_mode(), engine::Lim::High);
  EXPECT_EQ(r.tc->control().order_mode(), engine::Lim::Low);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(r.sys.root_keeps_consistency(k + i)) << i;
  EXPECT_LT(r.sys.residual_report(0.2, y.data(), yp.data(), 1).max_abs, 1e-12);
}
