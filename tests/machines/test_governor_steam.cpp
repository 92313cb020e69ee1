// GE mechanical-hydraulic governor + IEEE type 2 tandem reheat turbine (IEEEG1 form, 1973 PAS-92
// report): initialisation, closed-form response of the lag cascade to a speed step, servo rate
// limits and non-windup valve position limits, AD Jacobians in each mode, determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "machines/governor_steam.hpp"
#include "test_exciter_governor_util.hpp"

using namespace tcsim::machines;
using namespace tcsim::machines::testing;

namespace {

constexpr double kPm0 = 0.7;

struct Rig {
  System sys;
  Source* omega = nullptr;
  GovernorSteam* gov = nullptr;
  int pm = -1, gv = -1;
  explicit Rig(SteamGovParams p) {
    omega = &sys.emplace<Source>("gen.G1.omega", 1.0);
    gov = &sys.emplace<GovernorSteam>("G1", p);
    sys.emplace<Preset>(std::vector<std::pair<std::string, double>>{{"gen.G1.pm", kPm0}});
    sys.finalise();
    pm = sys.layout().find("gen.G1.pm");
    gv = sys.layout().find("governor.G1.gv");
  }
};

SteamGovParams reheat() {
  SteamGovParams p;
  p.R = 0.05;
  p.T1 = 0.2;
  p.T2 = 0.0;
  p.T3 = 0.3;
  p.Uo = 0.1;
  p.Uc = -1.0;
  p.Pmax = 1.0;
  p.Pmin = 0.0;
  p.T4 = 0.4;
  p.T5 = 7.0;
  p.T6 = 0.5;
  p.T7 = 0.0;
  p.K1 = 0.3;
  p.K3 = 0.3;
  p.K5 = 0.4;
  return p;
}

// Every fraction and a second reheater in use, a lead in the speed relay.
SteamGovParams all_stages() {
  SteamGovParams p = reheat();
  p.T2 = 0.1;
  p.T7 = 1.5;
  p.K1 = 0.2, p.K2 = 0.05, p.K3 = 0.25, p.K4 = 0.05, p.K5 = 0.2, p.K6 = 0.05, p.K7 = 0.1, p.K8 = 0.1;
  return p;
}

}  // namespace

TEST(GovernorSteam, ResidualZeroAtInitialisation) {
  for (auto p : {reheat(), all_stages()}) {
    Rig r(p);
    EXPECT_LT(init_residual(r.sys), 1e-12);
    EXPECT_NEAR(r.gov->pref(), kPm0, 1e-15);  // at synchronous speed P0 = gv0 = pm0 / sum K
  }
  SteamGovParams p = reheat();
  p.T1 = 0;  // algebraic speed relay
  p.T6 = 0;
  Rig r(p);
  EXPECT_LT(init_residual(r.sys), 1e-12);
}

TEST(GovernorSteam, SpeedStepFollowsLagCascade) {
  // Limits inactive: dgv = -K dw (1 + sT2)/((1 + sT1)(1 + sT3)), each turbine stage one more lag,
  // pm = sum over stages of (K_HP + K_LP) x_i.
  for (auto p : {reheat(), all_stages()}) {
    Rig r(p);
    const double dw = -0.0005, t1 = 0.1, K = 1 / p.R;
    r.omega->add_step(t1, dw);
    auto run = simulate(r.sys, 40.0, tight(0.01));
    ASSERT_TRUE(run.result.ok) << run.result.message;
    EXPECT_EQ(r.gov->rate_mode(), Lim::Free);
    const double k[4] = {p.K1 + p.K2, p.K3 + p.K4, p.K5 + p.K6, p.K7 + p.K8};
    const double Ts[4] = {p.T4, p.T5, p.T6, p.T7};
    double err = 0;
    for (size_t n = 0; n < run.trace.t.size(); ++n) {
      const double t = run.trace.t[n];
      std::vector<double> lags = {p.T1, p.T3};
      double want = kPm0;
      for (int i = 0; i < 4; ++i) {
        if (Ts[i] == 0) break;
        lags.push_back(Ts[i]);
        want += -K * dw * k[i] * step_response(p.T2, lags, t - t1);
      }
      err = std::max(err, std::fabs(run.trace.y[n][r.pm] - want));
    }
    EXPECT_LT(err, 1e-8);  // pm moves by 0.01
  }
}

