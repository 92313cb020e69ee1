// Three-phase EMT node: owns the instantaneous phase voltages bus.<id>.va, vb, vc (pu of the
// rated peak phase voltage, emt_linear.hpp); their rows are the node's KCL, filled by the devices
// connected to it. Signals: bus.<id>.va_pu, vb_pu, vc_pu and v_pu, the space-vector magnitude
// (the phasor |V| in a balanced steady state, so that one comparison reads both formulations).
//
// Index rule (docs/design.md §3): a node whose every device is inductive (a generator terminal
// between a source and a step-up transformer) would make its KCL a constraint on differential
// currents only, an index-2 DAE. Such a node (`capacitive` false) gets a stray conductance
// g_stray from each phase to ground, which makes its voltages algebraic variables of an index-1
// DAE; the builder gives it only where no device brings a capacitance (emt_network.hpp). A node
// with a capacitance (line charging, a capacitor bank) has differential voltages and no stray.
#pragma once

#include <complex>
#include <string>

#include "grid/emt_linear.hpp"

namespace tcsim::grid {

class EmtBus : public EmtLinear {
 public:
  // v0: the node's positive-sequence phasor at t0 (pu), for the initial instantaneous values.
  EmtBus(std::string id, std::complex<double> v0, double omega_b, bool capacitive,
         double g_stray_pu);
  std::string kind() const override { return "bus"; }
  void declare(engine::Layout& l) override;
  void connect(const engine::Layout& l) override;
  void initialise(double t0, double* y, double* yp) override;
  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override {
    picked_signals(t, y, yp, nullptr, out);
  }
  void picked_signals(double t, const double* y, const double* yp, const char* picked, double* out) const override;
  const Phases& v() const { return v_; }
  bool capacitive() const { return capacitive_; }

 private:
  std::complex<double> v0_;
  double omega_;
  bool capacitive_;
  double g_stray_;
  Phases v_{};
};

}  // namespace tcsim::grid
