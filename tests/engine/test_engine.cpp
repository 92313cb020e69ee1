// Engine tests against problems with known answers (issue 2, "Engine").
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "engine/block.hpp"
#include "engine/jacobian_check.hpp"
#include "engine/simulator.hpp"

using namespace tcsim::engine;

namespace {

struct Trace {
  std::vector<double> t;
  std::vector<std::vector<double>> y;
  Observer observer() {
    return {[this](double tt, const double* yy, const double*) {
              t.push_back(tt);
              y.emplace_back(yy, yy + n);
            },
            nullptr};
  }
  int n = 0;
};

RunResult simulate(System& sys, double t_end, Trace& tr, SolverOptions opt = {}) {
  sys.finalise();
  std::vector<double> y, yp;
  sys.initialise(y, yp);
  Simulator sim(sys, opt);
  tr.n = sys.size();
  return sim.run(0.0, t_end, y, yp, tr.observer());
}

// Series R-L-C across a DC source switched on at t = 0 (v_C(0) = i(0) = 0).
// Unknowns i, v_C (differential) and v_L (algebraic): L i' = v_L, C v_C' = i, V = R i + v_C + v_L.
class SeriesRlc : public Block<SeriesRlc, 3, 3> {
 public:
  SeriesRlc(double V, double R, double L, double C) : Block("rlc"), V_(V), R_(R), L_(L), C_(C) {}
  std::string kind() const override { return "test"; }
  enum { i, v_C, v_L };
  void declare(Layout& l) override {
    declare_own(l, {{"i", VarType::Differential}, {"v_C", VarType::Differential}, {"v_L", VarType::Algebraic}});
  }
  void connect(const Layout&) override {}
  void initialise(double /*t0*/, double* y, double* yp) override {
    y[var_[v_L]] = V_;  // all of V across the inductor at t = 0+
    yp[var_[i]] = V_ / L_;
  }
  template <class S>
  void eval(double, const S* x, const S* xp, S* f) const {
    f[i] = L_ * xp[i] - x[v_L];
    f[v_C] = C_ * xp[v_C] - x[i];
    f[v_L] = V_ - R_ * x[i] - x[v_C] - x[v_L];
  }
  double V_, R_, L_, C_;
};

}  // namespace

TEST(Engine, SeriesRlcMatchesClosedForm) {
  const double V = 1.0, R = 2.0, L = 0.1, C = 1e-3;
  System sys;
  sys.emplace<SeriesRlc>(V, R, L, C);
  Trace tr;
  SolverOptions opt;
  opt.rtol = 1e-9;
  opt.atol = 1e-11;
  opt.record_dt = 1e-3;
  auto res = simulate(sys, 0.2, tr, opt);
  ASSERT_TRUE(res.ok) << res.message;
  const double a = R / (2 * L), wd = std::sqrt(1 / (L * C) - a * a);
  double err_i = 0, err_v = 0;
  for (size_t k = 0; k < tr.t.size(); ++k) {
    const double t = tr.t[k];
    const double i = V / (L * wd) * std::exp(-a * t) * std::sin(wd * t);
    const double vc = V * (1 - std::exp(-a * t) * (std::cos(wd * t) + a / wd * std::sin(wd * t)));
    err_i = std::max(err_i, std::fabs(tr.y[k][0] - i));
    err_v = std::max(err_v, std::fabs(tr.y[k][1] - vc));
  }
  EXPECT_LT(err_i, 1e-6);  // peak current ~0.3 A
  EXPECT_LT(err_v, 1e-6);
  EXPECT_EQ(tr.t.size(), 201u);
}

