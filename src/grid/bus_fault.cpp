#include "grid/bus_fault.hpp"

#include "grid/phasor_bus.hpp"

namespace tcsim::grid {

BusFault::BusFault(std::string id, std::string bus, const FaultEquivalent& eq, double t_on, double t_off)
    : Block(std::move(id)), bus_(std::move(bus)), equiv_(eq), y_(eq.y) {
  switching_.add(t_on, true);
  switching_.add(t_off, false);
}

void BusFault::connect(const engine::Layout& l) {
  var_[0] = l.require(bus_vr(bus_), name());
  var_[1] = l.require(bus_vi(bus_), name());
  eq_ = var_;
}

bool BusFault::on_time_event(double t, double*, double*) {
  const bool before = on_;
  switching_.apply_at(t, [&](bool on) { on_ = on; });
  return on_ != before;
}

void BusFault::signal_names(std::vector<std::string>& names) const {
  for (const char* q : {".ia_pu", ".ib_pu", ".ic_pu"}) names.push_back(name() + q);
}

void BusFault::signals(double, const double* y, const double*, double* out) const {
  const double i1 = on_ ? std::abs(y_ * std::complex<double>(y[var_[0]], y[var_[1]])) : 0.0;
  for (int p = 0; p < 3; ++p) out[p] = equiv_.gain[p] * i1;
}

}  // namespace tcsim::grid
