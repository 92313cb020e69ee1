// Warm restarts (simulator.cpp, "Warm restarts"): after a cheap restart IDA steps on with a
// history rebuilt for the new modes instead of restarting at order 1, whether the event holds a
// variable or releases it. Closed form: a harmonic oscillator beside a ramp that stops at a
// limit and later runs back down.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "engine/block.hpp"
#include "engine/simulator.hpp"
#include "run_from_start.hpp"

using namespace tcsim::engine;

namespace {

constexpr double kOmega = 2 * M_PI;  // oscillator, rad/s
constexpr double kRate = 1.0;        // ramp speed, 1/s
constexpr double kLimit = 0.75;      // the ramp holds here from t = 0.75 s
constexpr double kRelease = 2.0;     // and runs down from here

// u' = omega v, v' = -omega u (u = cos omega t), z' = s with s = rate until z reaches the limit,
// then 0 (held), then -rate from t = kRelease (released); w = u + z an algebraic follower.
class HeldRamp : public Block<HeldRamp, 4, 4> {
 public:
  HeldRamp() : Block("r") {}
  std::string kind() const override { return "test"; }
  enum { U, V, Z, W };
  void declare(Layout& l) override {
    declare_own(l, {{"u", VarType::Differential},
                    {"v", VarType::Differential},
                    {"z", VarType::Differential},
                    {"w", VarType::Algebraic}});
  }
  void connect(const Layout&) override {}
  void initialise(double, double* y, double* yp) override {
    y[var_[U]] = 1;
    yp[var_[V]] = -kOmega;
    yp[var_[Z]] = kRate;
    y[var_[W]] = 1;
  }
  template <class S>
  void eval(double, const S* x, const S* xp, S* f) const {
    f[U] = xp[U] - kOmega * x[V];
    f[V] = xp[V] + kOmega * x[U];
    f[Z] = xp[Z] - slope_;
    f[W] = x[W] - x[U] - x[Z];
  }
  int num_roots() const override { return 1; }
  void roots(double t, const double* y, const double*, double* g) const override {
    g[0] = slope_ > 0 ? y[var_[Z]] - kLimit : t - kRelease;
  }
  bool on_root(int, int, double, double*, double* yp) override {
    if (slope_ < 0) return false;  // released already
    slope_ = slope_ > 0 ? 0.0 : -kRate;
    yp[var_[Z]] = slope_;
    return true;
  }
  bool root_keeps_consistency(int) const override { return true; }
  static double z_exact(double t) {
    return t < kLimit ? kRate * t : t < kRelease ? kLimit : kLimit - kRate * (t - kRelease);
  }

 private:
  double slope_ = kRate;
};

struct RampRun {
  RunResult res;
  double worst_u = 0, worst_z = 0, worst_w = 0;
};

// One device alone from its initial point at rtol 1e-7, with or without warm restarts.
template <class Device>
RunResult run_alone(bool warm, double t_end, double record_dt,
                    const std::function<void(double, const double*)>& record) {
  System sys;
  sys.emplace<Device>();
  sys.finalise();
  SolverOptions o;
  o.rtol = 1e-7;
  o.atol = 1e-9;
  o.record_dt = record_dt;
  o.warm_restarts = warm;
  return run_from_start(sys, o, t_end, record);
}

RampRun run_ramp(bool warm) {
  RampRun r;
  r.res = run_alone<HeldRamp>(warm, 3.0, 0.05, [&](double t, const double* yy) {
    r.worst_u = std::max(r.worst_u, std::fabs(yy[0] - std::cos(kOmega * t)));
    r.worst_z = std::max(r.worst_z, std::fabs(yy[2] - HeldRamp::z_exact(t)));
    r.worst_w = std::max(r.worst_w, std::fabs(yy[3] - yy[0] - yy[2]));
  });
  return r;
}

}  // namespace