TEST(Engine, ConvergesUnderToleranceRefinement) {
  // Error of the RLC at t = 0.05 shrinks as rtol tightens: the solver, not luck, delivers accuracy.
  const double V = 1.0, R = 2.0, L = 0.1, C = 1e-3;
  const double a = R / (2 * L), wd = std::sqrt(1 / (L * C) - a * a);
  const double t1 = 0.05, exact = V / (L * wd) * std::exp(-a * t1) * std::sin(wd * t1);
  double prev = INFINITY;
  for (double rtol : {1e-4, 1e-6, 1e-8}) {
    System sys;
    sys.emplace<SeriesRlc>(V, R, L, C);
    Trace tr;
    SolverOptions opt;
    opt.rtol = rtol;
    opt.atol = rtol * 1e-2;
    opt.record_dt = t1;
    ASSERT_TRUE(simulate(sys, t1, tr, opt).ok);
    const double err = std::fabs(tr.y.back()[0] - exact);
    EXPECT_LT(err, prev);
    prev = err;
  }
  EXPECT_LT(prev, 1e-7);
}

namespace {

// Index-1 DAE with an algebraic loop split over two components that see each other only through
// ports: x' = -z1, z1 = x - z2, z2 = z1  =>  z1 = z2 = x/2 and x = x0 exp(-t/2).
class LoopA : public Block<LoopA, 3, 2> {
 public:
  LoopA() : Block("a") {}
  std::string kind() const override { return "test"; }
  void declare(Layout& l) override { declare_own(l, {{"x", VarType::Differential}, {"z1", VarType::Algebraic}}); }
  void connect(const Layout& l) override { var_[2] = l.require("test.b.z2", name()); }
  void initialise(double /*t0*/, double* y, double* yp) override {
    y[var_[0]] = 1.0;
    y[var_[1]] = 0.45;  // off the consistent 0.5, so the report has a clear worst row
    yp[var_[0]] = -0.5;
  }
  template <class S>
  void eval(double, const S* x, const S* xp, S* f) const {
    f[0] = xp[0] + x[1];
    f[1] = x[1] - (x[0] - x[2]);
  }
};
class LoopB : public Block<LoopB, 2, 1> {
 public:
  LoopB() : Block("b") {}
  std::string kind() const override { return "test"; }
  void declare(Layout& l) override { declare_own(l, {{"z2", VarType::Algebraic}}); }
  void connect(const Layout& l) override { var_[1] = l.require("test.a.z1", name()); }
  void initialise(double /*t0*/, double* y, double*) override { y[var_[0]] = 0.3; }  // deliberately inconsistent
  template <class S>
  void eval(double, const S* x, const S*, S* f) const { f[0] = x[0] - x[1]; }
};

}  // namespace

TEST(Engine, AlgebraicLoopAcrossComponents) {
  System sys;
  sys.emplace<LoopA>();
  sys.emplace<LoopB>();
  sys.finalise();
  std::vector<double> y, yp;
  sys.initialise(y, yp);
  EXPECT_GT(sys.residual_report(0, y.data(), yp.data()).max_abs, 0.1);
  EXPECT_EQ(sys.residual_report(0, y.data(), yp.data()).worst[0].variable, "test.a.z1");
  Simulator sim(sys, {.rtol = 1e-9, .atol = 1e-11, .record_dt = 0.1});
  ASSERT_EQ(sim.make_consistent(0, y, yp), "");
  EXPECT_NEAR(y[2], 0.5, 1e-10);  // IDACalcIC fixed the algebraic variable
  Trace tr;
  tr.n = sys.size();
  auto res = sim.run(0, 4.0, y, yp, tr.observer());
  ASSERT_TRUE(res.ok) << res.message;
  for (size_t k = 0; k < tr.t.size(); ++k) {
    EXPECT_NEAR(tr.y[k][0], std::exp(-tr.t[k] / 2), 1e-7);
    EXPECT_NEAR(tr.y[k][1], tr.y[k][2], 1e-9);
  }
}

