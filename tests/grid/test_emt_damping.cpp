// The EMT network's damping resistors (simulation.emt.damping_r_over_x, emt_network_params.hpp):
// a resistor R_p = k X across a transformer leakage damps the leakage-capacitance resonance at
// sigma = 1 / (2 R_p C), the parallel RLC's; the line's two-port at the fundamental is the chain
// of sections with R_p across each series branch (EmtLine::abcd, which the EMT power flow uses),
// and the run holds that steady state; an open breaker opens the resistor too.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include <Eigen/Eigenvalues>

#include "emt_run.hpp"
#include "grid/emt_bus.hpp"
#include "grid/emt_line.hpp"
#include "grid/emt_shunt.hpp"
#include "grid/emt_source.hpp"
#include "grid/emt_transformer.hpp"

using namespace tcsim;
using namespace tcsim::grid;
using cplx = std::complex<double>;

namespace {

constexpr double kF = 60.0, kW = 2 * M_PI * kF, kS = 100.0, kKv = 230.0;

// Source at H (its own reactance 1e-4 pu), a YNyn transformer X = 0.1 pu (R = 0) to the
// capacitive bus L with a capacitor B = 0.1 pu: the leakage and the capacitor resonate at
// f0 sqrt(1 / (X B)) = 600 Hz. Returns the decay rate of the free oscillation after the capacitor
// voltage of phase a is moved by 0.05 pu from its steady state, from the ratio of the first and
// third positive peaks of the deviation.
// The branch is the transformer (r_over_x: its damping resistor) or, with a snubber, a line of
// one section without charging and the same reactance, its snubber R_s = snubber_r_over_x X with
// the corner at snubber_corner_pu f0.
struct Snubber {
  double r_over_x = 0, corner_pu = 10;
};
double resonance_decay_rate(double r_over_x, double* omega_d = nullptr, Snubber snub = {},
                            int first_peak = 0, double t_end = 0.006) {
  const double x = 0.1, b = 0.1, g_stray = 1e-6;
  const cplx zs{0.0, 1e-4};
  EmtTransformerData d;
  d.z = {0.0, x};
  d.damping_r_over_x = r_over_x;
  EmtLineData ld;
  ld.z1 = ld.z0 = {0.0, x};
  ld.snubber_r_over_x = snub.r_over_x, ld.snubber_corner_pu = snub.corner_pu;
  const cplx vh = std::polar(1.0, 0.2);
  const cplx yt = snub.r_over_x > 0 ? 1.0 / ld.z1 + ld.damping_y() : 1.0 / d.z + d.damping_g();
  const cplx vl = vh * yt / (yt + cplx{0.0, b});
  const cplx it = (vh - vl) * yt;
  engine::System sys;
  sys.emplace<EmtBus>("H", vh, kW, false, g_stray);
  sys.emplace<EmtBus>("L", vl, kW, true, 0.0);
  sys.emplace<EmtSource>("S", "H", EmtSource::emf_for(vh, it + g_stray * vh, zs), zs, kW, kS)
      .set_initial_voltage(vh);
  if (snub.r_over_x > 0)
    sys.emplace<EmtLine>("T", "H", "L", ld, kW, kS, kKv).set_initial_voltages(vh, vl);
  else
    sys.emplace<EmtTransformer>("T", "H", "L", d, kW, kS, kKv).set_initial_voltages(vh, vl);
  sys.emplace<EmtShunt>("C", "L", cplx{0.0, b}, false, kW, kS).set_initial_voltage(vl);
  sys.finalise();
  std::vector<double> y(sys.size()), yp(sys.size());
  sys.initialise(y, yp);
  const int va = sys.layout().find("bus.L.va");
  y[va] += 0.05;
  engine::SolverOptions o;
  o.rtol = 1e-9;
  o.atol = 1e-11;
  const double dt = 1e-6;
  o.record_dt = dt;
  engine::Simulator sim(sys, o);
  EXPECT_EQ(sim.make_consistent(0.0, y, yp), "");
  std::vector<double> t, dev;
  engine::Observer obs;
  obs.record = [&](double tt, const double* yy, const double*) {
    t.push_back(tt);
    dev.push_back(yy[va] - instantaneous(vl, kW, tt, 0));
  };
  const auto r = sim.run(0.0, t_end, y, yp, obs);
  EXPECT_TRUE(r.ok) << r.message;
  // Positive peaks of the deviation (parabola through the three samples around each).
  std::vector<double> tp, ap;
  for (std::size_t k = 1; k + 1 < dev.size(); ++k)
    if (dev[k] > 0 && dev[k] >= dev[k - 1] && dev[k] > dev[k + 1]) {
      const double a = dev[k - 1], m = dev[k], c = dev[k + 1];
      const double s = 0.5 * (a - c) / (a - 2 * m + c);
      tp.push_back(t[k] + s * dt);
      ap.push_back(m - 0.25 * (a - c) * s);
    }
  const std::size_t p0 = first_peak, p2 = first_peak + 2;
  EXPECT_GT(tp.size(), p2);
  if (tp.size() <= p2) return 0.0;
  if (omega_d) *omega_d = 2 * M_PI * 2 / (tp[p2] - tp[p0]);
  return std::log(ap[p0] / ap[p2]) / (tp[p2] - tp[p0]);
}

// Between two sources, a run of the line starts on its periodic steady state and its measured
// fundamental-frequency two-port is EmtLine::abcd's (which the EMT power flow uses).
void expect_the_run_holds_the_two_port(const EmtLineData& d) {
  const Eigen::Matrix2cd m = EmtLine::abcd(d);
  const cplx z_eq = m(0, 1), y_half = (m(0, 0) - 1.0) / m(0, 1);
  const cplx v1 = std::polar(1.0, 0.0), v2 = std::polar(0.97, -0.4);
  const cplx i2 = (m(0, 0) * v2 - v1) / m(0, 1);  // into the line at the to end
  const cplx i1 = m(1, 0) * v2 - m(1, 1) * i2;
  const cplx zs{0.0, 0.05};
  engine::System sys;
  sys.emplace<EmtBus>("1", v1, kW, true, 0.0);
  sys.emplace<EmtBus>("2", v2, kW, true, 0.0);
  sys.emplace<EmtSource>("S1", "1", v1 + zs * i1, zs, kW, kS).set_initial_voltage(v1);
  sys.emplace<EmtSource>("S2", "2", v2 + zs * i2, zs, kW, kS).set_initial_voltage(v2);
  sys.emplace<EmtLine>("L", "1", "2", d, kW, kS, kKv).set_initial_voltages(v1, v2);
  sys.finalise();
  const double ib = peak_current_ka(kS, kKv);
  const auto run = test::run_emt(sys, 0.1, 1.0 / (kF * 128),
                                 {"bus.1.va_pu", "bus.2.va_pu", "line.L.ia_ka", "line.L.ia_to_ka"});
  ASSERT_TRUE(run.result.ok) << run.result.message;
  const double t1 = 0.1 - 1 / kF;
  const cplx mv1 = test::fundamental(run, 0, t1, kF), mv2 = test::fundamental(run, 1, t1, kF);
  const cplx mi1 = test::fundamental(run, 2, t1, kF) / ib,
             mi2 = test::fundamental(run, 3, t1, kF) / ib;
  const cplx yh = (mi1 + mi2) / (mv1 + mv2);
  const cplx zm = (mv1 - mv2) / (mi1 - mv1 * yh);
  EXPECT_NEAR(std::abs(mi1 - i1), 0.0, 1e-6 * std::abs(i1));
  EXPECT_NEAR(std::abs(zm - z_eq) / std::abs(z_eq), 0.0, 1e-6);
  EXPECT_NEAR(std::abs(yh - y_half) / std::abs(y_half), 0.0, 1e-6);
}

}  // namespace

