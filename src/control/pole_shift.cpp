#include "control/pole_shift.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tcsim::control {

namespace {

double violation(double u, double lo, double hi) { return u < lo ? lo - u : (u > hi ? u - hi : 0.0); }

void insertion_sort(double* x, int n) {
  for (int i = 1; i < n; ++i)
    for (int j = i; j > 0 && x[j] < x[j - 1]; --j) std::swap(x[j], x[j - 1]);
}

void shift_in(double* h, int len, double x) {
  for (int i = len - 1; i > 0; --i) h[i] = h[i - 1];
  h[0] = x;
}

}  // namespace

int alpha_feasible_intervals(const AlphaProblem& p, double (*iv)[2]) {
  // Breakpoints: interval ends and every crossing of a u-limit; u is continuous, so feasibility
  // is constant between consecutive breakpoints and a midpoint test decides each piece.
  double bp[2 * kMaxPolyDeg + 2];
  int nb = 0;
  bp[nb++] = p.lo;
  Poly q = p.u;
  if (std::isfinite(p.u_min)) {
    q.c[0] = p.u.c[0] - p.u_min;
    nb += real_roots_in(q, p.lo, p.hi, bp + nb);
  }
  if (std::isfinite(p.u_max)) {
    q.c[0] = p.u.c[0] - p.u_max;
    nb += real_roots_in(q, p.lo, p.hi, bp + nb);
  }
  bp[nb++] = p.hi;
  insertion_sort(bp, nb);
  const double tol = 1e-12 * (1 + std::max(std::abs(p.u_min), std::abs(p.u_max)));
  int n = 0;
  for (int k = 0; k + 1 < nb; ++k) {
    const double x0 = bp[k], x1 = bp[k + 1];
    const double um = p.u(0.5 * (x0 + x1));
    if (um < p.u_min - tol || um > p.u_max + tol) continue;
    if (n > 0 && iv[n - 1][1] == x0) iv[n - 1][1] = x1;  // contiguous: merge
    else {
      iv[n][0] = x0;
      iv[n][1] = x1;
      ++n;
    }
  }
  return n;
}

AlphaResult alpha_exact(const AlphaProblem& p) {
  double iv[kMaxPolyDeg + 2][2];
  const int n = alpha_feasible_intervals(p, iv);
  AlphaResult r;
  if (n == 0) {
    // No α meets the u-limits: take the one whose u(α) is nearest to them (ends or extrema of u).
    double cand[kMaxPolyDeg + 2];
    int nc = 0;
    cand[nc++] = p.lo;
    cand[nc++] = p.hi;
    nc += real_roots_in(p.u.derivative(), p.lo, p.hi, cand + nc);
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < nc; ++i) {
      const double v = violation(p.u(cand[i]), p.u_min, p.u_max);
      if (v < best) {
        best = v;
        r.alpha = cand[i];
      }
    }
    r.J = p.J(r.alpha);
    r.feasible = false;
    return r;
  }
  double crit[kMaxPolyDeg + 1];
  const int ncrit = real_roots_in(p.J.derivative(), p.lo, p.hi, crit);
  r.J = std::numeric_limits<double>::infinity();
  auto consider = [&](double a) {
    const double j = p.J(a);
    if (j < r.J) {
      r.J = j;
      r.alpha = a;
    }
  };
  for (int k = 0, c = 0; k < n; ++k) {
    consider(iv[k][0]);
    consider(iv[k][1]);
    while (c < ncrit && crit[c] < iv[k][0]) ++c;
    for (int i = c; i < ncrit && crit[i] <= iv[k][1]; ++i) consider(crit[i]);
  }
  return r;
}

