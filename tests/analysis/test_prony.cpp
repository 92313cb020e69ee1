// Prony analysis on synthetic signals with known modes, order selection, and resampling of a
// recording with repeated event instants.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analysis/prony.hpp"

using namespace tcsim::analysis;

namespace {

struct Damped {
  double f_hz, zeta, amp, phase;
  double sigma() const { return -zeta * omega_n(); }
  double omega_n() const { return 2 * M_PI * f_hz / std::sqrt(1 - zeta * zeta); }
  double operator()(double t) const { return amp * std::exp(sigma() * t) * std::cos(2 * M_PI * f_hz * t + phase); }
};

const Damped kA{0.5, 0.05, 1.0, 0.3}, kB{1.3, 0.10, 0.5, -1.0};

std::vector<double> sample(double dt, int n, double dc, double noise, unsigned seed = 42) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> nd(0.0, 1.0);
  std::vector<double> x(n);
  for (int k = 0; k < n; ++k) x[k] = kA(k * dt) + kB(k * dt) + dc + noise * nd(gen);
  return x;
}

const PronyMode* near(const PronyResult& r, double f_hz) {
  const PronyMode* best = nullptr;
  for (const auto& m : r.modes)
    if (!best || std::fabs(m.freq_hz - f_hz) < std::fabs(best->freq_hz - f_hz)) best = &m;
  return best;
}

}  // namespace

TEST(Prony, RecoversTwoDampedSinusoidsExactly) {
  const double dt = 0.05;
  const auto x = sample(dt, 201, 0.0, 0.0);
  const auto r = prony(x, dt);
  EXPECT_EQ(r.order, 4);  // two pairs, chosen from the singular values
  ASSERT_EQ(r.modes.size(), 2u);
  for (const Damped& d : {kA, kB}) {
    const auto* m = near(r, d.f_hz);
    EXPECT_NEAR(m->freq_hz, d.f_hz, 1e-8);
    EXPECT_NEAR(m->damping_pct, 100 * d.zeta, 1e-6);
    EXPECT_NEAR(m->amplitude, d.amp, 1e-7);
    EXPECT_NEAR(m->phase, d.phase, 1e-7);
  }
  EXPECT_EQ(r.modes[0].freq_hz > 0.4 && r.modes[0].freq_hz < 0.6, true);  // larger energy first
  EXPECT_GT(r.snr_db, 120);
  EXPECT_NEAR(r.evaluate(3.33), kA(3.33) + kB(3.33), 1e-8);
}

TEST(Prony, WithNoiseWithinStatedBounds) {
  // 1 % of the peak as white noise: frequency within 0.5 %, damping within 0.5 percentage points,
  // amplitude within 5 % (worst over 50 seeds: 0.38 %, 0.34 points, 3.3 %).
  const double dt = 0.05;
  const auto x = sample(dt, 301, 0.0, 0.01);
  const auto r = prony(x, dt);
  EXPECT_EQ(r.order, 4);
  for (const Damped& d : {kA, kB}) {
    const auto* m = near(r, d.f_hz);
    EXPECT_NEAR(m->freq_hz, d.f_hz, 0.005 * d.f_hz);
    EXPECT_NEAR(m->damping_pct, 100 * d.zeta, 0.5);
    EXPECT_NEAR(m->amplitude, d.amp, 0.05 * d.amp);
  }
  EXPECT_GT(r.snr_db, 25);  // the residual is the noise
  EXPECT_LT(r.snr_db, 45);
}

TEST(Prony, OrderSelectionCountsAnOffsetAsARealMode) {
  const double dt = 0.05;
  const auto x = sample(dt, 201, 0.7, 0.0);
  const auto r = prony(x, dt);
  EXPECT_EQ(r.order, 5);
  ASSERT_EQ(r.modes.size(), 3u);
  const auto* dc = near(r, 0.0);
  EXPECT_NEAR(dc->freq_hz, 0.0, 1e-12);
  EXPECT_NEAR(dc->real, 0.0, 1e-8);
  EXPECT_NEAR(dc->amplitude, 0.7, 1e-7);
  // Singular values beyond the order sit at round-off.
  EXPECT_LT(r.singular_values[5], 1e-9 * r.singular_values[0]);
}

TEST(Prony, FixedOrderKeepsTheMostEnergeticModes) {
  const double dt = 0.05;
  const auto x = sample(dt, 201, 0.0, 0.0);
  PronyOptions o;
  o.order = 2;
  const auto r = prony(x, dt, o);
  ASSERT_EQ(r.modes.size(), 1u);
  EXPECT_NEAR(r.modes[0].freq_hz, 0.5, 0.05);  // the stronger mode, biased by the unmodelled one
}

