// Shunt capacitor or reactor bank (EMT), per phase: a conductance G in parallel with a
// capacitance (B > 0) or an inductance (B < 0), the admittance Y = G + jB at the fundamental
// (pu, system base, as grid::Shunt: at 1 pu it absorbs G and injects B).
//
//   grounded wye: phase p to ground, i_p = G v_p + (B/omega_b) v_p'      (capacitive) or
//                 i_p = G v_p + i_L,p with (1/(omega_b |B|)) i_L,p' = v_p  (inductive)
//   delta (an ungrounded bank, io::ShuntSpec::grounded = false): the same element between each
//                 pair of phases with Y/3, the delta equivalent of a wye Y in the positive and
//                 negative sequences; no zero-sequence path, as the phasor model's zero sequence.
//
// Inductor currents are own differential states (<kind>.<id>.iLa ..., the a-b, b-c, c-a pairs
// for a delta). Also the base of EmtLoad, a grounded-wye constant impedance.
#pragma once

#include <complex>
#include <string>

#include "grid/emt_linear.hpp"

namespace tcsim::grid {

class EmtShunt : public EmtLinear {
 public:
  EmtShunt(std::string id, std::string bus, std::complex<double> y_pu, bool delta, double omega_b,
           double s_base_mva);
  std::string kind() const override { return "shunt"; }
  void declare(engine::Layout& l) override;
  void connect(const engine::Layout& l) override;
  void initialise(double t0, double* y, double* yp) override;
  void set_initial_voltage(std::complex<double> v) { v0_ = v; }
  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override;
  // A capacitance from every phase to ground (what the EMT node index rule asks for).
  bool grounded_capacitance() const { return !delta_ && y_.imag() > 0; }
  bool capacitance() const { return y_.imag() > 0; }

 protected:
  // Before connect(): the element admittance (EmtLoad's fixed part after a rejection split).
  void set_admittance(std::complex<double> y) { y_ = y; }
  std::complex<double> admittance() const { return y_; }
  const std::string& bus() const { return bus_; }
  std::complex<double> initial_voltage() const { return v0_; }

 private:
  std::string bus_;
  std::complex<double> y_;
  bool delta_;
  double omega_, s_base_;
  std::complex<double> v0_;
  Phases v_{}, il_{};
  bool inductive() const { return y_.imag() < 0; }
  // Element k joins phase k and ground (wye) or phase k and phase k+1 (delta); its voltage and
  // admittance per element.
  Mat3 incidence() const;  // element voltages = incidence * node voltages
  double element_scale() const { return delta_ ? 1.0 / 3.0 : 1.0; }
  double phase_current(int p, const double* y, const double* yp) const;
};

}  // namespace tcsim::grid
