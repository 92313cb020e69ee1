#include "grid/phasor_bus.hpp"

#include <cmath>

namespace tcsim::grid {

void PhasorBus::declare(engine::Layout& l) {
  var_[0] = l.add(bus_vr(id()), engine::VarType::Algebraic);
  var_[1] = l.add(bus_vi(id()), engine::VarType::Algebraic);
}

void PhasorBus::initialise(double /*t0*/, double* y, double*) {
  y[var_[0]] = v0_.real();
  y[var_[1]] = v0_.imag();
}

void PhasorBus::signal_names(std::vector<std::string>& names) const {
  names.push_back(name() + ".v_pu");
  names.push_back(name() + ".angle_deg");
}

void PhasorBus::picked_signals(double, const double* y, const double*, const char* picked, double* out) const {
  const double vr = y[var_[0]], vi = y[var_[1]];
  if (engine::signal_picked(picked, 0)) out[0] = std::hypot(vr, vi);
  if (engine::signal_picked(picked, 1)) out[1] = std::atan2(vi, vr) * 180.0 / M_PI;
}

}  // namespace tcsim::grid
