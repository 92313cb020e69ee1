// Limiter events declared consistent (Component::root_keeps_consistency) in the ESST3A exciter,
// the steam (IEEEG1) and hydro governors and the PSS output stage (IEEEST; ST2CUT shares it): at a
// consistent point exactly on the limit, the residual right after on_root is zero to rounding,
// engaging (the held lag's or frozen integrator's y' jump written by on_root) and releasing; the
// ESST3A FEX breakpoints where the standard's rounded constants step FEX are not claimed. The rigs
// put the limit exactly at the value the signal has at the consistent point (a first rig finds that
// value).
#include <gtest/gtest.h>

#include <cmath>

#include "machines/exciter_esst3a.hpp"
#include "machines/governor_hydro.hpp"
#include "machines/governor_steam.hpp"
#include "machines/pss_ieeest.hpp"
#include "test_exciter_governor_util.hpp"

using namespace tcsim::machines;
using namespace tcsim::machines::testing;

namespace {

constexpr double kPm0 = 0.7;

int first_root_of(const System& sys, const Component* c) {
  for (int i = 0; i < sys.num_roots(); ++i)
    if (sys.components()[sys.root_owner(i)].get() == c) return i;
  return -1;
}

// Consistent initialisation to rounding: IDACalcIC stops once its Newton step is below a fraction
// of the tolerance (differential y' weighted by its pseudo-step), so the tolerance is tiny here.
SolverOptions exact() {
  SolverOptions o = tight();
  o.rtol = 1e-14;
  o.atol = 1e-16;
  return o;
}

double max_abs_residual(const System& sys, double t, const std::vector<double>& y,
                        const std::vector<double>& yp) {
  return sys.residual_report(t, y.data(), yp.data(), 1).max_abs;
}

// A governor on a speed source, Pm0 preset as the machine would write it.
template <class Gov, class P>
struct GovRig {
  System sys;
  Source* omega = nullptr;
  Gov* gov = nullptr;
  explicit GovRig(const P& p) {
    omega = &sys.emplace<Source>("gen.G1.omega", 1.0);
    gov = &sys.emplace<Gov>("G1", p);
    sys.emplace<Preset>(std::vector<std::pair<std::string, double>>{{"gen.G1.pm", kPm0}});
    sys.finalise();
  }
  int var(const std::string& local) const { return sys.layout().find("governor.G1." + local); }
  int root(int k) const { return first_root_of(sys, gov) + k; }
};

// The consistent point right after a speed step dw at t (from the initial steady state).
template <class Rig>
void speed_step(Rig& r, double t, double dw, std::vector<double>& y, std::vector<double>& yp) {
  r.sys.initialise(y, yp);
  r.omega->add_step(t, dw);
  ASSERT_TRUE(r.sys.on_time_event(t, y.data(), yp.data()));
  Simulator sim(r.sys, exact());
  ASSERT_EQ(sim.make_consistent(t, y, yp), "");
  ASSERT_LT(max_abs_residual(r.sys, t, y, yp), 1e-12);
}

SteamGovParams steam_on_its_valve_limit() {
  SteamGovParams p;
  p.R = 0.05;
  p.T1 = 0.0;  // algebraic relay: the speed step reaches the servo at once
  p.T3 = 0.3;
  p.Uo = 0.5;
  p.Uc = -1.0;
  p.Pmax = kPm0;  // the initial valve position sits exactly on its upper limit
  p.Pmin = 0.0;
  p.T4 = 0.4;
  p.T5 = 7.0;
  p.T6 = 0.5;
  p.K1 = 0.3;
  p.K3 = 0.3;
  p.K5 = 0.4;
  return p;
}

}  // namespace

TEST(LimiterClaims, SteamValveLimitEngagesAndReleasesWithTheResidualZero) {
  GovRig<GovernorSteam, SteamGovParams> r(steam_on_its_valve_limit());
  const int gv = r.var("gv");
  std::vector<double> y, yp;
  // The speed falls: the servo opens the valve, gv' = K dw / T3 > 0, on the limit.
  const double t1 = 0.1, dw = -0.002;
  speed_step(r, t1, dw, y, yp);
  ASSERT_EQ(y[gv], kPm0);
  EXPECT_NEAR(yp[gv], -dw / 0.05 / 0.3, 1e-12);
  const int hi = r.root(2);
  ASSERT_TRUE(r.sys.on_root(hi, +1, t1, y.data(), yp.data()));
  EXPECT_TRUE(r.sys.root_keeps_consistency(hi));
  EXPECT_EQ(r.gov->gate_mode(), Lim::High);
  EXPECT_EQ(yp[gv], 0.0);
  EXPECT_LT(max_abs_residual(r.sys, t1, y, yp), 1e-12);
  // Speed back: the unclamped rate is zero, where the release root falls; both modes agree.
  const double t2 = 0.2;
  r.omega->add_step(t2, -dw);
  ASSERT_TRUE(r.sys.on_time_event(t2, y.data(), yp.data()));
  Simulator sim(r.sys, exact());
  ASSERT_EQ(sim.make_consistent(t2, y, yp), "");
  ASSERT_TRUE(r.sys.on_root(hi, -1, t2, y.data(), yp.data()));
  EXPECT_EQ(r.gov->gate_mode(), Lim::Free);
  EXPECT_LT(max_abs_residual(r.sys, t2, y, yp), 1e-12);
  // The servo rate limits are static: consistent too.
  EXPECT_TRUE(r.sys.root_keeps_consistency(r.root(0)));
  EXPECT_TRUE(r.sys.root_keeps_consistency(r.root(1)));
}

