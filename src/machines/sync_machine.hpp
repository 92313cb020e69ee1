// Synchronous machine, 7th-order d-q-0 model (windings d, q, 0, fd, 1d, 1q, 2q, plus δ and ω) in
// the flux-linkage form of Kundur §3.4.9, per unit on the machine base, time in seconds
// (p = d/dt / ω_base in the book's per-unit-time equations). Book: Kundur 1994 (see
// sync_machine_params.hpp for the parameter conversion).
//
// Variables (kind "gen", so gen.<id>.<name>):
//   delta [rad]  angle of the q axis ahead of the synchronously rotating network frame
//   omega [pu]   rotor speed, 1 = synchronous (governors read gen.<id>.omega)
//   psi_d, psi_q, psi_0      stator flux linkages (algebraic in phasor mode)
//   psi_fd, psi_1d, psi_1q, psi_2q   rotor flux linkages
//   psi_ad, psi_aq           mutual (air-gap) flux linkages, algebraic: they carry saturation
// Ports read (owned by an exciter/governor or an engine::HeldValue):
//   gen.<id>.efd  field voltage E_fd in the EXCITER ("non-reciprocal", X_ad i_fd) base of Kundur
//                 §8: E_fd = (L_adu / R_fd) e_fd, so E_fd = 1 gives 1 pu open-circuit terminal
//                 voltage on the air-gap line. ST1A's output is fed in this unit.
//   gen.<id>.pm   mechanical POWER, pu on the machine base; the torque is T_m = P_m / ω. With
//                 mechanical_input: torque the port is the torque T_m itself (constant when held).
//
// Rotor frame: q axis at angle δ in the network frame, d axis 90° behind it, so a network phasor
// V = (v_d + j v_q) e^{j(δ - π/2)}; currents i_d, i_q are positive out of the machine (generator
// convention, Kundur §3.1).
//
// Formulation (docs/design.md §3): the equations below are written once; the terminal binding
// (model/terminal.hpp), a template parameter, changes only how (v_d, v_q, v_0) are read from the
// network and where (i_d, i_q, i_0) go.
//   phasor stator (setup.formulation = Phasor, PhasorTerminal only): stator flux derivatives
//           dropped AND ω = 1 in the stator EMFs (ω ψ → ψ), the pair of simplifications Kundur
//           §5.1 recommends together because their effects on the low-frequency response largely
//           cancel; the swing equation keeps ω in T_m = P_m/ω and in the damping term. ψ_0 is held
//           at 0 (balanced network; the row is ψ_0 = 0).
//   emt stator: full stator equations e_d = p ψ_d − ω ψ_q − R_a i_d ... with ψ_0 a state.
//           SyncMachineEmt (EmtTerminal) reads the phase voltages bus.<b>.va/vb/vc by Park at
//           θ = ω_b t + δ and injects the phase currents by inverse Park. With the PhasorTerminal
//           the same stator transients see the terminal voltage in the synchronous frame, which
//           suffices for the terminal short circuit (v = 0 in every frame,
//           tests/machines/test_sync_machine_short_circuit.cpp).
//           Zero sequence: ungrounded neutral (the default, neutral_grounded: false) i_0 = 0 and
//           ψ_0 stays 0; grounded, ψ_0 = −(X_0 + 3 X_n) i_0 (the neutral reactor's flux counted
//           in ψ_0) and e_0 = p ψ_0 − R_a i_0 (Kundur eq. 3.122).
//           Phase currents gen.<id>.ia_pu, ib_pu, ic_pu (inverse Park), pu of the rated peak.
//
// Saturation (Kundur §3.8.2): L_ads = K_sd L_adu, K_sd = ψ_at / (ψ_at + ψ_I), ψ_at = |ψ_ad + jψ_aq|,
// ψ_I = Asat exp(Bsat (ψ_at − ψT1)) for ψ_at > ψT1 and 0 below; K_sq = K_sd when saturate_q
// (round rotor) else 1. Kundur's ψ_I jumps by Asat at ψT1, so as a function of the magnetising
// MMF m = (L_adu i_ad, L_aqu i_aq) the flux ψ_at(|m|) is continuous but FLAT (ψ_at = ψT1) while
// |m| − ψT1 runs from 0 to Asat. Three modes, switched by root events on continuous quantities
// (no branching on the state inside the residual, and no chattering at the threshold):
//   Linear: K = 1                          -> Flat   when ψ_at rises through ψT1
//   Flat:   K chosen so that ψ_at = ψT1    -> Linear when K rises through 1,
//                                          -> Exp    when K falls through ψT1/(ψT1 + Asat)
//   Exp:    Kundur's exponential           -> Flat   when ψ_at falls through ψT1
//
// Network interface (the one place bases meet): machine-base quantities are converted with
//   v_machine = v_bus / k_v,  i_bus = i_machine · (S_mva / S_system) / k_v,  k_v = V_kv / V_bus_kv,
// and the machine adds −i_bus (its injection) to its bus's current-balance rows.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "engine/block.hpp"
#include "machines/sync_machine_params.hpp"
#include "model/terminal.hpp"

