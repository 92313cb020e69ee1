// The thyristor-level TCSC as a three-phase series device of the EMT network (docs/tcsc.md,
// "TCSC in the EMT network"): per phase the capacitor C between the nodes `from` and `to`, in
// parallel with the reactor L in series with an antiparallel thyristor pair (thyristor_pair.hpp)
// as ideal switches. Units: node voltages and the KCL rows in the network's pu
// (grid/emt_linear.hpp: peak phase voltage sqrt(2/3) V_kv, peak phase current sqrt(2) S / (sqrt(3)
// V_kv)); the module's own variables in kV, kA, s like tcsc_emt_module.hpp, so the boost control
// measures ohms.
//
// Per phase p (V_pk, I_pk the two bases in kV and kA):
//   v_C = V_pk (v_from - v_to)                        capacitor voltage, own algebraic variable
//   L i_L' = v_C   while a thyristor conducts          reactor current, own differential state
//   L i_L' = 0     while the valve is blocked          (held at the exact zero of its turn-off)
//   i = C V_pk (v_from' - v_to') + i_L                 line current from -> to, own algebraic
//   KCL: + i / I_pk at from, - i / I_pk at to
//
// Why the capacitor is written between the nodes and not as a state of its own (as in the
// one-module bench, tcsc_emt_module.hpp): both nodes of a series device in a network usually
// have a capacitance to ground (line charging), and a capacitor state v_C beside them would
// close a loop of capacitors, v_C = V_pk (v_from - v_to) as a constraint among differential
// states: an index-2 DAE. Written as a branch capacitance (EMTP's nodal form) the capacitor adds
// C to the nodes' capacitance matrix, which stays nonsingular as long as the two nodes together
// have a capacitance to ground: the network builder makes both nodes capacitive then
// (grid/emt_network.hpp). The line current is an algebraic variable of the node derivatives.
//
// Firing is synchronised to the line current as in tcsc_emt_module.hpp: with theta = omega_0 t +
// phi (phi: the PLL's phase, pll.hpp) and i_p ~ I cos(theta + phase_shift(p)), phase p's valves
// get the gate pulse at theta_p = k pi - beta (root of sin(theta_p + beta)), beta = pi - alpha,
// alpha the boost control's order (tcsc_emt_boost.hpp); the valve blocks at its current zero.
// A jump of the order (a new measurement, a sampled supplementary controller) can move the
// firing instant behind the present angle without the root function crossing zero; the pulse is
// then given late, at the restart (settle_modes), as a firing controller would, while the valve
// is still forward biased for that half cycle.
//
// Minimum firing angle against the capacitor voltage itself (alpha_guard, the control's
// alpha_min): a gate pulse earlier than alpha_guard after the last actual zero crossing of v_C
// (root of v_C) is held back until that instant (a timed event). In steady state the PLL's
// angle puts the pulse at alpha >= alpha_min and the guard never acts; after a disturbance the
// PLL's angle lags or leads the actual voltage, and a pulse placed by it alone could fire beyond
// the parallel resonance, where the module turns inductive and the boost control's sign reverses
// (it then advances the firing further: latch-up at alpha_min, measured without the guard).
//
// Start (t0): from the power flow at kB_ref (the network placed the module at X = kB_ref X_C):
// the line-current phasor I = (V_from - V_to)/(-j kB_ref X_C) from the node voltages at t0 (each
// node's phasor from its value and derivative, v - j v'/omega), then per phase the closed-form
// periodic state (v_C, i_L, valve mode) at beta(kB_ref) (TcscCircuit::periodic_state). The
// periodic capacitor voltage carries the harmonics of the valve current, which the network's
// sinusoidal power-flow start does not have; the `to` node takes them (v_to = v_from - v_C/V_pk,
// option start_periodic_capacitor) or the capacitor starts at the sinusoidal node difference
// (false). Either way the node derivatives at t0 no longer balance the other devices' currents
// exactly: the run must start with a consistent-initialisation solve (make_emt_start_consistent
// below). What is left of the start-up transient is measured in
// tests/tcsc/test_tcsc_emt_network.cpp.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/block.hpp"
#include "engine/system.hpp"
#include "tcsc/pll.hpp"
#include "tcsc/tcsc_circuit.hpp"
#include "tcsc/tcsc_params.hpp"
#include "tcsc/thyristor_pair.hpp"

namespace tcsim::tcsc {

class TcscEmtBranch : public engine::Block<TcscEmtBranch, 17, 15> {
 public:
  // Own: capacitor voltages (kV), reactor currents (kA), line currents (kA), phases a, b, c;
  // ports: the two nodes' phase voltages (pu), the synchronising phase phi, the firing order.
  enum Local { VC = 0, IL = 3, I = 6, VF = 9, VT = 12, PHASE = 15, ALPHA = 16 };

  struct Bases {
    double v_kv = 0;        // nominal line-to-line voltage of both buses
    double s_base_mva = 0;  // system base
  };

  // alpha_var empty: fired at the fixed angle pi - beta(kb_ref) (open loop).
  TcscEmtBranch(std::string id, const TcscCircuit& circuit, std::string from_bus,
                std::string to_bus, const Bases& bases, double kb_ref, std::string phase_var,
                std::string alpha_var = {}, bool start_periodic_capacitor = true,
                double alpha_guard_rad = 0);
  std::string kind() const override { return "tcsc"; }
  void declare(engine::Layout& l) override;
  void connect(const engine::Layout& l) override;
  int init_rank() const override { return 1; }  // after the nodes, before the PLL reads i
  void initialise(double t0, double* y, double* yp) override;

