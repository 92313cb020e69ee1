// Lead-lag supplementary controller (control/lead_lag.hpp) against closed forms: step response by
// partial fractions, sinusoidal steady state from G(jω), output-limit instants from the closed-form
// unlimited output, plus initial residual, Jacobian per limiter mode and parameter checks.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>

#include "control/lead_lag.hpp"
#include "engine/jacobian_check.hpp"
#include "engine/simulator.hpp"

using namespace tcsim;
using control::LeadLag;
using control::LeadLagParams;
using engine::VarType;
using engine::Lim;

namespace {

// Input signal src.in.x = x0 + Σ steps (timed events, hit exactly) + A (1 − cos ω t): the
// sinusoid starts with zero slope, so the rest state at t = 0 (y' = 0) is consistent.
class Source : public engine::Block<Source, 1, 1> {
 public:
  Source(double x0, double A = 0, double w = 0) : Block("in"), x0_(x0), A_(A), w_(w) {}
  std::string kind() const override { return "src"; }
  void declare(engine::Layout& l) override { declare_own(l, {{"x", VarType::Algebraic}}); }
  void connect(const engine::Layout&) override {}
  void initialise(double /*t0*/, double* y, double*) override { y[var_[0]] = x0_; }
  template <class S>
  void eval(double t, const S* x, const S*, S* f) const {
    f[0] = x[0] - (x0_ + level_ + A_ * (1 - std::cos(w_ * t)));
  }
  double next_event_time(double t) const override {
    double n = engine::kNever;
    for (auto [ts, d] : steps) (void)d, n = ts > t ? std::min(n, ts) : n;
    return n;
  }
  bool on_time_event(double t, double*, double*) override {
    bool ch = false;
    for (auto [ts, d] : steps)
      if (ts == t) level_ += d, ch = true;
    return ch;
  }
  std::vector<std::pair<double, double>> steps;

 private:
  double x0_, A_, w_, level_ = 0;
};

struct Run {
  std::vector<double> t, u, uu;  // output, unlimited output
  std::vector<Lim> mode;
  engine::RunResult res;
};

Run simulate(engine::System& sys, LeadLag& ll, double t_end, double dt) {
  sys.finalise();
  std::vector<double> y, yp;
  sys.initialise(y, yp);
  engine::Simulator sim(sys, {.rtol = 1e-10, .atol = 1e-12, .record_dt = dt});
  Run r;
  const int iu = sys.layout().find("ctrl.pss.u");
  engine::Observer obs;
  obs.record = [&](double t, const double* yy, const double*) {
    r.t.push_back(t);
    r.u.push_back(yy[iu]);
    r.uu.push_back(ll.u_unlimited(yy));
    r.mode.push_back(ll.mode());
  };
  r.res = sim.run(0, t_end, y, yp, obs);
  return r;
}

// Unit-step response of K·sTw/(1+sTw)·(1+sT1)/(1+sT2)·(1+sT3)/(1+sT4) by partial fractions:
// G(s)/s = K Tw N(s) / (Π T_lag · Π (s − p_i)), p_i = −1/T for the washout and each dynamic lag,
// strictly proper, so g(τ) = Σ r_i e^{p_i τ} with r_i = K Tw N(p_i) / (Π T_lag Π_{j≠i} (p_i − p_j)).
struct StepResponse {
  std::vector<double> p, r;
  explicit StepResponse(const LeadLagParams& q) {
    std::vector<double> lead, lag = {q.Tw_s};
    if (q.T2_s > 0 && q.T1_s != q.T2_s) lead.push_back(q.T1_s), lag.push_back(q.T2_s);
    if (q.T4_s > 0 && q.T3_s != q.T4_s) lead.push_back(q.T3_s), lag.push_back(q.T4_s);
    for (double T : lag) p.push_back(-1 / T);
    for (size_t i = 0; i < p.size(); ++i) {
      double num = q.K * q.Tw_s, den = 1;
      for (double T : lead) num *= 1 + p[i] * T;
      for (size_t j = 0; j < p.size(); ++j) den *= lag[j] * (j == i ? 1 : p[i] - p[j]);
      r.push_back(num / den);
    }
  }
  double operator()(double tau) const {
    if (tau < 0) return 0;
    double g = 0;
    for (size_t i = 0; i < p.size(); ++i) g += r[i] * std::exp(p[i] * tau);
    return g;
  }
};

std::complex<double> G(const LeadLagParams& q, double w) {
  const std::complex<double> s(0, w);
  return q.K * s * q.Tw_s / (1.0 + s * q.Tw_s) * (1.0 + s * q.T1_s) / (1.0 + s * q.T2_s) *
         (1.0 + s * q.T3_s) / (1.0 + s * q.T4_s);
}

LeadLagParams full_params() {
  LeadLagParams p;
  p.K = 2.0;
  p.Tw_s = 3.0;
  p.T1_s = 0.5, p.T2_s = 0.1, p.T3_s = 0.2, p.T4_s = 0.8;
  p.u_min = -10, p.u_max = 10;
  return p;
}

}  // namespace

