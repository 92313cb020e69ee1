// Measurement transducer (control/transducer.hpp), the lag 1/(1 + sT) in front of a damping
// controller, against closed forms: the step response x0 + A (1 − e^{−t/T}); the response to a
// 360 Hz ripple A (1 − cos ωt) from rest, x0 + A (1 − e^{−t/T}) − A|H| (cos(ωt + φ) − cos φ
// e^{−t/T}) with H = 1/(1 + jωT), φ = arg H; the ripple at a lead-lag's output dropping by exactly
// |H| when the lag is put in front of it; a constant input held flat; the t0 residual, the
// Jacobian, no allocation, bad parameters.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <vector>

#include "control/lead_lag.hpp"
#include "control/transducer.hpp"
#include "engine/jacobian_check.hpp"
#include "engine/simulator.hpp"
#include "test_alloc_counter.hpp"

using namespace tcsim;
using control::LeadLag;
using control::LeadLagParams;
using control::Transducer;
using engine::VarType;

namespace {

// src.in.x = x0 + A (1 − cos ωt) + a step of `step` at `t_step` (a timed event, hit exactly).
// The ripple starts with zero slope, so the rest state at t = 0 (y' = 0 everywhere) is consistent.
class Source : public engine::Block<Source, 1, 1> {
 public:
  Source(double x0, double A, double w, double t_step = engine::kNever, double step = 0)
      : Block("in"), x0_(x0), A_(A), w_(w), t_step_(t_step), step_(step) {}
  std::string kind() const override { return "src"; }
  void declare(engine::Layout& l) override { declare_own(l, {{"x", VarType::Algebraic}}); }
  void connect(const engine::Layout&) override {}
  void initialise(double, double* y, double*) override { y[var_[0]] = x0_; }
  template <class S>
  void eval(double t, const S* x, const S*, S* f) const {
    f[0] = x[0] - (x0_ + level_ + A_ * (1 - std::cos(w_ * t)));
  }
  double next_event_time(double t) const override { return t_step_ > t ? t_step_ : engine::kNever; }
  bool on_time_event(double, double*, double*) override {
    level_ = step_;
    return true;
  }

 private:
  double x0_, A_, w_, t_step_, step_, level_ = 0;
};

struct Trace {
  std::vector<double> t, y;
  engine::RunResult res;
};

// Runs the system and records variable `name` every dt.
Trace simulate(engine::System& sys, const std::string& name, double t_end, double dt) {
  sys.finalise();
  std::vector<double> y, yp;
  sys.initialise(y, yp);
  engine::Simulator sim(sys, {.rtol = 1e-10, .atol = 1e-12, .record_dt = dt});
  Trace r;
  const int i = sys.layout().find(name);
  EXPECT_GE(i, 0) << name;
  engine::Observer obs;
  obs.record = [&](double t, const double* yy, const double*) {
    r.t.push_back(t);
    r.y.push_back(yy[i]);
  };
  r.res = sim.run(0, t_end, y, yp, obs);
  return r;
}

// Amplitude of the ω component of (t, x) over [t0, t1]: least squares on sin, cos and a
// quadratic, which takes the slow transients of the washout and lags out of the window.
double amplitude(const Trace& r, double w, double t0, double t1) {
  Eigen::Matrix<double, 5, 5> N = Eigen::Matrix<double, 5, 5>::Zero();
  Eigen::Matrix<double, 5, 1> b = Eigen::Matrix<double, 5, 1>::Zero();
  const double tm = 0.5 * (t0 + t1);
  for (size_t k = 0; k < r.t.size(); ++k) {
    if (r.t[k] < t0 || r.t[k] > t1) continue;
    const double s = r.t[k] - tm;
    Eigen::Matrix<double, 5, 1> phi;
    phi << std::sin(w * r.t[k]), std::cos(w * r.t[k]), 1, s, s * s;
    N += phi * phi.transpose();
    b += phi * r.y[k];
  }
  const Eigen::Matrix<double, 5, 1> c = N.ldlt().solve(b);
  return std::hypot(c[0], c[1]);
}

constexpr double kT = 0.02;                 // the default time constant
constexpr double kW360 = 2 * M_PI * 360.0;  // the valves' 6th harmonic of the power at 60 Hz

}  // namespace

