#include "tcsc/pll.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace tcsim::tcsc {

SrfPll::SrfPll(std::string id, const PllParams& p, double omega0,
               std::vector<std::string> current_vars)
    : Block(std::move(id)), p_(p), omega0_(omega0), current_vars_(std::move(current_vars)) {
  if (current_vars_.size() != 3)
    throw std::invalid_argument(fmt::format("pll '{}': needs three phase currents", this->id()));
  if (!(p.fn_hz > 0) || !(p.zeta > 0) || !(p.i_min_ka > 0))
    throw std::invalid_argument(
        fmt::format("pll '{}': fn_hz, zeta and i_min_ka must be positive", this->id()));
  const double wn = 2 * M_PI * p.fn_hz;
  kp_ = 2 * p.zeta * wn;
  ki_ = wn * wn;
}

void SrfPll::declare(engine::Layout& l) {
  declare_own(l, {{"phi", engine::VarType::Differential}});
  // x (rad/s) moves phi through the loop, whose time constant is 1 / omega_n: an error dx puts
  // about dx / omega_n on the phase, so x's absolute tolerance is omega_n times phi's. At phi's
  // (atol 1e-8: 1e-6 rad/s on x at 20 Hz) x's error test was a fifth of three-area A's in EMT.
  var_[X] = eq_[X] = l.add(name() + ".x", engine::VarType::Differential, 2 * M_PI * p_.fn_hz);
}

void SrfPll::connect(const engine::Layout& l) {
  for (int k = 0; k < 3; ++k) var_[IA + k] = l.require(current_vars_[k], name());
}

void SrfPll::initialise(double t0, double* y, double* yp) {
  const double ia = y[var_[IA]], ib = y[var_[IB]], ic = y[var_[IC]];
  const double i_alpha = (2.0 / 3.0) * (ia - 0.5 * (ib + ic)), i_beta = (ib - ic) / std::sqrt(3.0);
  y[var_[PHI]] = std::atan2(i_beta, i_alpha) - omega0_ * t0;  // theta = theta_i at t0: no error
  y[var_[X]] = 0.0;
  yp[var_[PHI]] = 0.0;
  yp[var_[X]] = 0.0;
}

void SrfPll::signal_names(std::vector<std::string>& names) const {
  names.push_back(name() + ".freq_hz");
  names.push_back(name() + ".phase_deg");
}

void SrfPll::signals(double, const double* y, const double* yp, double* out) const {
  out[0] = (omega0_ + yp[var_[PHI]]) / (2 * M_PI);
  out[1] = std::remainder(y[var_[PHI]], 2 * M_PI) * 180 / M_PI;
}

}  // namespace tcsim::tcsc