TEST(EmtDamping, LeakageResonanceDecaysAtOneOverTwoRpC) {
  // Parallel RLC: s^2 + s / (R_p C) + 1 / (L C) = 0, sigma = 1 / (2 R_p C) with R_p = k X,
  // C = B / omega_b: sigma = omega_b / (2 k X B) = 377 1/s for k = 50 (zeta = 0.1 at 600 Hz).
  const double x = 0.1, b = 0.1, k = 50;
  const double sigma = kW / (2 * k * x * b);
  const double w0 = kW / std::sqrt(x * b);
  double wd = 0;
  const double measured = resonance_decay_rate(k, &wd);
  std::printf("R_p = %g X: sigma %.3f 1/s (closed form %.3f), omega_d %.1f rad/s (%.1f)\n", k,
              measured, sigma, wd, std::sqrt(w0 * w0 - sigma * sigma));
  EXPECT_NEAR(measured / sigma, 1.0, 5e-3);
  EXPECT_NEAR(wd / std::sqrt(w0 * w0 - sigma * sigma), 1.0, 5e-3);
  // Without the resistor the lossless leakage leaves the ring undamped (the stray conductance
  // of 1e-6 pu at the source bus only).
  const double undamped = resonance_decay_rate(0.0);
  std::printf("no damping resistor: sigma %.4f 1/s\n", undamped);
  EXPECT_NEAR(undamped, 0.0, 0.5);
}