TEST(Prony, GrowingOscillationIsFound) {
  const double dt = 0.02;
  std::vector<double> x(500);
  for (int k = 0; k < 500; ++k) x[k] = std::exp(0.1 * k * dt) * std::sin(2 * M_PI * 0.8 * k * dt);
  const auto r = prony(x, dt);
  ASSERT_EQ(r.modes.size(), 1u);
  EXPECT_NEAR(r.modes[0].real, 0.1, 1e-8);
  EXPECT_NEAR(r.modes[0].freq_hz, 0.8, 1e-9);
  EXPECT_LT(r.modes[0].damping_pct, 0);
  EXPECT_NEAR(r.modes[0].phase, -M_PI / 2, 1e-8);  // sin = cos(· - π/2)
}

TEST(Resample, RepeatedEventInstantsAndWindow) {
  // x = t before the jump at 0.5, x = 10 + t after; recorded on a 0.1 grid plus the event twice.
  std::vector<double> t = {0.0, 0.1, 0.2, 0.3, 0.4, 0.45, 0.45, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
  std::vector<double> x;
  for (size_t k = 0; k < t.size(); ++k) x.push_back((k >= 6 ? 10.0 : 0.0) + t[k]);
  const auto s = resample_uniform(t, x, 0.2, 0.8, 0.05);
  ASSERT_EQ(s.x.size(), 13u);
  EXPECT_DOUBLE_EQ(s.t0, 0.2);
  for (size_t k = 0; k < s.x.size(); ++k) {
    const double tk = s.time(k);
    const double expect = tk < 0.45 - 1e-12 ? tk : 10.0 + tk;
    EXPECT_NEAR(s.x[k], expect, 1e-12) << "t = " << tk;
  }
  // dt = 0: the median step of the recording (0.1), ignoring the zero-length step at the event.
  const auto m = resample_uniform(t, x, 0.0, 1.0);
  EXPECT_NEAR(m.dt, 0.1, 1e-12);
  EXPECT_EQ(m.x.size(), 11u);
  EXPECT_THROW(resample_uniform(t, x, 0.5, 1.2, 0.1), std::invalid_argument);
  std::vector<double> bad = t;
  std::swap(bad[2], bad[3]);
  EXPECT_THROW(resample_uniform(bad, x, 0.0, 1.0, 0.1), std::invalid_argument);
}

TEST(Resample, FromTimeSeriesColumn) {
  tcsim::io::TimeSeries ts;
  ts.names = {"a", "b"};
  for (int k = 0; k <= 10; ++k) ts.add_row(0.1 * k, {1.0, 2.0 * k});
  const auto s = resample_uniform(ts, "b", 0.25, 0.75, 0.25);
  ASSERT_EQ(s.x.size(), 3u);
  EXPECT_NEAR(s.x[0], 5.0, 1e-12);
  EXPECT_NEAR(s.x[2], 15.0, 1e-12);
  EXPECT_THROW(resample_uniform(ts, "c", 0, 1), std::invalid_argument);
}

TEST(Prony, LinearPredictionVariantAgrees) {
  // Hauer's linear-prediction root step (Kumaresan-Tufts rank-M predictor) on the same signals.
  const double dt = 0.05;
  PronyOptions o;
  o.method = PronyMethod::LinearPrediction;
  const auto exact = prony(sample(dt, 201, 0.0, 0.0), dt, o);
  EXPECT_EQ(exact.order, 4);
  for (const Damped& d : {kA, kB}) {
    const auto* m = near(exact, d.f_hz);
    EXPECT_NEAR(m->freq_hz, d.f_hz, 1e-8);
    EXPECT_NEAR(m->damping_pct, 100 * d.zeta, 1e-6);
    EXPECT_NEAR(m->amplitude, d.amp, 1e-7);
  }
  const auto noisy = prony(sample(dt, 301, 0.0, 0.01), dt, o);
  EXPECT_EQ(noisy.order, 4);
  for (const Damped& d : {kA, kB}) {
    const auto* m = near(noisy, d.f_hz);
    EXPECT_NEAR(m->freq_hz, d.f_hz, 0.01 * d.f_hz);
    EXPECT_NEAR(m->damping_pct, 100 * d.zeta, 1.0);
  }
}
