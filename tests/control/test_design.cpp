// Pole-shift design: paper eq. 20 (and what 3-digit rounding of a, b does to it), the pole ratio
// of eq. 19, the Diophantine identity itself and the report text.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include <Eigen/Cholesky>

#include "control/pole_shift_design.hpp"

using namespace tcsim::control;

namespace {
const std::vector<double> kA = {-1.374, 0.457, 0.096}, kB = {0.025, 0.031, -0.076};
constexpr double kAlpha = 0.5952;
// Eq. 20 as printed: u/y = (3.501 − 4.614 z⁻¹ − 0.738 z⁻²) / (1 + 0.644 z⁻¹ + 0.585 z⁻²) = −G/F.
const std::array<double, 5> kPrinted = {0.644, 0.585, 3.501, -4.614, -0.738};  // f1 f2 −g0 −g1 −g2

std::array<double, 5> controller(const std::vector<double>& a, const std::vector<double>& b) {
  const auto d = design_pole_shift(a, b, kAlpha);
  return {d.F[1], d.F[2], -d.G[0], -d.G[1], -d.G[2]};
}
}  // namespace

TEST(PoleShiftDesign, Eq20FromThePrintedModel) {
  const auto d = design_pole_shift(kA, kB, kAlpha);
  ASSERT_EQ(d.F.size(), 3u);
  ASSERT_EQ(d.G.size(), 3u);
  EXPECT_EQ(d.F[0], 1.0);
  // docs/design.md §6: F ≈ 1 + 0.647 z⁻¹ + 0.589 z⁻², −G ≈ 3.61 − 4.66 z⁻¹ − 0.74 z⁻².
  EXPECT_NEAR(d.F[1], 0.647, 0.0005);
  EXPECT_NEAR(d.F[2], 0.589, 0.0005);
  EXPECT_NEAR(-d.G[0], 3.61, 0.005);
  EXPECT_NEAR(-d.G[1], -4.66, 0.005);
  EXPECT_NEAR(-d.G[2], -0.74, 0.005);
  RecordProperty("F", ::testing::PrintToString(d.F));
  RecordProperty("G", ::testing::PrintToString(d.G));
}

// The printed a, b are rounded to 3 decimals; B is small (|b| < 0.08) so M is ill-conditioned in
// the g columns and ±0.0005 on b moves G by several percent. Sample the rounding box: each printed
// coefficient lies within the spread, and one perturbation inside the box reproduces all five
// printed numbers at once (to their printed 3 decimals).
TEST(PoleShiftDesign, Eq20PrintedValuesAreWithinRoundingOfAB) {
  std::mt19937_64 rng(20);
  std::uniform_real_distribution<double> d(-0.0005, 0.0005);
  std::array<double, 5> lo, hi;
  lo.fill(1e9);
  hi.fill(-1e9);
  for (int s = 0; s < 20000; ++s) {
    auto a = kA, b = kB;
    for (auto& x : a) x += d(rng);
    for (auto& x : b) x += d(rng);
    const auto c = controller(a, b);
    for (int i = 0; i < 5; ++i) lo[i] = std::min(lo[i], c[i]), hi[i] = std::max(hi[i], c[i]);
  }
  const auto nominal = controller(kA, kB);
  for (int i = 0; i < 5; ++i) {
    EXPECT_LE(lo[i], kPrinted[i]) << "coefficient " << i;
    EXPECT_GE(hi[i], kPrinted[i]) << "coefficient " << i;
    // ...and the spread is not trivially wide: the nominal value is within it and the spread is
    // under 10 % of the coefficient.
    EXPECT_LT(hi[i] - lo[i], 0.1 * std::abs(nominal[i]) + 0.02) << "coefficient " << i;
  }

  // One perturbation inside the box for all five at once: box-constrained least squares on the
  // linearised map (projected gradient), then checked on the exact map.
  auto eval = [&](const Eigen::Matrix<double, 6, 1>& dl) {
    std::vector<double> a = kA, b = kB;
    for (int i = 0; i < 3; ++i) a[i] += dl[i], b[i] += dl[3 + i];
    const auto c = controller(a, b);
    return Eigen::Matrix<double, 5, 1>(c[0], c[1], c[2], c[3], c[4]);
  };
  const Eigen::Matrix<double, 5, 1> target(kPrinted[0], kPrinted[1], kPrinted[2], kPrinted[3], kPrinted[4]);
  Eigen::Matrix<double, 6, 1> delta = Eigen::Matrix<double, 6, 1>::Zero();
  for (int outer = 0; outer < 3; ++outer) {
    const auto f0 = eval(delta);
    Eigen::Matrix<double, 5, 6> J;
    for (int k = 0; k < 6; ++k) {
      auto dp = delta;
      dp[k] += 1e-7;
      J.col(k) = (eval(dp) - f0) / 1e-7;
    }
    const double step = 1.0 / (J.transpose() * J).trace();
    const Eigen::Matrix<double, 6, 1> base = delta;
    for (int it = 0; it < 200000; ++it) {
      const Eigen::Matrix<double, 5, 1> r = f0 + J * (delta - base) - target;
      delta -= step * (J.transpose() * r);
      delta = delta.cwiseMax(-0.0005).cwiseMin(0.0005);
    }
  }
  const auto fit = eval(delta);
  EXPECT_LE(delta.cwiseAbs().maxCoeff(), 0.0005 + 1e-15);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(fit[i], kPrinted[i], 0.0015) << "coefficient " << i;
  std::printf("eq. 20 fit within the rounding box: delta = [%s], controller = [%.4f %.4f %.4f %.4f %.4f]\n",
              [&] { std::string s; for (int i = 0; i < 6; ++i) s += std::to_string(delta[i]) + " "; return s; }().c_str(),
              fit[0], fit[1], fit[2], fit[3], fit[4]);
  std::printf("rounding spread: f1 [%.4f, %.4f] f2 [%.4f, %.4f] -g0 [%.3f, %.3f] -g1 [%.3f, %.3f] -g2 [%.4f, %.4f]\n",
              lo[0], hi[0], lo[1], hi[1], lo[2], hi[2], lo[3], hi[3], lo[4], hi[4]);
  RecordProperty("delta_max", ::testing::PrintToString(delta.cwiseAbs().maxCoeff()));
}

