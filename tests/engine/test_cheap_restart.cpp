// Restarts without a consistent-initialisation solve (simulator.cpp, "Cheap restarts"): a
// component that declares its root events consistent and writes the jump of y' restarts IDA
// without IDACalcIC; one whose claim the residual contradicts falls back to the solve, is
// counted, and still gets the right answer. Closed form: a triangle wave.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/block.hpp"
#include "engine/simulator.hpp"
#include "run_from_start.hpp"

using namespace tcsim::engine;

namespace {

// x' = s, s = +1 or -1, reversing at x = 1 and x = 0 (a triangle wave of period 2 from x = 0);
// z = 2 x an algebraic follower, so that an algebraic row is checked too. Only the
// differential equation changes with the mode; writes_jump = false leaves the old x' in place
// (a false claim: the residual is then 2 off).
class Bouncer : public Block<Bouncer, 2, 2> {
 public:
  explicit Bouncer(bool writes_jump) : Block("b"), writes_jump_(writes_jump) {}
  std::string kind() const override { return "test"; }
  enum { X, Z };
  void declare(Layout& l) override {
    declare_own(l, {{"x", VarType::Differential}, {"z", VarType::Algebraic}});
  }
  void connect(const Layout&) override {}
  void initialise(double, double* y, double* yp) override {
    y[var_[X]] = 0;
    yp[var_[X]] = 1;
  }
  template <class S>
  void eval(double, const S* x, const S* xp, S* f) const {
    f[X] = xp[X] - slope_;
    f[Z] = x[Z] - 2.0 * x[X];
  }
  int num_roots() const override { return 1; }
  void roots(double, const double* y, const double*, double* g) const override {
    g[0] = slope_ > 0 ? y[var_[X]] - 1.0 : y[var_[X]];
  }
  bool on_root(int, int, double, double*, double* yp) override {
    slope_ = -slope_;
    if (writes_jump_) yp[var_[X]] = slope_;
    return true;
  }
  bool root_keeps_consistency(int) const override { return true; }
  static double exact(double t) {
    const double p = std::fmod(t, 2.0);
    return p < 1 ? p : 2 - p;
  }

 private:
  bool writes_jump_;
  double slope_ = 1.0;
};

struct BounceRun {
  RunResult res;
  double worst = 0;  // largest |x - triangle| and |z - 2 x| over the records
};

BounceRun run_bouncer(bool writes_jump) {
  System sys;
  sys.emplace<Bouncer>(writes_jump);
  sys.finalise();
  SolverOptions o;
  o.rtol = 1e-8;
  o.atol = 1e-10;
  o.record_dt = 0.05;
  BounceRun r;
  r.res = run_from_start(sys, o, 5.5, [&](double t, const double* yy) {
    r.worst =
        std::max({r.worst, std::fabs(yy[0] - Bouncer::exact(t)), std::fabs(yy[1] - 2 * yy[0])});
  });
  return r;
}

}  // namespace

TEST(CheapRestart, ADeclaredConsistentEventRestartsWithoutTheSolve) {
  const BounceRun r = run_bouncer(true);
  ASSERT_TRUE(r.res.ok) << r.res.message;
  EXPECT_EQ(r.res.stats.root_events, 5);  // x reaches 1, 0, 1, 0, 1 at t = 1 ... 5
  EXPECT_EQ(r.res.stats.cheap_restarts, 5);
  EXPECT_EQ(r.res.stats.consistency_fallbacks, 0);
  EXPECT_EQ(r.res.stats.consistency_solves, 0);
  EXPECT_LT(r.worst, 1e-7);
}

TEST(CheapRestart, AClaimTheResidualContradictsFallsBackToTheSolve) {
  const BounceRun r = run_bouncer(false);
  ASSERT_TRUE(r.res.ok) << r.res.message;
  EXPECT_EQ(r.res.stats.root_events, 5);
  EXPECT_EQ(r.res.stats.cheap_restarts, 0);
  EXPECT_EQ(r.res.stats.consistency_fallbacks, 5);
  EXPECT_EQ(r.res.stats.consistency_solves, 5);
  EXPECT_LT(r.worst, 1e-7);
}
