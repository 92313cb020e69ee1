// Phasor-network bus: owns the real and imaginary parts of the positive-sequence voltage phasor
// (pu, system base, synchronously rotating frame at the nominal frequency). Its two residual
// rows are the bus's current balance, written by the devices connected to it:
//
//   sum over devices of the current each draws FROM the bus = 0     (real row: vr, imag row: vi)
//
// so a branch or load adds its current leaving the bus, a generator adds minus its injection.
#pragma once

#include <complex>
#include <string>

#include "engine/block.hpp"
#include "model/terminal.hpp"

namespace tcsim::grid {

// Variable names of bus `id` (model/terminal.hpp): the contract between the network and the
// devices on it.
using model::bus_vi;
using model::bus_vr;

class PhasorBus : public engine::Block<PhasorBus, 2, 0> {
 public:
  PhasorBus(std::string id, std::complex<double> v0) : Block(std::move(id)), v0_(v0) {}
  std::string kind() const override { return "bus"; }
  void declare(engine::Layout& l) override;
  void connect(const engine::Layout&) override {}
  void initialise(double t0, double* y, double* yp) override;
  template <class S>
  void eval(double, const S*, const S*, S*) const {}  // rows are filled by the devices
  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override {
    picked_signals(t, y, yp, nullptr, out);
  }
  void picked_signals(double t, const double* y, const double* yp, const char* picked, double* out) const override;
  int vr_index() const { return var_[0]; }

 private:
  std::complex<double> v0_;
};

}  // namespace tcsim::grid
