// Pole-shift design (paper eq. 9–12): for the identified A, B and a pole-shift factor α, solve
//   A(α z⁻¹) = A(z⁻¹) F(z⁻¹) + B(z⁻¹) G(z⁻¹),   F = 1 + f1 z⁻¹ + … (nf = nb − 1),
//                                               G = g0 + g1 z⁻¹ + … (ng = na − 1),
// with B = b1 z⁻¹ + … + b_nb z⁻ⁿᵇ (docs/design.md §6), as M w = L(α), w = [f1..f_nf, g0..g_ng],
// L(α)_k = a_k (α^k − 1) for k ≤ na, 0 beyond (eq. 12). The control law is u = −(G/F) y (eq. 9).
// The roots of A(αz⁻¹) are α times those of A, so |α| < 1/λmax keeps the loop stable.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <complex>
#include <span>
#include <string>
#include <vector>

#include "control/poly.hpp"

namespace tcsim::control {

// Allocation-free solver used every sample: factor M once per model, then solve for any α.
class PoleShiftSolver {
 public:
  static constexpr int kMaxA = 6, kMaxB = 6, kMaxW = kMaxA + kMaxB - 1;
  using WVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxW, 1>;
  using MMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxW, kMaxW>;

  // Builds M from a (a1..a_na) and b (b1..b_nb) and factors it. Returns false when M is
  // numerically singular (smallest/largest LU pivot ≤ rcond_min: A and B share a root or
  // B ≈ 0); solves are then meaningless.
  bool set_model(const double* a, int na, const double* b, int nb, double rcond_min = 1e-10);
  void L(double alpha, WVec& out) const;           // eq. 12 right-hand side
  void solve(double alpha, WVec& w) const;         // w(α) = M⁻¹ L(α)
  // u(α) = Xᵀ M⁻¹ L(α) as a polynomial in α (degree na): with h = M⁻ᵀ X,
  // u(α) = Σ_k a_k h_k (α^k − 1). One transposed solve per sample instead of one per α.
  Poly control_poly(const WVec& X) const;

  int na() const { return na_; }
  int nb() const { return nb_; }
  int nf() const { return nb_ - 1; }
  int ng() const { return na_ - 1; }
  int size() const { return na_ + nb_ - 1; }
  double rcond() const { return rcond_; }  // pivot ratio of the last set_model
  const MMat& M() const { return M_; }
  double a(int i) const { return a_[i - 1]; }

 private:
  int na_ = 0, nb_ = 0;
  double a_[kMaxA] = {};
  double rcond_ = 0;
  MMat M_;
  Eigen::PartialPivLU<MMat> lu_;
};

// A(z⁻¹) as the z-polynomial z^na + a1 z^(na−1) + … + a_na (ascending coefficients), whose roots
// are the poles; with alpha ≠ 1 the coefficients become a_k α^k (A(αz⁻¹)).
Poly a_pole_poly(const double* a, int na, double alpha = 1.0);

// Convenience result for reports and tests (allocates; not for the per-sample path).
struct PoleShiftDesign {
  std::vector<double> F;  // [1, f1, .., f_nf]
  std::vector<double> G;  // [g0, .., g_ng]
  std::vector<std::complex<double>> open_loop_poles;    // roots of A, sorted
  std::vector<std::complex<double>> closed_loop_poles;  // roots of A(αz⁻¹), sorted (= α × open)
  double rcond = 0;
};

// Throws std::invalid_argument for empty/oversized a, b or a singular M.
PoleShiftDesign design_pole_shift(std::span<const double> a, std::span<const double> b, double alpha);

// `tcsim poleshift --a .. --b .. --alpha A [--json]`: keys a, b, alpha, F, G, open_loop_poles,
// closed_loop_poles (lists of [re, im]), lambda_max_open, lambda_max_closed.
std::string design_report_json(std::span<const double> a, std::span<const double> b, double alpha);
std::string design_report_text(std::span<const double> a, std::span<const double> b, double alpha);

}  // namespace tcsim::control