  template <class S>
  void eval(double t, const S* x, const S* xp, S* f) const;

  // [0, 3) gate pulses, [3, 6) valve-current zeros, [6, 9) capacitor-voltage zeros
  int num_roots() const override { return 9; }
  void roots(double t, const double* y, const double* yp, double* g) const override;
  int root_direction(int i) const override {
    return i >= 3 && i < 6 ? valve_[i - 3].turn_off_direction() : 0;
  }
  bool on_root(int i, int direction, double t, double* y, double* yp) override;
  // A gate pulse and a turn-off change only the reactor current's differential equation, at its
  // zero: y stays continuous and on_root writes the y' jump (0 or v_C / L).
  bool root_keeps_consistency(int i) const override { return i < 6; }
  // Gate pulses held back by the minimum-firing-angle guard.
  double next_event_time(double t) const override;
  bool on_time_event(double t, double* y, double* yp) override;
  bool settle_modes(double t, const double* y, const double* yp) override;

  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override;

  const ThyristorPair& valve(int p) const { return valve_[p]; }
  int var(int local) const { return var_[local]; }
  std::string line_current_var(int p) const;
  std::string capacitor_voltage_var(int p) const;
  const TcscCircuit& circuit() const { return circuit_; }

 private:
  double theta(double t, const double* y, int p) const;
  double beta_at(const double* y) const { return has_alpha_ ? M_PI - y[var_[ALPHA]] : beta0_; }
  // Index k of the voltage zero crossing theta_p = k pi whose conduction interval
  // [k pi - beta, k pi + beta] contains or last preceded theta_p + beta (a gate pulse at
  // theta_p = k pi - beta belongs to crossing k).
  static long crossing(double theta_p, double beta) {
    return static_cast<long>(std::floor((theta_p + beta) / M_PI));
  }

  TcscCircuit circuit_;
  std::string from_, to_, phase_var_, alpha_var_;
  bool has_alpha_;
  bool start_periodic_capacitor_;
  double kb_ref_, beta0_;
  double v_pk_kv_, i_pk_ka_, s_base_;
  std::array<ThyristorPair, 3> valve_;
  std::array<long, 3> last_fired_{};  // crossing index of each phase's last gate pulse
  double alpha_guard_;                // rad, 0: no guard
  std::array<double, 3> t_vzero_{};   // last zero crossing of each phase's capacitor voltage
  std::array<bool, 3> held_{};        // a gate pulse waits for the guard
  double guard_release(int p) const { return t_vzero_[p] + alpha_guard_ / circuit_.omega(); }
  // Gives phase p's gate pulse now (crossing k) unless the guard holds it; true if it fired.
  bool gate_pulse(int p, double t, long k, const double* y);
};

template <class S>
void TcscEmtBranch::eval(double, const S* x, const S* xp, S* f) const {
  for (int p = 0; p < 3; ++p) {
    f[VC + p] = x[VC + p] - v_pk_kv_ * (x[VF + p] - x[VT + p]);
    f[IL + p] = valve_[p].conducting() ? S(circuit_.l_h * xp[IL + p] - x[VC + p])
                                       : S(circuit_.l_h * xp[IL + p]);
    f[I + p] = x[I + p] - circuit_.c_f * v_pk_kv_ * (xp[VF + p] - xp[VT + p]) - x[IL + p];
    f[9 + p] = x[I + p] / i_pk_ka_;    // current leaving the from node
    f[12 + p] = -x[I + p] / i_pk_ka_;  // entering the to node
  }
}

// The module, its PLL and its boost control, as the network builder adds them.
struct EmtTcscParts {
  TcscEmtBranch* branch = nullptr;
  SrfPll* pll = nullptr;
  class TcscEmtBoost* boost = nullptr;
};

struct EmtTcscOptions {
  PllParams pll;
  bool start_periodic_capacitor = true;  // see TcscEmtBranch
  bool alpha_guard = true;  // minimum firing angle alpha_min against the actual v_C zero
};

// Adds TCSC `spec` between the EMT nodes bus.<from>.va/vb/vc and bus.<to>.va/vb/vc, whose
// node components must exist (grid::add_emt_network): the module (tcsc.<id>.vca ..., ia ...),
// a PLL on its line currents (pll.<id>), and the boost control (tcsc.<id>.kb_m, .alpha; kB
// measured on phase a, the same PI and limits as the phasor model, tcsc_emt_boost.hpp) driven by
// dkb_var (a supplementary controller's output, tcsc.<id>.dkb in the case; empty: none).
// v_kv: the buses' nominal voltage. Throws std::invalid_argument for data the phasor model would
// reject too (firing limits inside the resonance, kb_ref outside them).
EmtTcscParts add_emt_tcsc(engine::System& sys, const TcscSpec& spec, double v_kv, double s_base_mva,
                          double f_hz, const std::string& dkb_var = {},
                          const EmtTcscOptions& options = {});

// The consistent start a system with EMT TCSC modules needs (TcscEmtBranch, "Start"): the
// algebraic variables and the derivatives of the differential ones at t0 solved by Newton's
// method to |F| < 1e-12 (IDACalcIC leaves small derivative corrections undone). Differential
// states are not moved. Returns an empty string or the reason it failed.
std::string make_emt_start_consistent(engine::System& sys, double t0, std::vector<double>& y,
                                      std::vector<double>& yp);

}  // namespace tcsim::tcsc