AlphaResult alpha_nelder_mead(const AlphaProblem& p, double start, double step, int max_iter, double tol) {
  // 1-D simplex (two vertices). Constraints by penalty: the box by clamping plus the squared
  // distance outside it, the u-limits by the squared violation, both weighted far above J.
  const double W = 1e6 * (1.0 + std::abs(p.J(std::clamp(start, p.lo, p.hi))));
  auto f = [&](double a) {
    const double ac = std::clamp(a, p.lo, p.hi);
    const double v = violation(p.u(ac), p.u_min, p.u_max);
    return p.J(ac) + W * ((a - ac) * (a - ac) + v * v);
  };
  double x0 = std::clamp(start, p.lo, p.hi);
  double x1 = x0 + step <= p.hi ? x0 + step : x0 - step;
  double f0 = f(x0), f1 = f(x1);
  AlphaResult r;
  r.converged = false;
  int it = 0;
  for (; it < max_iter; ++it) {
    if (f1 < f0) {
      std::swap(x0, x1);
      std::swap(f0, f1);
    }
    if (std::abs(x1 - x0) < tol) {
      r.converged = true;
      break;
    }
    const double xr = 2 * x0 - x1, fr = f(xr);  // reflection of the worst through the best
    if (fr < f0) {
      const double xe = 3 * x0 - 2 * x1, fe = f(xe);  // expansion
      if (fe < fr) x1 = xe, f1 = fe;
      else x1 = xr, f1 = fr;
    } else {
      // Contraction (outside if the reflection beat the worst, else inside); in 1-D a failed
      // contraction's shrink toward the best is the inside contraction itself.
      const double xc = fr < f1 ? x0 + 0.5 * (xr - x0) : x0 + 0.5 * (x1 - x0);
      const double fc = f(xc);
      if (fc < std::min(fr, f1)) x1 = xc, f1 = fc;
      else x1 = x0 + 0.5 * (x1 - x0), f1 = f(x1);
    }
  }
  if (f1 < f0) x0 = x1;
  r.alpha = std::clamp(x0, p.lo, p.hi);
  r.J = p.J(r.alpha);
  r.iterations = it;
  r.feasible = violation(p.u(r.alpha), p.u_min, p.u_max) <= 1e-12 * (1 + std::abs(p.u_max));
  return r;
}

PoleShiftController::PoleShiftController(const PoleShiftConfig& cfg)
    : cfg_(cfg), exact_(cfg.alpha_search == "exact"), rls_(cfg.rls), prbs_(static_cast<std::uint64_t>(cfg.seed)) {
  if (cfg.alpha_search != "exact" && cfg.alpha_search != "nelder_mead")
    throw std::invalid_argument("pole_shift: alpha_search must be 'exact' or 'nelder_mead'");
  if (cfg.reference_mode == "none") ref_mode_ = 0;
  else if (cfg.reference_mode == "servo") ref_mode_ = 1;
  else if (cfg.reference_mode == "error") ref_mode_ = 2;
  else throw std::invalid_argument("pole_shift: reference_mode must be 'servo', 'error' or 'none'");
  if (cfg.rls.nd != 1)
    throw std::invalid_argument("pole_shift: needs nd = 1 (eq. 17 is a one-step-ahead predictor)");
  if (cfg.rls.na > PoleShiftSolver::kMaxA || cfg.rls.nb > PoleShiftSolver::kMaxB)
    throw std::invalid_argument("pole_shift: na, nb <= 6");
  if (!(cfg.u_min < cfg.u_max)) throw std::invalid_argument("pole_shift: need u_min < u_max");
  if (!(cfg.alpha_min <= cfg.alpha_max)) throw std::invalid_argument("pole_shift: need alpha_min <= alpha_max");
  if (!(cfg.Ts_s > 0)) throw std::invalid_argument("pole_shift: Ts_s must be > 0");
  reset();
}

void PoleShiftController::reset() {
  rls_.reset();
  prbs_.reset(static_cast<std::uint64_t>(cfg_.seed));
  st_ = {};
  alpha_prev_ = std::clamp(cfg_.alpha_ss, cfg_.alpha_min, cfg_.alpha_max);
  std::fill(std::begin(yc_), std::end(yc_), 0.0);
  std::fill(std::begin(uc_), std::end(uc_), 0.0);
  std::fill(std::begin(rc_), std::end(rc_), 0.0);
  yr_next_prev_ = 0;
  k_ = 0;
}

