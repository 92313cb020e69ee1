#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "control/poly.hpp"

using namespace tcsim::control;

namespace {
Poly from_roots(const std::vector<double>& r) {
  Poly p;
  p.c[0] = 1;
  for (double x : r) {
    Poly f;
    f.deg = 1;
    f.c[0] = -x;
    f.c[1] = 1;
    p = p * f;
  }
  return p;
}
}  // namespace

TEST(Poly, EigenRootsOfKnownPolynomials) {
  const Poly p = from_roots({-0.8, 0.25, 2.0});
  std::complex<double> r[kMaxPolyDeg];
  ASSERT_EQ(poly_roots(p, r), 3);
  std::vector<double> re;
  for (int i = 0; i < 3; ++i) {
    re.push_back(r[i].real());
    EXPECT_NEAR(r[i].imag(), 0, 1e-12);
  }
  std::sort(re.begin(), re.end());
  EXPECT_NEAR(re[0], -0.8, 1e-12);
  EXPECT_NEAR(re[1], 0.25, 1e-12);
  EXPECT_NEAR(re[2], 2.0, 1e-12);
  EXPECT_NEAR(max_root_abs(p), 2.0, 1e-12);
  Poly leading_zero = p;
  leading_zero.deg = 5;  // c[4] = c[5] = 0 are trimmed
  EXPECT_EQ(poly_roots(leading_zero, r), 3);
}

// The interval root isolator agrees with the companion-matrix roots on random polynomials.
TEST(Poly, RealRootsInIntervalMatchEigen) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 2000; ++trial) {
    Poly p;
    p.deg = 1 + trial % kMaxPolyDeg;
    for (int i = 0; i <= p.deg; ++i) p.c[i] = u(rng);
    const double lo = -1.2, hi = 1.1;
    double mine[kMaxPolyDeg];
    const int n = real_roots_in(p, lo, hi, mine);
    std::complex<double> r[kMaxPolyDeg];
    const int m = poly_roots(p, r);
    std::vector<double> ref;
    for (int i = 0; i < m; ++i)
      if (std::abs(r[i].imag()) < 1e-7 && r[i].real() >= lo && r[i].real() <= hi) ref.push_back(r[i].real());
    std::sort(ref.begin(), ref.end());
    // Near-double roots can legitimately differ in count; skip those rare cases.
    bool close_pair = false;
    for (size_t i = 1; i < ref.size(); ++i) close_pair |= ref[i] - ref[i - 1] < 1e-4;
    if (close_pair) continue;
    ASSERT_EQ(n, static_cast<int>(ref.size())) << "trial " << trial;
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(mine[i], ref[i], 1e-8) << "trial " << trial;
      if (i) {
        EXPECT_LT(mine[i - 1], mine[i]);
      }
    }
  }
}

TEST(Poly, MaxRootAbsMatchesPolynomialSolver) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int trial = 0; trial < 600; ++trial) {
    Poly p;
    p.deg = 1 + trial % 6;
    for (int i = 0; i <= p.deg; ++i) p.c[i] = u(rng);
    p.c[p.deg] = 1.0;
    std::complex<double> r[kMaxPolyDeg];
    const int n = poly_roots(p, r);
    double m = 0;
    for (int i = 0; i < n; ++i) m = std::max(m, std::abs(r[i]));
    EXPECT_NEAR(max_root_abs(p), m, 1e-9 * (1 + m)) << "trial " << trial;
  }
}