namespace tcsim::machines {

using model::Formulation;

struct SyncMachineSetup {
  std::string bus;                     // terminal bus id (variables bus.<bus>.vr/vi or .va/vb/vc)
  double s_system_mva = 100;
  double f_hz = 60;
  double bus_v_kv = 0;                 // nominal kV of the bus; 0 = the machine's V_kv
  Formulation formulation = Formulation::Phasor;  // stator model; the EMT terminal needs Emt
  // Power-flow operating point, system base: terminal voltage phasor and output P + jQ.
  std::complex<double> v_terminal{1.0, 0.0};
  std::complex<double> s_terminal{0.0, 0.0};
};

template <class Terminal>
class SynchronousMachine : public engine::Block<SynchronousMachine<Terminal>, 13 + Terminal::kPorts, 11 + Terminal::kPorts> {
  using Base = engine::Block<SynchronousMachine<Terminal>, 13 + Terminal::kPorts, 11 + Terminal::kPorts>;
  using Base::var_;
  using Base::eq_;

 public:
  // Local variables: own (rows 0..10), then ports: efd, pm and the terminal's (from `term`).
  // Equations from `bus_rows`: the terminal's bus rows.
  enum Var : int {
    delta, omega, psi_d, psi_q, psi_0, psi_fd, psi_1d, psi_1q, psi_2q, psi_ad, psi_aq,  // own
    efd, pm, term,                                                                      // ports
  };
  enum Eq : int { bus_rows = 11 };

  // Validates and converts the data (throws MachineDataError).
  SynchronousMachine(std::string id, const SyncMachineParams& params, const SyncMachineSetup& setup);

  std::string kind() const override { return "gen"; }
  void declare(engine::Layout& layout) override;
  void connect(const engine::Layout& layout) override;
  // Before exciters/governors/HeldValue (rank >= 2), which read the efd0/pm0 written here.
  int init_rank() const override { return 1; }
  void initialise(double t0, double* y, double* yp) override;
  // A new power-flow point for the next initialise().
  void set_operating_point(std::complex<double> v_terminal, std::complex<double> s_terminal);
  // EMT: the network's constant angle at the terminal bus against the power-flow frame (winding
  // shifts, model::EmtTerminal::set_rotation); δ and the operating point stay in the power-flow
  // frame. No effect with the phasor terminal.
  void set_terminal_rotation(double r) {
    if constexpr (Terminal::kFormulation == Formulation::Emt) term_.set_rotation(r);
  }

  // Saturation mode boundaries (only with Asat > 0); see the header comment.
  enum class SatMode { Linear, Flat, Exp };
  int num_roots() const override { return saturation_ ? 2 : 0; }
  void roots(double t, const double* y, const double* yp, double* g) const override;
  bool on_root(int i, int direction, double t, double* y, double* yp) override;
  bool settle_modes(double t, const double* y, const double* yp) override;

  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override {
    picked_signals(t, y, yp, nullptr, out);
  }
  void picked_signals(double t, const double* y, const double* yp, const char* picked, double* out) const override;

  template <class S>
  void eval(double t, const S* x, const S* xp, S* f) const;

  // For tests and the analysis layer.
  const FundamentalParams& fundamental() const { return fp_; }
  const SyncMachineParams& params() const { return p_; }
  Formulation formulation() const { return form_; }
  bool saturated() const { return sat_mode_ != SatMode::Linear; }
  SatMode sat_mode() const { return sat_mode_; }
  double efd0() const { return efd0_; }    // E_fd written at initialisation, exciter base
  double pm0() const { return pm0_; }      // P_m written at initialisation, machine base
  double delta0() const { return delta0_; }
  int var_index(Var v) const { return var_[v]; }