namespace {

// Half-wave rectifier: source V sin(wt) -> ideal diode with series resistance Rs -> C || R.
// Mode on: C v' = (vs - v)/Rs - v/R; off: C v' = -v/R. On -> off where the diode current falls
// through zero, off -> on where vs - v rises through zero.
class Rectifier : public Block<Rectifier, 1, 1> {
 public:
  Rectifier(double V, double w, double Rs, double R, double C)
      : Block("rect"), V_(V), w_(w), Rs_(Rs), R_(R), C_(C) {}
  std::string kind() const override { return "test"; }
  void declare(Layout& l) override { declare_own(l, {{"v", VarType::Differential}}); }
  void connect(const Layout&) override {}
  // A source rising from zero into an uncharged capacitor: the diode conducts from t = 0+.
  void initialise(double /*t0*/, double*, double*) override { on_ = true; }
  template <class S>
  void eval(double t, const S* x, const S* xp, S* f) const {
    const double vs = V_ * std::sin(w_ * t);
    const S i_d = on_ ? (vs - x[0]) / Rs_ : S(0.0);
    f[0] = C_ * xp[0] - i_d + x[0] / R_;
  }
  int num_roots() const override { return 1; }
  void roots(double t, const double* y, const double*, double* g) const override {
    g[0] = V_ * std::sin(w_ * t) - y[var_[0]];  // = Rs * i_d when on
  }
  int root_direction(int) const override { return on_ ? -1 : +1; }
  bool on_root(int, int dir, double, double*, double*) override {
    const bool was = on_;
    on_ = dir > 0;
    return was != on_;
  }
  double V_, w_, Rs_, R_, C_;
  bool on_ = false;
  int switches = 0;
};

}  // namespace

TEST(Engine, HalfWaveRectifierMatchesPiecewiseSolution) {
  const double V = 1.0, w = 2 * M_PI * 50, Rs = 1.0, R = 1000.0, C = 100e-6;
  System sys;
  auto& rect = sys.emplace<Rectifier>(V, w, Rs, R, C);
  Trace tr;
  SolverOptions opt;
  opt.rtol = 1e-9;
  opt.atol = 1e-11;
  opt.record_dt = 1e-4;
  // Root directions depend on the mode; IDA's are fixed at init, so filter in on_root instead.
  auto res = simulate(sys, 0.06, tr, opt);
  ASSERT_TRUE(res.ok) << res.message;
  EXPECT_GE(res.stats.root_events, 5);  // on/off in each of three cycles

  // Reference: integrate the same piecewise-linear ODE analytically mode by mode.
  // On: v' = -(1/(Rs C) + 1/(R C)) v + vs/(Rs C); its exact solution with sinusoidal forcing.
  const double k = 1 / (Rs * C) + 1 / (R * C), g = V / (Rs * C);
  auto on_sol = [&](double t0, double v0, double t) {
    // particular: A sin wt + B cos wt
    const double A = g * k / (k * k + w * w), B = -g * w / (k * k + w * w);
    const double vp0 = A * std::sin(w * t0) + B * std::cos(w * t0);
    return A * std::sin(w * t) + B * std::cos(w * t) + (v0 - vp0) * std::exp(-k * (t - t0));
  };
  auto off_sol = [&](double t0, double v0, double t) { return v0 * std::exp(-(t - t0) / (R * C)); };
  auto bisect = [](auto f, double a, double b) {
    for (int it = 0; it < 200; ++it) {
      const double m = 0.5 * (a + b);
      (f(a) * f(m) <= 0 ? b : a) = m;
    }
    return 0.5 * (a + b);
  };
  // Walk the modes on a fine grid to locate switchings, refine by bisection.
  std::vector<double> tsw;
  std::vector<std::function<double(double)>> piece;
  double t0 = 0, v0 = 0;
  bool on = true;
  const double h = 1e-6;
  while (t0 < 0.06) {
    auto sol = [=](double t) { return on ? on_sol(t0, v0, t) : off_sol(t0, v0, t); };
    auto sw = [=](double t) { return V * std::sin(w * t) - sol(t); };
    double t = t0 + h;
    while (t < 0.06 && !((on && sw(t) < 0) || (!on && sw(t) > 0))) t += h;
    const double te = t < 0.06 ? bisect(sw, t - h, t) : 0.06;
    tsw.push_back(te);
    piece.push_back(sol);
    v0 = sol(te);
    t0 = te;
    on = !on;
  }
  double err = 0;
  for (size_t n = 0; n < tr.t.size(); ++n) {
    const double t = tr.t[n];
    size_t p = 0;
    while (p + 1 < tsw.size() && t > tsw[p]) ++p;
    err = std::max(err, std::fabs(tr.y[n][0] - piece[p](t)));
  }
  EXPECT_LT(err, 1e-5);  // the ripple is ~0.2 V
  (void)rect;
}

