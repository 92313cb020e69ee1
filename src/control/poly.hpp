// Small fixed-capacity polynomials (ascending coefficients, c[0] + c[1] x + ...) and their roots,
// for the per-sample pole-shift path: nothing here touches the heap.
#pragma once

#include <array>
#include <complex>
#include <utility>

namespace tcsim::control {

inline constexpr int kMaxPolyDeg = 12;  // J(α) has degree 2·na ≤ 12 for na ≤ 6
inline constexpr int kMaxFixedRootDeg = 6;  // poly_roots is allocation-free up to this degree

struct Poly {
  std::array<double, kMaxPolyDeg + 1> c{};
  int deg = 0;

  double operator()(double x) const {  // Horner
    double r = c[deg];
    for (int i = deg - 1; i >= 0; --i) r = r * x + c[i];
    return r;
  }
  Poly derivative() const;
  // Drops leading coefficients below rel_tol · max|c| (keeps degree ≥ 0).
  void trim(double rel_tol = 1e-13);
};

Poly operator*(const Poly& p, const Poly& q);  // deg(p) + deg(q) ≤ kMaxPolyDeg
Poly operator+(const Poly& p, const Poly& q);
Poly operator*(double s, const Poly& p);

// All complex roots of c[0] + ... + c[deg] x^deg via Eigen's PolynomialSolver (companion-matrix
// QR), dispatched to the fixed-degree solver so no allocation happens up to degree
// kMaxFixedRootDeg (model orders); higher degrees use the dynamic solver. Leading coefficients that
// are negligible are trimmed first; returns the number of roots written (the trimmed degree).
int poly_roots(const Poly& p, std::complex<double>* out);

// Largest root magnitude (0 for a constant polynomial).
double max_root_abs(const Poly& p);

// Real roots of p in [lo, hi], ascending, found by isolating them between the critical points
// (roots of p', recursively) and polishing each bracketed sign change by safeguarded Newton.
// Faster than the companion QR for the α search and it never returns a root outside [lo, hi].
// Roots of even multiplicity (tangencies) are not reported. Returns the count (≤ deg).
int real_roots_in(const Poly& p, double lo, double hi, double* out);

}  // namespace tcsim::control
