// HYGOV (PES-TR1 / PSS/E form, docs/data-sources.md): initialisation, small-signal response
// against the hand-linearised block diagram, the non-minimum-phase dip of twice the gate change,
// velocity and gate limits, AD Jacobians in each mode, determinism.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "engine/jacobian_check.hpp"
#include "machines/governor_hydro.hpp"
#include "test_exciter_governor_util.hpp"

using namespace tcsim::machines;
using namespace tcsim::machines::testing;

namespace {

constexpr double kPm0 = 0.7;

struct Rig {
  System sys;
  Source* omega = nullptr;
  GovernorHydro* gov = nullptr;
  int pm = -1, g = -1, c = -1, xi = -1, e = -1;
  explicit Rig(HygovParams p) {
    omega = &sys.emplace<Source>("gen.G1.omega", 1.0);
    gov = &sys.emplace<GovernorHydro>("G1", p);
    sys.emplace<Preset>(std::vector<std::pair<std::string, double>>{{"gen.G1.pm", kPm0}});
    sys.finalise();
    pm = sys.layout().find("gen.G1.pm");
    g = sys.layout().find("governor.G1.g");
    c = sys.layout().find("governor.G1.c");
    xi = sys.layout().find("governor.G1.xi");
    e = sys.layout().find("governor.G1.e");
  }
};

// Ideal turbine (At = 1, qNL = 0, Dturb = 0, Hdam = 1): dPm/dg = (1 - s Tw g0)/(1 + s Tw g0/2).
HygovParams ideal() {
  HygovParams p;
  p.At = 1.0;
  p.qNL = 0.0;
  p.Dturb = 0.0;
  p.Tw = 2.0;
  return p;
}

// Hand linearisation of the block diagram about the initial point (Hdam = 1, omega0 = 1), states
// z = [e, xi, g, q], inputs dPref and dw; integrated by RK4 on a fine grid.
struct Linear {
  HygovParams p;
  double q0, g0;
  explicit Linear(HygovParams pp) : p(pp) {
    q0 = (kPm0 + p.At * p.qNL) / p.At;
    g0 = q0;
  }
  std::array<double, 4> f(const std::array<double, 4>& z, double dP, double dw) const {
    const double c = z[0] / p.r + z[1];
    const double dh = 2 * q0 / (g0 * g0) * z[3] - 2 * q0 * q0 / (g0 * g0 * g0) * z[2];
    return {(dP - dw - p.R * c - z[0]) / p.Tf, z[0] / (p.r * p.Tr), (c - z[2]) / p.Tg, -dh / p.Tw};
  }
  double pm(const std::array<double, 4>& z, double dw) const {
    const double dh = 2 * q0 / (g0 * g0) * z[3] - 2 * q0 * q0 / (g0 * g0 * g0) * z[2];
    return p.At * ((q0 - p.qNL) * dh + z[3]) - p.Dturb * dw * g0;
  }
};

}  // namespace

TEST(GovernorHydro, ResidualZeroAtInitialisation) {
  for (auto p : {HygovParams{}, ideal()}) {
    Rig r(p);
    EXPECT_LT(init_residual(r.sys), 1e-12);
  }
  HygovParams p;
  p.Tf = 0;
  p.Tg = 0;  // algebraic filter and servo
  Rig r(p);
  EXPECT_LT(init_residual(r.sys), 1e-12);
  // Off-nominal speed at t = 0: Pref and the flow absorb it (Dturb term).
  System sys;
  sys.emplace<Source>("gen.G1.omega", 1.002);
  sys.emplace<GovernorHydro>("G1", HygovParams{});
  sys.emplace<Preset>(std::vector<std::pair<std::string, double>>{{"gen.G1.pm", kPm0}});
  sys.finalise();
  EXPECT_LT(init_residual(sys), 1e-12);
}