TEST(LeadLag, StepResponseMatchesPartialFractions) {
  const auto p = full_params();
  const double x0 = 1.02, A = 0.1, scale = 1.5, ts = 0.7;
  engine::System sys;
  auto& src = sys.emplace<Source>(x0);
  src.steps = {{ts, A}};
  auto& ll = sys.emplace<LeadLag>("pss", p, "src.in.x", scale);
  const auto r = simulate(sys, ll, 12.0, 0.01);
  ASSERT_TRUE(r.res.ok) << r.res.message;
  const StepResponse g(p);
  // g(0+) = K T1 T3 / (T2 T4): the proper leads pass the step straight through.
  EXPECT_NEAR(g(0), p.K * p.T1_s * p.T3_s / (p.T2_s * p.T4_s), 1e-12);
  double err = 0;
  int pre = 0, post = 0;
  for (size_t k = 0; k < r.t.size(); ++k) {
    if (r.t[k] == ts) {  // recorded before and after the jump
      (k > 0 && r.t[k - 1] == ts ? post : pre)++;
      const double want = k > 0 && r.t[k - 1] == ts ? scale * A * g(0) : 0.0;
      err = std::max(err, std::fabs(r.u[k] - want));
      continue;
    }
    err = std::max(err, std::fabs(r.u[k] - scale * A * g(r.t[k] - ts)));
  }
  EXPECT_EQ(pre, 1);
  EXPECT_EQ(post, 1);
  EXPECT_LT(err, 1e-7) << "peak " << scale * A * g(0);
  std::printf("  step: u(0+) = %.9f, max |u - closed form| = %.2e over 12 s\n", scale * A * g(0), err);
}

TEST(LeadLag, SinusoidalSteadyStateHasTheAnalyticGainAndPhase) {
  const double w = 2 * M_PI * 0.8, A = 0.01, scale = 2.0;
  LeadLagParams washout_only = full_params();
  washout_only.T1_s = washout_only.T2_s = 0;     // no stage
  washout_only.T3_s = washout_only.T4_s = 0.25;  // equal constants: no stage either
  washout_only.Tw_s = 1.5;
  for (const auto& p : {full_params(), washout_only}) {
    engine::System sys;
    sys.emplace<Source>(0.5, A, w);
    auto& ll = sys.emplace<LeadLag>("pss", p, "src.in.x", scale);
    const auto r = simulate(sys, ll, 60.0, 0.005);
    ASSERT_TRUE(r.res.ok) << r.res.message;
    const auto Gw = G(p, w);
    // The washout removes the constant part of A (1 − cos ωt): the steady state is
    // −scale A |G| cos(ωt + arg G). Pointwise against it, and a least-squares fit of
    // a sin + b cos over the last 8 periods (10 s), once the slowest transient e^{-t/Tw} is < 1e-12.
    double err = 0, ss = 0, sc = 0, cc = 0, us = 0, uc = 0;
    for (size_t k = 0; k < r.t.size(); ++k) {
      const double t = r.t[k];
      if (t < 50) continue;
      err = std::max(err, std::fabs(r.u[k] + scale * A * std::abs(Gw) * std::cos(w * t + std::arg(Gw))));
      const double s = std::sin(w * t), c = std::cos(w * t);
      ss += s * s, sc += s * c, cc += c * c, us += r.u[k] * s, uc += r.u[k] * c;
    }
    const double det = ss * cc - sc * sc, a = (us * cc - uc * sc) / det, b = (uc * ss - us * sc) / det;
    const double gain = std::hypot(a, b) / (scale * A), phase = std::remainder(std::atan2(b, a) + M_PI / 2, 2 * M_PI);
    EXPECT_LT(err, 1e-8);  // amplitude scale A |G| ~ 0.02 .. 0.2
    EXPECT_NEAR(gain, std::abs(Gw), 1e-7 * std::abs(Gw));
    EXPECT_NEAR(phase, std::arg(Gw), 1e-7);
    std::printf("  |G(j0.8Hz)| = %.9f (fit %.9f), arg = %.6f deg (fit %.6f), max pointwise err %.2e\n",
                std::abs(Gw), gain, std::arg(Gw) * 180 / M_PI, phase * 180 / M_PI, err);
  }
}