namespace {

// x' = u with u stepping 0 -> 1 at t_e: x(t) = max(0, t - t_e), exactly representable.
class StepIntegrator : public Block<StepIntegrator, 1, 1> {
 public:
  explicit StepIntegrator(double te) : Block("step"), te_(te) {}
  std::string kind() const override { return "test"; }
  void declare(Layout& l) override { declare_own(l, {{"x", VarType::Differential}}); }
  void connect(const Layout&) override {}
  void initialise(double /*t0*/, double*, double*) override {}
  template <class S>
  void eval(double, const S*, const S* xp, S* f) const { f[0] = xp[0] - u_; }
  double next_event_time(double t) const override { return t < te_ ? te_ : kNever; }
  bool on_time_event(double t, double*, double*) override {
    hit_at = t;
    u_ = 1.0;
    return true;
  }
  double te_, u_ = 0.0, hit_at = -1;
};

}  // namespace

TEST(Engine, TimedEventsLandExactly) {
  const double te = 0.3337;  // deliberately off the 0.01 s record grid
  System sys;
  auto& c = sys.emplace<StepIntegrator>(te);
  Trace tr;
  auto res = simulate(sys, 1.0, tr, {.rtol = 1e-8, .atol = 1e-10, .record_dt = 0.01});
  ASSERT_TRUE(res.ok) << res.message;
  EXPECT_EQ(c.hit_at, te);
  EXPECT_EQ(res.stats.time_events, 1);
  EXPECT_NEAR(tr.y.back()[0], 1.0 - te, 1e-9);
  // The event instant is in the output (before and after the jump).
  int at_event = 0;
  for (double t : tr.t) at_event += (t == te);
  EXPECT_EQ(at_event, 2);
  for (size_t k = 0; k < tr.t.size(); ++k) {
    if (tr.t[k] <= te) {
      EXPECT_NEAR(tr.y[k][0], 0.0, 1e-12);
    }
  }
}

namespace {

// Sampled proportional controller (period Ts, zero-order hold) on a first-order plant
// T x' = -x + u. Between samples the plant sees constant u, so the exact discrete recursion is
// x[k+1] = e^{-Ts/T} x[k] + (1 - e^{-Ts/T}) u[k] with u[k] = Kp (r - x[k]).
class SampledLoop : public Block<SampledLoop, 1, 1> {
 public:
  SampledLoop(double T, double Ts, double Kp, double r) : Block("loop"), T_(T), Ts_(Ts), Kp_(Kp), r_(r) {}
  std::string kind() const override { return "test"; }
  void declare(Layout& l) override { declare_own(l, {{"x", VarType::Differential}}); }
  void connect(const Layout&) override {}
  void initialise(double /*t0*/, double*, double* yp) override {
    u_ = Kp_ * r_;  // the sample at t = 0, with x = 0
    yp[var_[0]] = u_ / T_;
  }
  template <class S>
  void eval(double, const S* x, const S* xp, S* f) const { f[0] = T_ * xp[0] + x[0] - u_; }
  double next_event_time(double t) const override {
    return (std::floor(t / Ts_ + 1e-9) + 1) * Ts_;  // k*Ts, k integer: no drift from summing Ts
  }
  bool on_time_event(double, double* y, double*) override {
    u_ = Kp_ * (r_ - y[var_[0]]);
    return true;
  }
  double T_, Ts_, Kp_, r_, u_ = 0;
};

}  // namespace

