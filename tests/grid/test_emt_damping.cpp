// The EMT network's damping resistors (simulation.emt.damping_r_over_x, emt_network_params.hpp):
// a resistor R_p = k X across a transformer leakage damps the leakage-capacitance resonance at
// sigma = 1 / (2 R_p C), the parallel RLC's; the line's two-port at the fundamental is the chain
// of sections with R_p across each series branch (EmtLine::abcd, which the EMT power flow uses),
// and the run holds that steady state; an open breaker opens the resistor too.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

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
double resonance_decay_rate(double r_over_x, double* omega_d = nullptr) {
  const double x = 0.1, b = 0.1, g_stray = 1e-6;
  const cplx zs{0.0, 1e-4};
  EmtTransformerData d;
  d.z = {0.0, x};
  d.damping_r_over_x = r_over_x;
  const cplx vh = std::polar(1.0, 0.2);
  const cplx yt = 1.0 / d.z + d.damping_g();
  const cplx vl = vh * yt / (yt + cplx{0.0, b});
  const cplx it = (vh - vl) * yt;
  engine::System sys;
  sys.emplace<EmtBus>("H", vh, kW, false, g_stray);
  sys.emplace<EmtBus>("L", vl, kW, true, 0.0);
  sys.emplace<EmtSource>("S", "H", EmtSource::emf_for(vh, it + g_stray * vh, zs), zs, kW, kS)
      .set_initial_voltage(vh);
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
  const auto r = sim.run(0.0, 0.006, y, yp, obs);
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
  EXPECT_GE(tp.size(), 3u);
  if (tp.size() < 3) return 0.0;
  if (omega_d) *omega_d = 2 * M_PI * 2 / (tp[2] - tp[0]);
  return std::log(ap[0] / ap[2]) / (tp[2] - tp[0]);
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
  // g_p / (g_p + g_stray) of the source voltage.
  const double g_stray = 1e-4;
  EmtLineData d;
  d.z1 = {0.02, 0.3}, d.z0 = {0.06, 0.9};
  d.damping_r_over_x = 30;
  const cplx v1 = std::polar(1.0, 0.1);
  const cplx yl = 1.0 / (1.0 / d.z1 + d.damping_g());  // series branch || R_p, as an impedance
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
  EXPECT_NEAR(before, std::abs(v2), 1e-6);
  EXPECT_LT(after, 1e-8);
}