TEST(LeadLag, OutputLimitEngagesAndReleasesAtTheAnalyticInstants) {
  LeadLagParams p;
  p.K = 10, p.Tw_s = 2, p.T1_s = 0, p.T2_s = 0.5, p.T3_s = p.T4_s = 0;  // washout + pure lag
  p.u_min = -0.3, p.u_max = 0.3;
  const double t1 = 1.0, A1 = 0.1, t2 = 10.0, A2 = -0.2;
  engine::System sys;
  auto& src = sys.emplace<Source>(0.0);
  src.steps = {{t1, A1}, {t2, A2}};
  auto& ll = sys.emplace<LeadLag>("pss", p, "src.in.x");
  const auto r = simulate(sys, ll, 20.0, 0.01);
  ASSERT_TRUE(r.res.ok) << r.res.message;
  const StepResponse g(p);
  auto uu = [&](double t) { return A1 * g(t - t1) + A2 * g(t - t2); };
  // Analytic crossings of ±0.3 by the unlimited output: scan, then bisect.
  std::vector<double> cross;
  for (double lim : {p.u_max, p.u_min}) {
    const double h = 1e-3;
    for (double t = t1 + h; t < 20; t += h) {
      double a = t - h, b = t;
      if ((uu(a) - lim) * (uu(b) - lim) >= 0 || a < t1 || (a < t2 && b > t2)) continue;
      for (int it = 0; it < 100; ++it) {
        const double m = 0.5 * (a + b);
        ((uu(a) - lim) * (uu(m) - lim) <= 0 ? b : a) = m;
      }
      cross.push_back(0.5 * (a + b));
    }
  }
  std::sort(cross.begin(), cross.end());
  ASSERT_EQ(cross.size(), 4u);  // High on, High off, Low on, Low off
  // Mode changes in the record: the first record in the new mode is at the root instant.
  std::vector<double> sw;
  std::vector<Lim> to;
  for (size_t k = 1; k < r.t.size(); ++k)
    if (r.mode[k] != r.mode[k - 1]) sw.push_back(r.t[k]), to.push_back(r.mode[k]);
  ASSERT_EQ(sw.size(), 4u);
  EXPECT_EQ(to[0], Lim::High);
  EXPECT_EQ(to[1], Lim::Free);
  EXPECT_EQ(to[2], Lim::Low);
  EXPECT_EQ(to[3], Lim::Free);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(sw[i], cross[i], 1e-7) << i;
    std::printf("  limit switch %d: engine %.9f s, analytic %.9f s\n", i, sw[i], cross[i]);
  }
  EXPECT_EQ(r.res.stats.root_events, 4);
  // Windup-free: the states ran free, so u is exactly the clamped closed form throughout.
  double err = 0, err_uu = 0;
  for (size_t k = 0; k < r.t.size(); ++k) {
    if (r.t[k] == t1 || r.t[k] == t2) continue;
    err = std::max(err, std::fabs(r.u[k] - std::clamp(uu(r.t[k]), p.u_min, p.u_max)));
    err_uu = std::max(err_uu, std::fabs(r.uu[k] - uu(r.t[k])));
    EXPECT_LE(r.u[k], p.u_max + 1e-9);  // the algebraic u = limit to Newton's tolerance
    EXPECT_GE(r.u[k], p.u_min - 1e-9);
  }
  EXPECT_LT(err, 1e-7);
  EXPECT_LT(err_uu, 1e-7);
}