TEST(Transducer, StepResponseIsTheClosedForm) {
  const double x0 = 2.2, A = 0.3, ts = 0.05;
  engine::System sys;
  sys.emplace<Source>(x0, 0.0, 0.0, ts, A);
  sys.emplace<Transducer>("pod", kT, "src.in.x");
  const Trace r = simulate(sys, "ctrl.pod.y_meas", 0.3, 1e-3);
  ASSERT_TRUE(r.res.ok) << r.res.message;
  double err = 0;
  for (size_t k = 0; k < r.t.size(); ++k) {
    const double want = r.t[k] <= ts ? x0 : x0 + A * (1 - std::exp(-(r.t[k] - ts) / kT));
    err = std::max(err, std::fabs(r.y[k] - want));
  }
  EXPECT_LT(err, 1e-8);  // rtol 1e-10 on |y| ~ 2.5
  std::printf("  step of %.2f: max |y_meas - closed form| = %.2e over 0.3 s (T = %.3f s)\n", A, err,
              kT);
}

TEST(Transducer, RippleFromRestIsTheClosedFormAttenuatedByTheLagsGain) {
  const double x0 = 2.2, A = 0.0115;  // 1.15 MW of 360 Hz on 220 MW (12-bus A, EMT, measured)
  engine::System sys;
  sys.emplace<Source>(x0, A, kW360);
  sys.emplace<Transducer>("pod", kT, "src.in.x");
  const Trace r = simulate(sys, "ctrl.pod.y_meas", 0.5, 1e-5);
  ASSERT_TRUE(r.res.ok) << r.res.message;
  const std::complex<double> H = 1.0 / std::complex<double>(1.0, kW360 * kT);
  const double phi = std::arg(H);
  double err = 0;
  for (size_t k = 0; k < r.t.size(); ++k) {
    const double t = r.t[k];
    const double want =
        x0 + A * (1 - std::exp(-t / kT)) -
        A * std::abs(H) * (std::cos(kW360 * t + phi) - std::cos(phi) * std::exp(-t / kT));
    err = std::max(err, std::fabs(r.y[k] - want));
  }
  EXPECT_LT(err, 1e-9);  // amplitude A |H| = 2.5e-4
  const double gain = amplitude(r, kW360, 0.4, 0.5) / A;
  EXPECT_NEAR(gain, std::abs(H), 1e-6 * std::abs(H));
  std::printf(
      "  360 Hz through the lag: |H| = %.6f (1/%.2f), measured %.6f; max pointwise err %.2e\n",
      std::abs(H), 1 / std::abs(H), gain, err);
}

// The 12-bus case's lead-lag (cases/ieee12/network.yaml: K 0.05, Tw 1 s, T1 = T3 = 0.5 s,
// T2 = T4 = 0.05 s, input_scale 100; limits widened so that it stays linear) fed the 360 Hz
// ripple measured on its input in EMT: its output ripple is 100 A |G(jω)| = 5.7 directly and
// |H| = 1/45 of that through the lag.
TEST(Transducer, LeadLagOutputRippleDropsByTheLagsGain) {
  LeadLagParams p;
  p.K = 0.05, p.Tw_s = 1.0, p.T1_s = p.T3_s = 0.5, p.T2_s = p.T4_s = 0.05;
  p.u_min = -100, p.u_max = 100;
  const double x0 = 2.2, A = 0.0115;
  double ripple[2];
  for (int with_lag = 0; with_lag < 2; ++with_lag) {
    engine::System sys;
    sys.emplace<Source>(x0, A, kW360);
    if (with_lag) sys.emplace<Transducer>("pod", kT, "src.in.x");
    sys.emplace<LeadLag>("pod", p, with_lag ? "ctrl.pod.y_meas" : "src.in.x", 100.0);
    const Trace r = simulate(sys, "ctrl.pod.u", 1.0, 1e-5);
    ASSERT_TRUE(r.res.ok) << r.res.message;
    ripple[with_lag] = amplitude(r, kW360, 0.9, 1.0);
  }
  const std::complex<double> s(0, kW360);
  const double G = std::abs(p.K * s * p.Tw_s / (1.0 + s * p.Tw_s) * (1.0 + s * p.T1_s) /
                            (1.0 + s * p.T2_s) * (1.0 + s * p.T3_s) / (1.0 + s * p.T4_s));
  const double H = 1 / std::hypot(1.0, kW360 * kT);
  EXPECT_NEAR(ripple[0], 100 * A * G, 1e-6 * 100 * A * G);
  EXPECT_NEAR(ripple[1] / ripple[0], H, 1e-6 * H);
  std::printf(
      "  lead-lag output at 360 Hz: %.4f without, %.5f with the lag (ratio %.6f, |H| %.6f)\n",
      ripple[0], ripple[1], ripple[1] / ripple[0], H);
}

