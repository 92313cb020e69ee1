#include "grid/emt_bus.hpp"

#include <cmath>

namespace tcsim::grid {

EmtBus::EmtBus(std::string id, std::complex<double> v0, double omega_b, bool capacitive,
               double g_stray_pu)
    : EmtLinear(std::move(id)),
      v0_(v0),
      omega_(omega_b),
      capacitive_(capacitive),
      g_stray_(capacitive ? 0.0 : g_stray_pu) {}

void EmtBus::declare(engine::Layout& l) {
  // A stray node's voltage is its current imbalance over g_stray (v = sum i / g): an error δi in
  // the currents is δi / g in v. With the currents' absolute tolerance on v, IDA's error test on
  // these algebraic voltages demands currents 1/g times finer than their own tolerance and
  // rejects nearly every step (Kundur, rtol 1e-6: 54 000 steps per cycle, each with an
  // error-test failure). Their tolerance is the currents' over g with a factor of 10 in hand
  // (0.1 / g: ~2 200 steps per cycle; 1 / g: ~1 900, 0.01 / g: rejects every step again).
  v_ = capacitive_ ? declare_phases(l, "v", engine::VarType::Differential)
                   : declare_phases(l, "v", engine::VarType::Algebraic, 0.1 / g_stray_);
}

void EmtBus::connect(const engine::Layout&) {
  for (int p = 0; p < 3; ++p)
    if (g_stray_ > 0) add(v_[p], v_[p], g_stray_);
}

void EmtBus::initialise(double t0, double* y, double* yp) {
  for (int p = 0; p < 3; ++p) {
    y[v_[p]] = instantaneous(v0_, omega_, t0, p);
    yp[v_[p]] = instantaneous_dot(v0_, omega_, t0, p);
  }
}

void EmtBus::signal_names(std::vector<std::string>& names) const {
  for (int p = 0; p < 3; ++p) names.push_back(name() + ".v" + kPhaseNames[p] + "_pu");
  names.push_back(name() + ".v_pu");
}

void EmtBus::picked_signals(double, const double* y, const double*, const char* picked, double* out) const {
  for (int p = 0; p < 3; ++p) out[p] = y[v_[p]];
  if (!engine::signal_picked(picked, 3)) return;
  // Space-vector magnitude |v_alpha + j v_beta| (amplitude-invariant Clarke, as the terminal
  // voltage meter): the phasor |V| for balanced fundamental waveforms, with a 2f ripple of the
  // negative-sequence amplitude under unbalance.
  const double a = (2.0 / 3.0) * (out[0] - 0.5 * (out[1] + out[2]));
  const double b = (out[1] - out[2]) / std::sqrt(3.0);
  out[3] = std::hypot(a, b);
}

}  // namespace tcsim::grid