TEST(Engine, SampledControllerMatchesDiscreteRecursion) {
  const double T = 0.5, Ts = 0.1, Kp = 2.0, r = 1.0;
  System sys;
  sys.emplace<SampledLoop>(T, Ts, Kp, r);
  Trace tr;
  auto res = simulate(sys, 3.0, tr, {.rtol = 1e-10, .atol = 1e-12, .record_dt = Ts});
  ASSERT_TRUE(res.ok) << res.message;
  const double e = std::exp(-Ts / T);
  double x = 0;
  int k = 0;
  for (size_t n = 0; n < tr.t.size(); ++n) {
    if (n > 0 && tr.t[n] == tr.t[n - 1]) continue;  // post-event duplicate of a sample instant
    const int kk = static_cast<int>(std::lround(tr.t[n] / Ts));
    while (k < kk) {
      x = e * x + (1 - e) * Kp * (r - x);
      ++k;
    }
    EXPECT_NEAR(tr.y[n][0], x, 1e-8) << "t = " << tr.t[n];
  }
  EXPECT_EQ(k, 30);
  // Counters survive the re-initialisation at every sample: each of the 30 intervals took steps.
  EXPECT_EQ(res.stats.time_events, 30);
  EXPECT_EQ(res.stats.reinits, 30);
  EXPECT_GE(res.stats.steps, 60);
}

namespace {

// A nonlinear block (products, trigonometry, division) to check AD against finite differences.
class Nonlinear : public Block<Nonlinear, 3, 3> {
 public:
  Nonlinear() : Block("nl") {}
  std::string kind() const override { return "test"; }
  void declare(Layout& l) override {
    declare_own(l, {{"a", VarType::Differential}, {"b", VarType::Differential}, {"c", VarType::Algebraic}});
  }
  void connect(const Layout&) override {}
  void initialise(double /*t0*/, double* y, double*) override {
    y[var_[0]] = 0.3;
    y[var_[1]] = -1.2;
    y[var_[2]] = 2.0;
  }
  template <class S>
  void eval(double t, const S* x, const S* xp, S* f) const {
    using std::cos;
    using std::sin;
    using std::sqrt;
    f[0] = xp[0] * x[2] - sin(x[1]) * x[0];
    f[1] = xp[1] + x[0] * x[0] / (1.0 + x[2] * x[2]) - t;
    f[2] = sqrt(1.0 + x[0] * x[0]) * cos(x[2]) - x[1] * xp[0];
  }
};

}  // namespace

TEST(Engine, JacobianMatchesFiniteDifferences) {
  System sys;
  sys.emplace<Nonlinear>();
  sys.finalise();
  std::vector<double> y, yp;
  sys.initialise(y, yp);
  yp = {0.7, -0.2, 0.0};
  auto chk = check_jacobian(sys, 0.4, y, yp, 13.0);
  EXPECT_LT(chk.max_rel_error, 1e-7) << chk.str(sys);
  EXPECT_EQ(chk.missing_entries, 0);
}

TEST(Engine, UnresolvedPortNamesTheComponent) {
  System sys;
  sys.emplace<LoopA>();  // needs test.b.z2, which nobody declares
  try {
    sys.finalise();
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("test.a: needs 'test.b.z2'"), std::string::npos) << e.what();
  }
}

namespace {

// x' = x^2 from x(0) = 1 blows up at t = 1: the failure must say when, and keep what was computed.
class BlowUp : public Block<BlowUp, 1, 1> {
 public:
  BlowUp() : Block("blowup") {}
  std::string kind() const override { return "test"; }
  void declare(Layout& l) override { declare_own(l, {{"x", VarType::Differential}}); }
  void connect(const Layout&) override {}
  void initialise(double /*t0*/, double* y, double* yp) override {
    y[var_[0]] = 1.0;
    yp[var_[0]] = 1.0;
  }
  template <class S>
  void eval(double, const S* x, const S* xp, S* f) const { f[0] = xp[0] - x[0] * x[0]; }
};

}  // namespace

TEST(Engine, SolverFailureReportsTimeAndKeepsResults) {
  System sys;
  sys.emplace<BlowUp>();
  Trace tr;
  auto res = simulate(sys, 2.0, tr, {.rtol = 1e-6, .atol = 1e-8, .record_dt = 0.01});
  EXPECT_FALSE(res.ok);
  EXPECT_GT(res.t_reached, 0.9);
  EXPECT_LT(res.t_reached, 1.0 + 1e-6);
  EXPECT_NE(res.message.find("IDA failed at t = "), std::string::npos) << res.message;
  EXPECT_NE(res.message.find("test.blowup.x"), std::string::npos) << res.message;
  EXPECT_GT(tr.t.size(), 80u);  // everything up to t ~ 0.9 was delivered
}