TEST(GovernorSteam, RateLimitsAndNonWindupValveLimits) {
  // Constant speed (ys = 0): r = (P0 - gv)/T3. Pref +0.5 at t = 1: r = 1.67 > Uo, the valve opens
  // at Uo = 0.1 pu/s and reaches Pmax = 0.9 at t = 3, where it is held (non-windup). Pref -0.8 at
  // t = 5 (P0 = 0.4): r = -1.67 < Uc, so the valve leaves Pmax at once and closes at Uc = -1 pu/s
  // until r = Uc, i.e. gv = P0 - Uc T3 = 0.7 at t = 5.2, then gv = 0.4 + 0.3 exp(-(t - 5.2)/T3).
  SteamGovParams p = reheat();
  p.Pmax = 0.9;
  Rig r(p);
  r.gov->add_pref_step(1.0, 0.5);
  r.gov->add_pref_step(5.0, -0.8);
  auto run = simulate(r.sys, 7.0, tight(1e-3));
  ASSERT_TRUE(run.result.ok) << run.result.message;
  // The opening limit engages at the Pref step itself (settle_modes); the valve reaching Pmax and
  // the closing rate letting go at t = 5.2 are root events.
  EXPECT_EQ(run.result.stats.root_events, 2);
  auto want = [](double t) {
    if (t <= 1) return 0.7;
    if (t <= 3) return 0.7 + 0.1 * (t - 1);
    if (t <= 5) return 0.9;
    if (t <= 5.2) return 0.9 - (t - 5);
    return 0.4 + 0.3 * std::exp(-(t - 5.2) / 0.3);
  };
  double err = 0;
  for (size_t n = 0; n < run.trace.t.size(); ++n) {
    const double t = run.trace.t[n];
    err = std::max(err, std::fabs(run.trace.y[n][r.gv] - want(t)));
    if (t > 3.0001 && t < 5) {
      EXPECT_EQ(run.trace.y[n][r.gv], 0.9) << t;
    }
  }
  EXPECT_LT(err, 1e-7);
  EXPECT_EQ(r.gov->gate_mode(), Lim::Free);
  EXPECT_EQ(r.gov->rate_mode(), Lim::Free);
}

TEST(GovernorSteam, JacobianInEveryMode) {
  SteamGovParams p = all_stages();
  p.Pmax = 0.9;
  struct Case {
    double t_end;
    Lim rate, gate;
  };
  for (auto c : {Case{0.8, Lim::Free, Lim::Free}, Case{2.0, Lim::High, Lim::Free},
                 Case{4.0, Lim::High, Lim::High}, Case{5.1, Lim::Low, Lim::Free}}) {
    Rig r(p);
    r.omega->add_step(0.5, 0.0002);
    r.gov->add_pref_step(1.0, 0.5);
    r.gov->add_pref_step(5.0, -0.8);
    auto run = simulate(r.sys, c.t_end);
    ASSERT_TRUE(run.result.ok) << run.result.message;
    EXPECT_EQ(r.gov->rate_mode(), c.rate) << c.t_end;
    EXPECT_EQ(r.gov->gate_mode(), c.gate) << c.t_end;
    auto chk = check_jacobian(r.sys, c.t_end, run.y, run.yp, 9.0);
    EXPECT_LT(chk.max_rel_error, 1e-6) << c.t_end << ": " << chk.str(r.sys);
    EXPECT_EQ(chk.missing_entries, 0);
  }
}

TEST(GovernorSteam, Deterministic) {
  auto once = [] {
    SteamGovParams p = all_stages();
    p.Pmax = 0.9;
    Rig r(p);
    r.omega->add_step(0.5, -0.002);
    r.gov->add_pref_step(1.0, 0.3);
    r.gov->add_pref_step(4.0, -0.6);
    return simulate(r.sys, 8.0);
  };
  const SimRun a = once(), b = once();
  ASSERT_TRUE(a.result.ok && b.result.ok);
  EXPECT_EQ(a.trace.t, b.trace.t);
  EXPECT_EQ(a.trace.y, b.trace.y);
}