TEST(Transducer, ConstantInputStaysFlatFromAConsistentStart) {
  const double x0 = 4.0033;
  engine::System sys;
  sys.emplace<Source>(x0, 0.0, 0.0);
  auto& tr = sys.emplace<Transducer>("pod", kT, "src.in.x");
  sys.finalise();
  std::vector<double> y, yp;
  sys.initialise(y, yp);
  const int iy = sys.layout().find("ctrl.pod.y_meas");
  ASSERT_GE(iy, 0);
  EXPECT_EQ(y[iy], x0);  // the filter state starts at the measured value
  EXPECT_EQ(yp[iy], 0.0);
  EXPECT_EQ(sys.variables()[iy].type, VarType::Differential);
  EXPECT_EQ(sys.residual_report(0, y.data(), yp.data()).max_abs, 0.0);
  EXPECT_EQ(tr.time_constant(), kT);
  engine::System sys2;
  sys2.emplace<Source>(x0, 0.0, 0.0);
  sys2.emplace<Transducer>("pod", kT, "src.in.x");
  const Trace r = simulate(sys2, "ctrl.pod.y_meas", 2.0, 0.01);
  ASSERT_TRUE(r.res.ok) << r.res.message;
  for (double v : r.y) EXPECT_EQ(v, x0);
}

// start_at(y0): the lag starts at y0 with the derivative of its equation (a consistent start)
// and relaxes to the input as x + (y0 − x) e^{−t/T}.
TEST(Transducer, StartAtAGivenValueRelaxesToTheInput) {
  const double x = 2.2, y0 = 2.25;
  engine::System sys;
  sys.emplace<Source>(x, 0.0, 0.0);
  auto& tr = sys.emplace<Transducer>("pod", kT, "src.in.x");
  tr.start_at(y0);
  sys.finalise();
  std::vector<double> y, yp;
  sys.initialise(y, yp);
  const int iy = sys.layout().find("ctrl.pod.y_meas");
  EXPECT_EQ(y[iy], y0);
  EXPECT_NEAR(yp[iy], (x - y0) / kT, 1e-12);
  EXPECT_LT(sys.residual_report(0, y.data(), yp.data()).max_abs, 1e-15);
  engine::System sys2;
  sys2.emplace<Source>(x, 0.0, 0.0);
  sys2.emplace<Transducer>("pod", kT, "src.in.x").start_at(y0);
  const Trace r = simulate(sys2, "ctrl.pod.y_meas", 0.2, 1e-3);
  ASSERT_TRUE(r.res.ok) << r.res.message;
  double err = 0;
  for (size_t k = 0; k < r.t.size(); ++k)
    err = std::max(err, std::fabs(r.y[k] - (x + (y0 - x) * std::exp(-r.t[k] / kT))));
  EXPECT_LT(err, 1e-9);
}

TEST(Transducer, JacobianIsExactAndTheResidualDoesNotAllocate) {
  engine::System sys;
  sys.emplace<Source>(1.1, 0.2, 50.0);
  sys.emplace<Transducer>("pod", 0.05, "src.in.x");
  sys.finalise();
  std::vector<double> y, yp;
  sys.initialise(y, yp);
  for (size_t i = 0; i < y.size(); ++i) y[i] += 0.1 * (i + 1), yp[i] = 0.3 * i - 0.2;
  const auto chk = engine::check_jacobian(sys, 0.01, y, yp, 10.0);
  EXPECT_LT(chk.max_rel_error, 1e-8) << chk.str(sys);
  EXPECT_EQ(chk.missing_entries, 0);
  std::vector<double> F(y.size()), J(sys.nnz());
  const auto before = tcsim::test::g_new_calls.load();
  for (int k = 0; k < 100; ++k) {
    sys.residual(0.01, y.data(), yp.data(), F.data());
    sys.jacobian(0.01, y.data(), yp.data(), 1.0, 10.0, J.data());
  }
  EXPECT_EQ(tcsim::test::g_new_calls.load() - before, 0u);
}

TEST(Transducer, RejectsANonPositiveTimeConstantAndAMissingInput) {
  for (double T : {0.0, -0.01, std::nan("")}) {
    try {
      Transducer tr("pod", T, "src.in.x");
      ADD_FAILURE() << T;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("T_s"), std::string::npos) << e.what();
    }
  }
  engine::System sys;
  sys.emplace<Transducer>("pod", kT, "line.L9_9.p");
  try {
    sys.finalise();
    ADD_FAILURE() << "no error for a missing input";
  } catch (const std::exception& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("ctrl.pod"), std::string::npos) << w;
    EXPECT_NE(w.find("line.L9_9.p"), std::string::npos) << w;
  }
}
