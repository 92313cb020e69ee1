#include "control/poly.hpp"

#include <algorithm>
#include <cmath>
#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/Polynomials>

namespace tcsim::control {

Poly Poly::derivative() const {
  Poly d;
  d.deg = deg > 0 ? deg - 1 : 0;
  for (int i = 1; i <= deg; ++i) d.c[i - 1] = i * c[i];
  return d;
}

void Poly::trim(double rel_tol) {
  double m = 0;
  for (int i = 0; i <= deg; ++i) m = std::max(m, std::abs(c[i]));
  while (deg > 0 && std::abs(c[deg]) <= rel_tol * m) c[deg--] = 0;
}

Poly operator*(const Poly& p, const Poly& q) {
  Poly r;
  r.deg = std::min(p.deg + q.deg, kMaxPolyDeg);
  for (int i = 0; i <= p.deg; ++i)
    for (int j = 0; j <= q.deg && i + j <= kMaxPolyDeg; ++j) r.c[i + j] += p.c[i] * q.c[j];
  return r;
}

Poly operator+(const Poly& p, const Poly& q) {
  Poly r;
  r.deg = std::max(p.deg, q.deg);
  for (int i = 0; i <= r.deg; ++i) r.c[i] = (i <= p.deg ? p.c[i] : 0.0) + (i <= q.deg ? q.c[i] : 0.0);
  return r;
}

Poly operator*(double s, const Poly& p) {
  Poly r = p;
  for (int i = 0; i <= r.deg; ++i) r.c[i] *= s;
  return r;
}

namespace {

// Roots as eigenvalues of the companion matrix, in storage of fixed maximum size: no heap use, and
// one instantiation of the eigen-solver. (A fixed-size PolynomialSolver per degree took GCC tens
// of minutes to compile at -O2.)
using CompanionMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxFixedRootDeg, kMaxFixedRootDeg>;

int roots_companion(const Poly& p, std::complex<double>* out) {
  const int n = p.deg;
  CompanionMatrix C = CompanionMatrix::Zero(n, n);
  for (int i = 1; i < n; ++i) C(i, i - 1) = 1.0;
  for (int i = 0; i < n; ++i) C(i, n - 1) = -p.c[i] / p.c[n];
  Eigen::EigenSolver<CompanionMatrix> es(C, false);
  for (int i = 0; i < n; ++i) out[i] = es.eigenvalues()[i];
  return n;
}

}  // namespace

int poly_roots(const Poly& p_in, std::complex<double>* out) {
  Poly p = p_in;
  p.trim();
  if (p.deg == 0) return 0;
  if (p.deg <= kMaxFixedRootDeg)
    return roots_companion(p, out);
  // Degrees above the model orders (tests only): the dynamic solver, which allocates.
  Eigen::Map<const Eigen::VectorXd> coeffs(p.c.data(), p.deg + 1);
  Eigen::PolynomialSolver<double, Eigen::Dynamic> solver(coeffs);
  for (int i = 0; i < p.deg; ++i) out[i] = solver.roots()[i];
  return p.deg;
}

namespace {

// Per-sample λmax: eigenvalues of the monic companion matrix by real Schur only — what
// PolynomialSolver does, minus its eigenvectors, balancing and root polishing, which a stability
// bound does not need (≈ 3× faster for a cubic).
template <int D>
double max_abs_fixed(const Poly& p) {
  Eigen::Matrix<double, D, D> C = Eigen::Matrix<double, D, D>::Zero();
  for (int i = 1; i < D; ++i) C(i, i - 1) = 1.0;
  for (int i = 0; i < D; ++i) C(i, D - 1) = -p.c[i] / p.c[D];
  Eigen::EigenSolver<Eigen::Matrix<double, D, D>> es(C, /*computeEigenvectors=*/false);
  return es.eigenvalues().cwiseAbs().maxCoeff();
}

template <int... Ds>
double max_abs_dispatch(const Poly& p, std::integer_sequence<int, Ds...>) {
  double m = 0;
  ((p.deg == Ds + 1 ? (m = max_abs_fixed<Ds + 1>(p), true) : false) || ...);
  return m;
}

}  // namespace

namespace {
// Largest root magnitude of c0 + c1 x + x² (monic).
double quad_max_abs(double c0, double c1) {
  const double disc = c1 * c1 - 4 * c0;
  if (disc < 0) return std::sqrt(c0);  // complex pair: |x|² = c0
  const double s = std::sqrt(disc);
  return std::max(std::abs(-c1 + s), std::abs(-c1 - s)) * 0.5;
}
}  // namespace

double max_root_abs(const Poly& p_in) {
  Poly p = p_in;
  p.trim();
  if (p.deg == 0) return 0;
  if (p.deg == 1) return std::abs(p.c[0] / p.c[1]);
  if (p.deg == 2) return quad_max_abs(p.c[0] / p.c[2], p.c[1] / p.c[2]);
  if (p.deg == 3) {
    // The cubic's paper case: one real root r by isolation inside the Cauchy bound, then the
    // deflated quadratic in closed form — ~20× cheaper than a companion-matrix QR.
    Poly m = (1.0 / p.c[3]) * p;
    const double R = 1 + std::max({std::abs(m.c[0]), std::abs(m.c[1]), std::abs(m.c[2])});
    double r[3];
    const int n = real_roots_in(m, -R, R, r);
    if (n > 0) {
      const double x = r[n - 1];
      // m = (x_ − x)(x_² + q1 x_ + q0): q1 = c2 + x, q0 = c1 + x q1.
      const double q1 = m.c[2] + x, q0 = m.c[1] + x * q1;
      return std::max(std::abs(x), quad_max_abs(q0, q1));
    }
  }
  if (p.deg <= kMaxFixedRootDeg)
    return max_abs_dispatch(p, std::make_integer_sequence<int, kMaxFixedRootDeg>{});
  std::array<std::complex<double>, kMaxPolyDeg> r;
  const int n = poly_roots(p, r.data());
  double m = 0;
  for (int i = 0; i < n; ++i) m = std::max(m, std::abs(r[i]));
  return m;
}

namespace {

// p is monotone on [a, b] with p(a), p(b) of opposite signs: bracketed Newton, bisection when a
// Newton step leaves the bracket.
double polish(const Poly& p, const Poly& dp, double a, double b, double fa) {
  double x = 0.5 * (a + b);
  for (int it = 0; it < 100; ++it) {
    const double f = p(x);
    if (f == 0) return x;
    if ((f < 0) == (fa < 0)) {
      a = x;
      fa = f;
    } else {
      b = x;
    }
    const double d = dp(x);
    double xn = d != 0 ? x - f / d : 0.5 * (a + b);
    if (!(xn > a && xn < b)) xn = 0.5 * (a + b);
    if (std::abs(xn - x) <= 4e-16 * (1 + std::abs(x)) || b - a <= 4e-16 * (1 + std::abs(x))) return xn;
    x = xn;
  }
  return x;
}

}  // namespace

int real_roots_in(const Poly& p_in, double lo, double hi, double* out) {
  Poly p = p_in;
  p.trim();
  if (p.deg == 0 || !(lo <= hi)) return 0;  // a nonzero constant has no roots; zero is ignored
  if (p.deg == 1) {
    const double r = -p.c[0] / p.c[1];
    if (r >= lo && r <= hi) {
      out[0] = r;
      return 1;
    }
    return 0;
  }
  const Poly dp = p.derivative();
  std::array<double, kMaxPolyDeg + 1> pts;
  pts[0] = lo;
  int np = 1 + real_roots_in(dp, lo, hi, pts.data() + 1);
  pts[np++] = hi;
  int n = 0;
  double fa = p(pts[0]);
  if (fa == 0) out[n++] = pts[0];
  for (int k = 0; k + 1 < np; ++k) {
    const double a = pts[k], b = pts[k + 1];
    const double fb = p(b);
    if (fb == 0) {
      if (n == 0 || out[n - 1] != b) out[n++] = b;
    } else if (fa != 0 && (fa < 0) != (fb < 0)) {
      out[n++] = polish(p, dp, a, b, fa);
    }
    fa = fb;
  }
  return n;
}

}  // namespace tcsim::control
