// Limiter mode changes restart IDA without a consistent-initialisation solve
// (Component::root_keeps_consistency, engine/limiter.hpp NonWindup::hold_on_limit): at a
// consistent point exactly on the limit, the residual right after on_root is zero to rounding,
// engaging (the held lag's y' jump written) and releasing (both modes agree where the unclamped
// derivative is zero); and in a run every such event restarts cheaply, none falls back.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "machines/exciter_dc.hpp"
#include "test_exciter_psse_util.hpp"

using namespace tcsim::machines;
using namespace tcsim::machines::testing;

namespace {

// Open loop (Vt held), linear blocks: VR0 = KE Efd0 = 1.8.
IEEEX1Params regulator_at_its_limit() {
  IEEEX1Params p;
  p.TR = 0.02;
  p.KA = 50;
  p.TA = 0.05;
  p.TB = 0;
  p.TC = 0;
  p.VRMAX = kEfd0;  // the initial VR sits exactly on its upper limit
  p.VRMIN = -10;
  p.KE = 1.0;
  p.TE = 0.5;
  p.KF = 0;
  p.TF1 = 1.0;
  return p;
}

int first_root_of(const System& sys, const Component* c) {
  for (int i = 0; i < sys.num_roots(); ++i)
    if (sys.components()[sys.root_owner(i)].get() == c) return i;
  return -1;
}

double max_abs_residual(const System& sys, double t, const std::vector<double>& y,
                        const std::vector<double>& yp) {
  return sys.residual_report(t, y.data(), yp.data(), 1).max_abs;
}

}  // namespace

TEST(LimiterRestarts, NonWindupEngageAndReleaseLeaveTheResidualZero) {
  ExciterRig<ExciterDC> r(regulator_at_its_limit());
  const int vr = r.var("vr");
  std::vector<double> y, yp;
  r.sys.initialise(y, yp);
  ASSERT_NEAR(y[vr], kEfd0, 1e-15);
  Simulator sim(r.sys, tight());
  // A Vref step pushes VR outward: consistent point with TA VR' = KA dref = 5 on the limit.
  const double t1 = 0.1, dref = 0.1;
  r.exc->add_vref_step(t1, dref);
  ASSERT_TRUE(r.sys.on_time_event(t1, y.data(), yp.data()));
  ASSERT_EQ(sim.make_consistent(t1, y, yp), "");
  EXPECT_NEAR(yp[vr], 50 * dref / 0.05, 1e-9);
  const double before = max_abs_residual(r.sys, t1, y, yp);
  EXPECT_LT(before, 1e-12);
  const int root_hi = first_root_of(r.sys, r.exc);
  ASSERT_GE(root_hi, 0);
  EXPECT_TRUE(r.sys.root_keeps_consistency(root_hi));
  // Engaging: held, VR on VRMAX with VR' = 0, the residual stays zero (it was TA VR' = 5 with
  // the old derivative left in place).
  ASSERT_TRUE(r.sys.on_root(root_hi, +1, t1, y.data(), yp.data()));
  EXPECT_EQ(r.exc->vr_mode(), Lim::High);
  EXPECT_EQ(y[vr], kEfd0);
  EXPECT_EQ(yp[vr], 0.0);
  EXPECT_LT(max_abs_residual(r.sys, t1, y, yp), 1e-12);
  // Vref back: the unclamped derivative KA Vi - VR is zero, which is where the release root
  // falls; both modes give VR' = 0 there.
  const double t2 = 0.2;
  r.exc->add_vref_step(t2, -dref);
  ASSERT_TRUE(r.sys.on_time_event(t2, y.data(), yp.data()));
  ASSERT_EQ(sim.make_consistent(t2, y, yp), "");
  EXPECT_LT(max_abs_residual(r.sys, t2, y, yp), 1e-12);
  ASSERT_TRUE(r.sys.on_root(root_hi, -1, t2, y.data(), yp.data()));
  EXPECT_EQ(r.exc->vr_mode(), Lim::Free);
  EXPECT_LT(max_abs_residual(r.sys, t2, y, yp), 1e-12);
}

TEST(LimiterRestarts, EveryLimitEventOfARunRestartsWithoutTheSolve) {
  // The IEEEX1 non-windup scenario (test_exciter_ieeex1.cpp): VR engages VRMAX after a Vref step
  // and releases after the step back; the trajectory is its closed form.
  IEEEX1Params p = regulator_at_its_limit();
  p.VRMAX = 3.0;
  p.VRMIN = -3.0;
  ExciterRig<ExciterDC> r(p);
  const int vr = r.var("vr");
  const double t1 = 0.1, dref = 0.1;
  r.exc->add_vref_step(t1, dref);
  auto run = simulate(r.sys, 0.5, tight(1e-3));
  ASSERT_TRUE(run.result.ok) << run.result.message;
  const auto& s = run.result.stats;
  EXPECT_GE(s.root_events, 1);
  EXPECT_EQ(s.cheap_restarts, s.root_events);
  EXPECT_EQ(s.consistency_fallbacks, 0);
  // On the limit from t_hit: TA VR' = 6.8 - VR from 1.8 reaches 3 at t_hit.
  const double vr0 = kEfd0, target = vr0 + p.KA * dref;
  const double t_hit = t1 + p.TA * std::log((target - vr0) / (target - p.VRMAX));
  for (std::size_t k = 0; k < run.trace.t.size(); ++k) {
    const double t = run.trace.t[k];
    const double want = t < t1      ? vr0
                        : t < t_hit ? target + (vr0 - target) * std::exp(-(t - t1) / p.TA)
                                    : p.VRMAX;
    EXPECT_NEAR(run.trace.y[k][vr], want, 1e-6) << "t = " << t;
  }
}