TEST(LeadLag, InitialResidualIsZeroAndJacobianIsExactInEveryMode) {
  LeadLagParams pass = full_params();
  pass.T3_s = pass.T4_s = 0;
  pass.u_min = -0.05, pass.u_max = 0.05;
  LeadLagParams full = full_params();
  full.u_min = -0.05, full.u_max = 0.05;
  for (const auto& p : {full, pass}) {
    engine::System sys;
    sys.emplace<Source>(0.97, 0.02, 3.0);
    auto& ll = sys.emplace<LeadLag>("pss", p, "src.in.x", 1.3);
    sys.finalise();
    std::vector<double> y, yp;
    sys.initialise(y, yp);
    EXPECT_EQ(sys.residual_report(0, y.data(), yp.data()).max_abs, 0.0);
    EXPECT_EQ(ll.input0(), 0.97);
    EXPECT_EQ(y[sys.layout().find("ctrl.pss.u")], 0.0);
    const int ix1 = sys.layout().find("ctrl.pss.x1"), ixw = sys.layout().find("ctrl.pss.xw");
    EXPECT_EQ(sys.variables()[ix1].type, VarType::Differential);
    for (size_t i = 0; i < y.size(); ++i) yp[i] = 0.1 * (i + 1) - 0.25;
    // Washout state moved so that K y2 lands inside, above and below the band.
    for (double xw : {0.0, -0.2, 0.2}) {
      y[ixw] = xw;
      y[ix1] = 0.01;
      sys.settle_modes(0.3, y.data(), yp.data());
      const double uu = ll.u_unlimited(y.data());
      const Lim want = uu > p.u_max ? Lim::High : uu < p.u_min ? Lim::Low : Lim::Free;
      EXPECT_EQ(ll.mode(), want) << uu;
      const auto chk = engine::check_jacobian(sys, 0.3, y, yp, 10.0);
      EXPECT_LT(chk.max_rel_error, 1e-7) << chk.str(sys);
      EXPECT_EQ(chk.missing_entries, 0);
    }
  }
}

TEST(LeadLag, RejectsImproperStagesAndMissingInput) {
  auto msg = [](LeadLagParams p) {
    try {
      LeadLag ll("pss", p, "src.in.x");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  LeadLagParams p = full_params();
  p.T2_s = 0;  // T1 = 0.5
  auto m = msg(p);
  EXPECT_NE(m.find("T2_s"), std::string::npos) << m;
  EXPECT_NE(m.find("T1_s"), std::string::npos) << m;
  EXPECT_NE(m.find("pss"), std::string::npos) << m;
  p = full_params();
  p.T4_s = 0;
  m = msg(p);
  EXPECT_NE(m.find("T4_s"), std::string::npos) << m;
  p = full_params();
  p.u_min = 0.1;
  EXPECT_NE(msg(p).find("u_min"), std::string::npos);
  p = full_params();
  p.T1_s = p.T2_s = 0;  // no stage: accepted
  EXPECT_EQ(msg(p), "");

  engine::System sys;
  sys.emplace<LeadLag>("pss", full_params(), "gen.G9.omega");
  try {
    sys.finalise();
    FAIL() << "no error for a missing input";
  } catch (const std::exception& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("ctrl.pss"), std::string::npos) << w;
    EXPECT_NE(w.find("gen.G9.omega"), std::string::npos) << w;
  }
}