namespace {

// x' = -x with an algebraic z^2 = c(t); c jumps from 1 to -1 at t = 0.5, after which no real z
// exists: the re-initialisation must fail, say when, and keep what came before.
class NoSolutionAfterEvent : public Block<NoSolutionAfterEvent, 2, 2> {
 public:
  NoSolutionAfterEvent() : Block("nosol") {}
  std::string kind() const override { return "test"; }
  void declare(Layout& l) override { declare_own(l, {{"x", VarType::Differential}, {"z", VarType::Algebraic}}); }
  void connect(const Layout&) override {}
  void initialise(double /*t0*/, double* y, double* yp) override {
    y[var_[0]] = 1.0;
    yp[var_[0]] = -1.0;
    y[var_[1]] = 1.0;
  }
  template <class S>
  void eval(double, const S* x, const S* xp, S* f) const {
    f[0] = xp[0] + x[0];
    f[1] = x[1] * x[1] - c_;
  }
  double next_event_time(double t) const override { return t < 0.5 ? 0.5 : kNever; }
  bool on_time_event(double, double*, double*) override {
    c_ = -1.0;
    return true;
  }
  double c_ = 1.0;
};

}  // namespace

TEST(Engine, FailedReinitialisationReportsTheEventTime) {
  System sys;
  sys.emplace<NoSolutionAfterEvent>();
  Trace tr;
  auto res = simulate(sys, 1.0, tr, {.rtol = 1e-8, .atol = 1e-10, .record_dt = 0.1});
  EXPECT_FALSE(res.ok);
  EXPECT_EQ(res.t_reached, 0.5);
  EXPECT_NE(res.message.find("after the event at t = 0.500000 s"), std::string::npos) << res.message;
  EXPECT_NE(res.message.find("test.nosol.z"), std::string::npos) << res.message;
  EXPECT_EQ(tr.t.back(), 0.5);  // rows up to the event were delivered
  EXPECT_NEAR(tr.y.back()[0], std::exp(-0.5), 1e-6);
}

#include "engine/schedule.hpp"

TEST(Schedule, ApplyAtFiresEverythingWithinTheInstantTolerance) {
  Schedule<int> s;
  s.add(0.7 + 0.1, 1);  // 0.7999999999999999
  s.add(0.8, 2);
  s.add(0.9, 3);
  std::vector<int> fired;
  EXPECT_TRUE(s.apply_at(0.8, [&](int c) { fired.push_back(c); }));
  EXPECT_EQ(fired, (std::vector<int>{1, 2}));
  fired.clear();
  EXPECT_TRUE(s.apply_at(0.7 + 0.1, [&](int c) { fired.push_back(c); }));
  EXPECT_EQ(fired, (std::vector<int>{1, 2}));
  EXPECT_FALSE(s.apply_at(0.85, [](int) {}));
}

namespace {

// x' = u, u steps by 1 at t_e; records the instant it was told to act at.
class StepAt : public Block<StepAt, 1, 1> {
 public:
  StepAt(std::string id, double te) : Block(std::move(id)), te_(te) {}
  std::string kind() const override { return "test"; }
  void declare(Layout& l) override { declare_own(l, {{"x", VarType::Differential}}); }
  void connect(const Layout&) override {}
  void initialise(double /*t0*/, double*, double*) override {}
  template <class S>
  void eval(double, const S*, const S* xp, S* f) const { f[0] = xp[0] - u_; }
  double next_event_time(double t) const override { return t < te_ ? te_ : kNever; }
  bool on_time_event(double t, double*, double*) override {
    if (t != te_) return false;  // like a component that compares its own instant exactly
    ++hits;
    u_ = 1.0;
    return true;
  }
  double te_, u_ = 0.0;
  int hits = 0;
};

}  // namespace