TEST(WarmRestart, AHoldAndAReleaseBothKeepTheHistory) {
  const RampRun warm = run_ramp(true);
  ASSERT_TRUE(warm.res.ok) << warm.res.message;
  EXPECT_EQ(warm.res.stats.root_events, 2);     // the limit at 0.75 s, the release at 2 s
  EXPECT_EQ(warm.res.stats.cheap_restarts, 2);  // both declared and found consistent
  EXPECT_EQ(warm.res.stats.warm_restarts, 2);   // the hold and the release
  EXPECT_EQ(warm.res.stats.reinits, 0);
  EXPECT_EQ(warm.res.stats.consistency_solves, 0);
  std::printf("oscillator %.2e, ramp %.2e, follower %.2e; %ld steps, %ld error-test failures\n",
              warm.worst_u, warm.worst_z, warm.worst_w, warm.res.stats.steps,
              warm.res.stats.error_test_fails);
  // The oscillator to the accuracy asked: the global error of rtol 1e-7 over three periods
  // (3.4e-6 with restarts at order 1); the ramp exact where it is held and where it runs down
  // (its new mode's Taylor polynomial is the ramp itself); the algebraic follower at the records
  // (interpolated inside a step, where its constraint is not imposed) within twice its local
  // tolerance rtol |w| + atol, |w| <= 1.75.
  EXPECT_LT(warm.worst_u, 1e-5);
  EXPECT_LT(warm.worst_z, 1e-12);
  EXPECT_LT(warm.worst_w, 2 * (1e-7 * 1.75 + 1e-9));
}

TEST(WarmRestart, SavesTheClimbBackFromOrderOne) {
  const RampRun warm = run_ramp(true), cold = run_ramp(false);
  ASSERT_TRUE(warm.res.ok && cold.res.ok);
  EXPECT_EQ(cold.res.stats.warm_restarts, 0);
  EXPECT_EQ(cold.res.stats.reinits, 2);
  EXPECT_EQ(warm.res.stats.reinits, 0);
  // Same accuracy (within a factor of two of each other) ...
  EXPECT_LT(warm.worst_u, 2 * cold.worst_u + 1e-7);
  EXPECT_LT(cold.worst_u, 2 * warm.worst_u + 1e-7);
  // ... for fewer steps at order 1 and fewer Jacobians: the cold restart at the hold climbs
  // back from order 1 with steps of ~1e-5 s and a Jacobian at nearly each doubling.
  EXPECT_LT(warm.res.stats.steps_at_order[1] + 5, cold.res.stats.steps_at_order[1]);
  EXPECT_LT(warm.res.stats.jacobian_evals + 5, cold.res.stats.jacobian_evals);
  EXPECT_LT(warm.res.stats.steps, cold.res.stats.steps);
}

namespace {

constexpr double kOmega1 = 2 * M_PI, kOmega2 = 6 * M_PI;  // rad/s, before and after the switch
constexpr double kSwitch = 0.8;                           // s

// An oscillator whose frequency triples at kSwitch: u' = omega v, v' = -omega u, so u and v are
// continuous but u', v' and every higher derivative jump, and the new mode's curvature
// (u'' = -omega2^2 u) is nowhere in the old history. w = u^2 + v u an algebraic follower whose
// derivatives jump with them.
class SwitchedOscillator : public Block<SwitchedOscillator, 3, 3> {
 public:
  SwitchedOscillator() : Block("o") {}
  std::string kind() const override { return "test"; }
  enum { U, V, W };
  void declare(Layout& l) override {
    declare_own(
        l, {{"u", VarType::Differential}, {"v", VarType::Differential}, {"w", VarType::Algebraic}});
  }
  void connect(const Layout&) override {}
  void initialise(double, double* y, double* yp) override {
    y[var_[U]] = 1;
    yp[var_[V]] = -kOmega1;
    y[var_[W]] = 1;
  }
  template <class S>
  void eval(double, const S* x, const S* xp, S* f) const {
    f[U] = xp[U] - omega_ * x[V];
    f[V] = xp[V] + omega_ * x[U];
    f[W] = x[W] - x[U] * x[U] - x[V] * x[U];
  }
  int num_roots() const override { return 1; }
  void roots(double t, const double*, const double*, double* g) const override {
    g[0] = t - kSwitch;
  }
  bool on_root(int, int, double, double* y, double* yp) override {
    if (omega_ == kOmega2) return false;
    omega_ = kOmega2;
    yp[var_[U]] = omega_ * y[var_[V]];
    yp[var_[V]] = -omega_ * y[var_[U]];
    return true;
  }
  bool root_keeps_consistency(int) const override { return true; }
  // The closed form: a rotation at omega1, then at omega2 from the switch.
  static void exact(double t, double& u, double& v) {
    const double ts = std::min(t, kSwitch);
    const double us = std::cos(kOmega1 * ts), vs = -std::sin(kOmega1 * ts);
    const double a = kOmega2 * std::max(0.0, t - kSwitch);
    u = us * std::cos(a) + vs * std::sin(a);
    v = -us * std::sin(a) + vs * std::cos(a);
  }

