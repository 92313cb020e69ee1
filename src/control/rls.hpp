// Constrained extended recursive least squares (paper eq. 2–8; typos fixed: docs/design.md §6):
//   A(z⁻¹) y(t) = B(z⁻¹) u(t) + C(z⁻¹) e(t),
//   A = 1 + a1 z⁻¹ + … + a_na z⁻ⁿᵃ,  B = z^-(nd-1) (b1 z⁻¹ + … + b_nb z⁻ⁿᵇ),  C = 1 + c1 z⁻¹ + …,
// i.e. b1 multiplies u(t − nd). With nd = 1 this is docs/design.md §6's B = b1 z⁻¹ + … (the paper's
// "B = 1 + …" is a typo). θ = [a1..a_na, b1..b_nb, c1..c_nc], Ψ(t) = [−y(t−1)..−y(t−na),
// u(t−nd)..u(t−nd−nb+1), ε(t−1)..ε(t−nc)] (eq. 3–4), e approximated by the residual ε (eq. 5).
//
// Per update (eq. 6–8):
//   ε = y − Ψᵀθ̂(t−1)                        a-priori error
//   K = PΨ / (λ + ΨᵀPΨ)                     eq. 6b, with '+' (the paper's '−' is a typo)
//   Δ = K ε,  N1 = max(‖θ̂(t−1)‖, n1_floor),  N2 = ‖Δ‖ (a-priori error, docs/design.md §6)
//   β = 1 if N2 ≤ β0 N1, else β0 N1 / N2     eq. 8, see below
//   θ̂(t) = θ̂(t−1) + β Δ                     eq. 7
//   P = (P − β K ΨᵀP) / λ                    eq. 6c (β = 1: as printed), symmetrised, bounded
// β also scales the covariance reduction: the paper says β(t) keeps θ̂ *and* P bounded, and a
// truncated θ̂ step with a full P update lets the gain die while θ̂ is still wrong.
// Eq. 8 as printed (β = β0/N2 when N2/N1 > β0) is discontinuous unless N1 = 1 and needs θ̂(t)
// before it exists. We use θ̂(t−1) in N1 and the continuous form β0·N1/N2, which caps the step
// at ‖Δθ‖ = β0·N1 ("no more than 10 % change per sample" for β0 = 0.10). With the default
// n1_floor = 1 it is exactly the printed law while ‖θ̂‖ ≤ 1, and the floor lets the estimate
// leave θ̂ = 0 at start-up.
//
// Forgetting: "fixed" λ(t) = lambda, or "variable" (Fortescue–Kershenbaum–Ydstie 1981, in its
// a-priori form): λ(t) = 1 − ε² / (Σ0 (1 + ΨᵀPΨ)), clamped to [lambda_min, lambda], with
// Σ0 = sigma0 (expected noise variance × asymptotic memory length). Information that the new
// sample brings is "forgotten" at the rate it arrives, so λ → 1 in steady state and drops on
// surprises.
// Covariance: P(0) = p0·I; after each update P is symmetrised and, if trace(P) > trace_max, scaled
// down to trace_max (no wind-up under forgetting with poor excitation); if trace(P) < trace_min
// (> 0), scaled up (stays alert). A trace bound rather than an eigenvalue floor: it costs O(n)
// instead of an eigendecomposition per sample.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>
#include "control/rls_config.hpp"

namespace tcsim::control {


class ExtendedRls {
 public:
  static constexpr int kMaxParams = 12;
  static constexpr int kMaxLag = 12;
  using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxParams, 1>;
  using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxParams, kMaxParams>;

  explicit ExtendedRls(const RlsConfig& cfg);  // throws std::invalid_argument on bad sizes
  void reset();  // θ̂ = θ0, P = p0 I, histories cleared

  // One sample: y(t) measured; Ψ(t) built from the stored y, u, ε history. Returns ε(t).
  double update(double y);
  // Records u(t), the input applied after update(y(t)); used from the next update on.
  void push_input(double u);
  // Low level: one eq. 6–8 step with an explicit regressor (no history bookkeeping).
  double update_with(const Vec& psi, double y);

  int n() const { return n_; }
  int na() const { return na_; }
  int nb() const { return nb_; }
  int nc() const { return nc_; }
  int nd() const { return nd_; }
  const Vec& theta() const { return theta_; }
  double a(int i) const { return theta_[i - 1]; }            // i = 1..na
  double b(int i) const { return theta_[na_ + i - 1]; }      // i = 1..nb
  double c(int i) const { return theta_[na_ + nb_ + i - 1]; }  // i = 1..nc
  const Mat& P() const { return P_; }
  const Vec& regressor() const { return psi_; }
  double lambda() const { return lambda_; }  // λ(t) of the last update
  double beta() const { return beta_; }      // β(t) of the last update
  double error() const { return eps_; }      // a-priori ε(t) of the last update
  double residual(int lag) const { return e_hist_[lag]; }  // ε(t−lag) after update at t (lag 0 = t)
  const RlsConfig& config() const { return cfg_; }

 private:
  RlsConfig cfg_;
  int na_, nb_, nc_, nd_, n_;
  bool variable_;
  Vec theta_, theta0_, psi_, Ppsi_, K_;
  Mat P_;
  double lambda_ = 1, beta_ = 1, eps_ = 0;
  // Newest first: y_hist_[0] = y(t−1) before update, u_hist_[0] = u(t−1), e_hist_[0] = ε(t−1).
  double y_hist_[kMaxLag] = {}, u_hist_[kMaxLag] = {}, e_hist_[kMaxLag] = {};
};

}  // namespace tcsim::control
