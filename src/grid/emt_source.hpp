// Ideal three-phase voltage source behind a series R-L per phase (EMT), grounded wye: the
// stand-in for a machine in network tests (a machine's own abc binding is separate), the EMT
// counterpart of machines::InfiniteBus. The EMF is a fixed balanced positive-sequence set,
//   e_p(t) = |E| cos(omega_b t + arg E + phase_shift(p)),
// and its current i (pu, injected into the bus) is an own state:
//
//   (X/omega_b) di/dt + R i = e(t) - v          bus KCL: - i
//
// Kind `infbus`, signals infbus.<id>.ia_pu ... and p_mw (instantaneous power into the network).
#pragma once

#include <complex>
#include <string>

#include "grid/emt_linear.hpp"

namespace tcsim::grid {

class EmtSource : public EmtLinear {
 public:
  EmtSource(std::string id, std::string bus, std::complex<double> e_pu, std::complex<double> z_pu,
            double omega_b, double s_base_mva);
  // The EMF that delivers the current i_pu into a bus at voltage v_pu (a power-flow point).
  static std::complex<double> emf_for(std::complex<double> v_pu, std::complex<double> i_pu,
                                      std::complex<double> z_pu) {
    return v_pu + z_pu * i_pu;
  }
  std::string kind() const override { return "infbus"; }
  void declare(engine::Layout& l) override;
  void connect(const engine::Layout& l) override;
  void initialise(double t0, double* y, double* yp) override;
  void set_initial_voltage(std::complex<double> v) { v0_ = v; }
  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override;
  const Phases& current() const { return i_; }

 protected:
  void forcing(double t, double* F) const override;

 private:
  std::string bus_;
  std::complex<double> e_, z_;
  double omega_, s_base_;
  std::complex<double> v0_;
  Phases i_{}, v_{};
};

}  // namespace tcsim::grid