TEST(GovernorHydro, SmallSignalMatchesLinearisedBlockDiagram) {
  // Typical CIM data (At 1.2, qNL 0.08, Dturb 0.5); a Pref step, then a speed step.
  const HygovParams p;
  Rig r(p);
  const double dP = 1e-4, tP = 0.5, dw = 5e-5, tw = 10.0, t_end = 30.0;
  r.gov->add_pref_step(tP, dP);
  r.omega->add_step(tw, dw);
  auto run = simulate(r.sys, t_end, tight(0.01));
  ASSERT_TRUE(run.result.ok) << run.result.message;

  const Linear lin(p);
  const double h = 1e-3;
  std::vector<double> ref;
  std::array<double, 4> z{};
  for (long k = 0;; ++k) {
    const double t = k * h;
    const double u = t >= tP - 1e-12 ? dP : 0.0, w = t >= tw - 1e-12 ? dw : 0.0;
    ref.push_back(lin.pm(z, w));
    if (t >= t_end) break;
    auto add = [](std::array<double, 4> a, const std::array<double, 4>& b, double s) {
      for (int i = 0; i < 4; ++i) a[i] += s * b[i];
      return a;
    };
    const auto k1 = lin.f(z, u, w), k2 = lin.f(add(z, k1, h / 2), u, w), k3 = lin.f(add(z, k2, h / 2), u, w),
               k4 = lin.f(add(z, k3, h), u, w);
    for (int i = 0; i < 4; ++i) z[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  double err = 0, peak = 0;
  for (size_t n = 0; n < run.trace.t.size(); ++n) {
    const double t = run.trace.t[n];
    if (std::fabs(t - tP) < 1e-9 || std::fabs(t - tw) < 1e-9) continue;  // two-sided at jumps
    const double want = ref[static_cast<size_t>(std::lround(t / h))];
    err = std::max(err, std::fabs(run.trace.y[n][r.pm] - kPm0 - want));
    peak = std::max(peak, std::fabs(want));
  }
  EXPECT_GT(peak, 5e-4);  // heading for dPref/R = 2.5e-3 with a ~40 s time constant
  EXPECT_LT(err, 2e-3 * peak);  // second-order terms only
}

TEST(GovernorHydro, NonMinimumPhaseDipIsTwiceTheGateChange) {
  const HygovParams p = ideal();
  Rig r(p);
  const double t1 = 1.0;
  r.gov->add_pref_step(t1, 0.01);
  auto run = simulate(r.sys, 500.0, tight(0.01));
  ASSERT_TRUE(run.result.ok) << run.result.message;
  // Early on the flow has not moved: dPm = (1 - s Tw g0)/(1 + s Tw g0/2) dg -> -2 dg.
  const double dg = run.trace.at(t1 + 0.02, r.g) - kPm0, dpm = run.trace.at(t1 + 0.02, r.pm) - kPm0;
  ASSERT_GT(dg, 1e-5);
  EXPECT_NEAR(dpm / dg, -2.0, 0.05);
  double pm_min = kPm0;
  for (const auto& y : run.trace.y) pm_min = std::min(pm_min, y[r.pm]);
  EXPECT_LT(pm_min, kPm0 - 1e-3);
  // Steady state: h = 1 and q = g, so dPm = dg = dPref / R (permanent droop) = 0.25.
  EXPECT_NEAR(run.y[r.pm], kPm0 + 0.01 / p.R, 1e-4);
  EXPECT_NEAR(run.y[r.g], run.y[r.pm], 1e-6);
}

TEST(GovernorHydro, VelocityAndGateLimits) {
  // VELM small: the filtered error sits on VELM and the PI integrates at exactly VELM/(r Tr);
  // the gate order then reaches Gmax, is held there with the integrator frozen, and comes off
  // shortly after Pref is stepped back down.
  HygovParams p;
  p.VELM = 0.02;
  Rig r(p);
  const double t1 = 1.0, t2 = 30.0;
  r.gov->add_pref_step(t1, 0.05);
  r.gov->add_pref_step(t2, -0.05);
  auto run = simulate(r.sys, 40.0, tight(0.01));
  ASSERT_TRUE(run.result.ok) << run.result.message;
  const double rate = p.VELM / (p.r * p.Tr);
  // Ramp phase: xi grows linearly.
  const double xa = run.trace.at(3.0, r.xi), xb = run.trace.at(8.0, r.xi);
  EXPECT_NEAR((xb - xa) / 5.0, rate, 1e-9);
  // Held phase: c = Gmax exactly, xi frozen.
  double t_hit = -1;
  for (size_t n = 0; n < run.trace.t.size(); ++n)
    if (t_hit < 0 && std::fabs(run.trace.y[n][r.c] - p.Gmax) < 1e-12) t_hit = run.trace.t[n];
  ASSERT_GT(t_hit, t1);
  ASSERT_LT(t_hit, t2);
  const double xi_hit = run.trace.at(t_hit + 0.01, r.xi);
  for (size_t n = 0; n < run.trace.t.size(); ++n) {
    const double t = run.trace.t[n];
    if (t > t_hit + 0.01 && t < t2) {
      EXPECT_NEAR(run.trace.y[n][r.c], p.Gmax, 1e-12) << t;
      EXPECT_NEAR(run.trace.y[n][r.xi], xi_hit, 1e-12) << t;
    }
  }
  // Ramp from xi0 = g0 to Gmax - VELM/r takes about (Gmax - VELM/r - g0)/rate.
  const double g0 = (kPm0 + p.At * p.qNL) / p.At;
  EXPECT_NEAR(t_hit - t1, (p.Gmax - p.VELM / p.r - g0) / rate, 0.1);
  // The gate order leaves Gmax the instant e falls below VELM (both limits let go together, about
  // 19 ms after t2, a boundary case for the mode logic): 0.1 s after t2, e = -0.007 and
  // c = e/r + xi = 0.91, with xi integrating again.
  const double tc = t2 + 0.1;
  EXPECT_NEAR(run.trace.at(tc, r.c), run.trace.at(tc, r.e) / p.r + run.trace.at(tc, r.xi), 1e-9);
  EXPECT_LT(run.trace.at(tc, r.c), p.Gmax - 0.05);
  EXPECT_EQ(r.gov->gate_mode(), Lim::Free);
}

TEST(GovernorHydro, JacobianInEveryMode) {
  HygovParams p;
  p.VELM = 0.02;
  struct Case {
    double t_end;
    Lim vel, gate;
  };
  for (auto c : {Case{0.9, Lim::Free, Lim::Free}, Case{5.0, Lim::High, Lim::Free},
                 Case{25.0, Lim::High, Lim::High}, Case{30.2, Lim::Low, Lim::Free}}) {
    Rig r(p);
    r.omega->add_step(0.5, 0.001);
    r.gov->add_pref_step(1.0, 0.05);
    r.gov->add_pref_step(30.0, -0.1);
    auto run = simulate(r.sys, c.t_end);
    ASSERT_TRUE(run.result.ok) << run.result.message;
    EXPECT_EQ(r.gov->velocity_mode(), c.vel) << c.t_end;
    EXPECT_EQ(r.gov->gate_mode(), c.gate) << c.t_end;
    auto chk = check_jacobian(r.sys, c.t_end, run.y, run.yp, 11.0);
    EXPECT_LT(chk.max_rel_error, 1e-6) << c.t_end << ": " << chk.str(r.sys);
    EXPECT_EQ(chk.missing_entries, 0);
  }
}

TEST(GovernorHydro, Deterministic) {
  auto once = [] {
    HygovParams p;
    p.VELM = 0.02;
    Rig r(p);
    r.omega->add_step(0.5, -0.002);
    r.gov->add_pref_step(1.0, 0.05);
    r.gov->add_pref_step(25.0, -0.08);
    return simulate(r.sys, 35.0);
  };
  const SimRun a = once(), b = once();
  ASSERT_TRUE(a.result.ok && b.result.ok);
  EXPECT_EQ(a.trace.t, b.trace.t);
  EXPECT_EQ(a.trace.y, b.trace.y);
}

TEST(GovernorHydro, ClosedGateAtGminZeroGivesNoNaN) {
  // Gmin = 0 (the CIM default) with an algebraic servo: at the lower limit the gate is exactly 0,
  // and h = (q/g)^2 divided by it. The residual and Jacobian must stay finite there, and a closed
  // gate passes (next to) no water: the head equation's equilibrium flow is tiny.
  HygovParams p;
  p.Gmin = 0.0;
  p.Tg = 0.0;
  Rig r(p);
  std::vector<double> y, yp;
  r.sys.initialise(y, yp);
  const int q = r.sys.layout().find("governor.G1.q");
  ASSERT_GE(q, 0);
  for (double qv : {0.0, 0.01}) {
    y[r.g] = y[r.c] = 0.0;
    y[q] = qv;
    std::vector<double> F(y.size());
    r.sys.residual(0, y.data(), yp.data(), F.data());
    for (double f : F) EXPECT_TRUE(std::isfinite(f)) << "q = " << qv;
    const auto J = tcsim::engine::dense_jacobian(r.sys, 0, y, yp, 1.0, 1.0);
    for (double j : J) EXPECT_TRUE(std::isfinite(j)) << "q = " << qv;
  }
  // Closed-gate equilibrium of Tw q' = Hdam - h: the flow where h = Hdam is below 1e-3 pu.
  y[r.g] = y[r.c] = 0.0;
  y[q] = 1e-3;
  std::vector<double> F(y.size());
  yp.assign(y.size(), 0.0);
  r.sys.residual(0, y.data(), yp.data(), F.data());
  EXPECT_GT(F[q], 0.0);  // h > Hdam already at q = 1e-3: the equilibrium flow is smaller
}