TEST(EmtDamping, LineTwoPortIsTheChainWithTheResistorsAndTheRunHoldsIt) {
  // As EmtLine.PositiveSequenceImpedanceAndChargingFromASteadyStateRun, with R_p = 20 X1 / n
  // across each of n = 3 sections: the measured two-port is EmtLine::abcd's, which the EMT
  // power flow uses (emt_equivalent_network), and the run starts on its periodic steady state.
  EmtLineData d;
  d.z1 = {0.04, 0.5}, d.z0 = {0.12, 1.5}, d.b1 = 0.8, d.b0 = 0.48, d.sections = 3;
  d.damping_r_over_x = 20;
  expect_the_run_holds_the_two_port(d);
  // The resistors' loss at the fundamental: a branch R + jX with R_p = k X across it is
  // 1 / (1 / (R + jX) + 1 / (k X)), whose resistance is R + X / k to first order in 1 / k
  // (k = 20: X / k = 0.015 pu, exact 0.0148; the chain without charging, one section).
  EmtLineData u;
  u.z1 = {0.02, 0.3}, u.z0 = {0.06, 0.9}, u.damping_r_over_x = 20;
  const double added_r = EmtLine::abcd(u)(0, 1).real() - u.z1.real();
  std::printf("series resistance added by R_p = 20 X: %.5f pu (X / 20 = %.5f)\n", added_r,
              u.z1.imag() / 20);
  EXPECT_NEAR(added_r / (u.z1.imag() / 20), 1.0, 0.02);
}

TEST(EmtDamping, AnOpenBreakerOpensTheResistorToo) {
  // A source feeds an unloaded line without charging (one R-L section, R_p = 30 X across it);
  // the line trips at both ends at t = 0.02 s. Once every pole is open the far bus, with only its
  // stray conductance left, is dead: through a resistor left in place it would sit at
  // g_p / (g_p + g_stray) of the source voltage. The same with an RC snubber (R_s = 30 X, corner
  // 5) instead: the snubber's capacitor, left connected, would keep charging the far bus.
  for (const bool snubber : {false, true}) {
  const double g_stray = 1e-4;
  EmtLineData d;
  d.z1 = {0.02, 0.3}, d.z0 = {0.06, 0.9};
  if (snubber)
    d.snubber_r_over_x = 30, d.snubber_corner_pu = 5;
  else
    d.damping_r_over_x = 30;
  const cplx v1 = std::polar(1.0, 0.1);
  const cplx yl = 1.0 / (1.0 / d.z1 + d.damping_y());  // series branch || R_p, as an impedance
  const cplx v2 = v1 / (1.0 + yl * g_stray);
  const cplx i = g_stray * v2;
  const cplx zs{0.0, 0.1};
  engine::System sys;
  sys.emplace<EmtBus>("1", v1, kW, false, g_stray);
  sys.emplace<EmtBus>("2", v2, kW, false, g_stray);
  sys.emplace<EmtSource>("S", "1", EmtSource::emf_for(v1, i + g_stray * v1, zs), zs, kW, kS)
      .set_initial_voltage(v1);
  auto& line = sys.emplace<EmtLine>("L", "1", "2", d, kW, kS, kKv);
  line.set_initial_voltages(v1, v2);
  line.add_switching(0.02, false, true, true);
  sys.finalise();
  const auto run =
      test::run_emt(sys, 0.06, 1e-4, {"bus.2.va_pu", "bus.2.vb_pu", "bus.2.vc_pu", "line.L.ia_ka"});
  ASSERT_TRUE(run.result.ok) << run.result.message;
  double before = 0, after = 0;
  for (std::size_t s = 0; s < run.t.size(); ++s) {
    const double v = std::max({std::fabs(run.x[0][s]), std::fabs(run.x[1][s]),
                               std::fabs(run.x[2][s])});
    if (run.t[s] < 0.02) before = std::max(before, v);
    if (run.t[s] > 0.05) after = std::max({after, v, std::fabs(run.x[3][s])});
  }
  EXPECT_NEAR(before, std::abs(v2), 1e-6) << snubber;
  EXPECT_LT(after, 1e-8) << snubber;
  }
}

