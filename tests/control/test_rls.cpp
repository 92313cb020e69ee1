// Constrained extended RLS: convergence on a known ARMA plant with noise, the Fig. 9 contrast
// (constrained vs unconstrained under a large disturbance), forgetting laws, reset.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "control/random.hpp"
#include "control/rls.hpp"

using namespace tcsim::control;

namespace {
// Stable ARMA(3,3,2), nd = 1: poles 0.5, 0.8 ± j0.3; B = 0.5 z⁻¹ + 0.3 z⁻² − 0.1 z⁻³.
const std::vector<double> kA = {-2.1, 1.53, -0.365}, kB = {0.5, 0.3, -0.1}, kC = {0.4, 0.1};

struct Arma {
  double y[3] = {}, u[3] = {}, e[2] = {};
  Gaussian g{11};
  double sigma = 0.02;
  // y(t) from the past and u(t−1).. ; `extra` is an unmodelled output disturbance.
  double step(double u_prev, double extra = 0) {
    for (int i = 2; i > 0; --i) u[i] = u[i - 1];
    u[0] = u_prev;
    const double et = sigma * g.next();
    double yt = et;
    for (int i = 0; i < 3; ++i) yt += -kA[i] * y[i] + kB[i] * u[i];
    for (int i = 0; i < 2; ++i) yt += kC[i] * e[i];
    for (int i = 2; i > 0; --i) y[i] = y[i - 1];
    y[0] = yt;
    e[1] = e[0];
    e[0] = et;
    return yt + extra;
  }
};

double ab_error(const ExtendedRls& r) {
  double s = 0;
  for (int i = 0; i < 3; ++i) s += std::pow(r.a(i + 1) - kA[i], 2) + std::pow(r.b(i + 1) - kB[i], 2);
  return std::sqrt(s);
}

// Runs `n` samples of PRBS-excited identification; records ‖θ̂(t) − θ̂(t0)‖ after a disturbance.
struct IdRun {
  std::vector<double> err, jump;
};
IdRun identify(RlsConfig cfg, int n, int t_dist = -1, double dist = 0, int dist_len = 3) {
  ExtendedRls rls(cfg);
  Arma plant;
  Prbs prbs(5);
  double u = 0;
  IdRun out;
  ExtendedRls::Vec th0;
  for (int t = 0; t < n; ++t) {
    const bool in_dist = t_dist >= 0 && t >= t_dist && t < t_dist + dist_len;
    const double y = plant.step(u, in_dist ? dist : 0.0);
    if (t == t_dist) th0 = rls.theta();
    rls.update(y);
    u = prbs.next();
    rls.push_input(u);
    out.err.push_back(ab_error(rls));
    if (t_dist >= 0 && t >= t_dist) out.jump.push_back((rls.theta() - th0).head(6).norm());
  }
  return out;
}
}  // namespace

TEST(Rls, ConvergesOnKnownArmaWithNoise) {
  for (const char* law : {"fixed", "variable"}) {
    for (bool constrained : {true, false}) {
      RlsConfig cfg;
      cfg.forgetting = law;
      cfg.lambda = 0.995;
      cfg.lambda_min = 0.95;
      cfg.sigma0 = 0.02 * 0.02 * 500;  // noise variance × memory length 500
      cfg.constrained = constrained;
      const IdRun r = identify(cfg, 3000);
      EXPECT_LT(r.err.back(), 0.03) << law << " constrained=" << constrained;
      EXPECT_LT(r.err[300], 0.1) << law << " constrained=" << constrained;  // within 30 s at 10 Hz
    }
  }
}

// Fig. 9: a fault-like output disturbance (8 units for 3 samples, ≫ the 0.02 noise) after the
// estimate has converged. Unconstrained, θ̂ jumps far from the true model; the β(t) constraint
// limits each step to β0·N1 so the estimate stays near it and recovers.
TEST(Rls, ConstraintKeepsEstimateBoundedUnderLargeDisturbance) {
  RlsConfig cfg;
  cfg.lambda = 0.98;
  RlsConfig off = cfg;
  off.constrained = false;
  const int t0 = 1500;
  const IdRun con = identify(cfg, 2000, t0, 8.0), unc = identify(off, 2000, t0, 8.0);
  double max_con = 0, max_unc = 0;
  for (size_t i = 0; i < 50; ++i) {
    max_con = std::max(max_con, con.jump[i]);
    max_unc = std::max(max_unc, unc.jump[i]);
  }
  RecordProperty("max_jump_constrained", ::testing::PrintToString(max_con));
  RecordProperty("max_jump_unconstrained", ::testing::PrintToString(max_unc));
  std::printf("max |theta - theta(t0)| over 5 s: constrained %.4f, unconstrained %.4f\n", max_con, max_unc);
  EXPECT_GT(max_unc, 0.5);
  EXPECT_LT(max_con, 0.25 * max_unc);
  // Each constrained step is at most β0·max(‖θ̂‖, 1): the 3 disturbed samples (+ the 2 after,
  // where ε still carries it through the C terms) move θ̂ by at most 5 × 0.1 × ‖θ̂‖.
  EXPECT_LT(max_con, 5 * 0.1 * 3.0);
  EXPECT_LT(con.err.back(), 0.05);  // and it recovers
}

TEST(Rls, VariableForgettingStaysInBoundsAndDropsOnSurprise) {
  RlsConfig cfg;
  cfg.forgetting = "variable";
  cfg.lambda = 1.0;
  cfg.lambda_min = 0.9;
  cfg.sigma0 = 0.02 * 0.02 * 1000;
  ExtendedRls rls(cfg);
  Arma plant;
  Prbs prbs(9);
  double u = 0, lmin = 1, lmin_quiet = 1;
  for (int t = 0; t < 1200; ++t) {
    const double y = plant.step(u, t >= 1000 && t < 1003 ? 3.0 : 0.0);
    rls.update(y);
    EXPECT_GE(rls.lambda(), 0.9);
    EXPECT_LE(rls.lambda(), 1.0);
    if (t >= 500 && t < 1000) lmin_quiet = std::min(lmin_quiet, rls.lambda());
    if (t >= 1000) lmin = std::min(lmin, rls.lambda());
    u = prbs.next();
    rls.push_input(u);
    EXPECT_LE(rls.P().trace(), cfg.trace_max * (1 + 1e-12));
  }
  EXPECT_GT(lmin_quiet, 0.98);   // steady state: little forgetting
  EXPECT_DOUBLE_EQ(lmin, 0.9);   // surprise: λ hits its floor
}

TEST(Rls, TraceBoundAndReset) {
  RlsConfig cfg;
  cfg.na = 2;
  cfg.nb = 2;
  cfg.nc = 0;
  cfg.lambda = 0.9;  // heavy forgetting with no excitation: P would wind up as λ^−t
  cfg.trace_max = 50;
  cfg.theta0 = {0.1, 0.2, 0.3, 0.4};
  ExtendedRls rls(cfg);
  for (int t = 0; t < 200; ++t) {
    rls.update(0.0);
    rls.push_input(0.0);
  }
  EXPECT_LE(rls.P().trace(), 50 * (1 + 1e-12));
  rls.update(1.0);
  rls.reset();
  for (int i = 0; i < 4; ++i) EXPECT_EQ(rls.theta()[i], cfg.theta0[i]);
  EXPECT_EQ(rls.P().trace(), 4 * cfg.p0);
  EXPECT_THROW(ExtendedRls(RlsConfig{.na = 6, .nb = 6, .nc = 4}), std::invalid_argument);
}
