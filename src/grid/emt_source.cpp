#include "grid/emt_source.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace tcsim::grid {

EmtSource::EmtSource(std::string id, std::string bus, std::complex<double> e_pu,
                     std::complex<double> z_pu, double omega_b, double s_base_mva)
    : EmtLinear(std::move(id)),
      bus_(std::move(bus)),
      e_(e_pu),
      z_(z_pu),
      omega_(omega_b),
      s_base_(s_base_mva),
      v0_(e_pu) {
  if (!(z_.imag() > 0) || z_.real() < 0)
    throw std::invalid_argument(
        fmt::format("source '{}': needs a positive series reactance and R >= 0, got {} + j{}",
                    this->id(), z_.real(), z_.imag()));
}

void EmtSource::declare(engine::Layout& l) {
  i_ = declare_phases(l, "i", engine::VarType::Differential);
}

void EmtSource::connect(const engine::Layout& l) {
  v_ = require_bus(l, bus_);
  terms_.clear();
  for (int p = 0; p < 3; ++p) {
    add(i_[p], i_[p], z_.real(), z_.imag() / omega_);
    add(i_[p], v_[p], 1.0);
    add(v_[p], i_[p], -1.0);
  }
}

void EmtSource::forcing(double t, double* F) const {
  for (int p = 0; p < 3; ++p) F[i_[p]] -= instantaneous(e_, omega_, t, p);
}

void EmtSource::initialise(double t0, double* y, double* yp) {
  const auto i = (e_ - v0_) / z_;
  for (int p = 0; p < 3; ++p) {
    y[i_[p]] = instantaneous(i, omega_, t0, p);
    yp[i_[p]] = instantaneous_dot(i, omega_, t0, p);
  }
}

void EmtSource::signal_names(std::vector<std::string>& names) const {
  for (int p = 0; p < 3; ++p) names.push_back(name() + ".i" + kPhaseNames[p] + "_pu");
  names.push_back(name() + ".p_mw");
}

void EmtSource::signals(double, const double* y, const double*, double* out) const {
  double pw = 0;
  for (int p = 0; p < 3; ++p) {
    out[p] = y[i_[p]];
    pw += y[v_[p]] * y[i_[p]];
  }
  out[3] = 2.0 / 3.0 * s_base_ * pw;
}

}  // namespace tcsim::grid
