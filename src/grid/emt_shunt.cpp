#include "grid/emt_shunt.hpp"

namespace tcsim::grid {

EmtShunt::EmtShunt(std::string id, std::string bus, std::complex<double> y_pu, bool delta,
                   double omega_b, double s_base_mva)
    : EmtLinear(std::move(id)),
      bus_(std::move(bus)),
      y_(y_pu),
      delta_(delta),
      omega_(omega_b),
      s_base_(s_base_mva) {}

Mat3 EmtShunt::incidence() const {
  Mat3 m = Mat3::Identity();
  if (delta_)
    for (int k = 0; k < 3; ++k) m(k, (k + 1) % 3) = -1.0;
  return m;
}

void EmtShunt::declare(engine::Layout& l) {
  if (inductive()) il_ = declare_phases(l, "iL", engine::VarType::Differential);
}

void EmtShunt::connect(const engine::Layout& l) {
  v_ = require_bus(l, bus_);
  terms_.clear();
  const Mat3 a = incidence(), zero = Mat3::Zero(), one = Mat3::Identity();
  const double s = element_scale(), g = s * y_.real(), b = s * y_.imag();
  // Element currents j = g u + ... with u = A v leave the nodes as Aᵀ j.
  const Mat3 ata = a.transpose() * a;
  if (g != 0.0 || b > 0) add3(v_, v_, g * ata, (b > 0 ? b / omega_ : 0.0) * ata);
  if (inductive()) {
    add3(il_, il_, zero, one / (omega_ * -b));
    add3(il_, v_, -a, zero);
    add3(v_, il_, a.transpose(), zero);
  }
}

void EmtShunt::initialise(double t0, double* y, double* yp) {
  if (!inductive()) return;
  // Element voltage phasor u = (1 - e^{-j120°}) V for a delta pair, V for wye; i_L = -j |b| u.
  const std::complex<double> u = delta_ ? v0_ * (1.0 - std::polar(1.0, phase_shift(1))) : v0_;
  const std::complex<double> il = std::complex<double>(0.0, element_scale() * y_.imag()) * u;
  for (int p = 0; p < 3; ++p) {
    y[il_[p]] = instantaneous(il, omega_, t0, p);
    yp[il_[p]] = instantaneous_dot(il, omega_, t0, p);
  }
}

double EmtShunt::phase_current(int p, const double* y, const double* yp) const {
  // Current drawn from the node by phase p: the row p of the terms above.
  const Mat3 a = incidence(), ata = a.transpose() * a;
  const double s = element_scale(), g = s * y_.real(), b = s * y_.imag();
  double i = 0;
  for (int j = 0; j < 3; ++j)
    i += g * ata(p, j) * y[v_[j]] + (b > 0 ? b / omega_ : 0.0) * ata(p, j) * yp[v_[j]];
  if (inductive())
    for (int k = 0; k < 3; ++k) i += a(k, p) * y[il_[k]];
  return i;
}

void EmtShunt::signal_names(std::vector<std::string>& names) const {
  for (int p = 0; p < 3; ++p) names.push_back(name() + ".i" + kPhaseNames[p] + "_pu");
  names.push_back(name() + ".p_mw");
}

void EmtShunt::signals(double, const double* y, const double* yp, double* out) const {
  double pw = 0;
  for (int p = 0; p < 3; ++p) {
    out[p] = phase_current(p, y, yp);
    pw += y[v_[p]] * out[p];
  }
  out[3] = 2.0 / 3.0 * s_base_ * pw;
}

}  // namespace tcsim::grid
