// HYGOV hydro governor and turbine (PSS/E HYGOV without deadband; PES-TR1 2013 §3 "HYGOV";
// CIM GovHydro1; structure as in Dynawo HyGov.mo and ANDES hygov.py; docs/data-sources.md):
//
//   filter       Tf e' = (Pref - dw - R c) - e                  dw = omega - 1, R permanent droop
//   velocity     el = e limited to [-VELM, VELM]                static limit (PSS/E, Dynawo)
//   gate order   c  = el/r + xi,  Tr xi' = el/r                  PI (1/r)(1 + 1/(s Tr)), r temporary
//                Gmin <= c <= Gmax: non-windup (at a limit c = limit and xi is frozen; released
//                when the PI's unclamped output el/r + xi re-enters the band)
//   gate servo   Tg g' = c - g
//   water column Tw q' = Hdam - h,  h = (q/g)^2                  rigid penstock, no surge tank
//   power        pm = At h (q - qNL) - Dturb dw g
//
// Linearised about q0 = g0 (Hdam = 1, qNL = 0, At = 1, Dturb = 0) the turbine is the classical
// dPm/dg = (1 - s Tw g0)/(1 + s Tw g0/2): an initial dip of twice the gate change (non-minimum
// phase), then +1 in steady state. The flow divides by the gate, so the hydraulics see a gate
// that never quite closes: g_h = (g + sqrt(g^2 + 4 eps^2))/2 with eps = 1e-4 pu, a leakage area
// (g_h = eps at g = 0; g_h - g = eps^2/g, 2e-8 at g = 0.5, far below any data). With Gmin = 0
// (the CIM default) the gate can then shut without a division by zero; the flow through a shut
// gate falls to eps sqrt(Hdam). Per unit on the machine base (turbine base = machine base).
//
// Ports: reads gen.<id>.omega, owns gen.<id>.pm. Initialises after the machine (init_rank 2):
// h0 = Hdam, q0 from pm0, g0 = c0 = xi0 = q0/sqrt(Hdam), e0 = 0, Pref = dw0 + R g0.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/block.hpp"
#include "engine/schedule.hpp"
#include "machines/governor_hydro_params.hpp"
#include "engine/limiter.hpp"

namespace tcsim::machines {

using engine::Lim;
using engine::NonWindup;
using engine::StaticClamp;

// Defaults: the CIM GovHydro1 typical values (docs/data-sources.md, "Model defaults").

class GovernorHydro : public engine::Block<GovernorHydro, 7, 6> {
 public:
  enum Local { E, XI, C, G, Q, PM, OMEGA };

  GovernorHydro(std::string gen_id, HygovParams p);
  std::string kind() const override { return "governor"; }
  void declare(engine::Layout& l) override;
  void connect(const engine::Layout& l) override;
  int init_rank() const override { return 2; }
  void initialise(double t0, double* y, double* yp) override;

  template <class S>
  void eval(double t, const S* x, const S* xp, S* f) const;

  int num_roots() const override { return 4; }
  void roots(double t, const double* y, const double* yp, double* g) const override;
  int root_direction(int i) const override;
  bool on_root(int i, int direction, double t, double* y, double* yp) override;
  // The velocity and gate clamps switch where their two modes agree; at a gate limit on_root
  // writes the integrator's derivative jump (Component::root_keeps_consistency).
  bool root_keeps_consistency(int) const override { return true; }
  bool settle_modes(double t, const double* y, const double* yp) override;
  double next_event_time(double t) const override;
  bool on_time_event(double t, double* y, double* yp) override;

  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override;

  void add_pref_step(double t, double delta_pu) { steps_.add(t, delta_pu); }
  double pref() const { return Pref_; }
  Lim velocity_mode() const { return vel_.mode; }
  Lim gate_mode() const { return pi_.mode; }

 private:
  // Unclamped PI output el/r + xi.
  template <class S>
  S pi_out(const S* x) const {
    return vel_.out(x[E], p_.VELM, -p_.VELM) / p_.r + x[XI];
  }
  std::array<double, 7> local(const double* y) const;

 public:
  static constexpr double kGateLeakPu = 1e-4;
  // The gate the water sees (see the header comment), and its inverse for the initialisation.
  template <class S>
  static S hydraulic_gate(const S& g) {
    using std::sqrt;
    return 0.5 * (g + sqrt(g * g + 4 * kGateLeakPu * kGateLeakPu));
  }
  static double gate_for_hydraulic(double gh) { return gh - kGateLeakPu * kGateLeakPu / gh; }

 private:

  std::string gen_id_;
  HygovParams p_;
  double Pref_ = 0;
  StaticClamp vel_, pi_;
  engine::Schedule<double> steps_;  // set-point steps, pu
};

template <class S>
void GovernorHydro::eval(double, const S* x, const S* xp, S* f) const {
  const S dw = x[OMEGA] - 1.0;
  const S err = Pref_ - dw - p_.R * x[C];
  f[E] = p_.Tf > 0 ? S(p_.Tf * xp[E] - (err - x[E])) : S(x[E] - err);
  const S el = vel_.out(x[E], p_.VELM, -p_.VELM);
  f[XI] = pi_.mode != Lim::Free ? S(xp[XI]) : S(p_.Tr * xp[XI] - el / p_.r);
  f[C] = x[C] - pi_.out(pi_out(x), p_.Gmax, p_.Gmin);
  f[G] = p_.Tg > 0 ? S(p_.Tg * xp[G] - (x[C] - x[G])) : S(x[G] - x[C]);
  const S gh = hydraulic_gate(x[G]);
  const S h = (x[Q] / gh) * (x[Q] / gh);
  f[Q] = p_.Tw * xp[Q] - (p_.Hdam - h);
  f[PM] = x[PM] - (p_.At * h * (x[Q] - p_.qNL) - p_.Dturb * dw * x[G]);
}

}  // namespace tcsim::machines
