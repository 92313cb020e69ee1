// Load (EMT): constant impedance at its power-flow point, per phase to ground (grounded wye): a
// resistance in parallel with an inductance (Q > 0) or a capacitance (a leading load, Q < 0),
//   G = P / |V|²,  B = -Q / |V|²    (pu, system base; |V| the power-flow voltage)
// so that it draws exactly P + jQ at the power-flow voltage, and scales with |V|² as a
// constant-impedance load in any other state (the phasor load's ZIP fractions and low-voltage
// modes have no EMT counterpart: EmtNetworkParams::zip_loads says what a case that sets them
// gets). The parallel connection is the choice here (series R-L draws the same P, Q at the
// fundamental; the two differ only off the fundamental): it gives every load node a conductive
// path to ground, which the EMT node index rule (emt_bus.hpp) would otherwise need a stray
// conductance for. Equations and signals of the fixed part: EmtShunt's, wye.
//
// Switched part (load_step, load_rejection): a second parallel G_s || L_s per phase behind a
// breaker, sized at the power-flow voltage like the fixed part (a step of dP + jdQ:
// G_s - jB_s = (dP + jdQ) / |V|²; a rejection of fraction f: f times the load, the fixed part
// keeping 1 - f). Lagging or resistive only (dQ >= 0): a capacitive part would switch a charged
// capacitor. Own states: the switched inductor currents load.<id>.iswa, b, c.
//   closing: every phase at the command instant (the inductor current is continuous, so no
//            impulse; the resistive current steps), as the phasor load's step;
//   opening: each phase at the zero of its own branch current g_s v + i_s (root event), as a
//            breaker interrupts; the G_s || L_s loop it leaves behind is isolated and its current
//            decays as L_s di_s/dt + i_s / G_s = 0 (held at its exact zero if G_s = 0), so no
//            variable changes its role (the valve rule, docs/design.md §3).
#pragma once

#include <array>

#include "engine/schedule.hpp"
#include "grid/emt_shunt.hpp"

namespace tcsim::grid {

class EmtLoad : public EmtShunt {
 public:
  // s_pu: P + jQ consumed at the voltage magnitude v_pu (the power-flow point).
  EmtLoad(std::string id, std::string bus, std::complex<double> s_pu, double v_pu, double omega_b,
          double s_base_mva)
      : EmtShunt(std::move(id), std::move(bus), std::conj(s_pu) / (v_pu * v_pu), false, omega_b,
                 s_base_mva),
        omega_(omega_b),
        v_pu_(v_pu),
        s_base_(s_base_mva) {}
  std::string kind() const override { return "load"; }

  // The switched part: s_switched_pu at the power-flow voltage, closed or open at t0, then
  // switched at t (closed = the state after). Throws std::invalid_argument for a capacitive
  // part. One switched part per load. A rejection shrinks the fixed part by the same s.
  void set_switched(std::complex<double> s_switched_pu, bool closed_at_t0, double t,
                    bool closed_after);

  void declare(engine::Layout& l) override;
  void connect(const engine::Layout& l) override;
  void initialise(double t0, double* y, double* yp) override;
  double next_event_time(double t) const override { return switching_.next_after(t); }
  bool on_time_event(double t, double* y, double* yp) override;
  int num_roots() const override { return has_switched_ ? 3 : 0; }
  void roots(double t, const double* y, const double* yp, double* g) const override;
  bool on_root(int i, int direction, double t, double* y, double* yp) override;
  void signals(double t, const double* y, const double* yp, double* out) const override;
  bool switched_closed(int p) const { return closed_[p]; }
  double opened_at(int p) const { return opened_at_[p]; }

 private:
  double omega_, v_pu_, s_base_;
  bool has_switched_ = false, closed_at_t0_ = false, opening_ = false;
  std::complex<double> y_sw_{};
  std::array<bool, 3> closed_{};
  std::array<double, 3> opened_at_{};
  engine::Schedule<bool> switching_;  // true: close, false: open at current zeros
  Phases bus_{}, isw_{};
  std::size_t first_sw_term_ = 0;  // the switched part's four terms per phase start here
  bool inductive_sw() const { return y_sw_.imag() < 0; }
  double switched_current(int p, const double* y) const;
  void set_phase(int p, bool closed);
};

}  // namespace tcsim::grid