TEST(PoleShiftDesign, ClosedLoopPolesAreAlphaTimesOpenLoop) {
  for (double alpha : {kAlpha, 0.6173, 0.0, -0.4, 0.95}) {
    const auto d = design_pole_shift(kA, kB, alpha);
    ASSERT_EQ(d.open_loop_poles.size(), 3u);
    ASSERT_EQ(d.closed_loop_poles.size(), 3u);
    for (auto p : d.open_loop_poles) {
      const auto target = alpha * p;
      double best = 1e9;
      for (auto q : d.closed_loop_poles) best = std::min(best, std::abs(q - target));
      EXPECT_LT(best, 1e-9) << "alpha " << alpha;
    }
  }
  // Eq. 19 example: identified open loop {−0.7027, 0.6811 ± j0.7807}, α = 0.6173 gives the printed
  // closed loop {−0.4338, 0.4205 ± j0.4819}.
  const std::complex<double> p1(-0.7027, 0), p2(0.6811, 0.7807), p3(0.6811, -0.7807);
  const auto A1 = -(p1 + p2 + p3), A2 = p1 * p2 + p1 * p3 + p2 * p3, A3 = -(p1 * p2 * p3);
  const std::vector<double> a = {A1.real(), A2.real(), A3.real()};
  const auto d = design_pole_shift(a, kB, 0.6173);
  EXPECT_NEAR(d.closed_loop_poles[0].real(), -0.4338, 1e-4);
  EXPECT_NEAR(d.closed_loop_poles[2].real(), 0.4205, 1e-4);
  EXPECT_NEAR(std::abs(d.closed_loop_poles[2].imag()), 0.4819, 1e-4);
}

// A(αz⁻¹) = A F + B G holds coefficient by coefficient for random models of several orders.
TEST(PoleShiftDesign, DiophantineIdentity) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int na = 1; na <= 6; ++na)
    for (int nb = 1; nb <= 6; ++nb) {
      std::vector<double> a(na), b(nb);
      for (auto& x : a) x = u(rng);
      for (auto& x : b) x = u(rng);
      const double alpha = u(rng);
      const auto d = design_pole_shift(a, b, alpha);
      ASSERT_EQ(static_cast<int>(d.F.size()), nb);
      ASSERT_EQ(static_cast<int>(d.G.size()), na);
      std::vector<double> A{1.0}, B{0.0};
      A.insert(A.end(), a.begin(), a.end());
      B.insert(B.end(), b.begin(), b.end());
      std::vector<double> T(na + nb + 1, 0.0);
      for (size_t i = 0; i < A.size(); ++i)
        for (size_t j = 0; j < d.F.size(); ++j) T[i + j] += A[i] * d.F[j];
      for (size_t i = 0; i < B.size(); ++i)
        for (size_t j = 0; j < d.G.size(); ++j) T[i + j] += B[i] * d.G[j];
      for (int k = 0; k <= na + nb; ++k) {
        const double want = k <= na ? A[k] * std::pow(alpha, k) : 0.0;
        EXPECT_NEAR(T[k], want, 1e-9) << "na " << na << " nb " << nb << " k " << k;
      }
    }
}

TEST(PoleShiftDesign, SingularModelThrows) {
  const std::vector<double> a = {-0.5}, b0 = {0.0};
  EXPECT_THROW(design_pole_shift(a, b0, 0.5), std::invalid_argument);
  // Common root: A = 1 − 0.5z⁻¹, B = z⁻¹(1 − 0.5z⁻¹).
  const std::vector<double> a2 = {-0.5}, b2 = {1.0, -0.5};
  EXPECT_THROW(design_pole_shift(a2, b2, 0.5), std::invalid_argument);
  EXPECT_THROW(design_pole_shift({}, kB, 0.5), std::invalid_argument);
}

TEST(PoleShiftDesign, ReportJsonAndText) {
  const std::string j = design_report_json(kA, kB, kAlpha);
  for (const char* key : {"\"F\": [1, 0.64", "\"G\": [-3.6", "\"open_loop_poles\": [[", "\"closed_loop_poles\": [["})
    EXPECT_NE(j.find(key), std::string::npos) << key << "\n" << j;
  EXPECT_EQ(j.front(), '{');
  EXPECT_EQ(j.substr(j.size() - 2), "}\n");
  const std::string t = design_report_text(kA, kB, kAlpha);
  EXPECT_NE(t.find("F(z^-1) = 1 + 0.64"), std::string::npos) << t;
  EXPECT_NE(t.find("closed-loop poles"), std::string::npos) << t;
}