 private:
  double omega_ = kOmega1;
};

struct SwitchRun {
  RunResult res;
  double worst_u = 0, worst_w = 0;
};

SwitchRun run_switch(bool warm) {
  SwitchRun r;
  r.res = run_alone<SwitchedOscillator>(warm, 1.5, 0.01, [&](double t, const double* yy) {
    double u, v;
    SwitchedOscillator::exact(t, u, v);
    r.worst_u = std::max({r.worst_u, std::fabs(yy[0] - u), std::fabs(yy[1] - v)});
    r.worst_w = std::max(r.worst_w, std::fabs(yy[2] - yy[0] * yy[0] - yy[1] * yy[0]));
  });
  return r;
}

}  // namespace

TEST(WarmRestart, AJumpInEveryDerivativeRestartsWarmFromTheNewModesTaylorTerms) {
  const SwitchRun warm = run_switch(true), cold = run_switch(false);
  ASSERT_TRUE(warm.res.ok && cold.res.ok) << warm.res.message << cold.res.message;
  EXPECT_EQ(warm.res.stats.warm_restarts, 1);
  EXPECT_EQ(warm.res.stats.reinits, 0);
  EXPECT_EQ(cold.res.stats.reinits, 1);
  std::printf(
      "warm: %.2e (follower %.2e), %ld steps, %ld at order 1, %ld Jacobians, %ld error-test "
      "failures; cold: %.2e, %ld steps, %ld at order 1, %ld Jacobians, %ld failures\n",
      warm.worst_u, warm.worst_w, warm.res.stats.steps, warm.res.stats.steps_at_order[1],
      warm.res.stats.jacobian_evals, warm.res.stats.error_test_fails, cold.worst_u,
      cold.res.stats.steps, cold.res.stats.steps_at_order[1], cold.res.stats.jacobian_evals,
      cold.res.stats.error_test_fails);
  // Against the closed form, to the accuracy rtol 1e-7 gives over the run (a few periods at
  // the higher frequency), as good as the restart at order 1 within a factor of two.
  EXPECT_LT(warm.worst_u, 1e-5);
  EXPECT_LT(warm.worst_u, 2 * cold.worst_u + 1e-7);
  EXPECT_LT(warm.worst_w, 2 * (1e-7 * 2 + 1e-9));
  // The rebuilt history carries the new curvature: the cold restart climbs back from order 1
  // through 7 more order-1 steps than the warm run takes, and IDA takes fewer steps and
  // Jacobians warm (measured 789 / 93 against 817 / 107).
  EXPECT_LE(warm.res.stats.steps_at_order[1] + 5, cold.res.stats.steps_at_order[1]);
  EXPECT_LT(warm.res.stats.steps, cold.res.stats.steps);
  EXPECT_LT(warm.res.stats.jacobian_evals, cold.res.stats.jacobian_evals);
}