TEST(Engine, TimedEventsOfDifferentComponentsWithinTheToleranceFireAtOneInstant) {
  System sys;
  auto& a = sys.emplace<StepAt>("a", 0.7 + 0.1);
  auto& b = sys.emplace<StepAt>("b", 0.8);
  Trace tr;
  auto res = simulate(sys, 1.0, tr, {.rtol = 1e-8, .atol = 1e-10, .record_dt = 0.01});
  ASSERT_TRUE(res.ok) << res.message;
  EXPECT_EQ(a.hits, 1);
  EXPECT_EQ(b.hits, 1);
  EXPECT_EQ(res.stats.time_events, 1);  // one instant
  EXPECT_NEAR(tr.y.back()[0], 0.2, 1e-9);
  EXPECT_NEAR(tr.y.back()[1], 0.2, 1e-9);
  for (size_t k = 1; k < tr.t.size(); ++k) EXPECT_GE(tr.t[k] - tr.t[k - 1], 0.0);
}

TEST(Engine, SmallMaxStepOverALongOutputIntervalRuns) {
  // 1 ms steps over 1 s output intervals: 1000 internal steps per output, twice IDA's default 500.
  System sys;
  sys.emplace<StepAt>("a", 0.25);
  Trace tr;
  auto res = simulate(sys, 3.0, tr, {.rtol = 1e-8, .atol = 1e-10, .max_step = 1e-3, .record_dt = 1.0});
  ASSERT_TRUE(res.ok) << res.message;
  EXPECT_GE(res.stats.steps, 3000);
  EXPECT_NEAR(tr.y.back()[0], 2.75, 1e-9);
}

TEST(Engine, TooManyStepsIsReportedWithTheSettingAndHowToRaiseIt) {
  System sys;
  sys.emplace<StepAt>("a", 0.25);
  Trace tr;
  auto res = simulate(sys, 3.0, tr,
                      {.rtol = 1e-8, .atol = 1e-10, .max_step = 1e-3, .record_dt = 1.0, .max_num_steps = 200});
  ASSERT_FALSE(res.ok);
  EXPECT_LT(res.t_reached, 0.25);  // 200 steps of 1 ms from t = 0
  EXPECT_NE(res.message.find("at t = 0.2"), std::string::npos) << res.message;
  EXPECT_NE(res.message.find("200 internal steps"), std::string::npos) << res.message;
  EXPECT_NE(res.message.find("max_num_steps"), std::string::npos) << res.message;
}

namespace {

// A rotation whose rate grows with time: u' = s v, v' = -s u, s' = 1, from u = 1, v = s = 0, so
// that u = cos(t^2 / 2), v = -sin(t^2 / 2). The entries du'/dv, du'/ds and dv'/du are exactly
// zero at the start: the factorised pattern (only entries seen nonzero) must grow as they appear.
class ChirpRotation : public Block<ChirpRotation, 3, 3> {
 public:
  ChirpRotation() : Block("chirp") {}
  std::string kind() const override { return "test"; }
  enum { u, v, s };
  void declare(Layout& l) override {
    declare_own(l, {{"u", VarType::Differential}, {"v", VarType::Differential}, {"s", VarType::Differential}});
  }
  void connect(const Layout&) override {}
  void initialise(double /*t0*/, double* y, double* yp) override {
    y[var_[u]] = 1.0;
    yp[var_[s]] = 1.0;
  }
  template <class S>
  void eval(double, const S* x, const S* xp, S* f) const {
    f[u] = xp[u] - x[s] * x[v];
    f[v] = xp[v] + x[s] * x[u];
    f[s] = xp[s] - 1.0;
  }
};

}  // namespace

TEST(Engine, JacobianEntriesZeroAtTheStartJoinTheFactorisedPattern) {
  System sys;
  sys.emplace<ChirpRotation>();
  Trace tr;
  SolverOptions opt;
  opt.rtol = 1e-9;
  opt.atol = 1e-11;
  opt.record_dt = 0.01;
  auto res = simulate(sys, 4.0, tr, opt);  // the phase t^2/2 reaches 8 rad
  ASSERT_TRUE(res.ok) << res.message;
  double err = 0;
  for (size_t k = 0; k < tr.t.size(); ++k) {
    const double phase = 0.5 * tr.t[k] * tr.t[k];
    err = std::max({err, std::fabs(tr.y[k][0] - std::cos(phase)), std::fabs(tr.y[k][1] + std::sin(phase))});
  }
  EXPECT_LT(err, 1e-6);
  // Declared: the whole 3 x 3 block. Factorised: the diagonal and du'/dv, du'/ds, dv'/du,
  // dv'/ds; s' = 1 never depends on u or v.
  EXPECT_EQ(res.stats.pattern_entries, 9);
  EXPECT_EQ(res.stats.factorised_entries, 7);
}

