// Classical synchronous-machine model on the abc terminal (EMT): constant flux linkage behind the
// transient inductance, with the stator transients (Kundur 1994, §5.1 with the stator flux
// derivatives kept, the classical model's assumption of constant flux linkage ψ' behind X'_d;
// the stator equations are Kundur eqs. 3.120-3.121 with ψ = ψ' − L'_d i). The phasor model is
// classical_machine.hpp; this is its EMT binding (the builder picks it by formulation).
//
// Rotor frame as SyncMachine (model/terminal.hpp): q axis at θ = ω_b t + r + δ from phase a,
// δ the angle of E' in the power-flow frame, r the network's rotation at the bus. Per unit on
// the machine base, time in seconds. With i_d, i_q positive out of the machine:
//   ψ_d = ψ'_d − L'_d i_d,  ψ_q = ψ'_q − L'_d i_q        (ψ'_d = |E'|, ψ'_q = 0 at the initial δ)
//   e_d = p ψ_d − ω ψ_q − R_a i_d,  e_q = p ψ_q + ω ψ_d − R_a i_q,   p = d/dt / ω_b
//   T_e = ψ_d i_q − ψ_q i_d = ψ'_d i_q − ψ'_q i_d
//   2H dω/dt = P_m/ω − T_e − D (ω − 1),  dδ/dt = ω_b (ω − 1)     (as ClassicalMachine)
// The EMF is ω ψ': at ω = 1 and p = 0 this is the phasor model's E' = V + (R_a + jX'_d) I, so
// both start from the same power-flow point at the same δ and |E'|. Neutral ungrounded (i_0 = 0).
// Own states: delta, omega, i_d, i_q (the stator currents, differential: the stator inductance
// is L'_d in both axes, no saliency). Ports: gen.<id>.pm, bus.<b>.va/vb/vc.
// Signals: as ClassicalMachine, plus gen.<id>.ia_pu, ib_pu, ic_pu (pu of the rated peak phase
// current, inverse Park).
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "engine/block.hpp"
#include "machines/classical_machine.hpp"
#include "model/terminal.hpp"

namespace tcsim::machines {

class ClassicalMachineEmt : public engine::Block<ClassicalMachineEmt, 8, 7> {
 public:
  enum Var : int { delta, omega, i_d, i_q, pm, va, vb, vc };

  // Throws std::invalid_argument on bad data (as ClassicalMachine).
  ClassicalMachineEmt(std::string id, const ClassicalMachineParams& params,
                      const ClassicalMachineSetup& setup);

  std::string kind() const override { return "gen"; }
  void declare(engine::Layout& layout) override;
  void connect(const engine::Layout& layout) override;
  int init_rank() const override { return 1; }  // before the governor / HeldValue reading pm
  void initialise(double t0, double* y, double* yp) override;
  // The EMT network's rotation at the terminal bus (model::EmtTerminal::set_rotation).
  void set_terminal_rotation(double r) { term_.set_rotation(r); }

  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override {
    picked_signals(t, y, yp, nullptr, out);
  }
  void picked_signals(double t, const double* y, const double* yp, const char* picked, double* out) const override;

  // Local variables: delta, omega, i_d, i_q (own), pm, v_a, v_b, v_c (ports); the last three
  // equations are the bus rows.
  template <class S>
  void eval(double t, const S* x, const S* xp, S* f) const {
    const model::Dq0<S> v = term_.to_dq(t, x[delta], x + 5);
    const S e_d = v.d / k_v_, e_q = v.q / k_v_;
    const S psi_d = psi_d_p_ - l_ * x[i_d], psi_q = psi_q_p_ - l_ * x[i_q];
    const S w = x[omega];
    f[0] = xp[delta] - wb_ * (w - 1.0);
    const S T_e = psi_d_p_ * x[i_q] - psi_q_p_ * x[i_d];
    f[1] = 2 * p_.H_s * xp[omega] - (x[pm] / w - T_e - p_.D_pu * (w - 1.0));
    f[2] = -l_ * xp[i_d] / wb_ - w * psi_q - p_.Ra_pu * x[i_d] - e_d;
    f[3] = -l_ * xp[i_q] / wb_ + w * psi_d - p_.Ra_pu * x[i_q] - e_q;
    S drawn[3] = {S(0.0), S(0.0), S(0.0)};
    term_.inject(t, x[delta], x[i_d], x[i_q], S(0.0), drawn);
    for (int k = 0; k < 3; ++k) f[4 + k] = k_i_ * drawn[k];
  }

  double e_mag() const { return psi_d_p_; }

 private:
  ClassicalMachineParams p_;
  ClassicalMachineSetup setup_;
  model::EmtTerminal term_;
  double k_v_ = 1, k_i_ = 1, wb_ = 0, l_ = 0;
  double psi_d_p_ = 1, psi_q_p_ = 0;  // ψ'_d, ψ'_q: the constant flux behind L'_d
};

}  // namespace tcsim::machines
