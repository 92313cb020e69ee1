// One phase of a TCSC module at thyristor level (EMT formulation): the capacitor C in parallel
// with the reactor L in series with an antiparallel thyristor pair (thyristor_pair.hpp) as ideal
// switches. Units kV, kA, s (C in F and L in H keep their values: F kV/s = kA, H kA/s = kV).
//
//   C v_C' = i - i_L                              capacitor (i: line current from -> to)
//   L i_L' = v_C      while a thyristor conducts   reactor, ideal switch closed
//   L i_L' = 0        while blocked                the current stays at its zero
//
// The reactor current keeps its role (a differential state) in both modes: blocked, its equation
// holds it at the value it had at the current zero, which the turn-off event sets to exactly 0.
// So no variable changes type with the mode, and an event changes only differential equations
// (y continuous, the component writes the jump of y' itself): the residual is zero right after
// it, no consistent-initialisation solve is needed.
//
// Firing is synchronised to the line current through the angle theta = omega_0 t + phi, phi a
// phase variable (a PLL's output in a network; the source's own phase in open loop; kept apart
// from omega_0 t so that its absolute tolerance stays meaningful over a long run), with the line
// current i ~ I cos(theta):
// theta = k pi are the line-current peaks, i.e. the capacitor-voltage zero crossings of the
// steady state, and the valves are fired at theta = k pi - beta, beta = pi - alpha (alpha, beta
// as defined in tcsc_circuit.hpp and docs/tcsc.md). Events:
//   root 0: sin(theta + beta) = 0      gate pulse to both thyristors (the forward-biased one fires)
//   root 1: i_L = 0 while conducting   natural commutation, in the conducting thyristor's direction
// Root instants are located by IDA's root finder to its tolerance: no interpolation onto a grid.
#pragma once

#include <string>
#include <vector>

#include "engine/block.hpp"
#include "tcsc/tcsc_circuit.hpp"
#include "tcsc/thyristor_pair.hpp"

namespace tcsim::tcsc {

class TcscEmtModule : public engine::Block<TcscEmtModule, 3, 2> {
 public:
  enum Local { VC, IL, ILINE };

  // line_current_var, phase_var: full variable names of the line current (kA) and of the
  // synchronising phase phi (rad). i_peak_init_ka: the line-current
  // amplitude at t0, for the periodic initial state. alpha_rad: the firing angle, fixed (open loop)
  // or, when alpha_var names a variable (a boost controller's order, rad), its initial value.
  TcscEmtModule(std::string id, const TcscCircuit& circuit, double alpha_rad,
                std::string line_current_var, std::string phase_var, double i_peak_init_ka,
                std::string alpha_var = {});
  std::string kind() const override { return "tcsc"; }
  void declare(engine::Layout& l) override;
  void connect(const engine::Layout& l) override;
  int init_rank() const override { return 1; }  // after the source of i and theta
  void initialise(double t0, double* y, double* yp) override;

  template <class S>
  void eval(double t, const S* x, const S* xp, S* f) const;

  int num_roots() const override { return 2; }
  void roots(double t, const double* y, const double* yp, double* g) const override;
  int root_direction(int i) const override { return i == 1 ? valve_.turn_off_direction() : 0; }
  bool on_root(int i, int direction, double t, double* y, double* yp) override;
  // Both events change only the reactor's differential equation and on_root writes its y' jump
  // (firing: i_L' = v_C / L; turn-off: i_L = i_L' = 0 at the zero): no consistent initialisation.
  bool root_keeps_consistency(int) const override { return true; }

  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override;

  // This phase's angle relative to the synchronising phase (0, -2pi/3, +2pi/3 for a, b, c).
  void set_phase_offset(double rad) { phase_offset_ = rad; }
  const ThyristorPair& valve() const { return valve_; }
  int var(Local k) const { return var_[k]; }

 private:
  TcscCircuit circuit_;
  double beta_;
  std::string line_current_var_, phase_var_, alpha_var_;
  double i_peak_init_;
  int phase_ = -1, alpha_ = -1;
  double phase_offset_ = 0;
  double theta(double t, const double* y) const {
    return circuit_.omega() * t + y[phase_] + phase_offset_;
  }
  double beta_at(const double* y) const { return alpha_ >= 0 ? M_PI - y[alpha_] : beta_; }
  ThyristorPair valve_;
};

template <class S>
void TcscEmtModule::eval(double, const S* x, const S* xp, S* f) const {
  f[VC] = circuit_.c_f * xp[VC] - (x[ILINE] - x[IL]);
  f[IL] = valve_.conducting() ? S(circuit_.l_h * xp[IL] - x[VC]) : S(circuit_.l_h * xp[IL]);
}

}  // namespace tcsim::tcsc