 private:
  SyncMachineParams p_;
  FundamentalParams fp_;
  SyncMachineSetup setup_;
  Formulation form_;
  Terminal term_;
  double k_v_ = 1.0;    // V_kv / V_bus_kv
  double k_i_ = 1.0;    // (S_mva / S_system) / k_v: machine-base current -> bus current
  bool saturation_ = false;  // Asat > 0
  bool torque_input_ = false;  // mechanical_input: torque
  double l_0_ = 0.0;    // zero-sequence inductance incl. 3 X_n; 0: ungrounded neutral, i_0 = 0
  SatMode sat_mode_ = SatMode::Linear;
  double efd0_ = 0, pm0_ = 0, delta0_ = 0;

  // ψ_at and the Flat-mode factor K at the global state y.
  double psi_at(const double* y) const;
  double k_flat(const double* y) const;
  // Flat mode: the K that puts ψ_at on ψT1 for magnetising MMF (m_d, m_q).
  template <class S>
  S k_flat(const S& m_d, const S& m_q) const {
    using std::sqrt;
    if (p_.saturate_q) return p_.psiT1_pu / sqrt(m_d * m_d + m_q * m_q);
    // Salient: only L_ad saturates. Once |m_q| alone exceeds psiT1 no K_sd puts psi_at on psiT1
    // (a Newton iterate may go there): the radicand is floored just above 0 (its derivative
    // stays finite), so K falls through the Flat -> Exp boundary instead of becoming NaN.
    const double floor = 1e-12 * p_.psiT1_pu * p_.psiT1_pu;
    const S r = p_.psiT1_pu * p_.psiT1_pu - m_q * m_q;
    return sqrt(r > floor ? r : S(floor)) / sqrt(m_d * m_d);
  }
  // Zero-sequence current from ψ_0 (0 with the neutral ungrounded or in the phasor stator).
  template <class S>
  S i_zero(const S& psi0) const {
    return l_0_ > 0 ? S(-psi0 / l_0_) : S(0.0);
  }
  // Air-gap torque and the winding currents at y (for signals).
  struct Currents {
    double i_d, i_q, i_0, i_fd, T_e;
  };
  Currents currents(const double* y) const;
};

// The phasor machine (the name the rest of the code uses) and the machine on an abc terminal.
using SyncMachine = SynchronousMachine<model::PhasorTerminal>;
using SyncMachineEmt = SynchronousMachine<model::EmtTerminal>;
extern template class SynchronousMachine<model::PhasorTerminal>;
extern template class SynchronousMachine<model::EmtTerminal>;

template <class Terminal>
template <class S>
void SynchronousMachine<Terminal>::eval(double t, const S* x, const S* xp, S* f) const {
  using std::exp;
  using std::sqrt;
  const FundamentalParams& m = fp_;
  const double wb = m.omega_base;
  const bool phasor = form_ == Formulation::Phasor;

  // Winding currents from the flux linkages, with ψ_ad = L_ads(−i_d + i_fd + i_1d) and
  // ψ_aq = L_aqs(−i_q + i_1q + i_2q) carried as variables:
  const S i_d = (x[psi_ad] - x[psi_d]) / m.L_l;     // ψ_d  = −(L_ad + L_l) i_d + L_ad(i_fd + i_1d)  (Kundur eq. 3.127)
  const S i_q = (x[psi_aq] - x[psi_q]) / m.L_l;     // ψ_q  = −(L_aq + L_l) i_q + L_aq(i_1q + i_2q)  (3.128)
  const S i_fd = (x[psi_fd] - x[psi_ad]) / m.L_fd;  // ψ_fd = L_ffd i_fd + L_ad(i_1d − i_d)          (3.130)
  const S i_1d = (x[psi_1d] - x[psi_ad]) / m.L_1d;  // ψ_1d = L_11d i_1d + L_ad(i_fd − i_d)          (3.131)
  const S i_1q = (x[psi_1q] - x[psi_aq]) / m.L_1q;  // ψ_1q = L_11q i_1q + L_aq(i_2q − i_q)          (3.132)
  const S i_2q = (x[psi_2q] - x[psi_aq]) / m.L_2q;  // ψ_2q = L_22q i_2q + L_aq(i_1q − i_q)          (3.133)

  // Saturation factors (Kundur §3.8.2), by mode.
  const S m_d = m.L_adu * (-i_d + i_fd + i_1d), m_q = m.L_aqu * (-i_q + i_1q + i_2q);  // unsaturated fluxes
  S K_sd = S(1.0), K_sq = S(1.0);
  if (sat_mode_ == SatMode::Exp) {
    const S psi_at_ = sqrt(x[psi_ad] * x[psi_ad] + x[psi_aq] * x[psi_aq]);
    const S psi_I = p_.Asat * exp(p_.Bsat * (psi_at_ - p_.psiT1_pu));
    K_sd = psi_at_ / (psi_at_ + psi_I);
    if (p_.saturate_q) K_sq = K_sd;
  } else if (sat_mode_ == SatMode::Flat) {
    K_sd = k_flat(m_d, m_q);
    if (p_.saturate_q) K_sq = K_sd;
  }
  f[psi_ad] = x[psi_ad] - K_sd * m_d;  // ψ_ad = L_ads i_ad
  f[psi_aq] = x[psi_aq] - K_sq * m_q;  // ψ_aq = L_aqs i_aq

  // Terminal voltage in the rotor frame, machine base.
  const model::Dq0<S> v = term_.to_dq(t, x[delta], x + term);
  const S e_d = v.d / k_v_, e_q = v.q / k_v_, e_0 = v.zero / k_v_;

  // Stator (Kundur eqs. 3.120-3.122); phasor: p ψ dropped and ω = 1 in the EMFs.
  const S w_emf = phasor ? S(1.0) : x[omega];
  const double p_stator = phasor ? 0.0 : 1.0 / wb;
  f[psi_d] = p_stator * xp[psi_d] - w_emf * x[psi_q] - m.R_a * i_d - e_d;  // e_d = p ψ_d − ω ψ_q − R_a i_d
  f[psi_q] = p_stator * xp[psi_q] + w_emf * x[psi_d] - m.R_a * i_q - e_q;  // e_q = p ψ_q + ω ψ_d − R_a i_q
  const S i_0 = phasor ? S(0.0) : i_zero(x[psi_0]);
  f[psi_0] = phasor ? S(x[psi_0]) : S(xp[psi_0] / wb - m.R_a * i_0 - e_0);  // e_0 = p ψ_0 − R_a i_0

  // Rotor (Kundur eqs. 3.123-3.126); e_fd = (R_fd / L_adu) E_fd converts the exciter base.
  const S e_fd = (m.R_fd / m.L_adu) * x[efd];
  f[psi_fd] = xp[psi_fd] / wb - (e_fd - m.R_fd * i_fd);
  f[psi_1d] = xp[psi_1d] / wb + m.R_1d * i_1d;
  f[psi_1q] = xp[psi_1q] / wb + m.R_1q * i_1q;
  f[psi_2q] = xp[psi_2q] / wb + m.R_2q * i_2q;

  // Motion (Kundur §3.9): 2H dω/dt = T_m − T_e − D Δω, dδ/dt = ω_base Δω, T_m = P_m / ω
  // (mechanical_input: power) or T_m = the port value (mechanical_input: torque).
  const S T_e = x[psi_d] * i_q - x[psi_q] * i_d;  // air-gap torque (Kundur eq. 3.117)
  f[delta] = xp[delta] - wb * (x[omega] - 1.0);
  const S T_m = torque_input_ ? S(x[pm]) : S(x[pm] / x[omega]);
  f[omega] = 2 * p_.H_s * xp[omega] - (T_m - T_e - p_.D_pu * (x[omega] - 1.0));

  // Injection into the bus, system base; the bus rows take the current drawn, i.e. minus it.
  S drawn[Terminal::kPorts];
  for (S& r : drawn) r = S(0.0);
  term_.inject(t, x[delta], i_d, i_q, i_0, drawn);
  for (int k = 0; k < Terminal::kPorts; ++k) f[bus_rows + k] = k_i_ * drawn[k];
}

}  // namespace tcsim::machines