TEST(LimiterClaims, HydroGateLimitWritesTheIntegratorsDerivativeJump) {
  // Tf = 0: the speed step reaches the PI at once, so at the consistent point after it the
  // integrator runs (xi' = el / (r Tr) != 0) and the PI output c has moved. A second rig puts
  // Gmax exactly there; engaging freezes xi (xi' = 0), releasing lets it run again.
  HygovParams p;
  p.Tf = 0.0;
  p.VELM = 10.0;
  const double t1 = 0.1, dw = -0.001;
  double c_after = 0;
  {
    GovRig<GovernorHydro, HygovParams> a(p);
    std::vector<double> y, yp;
    speed_step(a, t1, dw, y, yp);
    c_after = y[a.var("c")];
  }
  p.Gmax = c_after;
  GovRig<GovernorHydro, HygovParams> r(p);
  const int xi = r.var("xi");
  std::vector<double> y, yp;
  speed_step(r, t1, dw, y, yp);
  ASSERT_EQ(r.gov->gate_mode(), Lim::Free);
  ASSERT_EQ(y[r.var("c")], p.Gmax);
  const double xi_rate = yp[xi];
  ASSERT_GT(xi_rate, 1e-4);
  const int hi = r.root(2);
  ASSERT_TRUE(r.sys.on_root(hi, +1, t1, y.data(), yp.data()));
  EXPECT_TRUE(r.sys.root_keeps_consistency(hi));
  EXPECT_EQ(r.gov->gate_mode(), Lim::High);
  EXPECT_EQ(yp[xi], 0.0);
  EXPECT_LT(max_abs_residual(r.sys, t1, y, yp), 1e-12);
  // Released at the same point: the integrator's derivative is back, the residual zero.
  ASSERT_TRUE(r.sys.on_root(hi, -1, t1, y.data(), yp.data()));
  EXPECT_EQ(r.gov->gate_mode(), Lim::Free);
  EXPECT_NEAR(yp[xi], xi_rate, 1e-15 * std::fabs(xi_rate));
  EXPECT_LT(max_abs_residual(r.sys, t1, y, yp), 1e-12);
  EXPECT_TRUE(r.sys.root_keeps_consistency(r.root(0)));  // velocity limits: static
}

namespace {

constexpr double kAng = 0.3;

// ESST3A with a potential source only, the terminal voltage held at an angle, Efd0 preset.
struct Esst3aRig {
  System sys;
  Source *vr = nullptr, *vi = nullptr;
  ExciterESST3A* exc = nullptr;
  explicit Esst3aRig(const ESST3AParams& p) {
    vr = &sys.emplace<Source>("bus.B1.vr", std::cos(kAng));
    vi = &sys.emplace<Source>("bus.B1.vi", std::sin(kAng));
    exc = &sys.emplace<ExciterESST3A>("G1", "B1", p);
    sys.emplace<Preset>(std::vector<std::pair<std::string, double>>{{"gen.G1.efd", 2.0}});
    sys.finalise();
  }
  int var(const std::string& local) const { return sys.layout().find("exciter.G1." + local); }
  int root(int k) const { return first_root_of(sys, exc) + k; }
};

ESST3AParams esst3a_with_regulator_lag() {
  ESST3AParams p;
  p.KM = 8.0;
  p.TC = 1.0;
  p.TB = 5.0;
  p.KA = 20.0;
  p.TA = 0.05;  // a lag, so that VR's limit is non-windup
  p.KP = 3.67;
  p.TM = 0.4;
  p.VMMIN = 0.0;
  return p;
}

}  // namespace