namespace {

// A hand-written component without jacobian_by_column, adding into the RLC's algebraic row:
// F[v_L] += k i^2 + m v_C' + c i, the i entry listed twice (two terms sharing one slot).
class SharedRow : public Component {
 public:
  SharedRow() : Component("share") {}
  std::string kind() const override { return "test"; }
  void declare(Layout&) override {}
  void connect(const Layout& l) override {
    i_ = l.require("test.rlc.i", name());
    vc_ = l.require("test.rlc.v_C", name());
    row_ = l.require("test.rlc.v_L", name());
  }
  void pattern(std::vector<std::pair<int, int>>& e) const override {
    e.push_back({row_, i_});
    e.push_back({row_, vc_});
    e.push_back({row_, i_});
  }
  void residual(double, const double* y, const double* yp, double* F) const override {
    F[row_] += kK * y[i_] * y[i_] + kM * yp[vc_] + kC * y[i_];
  }
  void jacobian(double, const double* y, const double*, double a, double b,
                double* values) const override {
    values[slots_[0]] += a * 2 * kK * y[i_];
    values[slots_[1]] += b * kM;
    values[slots_[2]] += a * kC;
  }
  void initialise(double, double*, double*) override {}

 private:
  static constexpr double kK = 0.3, kM = 0.7, kC = -1.1;
  int i_ = -1, vc_ = -1, row_ = -1;
};

}  // namespace

TEST(Engine, JacobianByColumnCombinesThePartialJacobiansPerColumn) {
  // The one-pass Jacobian with a weight per column (Block's, by automatic differentiation) and
  // the fallback for a component without it (two jacobian() calls combined at its own slots),
  // the two adding into the same entries.
  System sys;
  sys.emplace<SeriesRlc>(1.0, 0.5, 0.2, 0.1);
  sys.emplace<SharedRow>();
  sys.finalise();
  std::vector<double> y = {0.4, -0.3, 0.8}, yp = {1.5, 2.5, 0.0};
  const int n = sys.size(), nnz = sys.nnz();
  std::vector<double> a = {1.0, 0.0, 2.0}, b = {3.0, 1.0, 0.0};
  std::vector<double> jy(nnz), jyp(nnz), by_col(nnz), scratch;
  sys.jacobian(0.1, y.data(), yp.data(), 1.0, 0.0, jy.data());
  sys.jacobian(0.1, y.data(), yp.data(), 0.0, 1.0, jyp.data());
  sys.jacobian_by_column(0.1, y.data(), yp.data(), a.data(), b.data(), by_col.data(), scratch);
  for (int c = 0; c < n; ++c)
    for (int k = sys.col_ptr()[c]; k < sys.col_ptr()[c + 1]; ++k)
      EXPECT_DOUBLE_EQ(by_col[k], a[c] * jy[k] + b[c] * jyp[k])
          << "row " << sys.row_idx()[k] << ", column " << c;
  // The shared row's entries: dF[v_L]/di = -R + 2 k i + c (weight a_i = 1), dF[v_L]/dv_C' = m
  // (weight b_vC = 1) beside the RLC's dF[v_L]/dv_C = -1 (weight a_vC = 0).
  const int row = 2;
  int seen = 0;
  for (int k = sys.col_ptr()[0]; k < sys.col_ptr()[1]; ++k) {
    if (sys.row_idx()[k] != row) continue;
    EXPECT_DOUBLE_EQ(by_col[k], -0.5 + 2 * 0.3 * 0.4 - 1.1);
    ++seen;
  }
  for (int k = sys.col_ptr()[1]; k < sys.col_ptr()[2]; ++k) {
    if (sys.row_idx()[k] != row) continue;
    EXPECT_DOUBLE_EQ(by_col[k], 0.7);
    ++seen;
  }
  EXPECT_EQ(seen, 2);
}
