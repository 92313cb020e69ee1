#include "control/rls.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tcsim::control {

namespace {
void shift_in(double* h, int len, double x) {
  for (int i = len - 1; i > 0; --i) h[i] = h[i - 1];
  h[0] = x;
}
}  // namespace

ExtendedRls::ExtendedRls(const RlsConfig& cfg)
    : cfg_(cfg),
      na_(static_cast<int>(cfg.na)),
      nb_(static_cast<int>(cfg.nb)),
      nc_(static_cast<int>(cfg.nc)),
      nd_(static_cast<int>(cfg.nd)),
      n_(na_ + nb_ + nc_) {
  if (na_ < 1 || nb_ < 1 || nc_ < 0 || nd_ < 1 || n_ > kMaxParams || na_ > kMaxLag ||
      nd_ + nb_ - 1 > kMaxLag || nc_ + 1 > kMaxLag)
    throw std::invalid_argument("rls: need na, nb >= 1, nc >= 0, nd >= 1, na + nb + nc <= 12");
  if (!cfg.theta0.empty() && static_cast<int>(cfg.theta0.size()) != n_)
    throw std::invalid_argument("rls: theta0 must have na + nb + nc entries");
  if (cfg.forgetting != "fixed" && cfg.forgetting != "variable")
    throw std::invalid_argument("rls: forgetting must be 'fixed' or 'variable'");
  if (!(cfg.lambda > 0 && cfg.lambda <= 1) || !(cfg.lambda_min > 0 && cfg.lambda_min <= cfg.lambda))
    throw std::invalid_argument("rls: need 0 < lambda_min <= lambda <= 1");
  variable_ = cfg.forgetting == "variable";
  theta0_ = Vec::Zero(n_);
  for (int i = 0; i < static_cast<int>(cfg.theta0.size()); ++i) theta0_[i] = cfg.theta0[i];
  psi_.resize(n_);
  Ppsi_.resize(n_);
  K_.resize(n_);
  P_.resize(n_, n_);
  reset();
}

void ExtendedRls::reset() {
  theta_ = theta0_;
  P_.setIdentity();
  P_ *= cfg_.p0;
  psi_.setZero();
  lambda_ = cfg_.lambda;
  beta_ = 1;
  eps_ = 0;
  std::fill(std::begin(y_hist_), std::end(y_hist_), 0.0);
  std::fill(std::begin(u_hist_), std::end(u_hist_), 0.0);
  std::fill(std::begin(e_hist_), std::end(e_hist_), 0.0);
}

double ExtendedRls::update(double y) {
  // Eq. 3: Ψ(t) from the past; u_hist_[k] = u(t−1−k), so u(t−nd−j) is u_hist_[nd−1+j].
  for (int i = 0; i < na_; ++i) psi_[i] = -y_hist_[i];
  for (int j = 0; j < nb_; ++j) psi_[na_ + j] = u_hist_[nd_ - 1 + j];
  for (int k = 0; k < nc_; ++k) psi_[na_ + nb_ + k] = e_hist_[k];
  const double eps = update_with(psi_, y);
  shift_in(y_hist_, kMaxLag, y);
  // Eq. 5 uses θ̂(t−1) (a priori); the a-posteriori option uses the just-updated θ̂(t).
  shift_in(e_hist_, kMaxLag, cfg_.posterior_residuals ? y - psi_.dot(theta_) : eps);
  return eps;
}

void ExtendedRls::push_input(double u) { shift_in(u_hist_, kMaxLag, u); }

double ExtendedRls::update_with(const Vec& psi, double y) {
  eps_ = y - psi.dot(theta_);
  Ppsi_.noalias() = P_ * psi;
  const double s = psi.dot(Ppsi_);  // ΨᵀPΨ ≥ 0 for P ≥ 0
  if (variable_) {
    // Fortescue: λ = 1 − (1 − ΨᵀK₁) ε²/Σ0 with K₁ = PΨ/(1 + ΨᵀPΨ), i.e. ε² / (Σ0 (1 + s)).
    lambda_ = std::clamp(1.0 - eps_ * eps_ / (cfg_.sigma0 * (1.0 + s)), cfg_.lambda_min, cfg_.lambda);
  } else {
    lambda_ = cfg_.lambda;
  }
  K_ = Ppsi_ / (lambda_ + s);  // eq. 6b
  const double n2 = K_.norm() * std::abs(eps_);
  const double n1 = std::max(theta_.norm(), cfg_.n1_floor);
  beta_ = (cfg_.constrained && n2 > cfg_.beta0 * n1) ? cfg_.beta0 * n1 / n2 : 1.0;  // eq. 8
  theta_.noalias() += (beta_ * eps_) * K_;  // eq. 7
  // Eq. 6c: P − β K (PΨ)ᵀ (P symmetric), then symmetrise to stop round-off drift. The sample
  // whose step β truncated is also only partly believed in P: without β here P collapses while
  // θ̂ is held back (start-up, faults), the gain dies with θ̂ still wrong and the ε-regressors
  // of the extended model then diverge. With β = 1 this is eq. 6c as printed.
  P_.noalias() -= beta_ * K_ * Ppsi_.transpose();
  P_ *= 1.0 / lambda_;
  for (int i = 0; i < n_; ++i)
    for (int j = i + 1; j < n_; ++j) P_(i, j) = P_(j, i) = 0.5 * (P_(i, j) + P_(j, i));
  const double tr = P_.trace();
  if (tr > cfg_.trace_max) P_ *= cfg_.trace_max / tr;
  else if (cfg_.trace_min > 0 && tr < cfg_.trace_min && tr > 0) P_ *= cfg_.trace_min / tr;
  return eps_;
}

}  // namespace tcsim::control
