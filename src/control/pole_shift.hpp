// Adaptive pole-shift controller (paper §II-B), sampled with period Ts. Each sample:
//   1. constrained extended RLS update with y(t) (eq. 2–8, control/rls.hpp);
//   2. pole-shift design for the new a, b: factor M (eq. 12);
//   3. u(α) = Xᵀ M⁻¹ L(α) (eq. 14), X = [−u(t−1)..−u(t−nf), −y(t)..−y(t−ng)], a polynomial of
//      degree na in α, and ŷ(t+1) = Xᵀβ + b1 u(α) (eq. 17; plus Σ c_k ε(t+1−k) when
//      predict_noise_terms, the extended-LS one-step predictor);
//   4. α minimising J = (ŷ(t+1) − y_r(t+1))² + μ(α − αss)² (eq. 18), a polynomial of degree 2·na,
//      over |α| ≤ (1 − margin)/λmax (λmax = largest |root| of the identified A) ∩
//      [alpha_min, alpha_max], subject to u_min ≤ u(α) ≤ u_max:
//        "exact": feasible set = union of intervals bounded by the real roots of u(α) − u_min/max;
//                 candidates are its ends and the real roots of J′ inside; least J wins;
//        "nelder_mead": the paper's 1-D simplex, warm-started at the previous α, with a
//                 quadratic penalty for leaving the feasible set;
//      when no α satisfies the u-limits, the α whose u(α) is nearest to them is used;
//   5. u = u(α) + dither·PRBS, clipped to the output limits (and the optional rate limit).
// Reference. Eq. 9 is a regulator (u = −(G/F) y); y_r only enters J, which cannot move y off 0
// when y ≈ 0 (X ≈ 0 ⇒ u(α) ≈ 0 for every α). For tracking (the §II-C plant) reference_mode
//   "servo" (default): F u = −G y + T y_r(t+1) with T(α) = A(α)/B(1) — the standard two-degree-
//            of-freedom pole placement; closed loop y = B T / A(αz⁻¹) y_r has unit DC gain for
//            every α. T(α) = (1 + Σ a_k α^k)/B(1) is a polynomial of degree na, so u(α) and J keep
//            their degrees;
//   "error": u = −(G/F)(y − y_r), X built from the tracking error;
//   "none":  the paper's regulator as printed (all three coincide for y_r ≡ 0, the TCSC case).
// Everything is sized at construction; step() does no heap allocation.
#pragma once

#include <limits>
#include <string>

#include "control/pole_shift_design.hpp"
#include "control/poly.hpp"
#include "control/random.hpp"
#include "control/rls.hpp"
#include "control/pole_shift_config.hpp"

namespace tcsim::control {


// Eq. 18 on one sample, as polynomials in α.
struct AlphaProblem {
  Poly u;  // u(α)
  Poly J;  // J(α)
  double lo = -1, hi = 1;
  double u_min = -std::numeric_limits<double>::infinity();
  double u_max = std::numeric_limits<double>::infinity();
};

struct AlphaResult {
  double alpha = 0;
  double J = 0;
  bool feasible = true;  // u(α) within limits
  int iterations = 0;    // Nelder–Mead only
  bool converged = true;
};

AlphaResult alpha_exact(const AlphaProblem& p);
AlphaResult alpha_nelder_mead(const AlphaProblem& p, double start, double step, int max_iter, double tol);
// Feasible α set as up to kMaxPolyDeg + 1 disjoint intervals [lo_i, hi_i]; returns the count.
int alpha_feasible_intervals(const AlphaProblem& p, double (*iv)[2]);

struct PoleShiftState {
  bool designed = false;  // M was well conditioned and α was chosen
  double alpha = 0, alpha_lo = 0, alpha_hi = 0, lambda_max = 0;
  double u_alpha = 0;  // u(α) before dither and limits
  double u = 0;        // output
  double y_hat = 0;    // ŷ(t+1) for the output u
  double J = 0;
  bool feasible = true;
  int nm_iterations = 0;
  bool nm_converged = true;
};

class PoleShiftController {
 public:
  explicit PoleShiftController(const PoleShiftConfig& cfg);  // throws std::invalid_argument
  void reset();
  // One sample: y = y(t), y_ref_next = y_r(t+1). Returns u(t).
  double step(double y, double y_ref_next);

  const PoleShiftState& state() const { return st_; }
  const ExtendedRls& rls() const { return rls_; }
  const PoleShiftSolver& solver() const { return solver_; }
  const AlphaProblem& problem() const { return prob_; }  // of the last designed sample
  const PoleShiftConfig& config() const { return cfg_; }

 private:
  PoleShiftConfig cfg_;
  bool exact_;
  int ref_mode_;  // 0 none, 1 servo, 2 error
  ExtendedRls rls_;
  PoleShiftSolver solver_;
  Prbs prbs_;
  AlphaProblem prob_;
  PoleShiftState st_;
  double alpha_prev_;
  static constexpr int kH = PoleShiftSolver::kMaxW;
  double yc_[kH] = {}, uc_[kH] = {};  // y(t), y(t−1), ..; u(t−1), u(t−2), ..
  double rc_[kH] = {};                // y_r(t), y_r(t−1), .. (from earlier y_ref_next)
  double yr_next_prev_ = 0;
  long k_ = 0;  // samples since reset
};

}  // namespace tcsim::control