TEST(LimiterClaims, Esst3aRegulatorLimitEngagesAndReleasesWithTheResidualZero) {
  ESST3AParams p = esst3a_with_regulator_lag();
  {
    Esst3aRig a(p);
    std::vector<double> y, yp;
    a.sys.initialise(y, yp);
    p.VRMAX = y[a.var("vr")];  // the initial VR exactly on its upper limit
  }
  Esst3aRig r(p);
  const int vr = r.var("vr");
  std::vector<double> y, yp;
  r.sys.initialise(y, yp);
  ASSERT_EQ(y[vr], p.VRMAX);
  // A Vref step: VA (the lead-lag's direct part TC/TB) and so VR' jump outward.
  const double t1 = 0.1, dref = 0.01;
  r.exc->add_vref_step(t1, dref);
  ASSERT_TRUE(r.sys.on_time_event(t1, y.data(), yp.data()));
  Simulator sim(r.sys, exact());
  ASSERT_EQ(sim.make_consistent(t1, y, yp), "");
  EXPECT_NEAR(yp[vr], p.KA * p.TC / p.TB * dref / p.TA, 1e-9);
  ASSERT_LT(max_abs_residual(r.sys, t1, y, yp), 1e-12);
  const int hi = r.root(2);
  ASSERT_TRUE(r.sys.on_root(hi, +1, t1, y.data(), yp.data()));
  EXPECT_TRUE(r.sys.root_keeps_consistency(hi));
  EXPECT_EQ(r.exc->vr_mode(), Lim::High);
  EXPECT_EQ(yp[vr], 0.0);
  EXPECT_LT(max_abs_residual(r.sys, t1, y, yp), 1e-12);
  // Vref back at once (the lead-lag's state has not moved): KA VA - VR = 0, the release root.
  const double t2 = 0.2;
  r.exc->add_vref_step(t2, -dref);
  ASSERT_TRUE(r.sys.on_time_event(t2, y.data(), yp.data()));
  ASSERT_EQ(sim.make_consistent(t2, y, yp), "");
  ASSERT_TRUE(r.sys.on_root(hi, -1, t2, y.data(), yp.data()));
  EXPECT_EQ(r.exc->vr_mode(), Lim::Free);
  EXPECT_LT(max_abs_residual(r.sys, t2, y, yp), 1e-12);
}

TEST(LimiterClaims, Esst3aFexStepsAreNotClaimed) {
  // IEEE 421.5-2005 Annex D's rounded constants: FEX is continuous at IN = 0 (1) and IN = 1 (0)
  // but steps at 0.433 (1 - 0.577 IN against sqrt(0.75 - IN^2)) and at 0.75 (sqrt(0.75 - IN^2)
  // against 1.732 (1 - IN)): those switches jump Efd and restart with the consistency solve.
  const double step_433 = std::sqrt(0.75 - 0.433 * 0.433) - (1 - 0.577 * 0.433);
  const double step_75 = 1.732 * (1 - 0.75) - std::sqrt(0.75 - 0.75 * 0.75);
  EXPECT_NEAR(std::fabs(step_433), 1.5e-4, 0.1e-4);
  EXPECT_NEAR(std::fabs(step_75), 1.3e-5, 0.1e-5);
  Esst3aRig r(esst3a_with_regulator_lag());
  for (int k = 0; k < 10; ++k) EXPECT_TRUE(r.sys.root_keeps_consistency(r.root(k))) << k;
  EXPECT_TRUE(r.sys.root_keeps_consistency(r.root(10)));   // IN = 0
  EXPECT_FALSE(r.sys.root_keeps_consistency(r.root(11)));  // 0.433
  EXPECT_FALSE(r.sys.root_keeps_consistency(r.root(12)));  // 0.75
  EXPECT_TRUE(r.sys.root_keeps_consistency(r.root(13)));   // IN = 1
}

namespace {

// IEEEST on speed (ICS 1) with no filter and no lead-lags: the washout output, K T5/T6 dw right
// after a speed step, is what the output clamp sees.
IeeestParams washout_only() {
  IeeestParams p;
  p.ICS = 1;
  p.KS = 5;
  p.T5 = 2, p.T6 = 2;
  p.LSMAX = 10, p.LSMIN = -10;
  return p;
}

struct PssRig {
  System sys;
  Source* omega = nullptr;
  PssIeeest* pss = nullptr;
  explicit PssRig(const IeeestParams& p) {
    omega = &sys.emplace<Source>("gen.G1.omega", 1.0);
    sys.emplace<Source>("bus.B1.vr", 1.0);
    sys.emplace<Source>("bus.B1.vi", 0.2);
    pss = &sys.emplace<PssIeeest>("G1", "B1", p);
    sys.finalise();
  }
  int root(int k) const { return first_root_of(sys, pss) + k; }
};

}  // namespace

TEST(LimiterClaims, PssOutputClampEngagesWithTheResidualZeroTheCutOffIsNotClaimed) {
  IeeestParams p = washout_only();
  const double t1 = 0.1, dw = 0.01;
  double vs_after = 0;
  {
    PssRig a(p);
    std::vector<double> y, yp;
    speed_step(a, t1, dw, y, yp);
    vs_after = y[a.sys.layout().find("pss.G1.vs")];
  }
  ASSERT_NEAR(vs_after, p.KS * p.T5 / p.T6 * dw, 1e-12);
  p.LSMAX = vs_after;  // the output right after the step is exactly on the limit
  PssRig r(p);
  std::vector<double> y, yp;
  speed_step(r, t1, dw, y, yp);
  ASSERT_TRUE(r.sys.on_root(r.root(0), +1, t1, y.data(), yp.data()));
  EXPECT_TRUE(r.sys.root_keeps_consistency(r.root(0)));
  EXPECT_TRUE(r.sys.root_keeps_consistency(r.root(1)));
  EXPECT_LT(max_abs_residual(r.sys, t1, y, yp), 1e-12);
  // The terminal-voltage cut-off (roots 2, 3) sets the output to 0: a jump, not claimed.
  EXPECT_FALSE(r.sys.root_keeps_consistency(r.root(2)));
  EXPECT_FALSE(r.sys.root_keeps_consistency(r.root(3)));
}