TEST(EmtDamping, ASnubberDampsTheRingAsItsCircuitSays) {
  // The ring of the previous test through a line section X = 0.1 pu (no charging) with an RC
  // snubber across it: R_s = k X, C_s = tau / R_s, tau = 1 / (corner omega_b). With the source
  // bus held, the capacitor bus's deviation v obeys
  //   C v' + v / (s L) + v s C_s / (1 + s tau) = 0
  //   => tau L C s^3 + L (C + C_s) s^2 + tau s + 1 = 0,
  // whose complex pair is the ring (550 Hz, sigma = 468 1/s); its third root, real (-2205 1/s),
  // has died by the third peak, where the measurement starts.
  const double x = 0.1, b = 0.1, k = 30, corner = 5;
  const double l = x / kW, c = b / kW, tau = 1 / (corner * kW), cs = tau / (k * x);
  Eigen::Matrix3d companion = Eigen::Matrix3d::Zero();  // monic: s^3 + a2 s^2 + a1 s + a0
  const double a3 = tau * l * c;
  companion(0, 2) = -1 / a3, companion(1, 2) = -tau / a3, companion(2, 2) = -l * (c + cs) / a3;
  companion(1, 0) = companion(2, 1) = 1;
  const Eigen::Vector3cd s = companion.eigenvalues();
  cplx ring{0, 0};
  for (int i = 0; i < 3; ++i)
    if (s(i).imag() > 0) ring = s(i);
  double wd = 0;
  const double measured = resonance_decay_rate(0.0, &wd, {k, corner}, 2, 0.012);
  std::printf("snubber R_s = %g X, corner %g f0: sigma %.2f 1/s (circuit %.2f), omega_d %.1f (%.1f)\n",
              k, corner, measured, -ring.real(), wd, ring.imag());
  EXPECT_NEAR(measured / -ring.real(), 1.0, 1e-2);
  EXPECT_NEAR(wd / ring.imag(), 1.0, 5e-3);
}

TEST(EmtDamping, ASnubberLosesLittleAtTheFundamentalAndTheRunHoldsItsTwoPort) {
  // Across a branch X (one section, no charging), R_s = k X in series with C_s, corner f_c:
  // the admittance (1 / R_s) j x / (1 + j x), x = f0 / f_c, adds to first order
  // R = X x^2 / (k (1 + x^2)) to a lossless branch and lengthens its reactance by
  // x / (k (1 + x^2)): k = 30, corner 10, 0.033 % and 0.33 % of X (a plain R_p = 30 X adds 3.3 %
  // of X as resistance).
  EmtLineData u;
  u.z1 = {0.0, 0.3}, u.z0 = {0.0, 0.9}, u.snubber_r_over_x = 30, u.snubber_corner_pu = 10;
  const double xf = 0.1, k = 30;
  const cplx z = EmtLine::abcd(u)(0, 1);
  const double added_r = z.real() - u.z1.real(), added_x = z.imag() - u.z1.imag();
  std::printf("snubber 30 X, corner 10: + %.3e pu R (%.3e), + %.3e pu X (%.3e)\n", added_r,
              u.z1.imag() * xf * xf / (k * (1 + xf * xf)), added_x,
              u.z1.imag() * xf / (k * (1 + xf * xf)));
  EXPECT_NEAR(added_r / (u.z1.imag() * xf * xf / (k * (1 + xf * xf))), 1.0, 0.05);
  EXPECT_NEAR(added_x / (u.z1.imag() * xf / (k * (1 + xf * xf))), 1.0, 0.05);
  // A charged chain of three sections with snubbers and damping resistors: the run's two-port
  // is EmtLine::abcd's (the EMT power flow's), on its periodic steady state from the start.
  EmtLineData d;
  d.z1 = {0.04, 0.5}, d.z0 = {0.12, 1.5}, d.b1 = 0.8, d.b0 = 0.48, d.sections = 3;
  d.damping_r_over_x = 200, d.snubber_r_over_x = 20, d.snubber_corner_pu = 5;
  expect_the_run_holds_the_two_port(d);
}
