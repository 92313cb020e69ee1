// The thyristor events of the EMT TCSC module keep the point consistent
// (TcscEmtModule::root_keeps_consistency): on the closed-form periodic solution just before an
// event, the residual right after on_root is zero to rounding (firing) or exactly the distance
// of the point from the current zero (turn-off), which vanishes with it; and a run restarts after
// every event without a consistent-initialisation solve, none falling back.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tcsc/tcsc_emt_bench.hpp"
#include "tcsc/tcsc_emt_module.hpp"

using namespace tcsim;
using tcsc::TcscCircuit;

namespace {

// Rai, Gokaraju & Faried 2013, appendix: C = 87.76 uF, L = 12.8 mH, 60 Hz.
const TcscCircuit kPaper{87.76e-6, 12.8e-3, 60.0};

struct OpenLoop {
  engine::System sys;
  tcsc::TcscEmtModule* mod = nullptr;
  double beta = 0;
  static constexpr double kTheta0 = M_PI / 2, kIPeak = 1.0;
  OpenLoop() {
    const double alpha = M_PI - kPaper.beta_for_kb(1.75);
    beta = M_PI - alpha;
    sys.emplace<tcsc::SineCurrentSource>("line", kIPeak, kPaper.omega(), kTheta0);
    mod = &sys.emplace<tcsc::TcscEmtModule>("T", kPaper, alpha, "source.line.i",
                                            "source.line.phase", kIPeak);
    sys.finalise();
  }
  // The instant the angle omega t + theta0 reaches theta.
  double at_angle(double theta) const { return (theta - kTheta0) / kPaper.omega(); }
  int root(int local) const {
    for (int i = 0; i < sys.num_roots(); ++i)
      if (sys.components()[sys.root_owner(i)].get() == mod) return i + local;
    return -1;
  }
  double residual(double t, const std::vector<double>& y, const std::vector<double>& yp) const {
    return sys.residual_report(t, y.data(), yp.data(), 1).max_abs;
  }
};

}  // namespace

TEST(TcscEmtRestarts, FiringLeavesTheResidualZero) {
  OpenLoop m;
  // Just before the gate pulse at theta = pi - beta: blocked, i_L = 0.
  const double t = m.at_angle(M_PI - m.beta) - 1e-7;
  std::vector<double> y, yp;
  m.sys.initialise(y, yp, t);
  ASSERT_FALSE(m.mod->valve().conducting());
  const double v_c = y[m.mod->var(tcsc::TcscEmtModule::VC)];
  EXPECT_LT(m.residual(t, y, yp), 1e-12 * std::fabs(v_c));
  EXPECT_TRUE(m.sys.root_keeps_consistency(m.root(0)));
  ASSERT_TRUE(m.sys.on_root(m.root(0), +1, t, y.data(), yp.data()));
  ASSERT_TRUE(m.mod->valve().conducting());
  // L i_L' = v_C from the first instant: the jump of i_L' is written, nothing else moves.
  EXPECT_LT(m.residual(t, y, yp), 1e-12 * std::fabs(v_c));
}

TEST(TcscEmtRestarts, TurnOffLeavesOnlyTheDistanceFromTheCurrentZero) {
  // delta before the current zero at theta = pi + beta the reactor still carries i_L ~ delta;
  // blocking sets it to 0, which moves the capacitor's balance by exactly that current and
  // nothing else, so the residual vanishes with delta (to rounding at the zero itself).
  double last = 0;
  for (double delta : {1e-6, 1e-8, 1e-10}) {
    OpenLoop m;
    const double t = m.at_angle(M_PI + m.beta) - delta;
    std::vector<double> y, yp;
    m.sys.initialise(y, yp, t);
    ASSERT_TRUE(m.mod->valve().conducting()) << delta;
    const double i_l = y[m.mod->var(tcsc::TcscEmtModule::IL)];
    const double v_c = y[m.mod->var(tcsc::TcscEmtModule::VC)];
    EXPECT_LT(m.residual(t, y, yp), 1e-12 * std::fabs(v_c));
    EXPECT_TRUE(m.sys.root_keeps_consistency(m.root(1)));
    ASSERT_TRUE(m.sys.on_root(m.root(1), m.mod->root_direction(1), t, y.data(), yp.data()));
    ASSERT_FALSE(m.mod->valve().conducting());
    const double r = m.residual(t, y, yp);
    EXPECT_NEAR(r, std::fabs(i_l), 1e-12 * std::fabs(v_c)) << delta;
    // i_L ~ (v_C / L) delta: a hundredth for each hundredth of delta.
    if (last > 0) {
      EXPECT_NEAR(r / last, 1e-2, 1e-4) << delta;
    }
    last = r;
  }
}

TEST(TcscEmtRestarts, EveryValveEventRestartsWithoutTheSolve) {
  tcsc::EmtBenchOptions o;
  o.cycles = 10;
  const auto r = tcsc::run_emt_bench(kPaper, M_PI - kPaper.beta_for_kb(1.75), o);
  const auto& s = r.stats;
  EXPECT_NEAR(static_cast<double>(s.root_events), 4.0 * o.cycles, 1.0);
  EXPECT_EQ(s.cheap_restarts, s.root_events);
  EXPECT_EQ(s.consistency_fallbacks, 0);
  EXPECT_EQ(s.consistency_solves, 0);
  // ... and the boost is the closed form's, as with the solve (test_tcsc_emt.cpp: 0.5 %).
  EXPECT_NEAR(r.kb / 1.75, 1.0, 5e-3);
}

TEST(TcscEmtRestarts, TheBoostMeasurementBanksWithoutTheSolve) {
  // Every half cycle the boost control banks its DFT integrals and a new measurement changes
  // kb_m, the firing order and the PI's derivative, which on_root writes
  // (TcscEmtBoost::root_keeps_consistency). Through a dkB step, closed loop: no bank falls back
  // to the solve, and the only solves are the step's (a timed event) and the clamp settles.
  tcsc::EmtBoostBenchOptions o;
  o.dkb_step = 0.1;
  o.t_end = 1.0;
  o.record_dt = 0.01;
  const auto r = tcsc::run_emt_boost_bench(kPaper, tcsc::BoostControlParams{}, o);
  const auto& s = r.stats;
  EXPECT_GE(s.root_events, 4 * 60 - 2);  // the four valve events per cycle at least
  EXPECT_EQ(s.consistency_fallbacks, 0);
  EXPECT_LE(s.consistency_solves, 2);
  EXPECT_GE(s.cheap_restarts, s.root_events - 2) << s.root_events << " " << s.consistency_solves;
}