double PoleShiftController::step(double y, double y_ref_next) {
  rls_.update(y);
  shift_in(yc_, kH, y);
  shift_in(rc_, kH, yr_next_prev_);  // y_r(t) is what the previous sample was told for t
  yr_next_prev_ = y_ref_next;
  const int na = rls_.na(), nb = rls_.nb(), nc = rls_.nc();
  const double* th = rls_.theta().data();
  const double* a = th;
  const double* b = th + na;
  const double* c = th + na + nb;

  // Eq. 17 without the b1 u(t) term: p0 = Σ_{j≥2} b_j u(t+1−j) − Σ a_i y(t+1−i) [+ Σ c_k ε(t+1−k)].
  double p0 = 0;
  for (int j = 2; j <= nb; ++j) p0 += b[j - 1] * uc_[j - 2];
  for (int i = 1; i <= na; ++i) p0 -= a[i - 1] * yc_[i - 1];
  if (cfg_.predict_noise_terms)
    for (int k = 1; k <= nc; ++k) p0 += c[k - 1] * rls_.residual(k - 1);

  // Output limits of this sample (the optional rate limit narrows them around u(t−1)).
  double ulo = cfg_.u_min, uhi = cfg_.u_max;
  if (cfg_.du_max_per_s > 0) {
    const double du = cfg_.du_max_per_s * cfg_.Ts_s;
    ulo = std::max(ulo, uc_[0] - du);
    uhi = std::min(uhi, uc_[0] + du);
  }

  const bool warm = static_cast<double>(k_++) * cfg_.Ts_s < cfg_.warmup_s - 1e-9;
  st_.designed = !warm && solver_.set_model(a, na, b, nb, cfg_.rcond_min);
  st_.u_alpha = 0;
  if (st_.designed) {
    st_.lambda_max = max_root_abs(a_pole_poly(a, na));
    const double r = st_.lambda_max > 0 ? (1 - cfg_.stability_margin) / st_.lambda_max
                                        : std::numeric_limits<double>::infinity();
    double lo = std::max(cfg_.alpha_min, -r), hi = std::min(cfg_.alpha_max, r);
    if (lo > hi) lo = hi = (cfg_.alpha_min > r ? r : -r);  // nearest stable value
    PoleShiftSolver::WVec X(solver_.size());
    const int nf = solver_.nf();
    for (int j = 0; j < nf; ++j) X[j] = -uc_[j];
    for (int j = 0; j < na; ++j) X[nf + j] = -(ref_mode_ == 2 ? yc_[j] - rc_[j] : yc_[j]);
    prob_.u = solver_.control_poly(X);
    double b_dc = 0;
    for (int j = 0; j < nb; ++j) b_dc += b[j];
    if (ref_mode_ == 1 && std::abs(b_dc) > 1e-6) {
      // T(α) y_r(t+1) with T(α) = A(α)/B(1) = (1 + Σ a_k α^k)/B(1).
      const double s = y_ref_next / b_dc;
      prob_.u.c[0] += s;
      for (int k = 1; k <= na; ++k) prob_.u.c[k] += s * a[k - 1];
    }
    Poly e = b[0] * prob_.u;  // ŷ(t+1) − y_r(t+1)
    e.c[0] += p0 - y_ref_next;
    Poly reg;  // μ (α − αss)²
    reg.deg = 2;
    reg.c[0] = cfg_.mu * cfg_.alpha_ss * cfg_.alpha_ss;
    reg.c[1] = -2 * cfg_.mu * cfg_.alpha_ss;
    reg.c[2] = cfg_.mu;
    prob_.J = e * e + reg;
    prob_.lo = lo;
    prob_.hi = hi;
    prob_.u_min = ulo;
    prob_.u_max = uhi;
    const AlphaResult res = exact_ ? alpha_exact(prob_)
                                   : alpha_nelder_mead(prob_, alpha_prev_, cfg_.nm_step,
                                                       static_cast<int>(cfg_.nm_max_iter), cfg_.nm_tol);
    st_.alpha = res.alpha;
    st_.alpha_lo = lo;
    st_.alpha_hi = hi;
    st_.J = res.J;
    st_.feasible = res.feasible;
    st_.nm_iterations = res.iterations;
    st_.nm_converged = res.converged;
    st_.u_alpha = prob_.u(res.alpha);
    alpha_prev_ = res.alpha;
  }
  const double d = cfg_.dither > 0 ? cfg_.dither * prbs_.next() : 0.0;
  st_.u = std::clamp(st_.u_alpha + d, ulo, uhi);
  st_.y_hat = p0 + b[0] * st_.u;
  rls_.push_input(st_.u);
  shift_in(uc_, kH, st_.u);
  return st_.u;
}

}  // namespace tcsim::control
