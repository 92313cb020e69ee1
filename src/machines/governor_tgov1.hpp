// PSS/E TGOV1 steam turbine-governor (PSS/E Model Library, TGOV1; the same block diagram in IEEE
// PES-TR1 (2013) §2 and the PowerWorld / ANDES TGOV1 pages):
//
//   dw   = omega - 1                                   speed deviation, pu
//   u    = Pref - dw / R                                droop; PSS/E writes (Ref - dw)/R, Ref = R
//   Pref T1 x1' = u - x1,  VMIN <= x1 <= VMAX                valve lag, non-windup limits y    = (1
//   + s T2)/(1 + s T3) x1                     reheat lead-lag: T3 x2' = x1 - x2,
//                                                       y = T2/T3 x1 + (1 - T2/T3) x2
//   Pm   = y - Dt dw                                    turbine damping on the speed deviation
//
// Per unit on the machine base MBASE: R is pu speed per pu power of MBASE (a 5 % droop is
// R = 0.05 whatever the rating), VMAX/VMIN and Pm are pu of MBASE. Pref is kept in pu power
// (the valve position it asks for at synchronous speed), so a `pref_step` of 0.1 raises the
// steady-state Pm by 0.1 pu as for the other governors; PSS/E's Ref is R times it.
//
// Non-windup: PSS/E draws VMAX/VMIN on the T1 lag itself, so the valve state stops at the limit
// and leaves it as soon as u - x1 points back inside (IEEE 421.5-2005 Annex E.2). T1 = 0 makes the
// valve algebraic and the limit a static clamp on u; T3 = 0 makes the lead-lag a pass-through
// (T2 must then be 0). Pm is the turbine's mechanical power; the machine converts it to torque.
//
// Ports: reads gen.<id>.omega, owns gen.<id>.pm. Initialises after the machine (init_rank 2) from
// the Pm0 it wrote: x1 = x2 = Pm0 + Dt dw0, Pref = x1 + dw0/R; throws if x1 is outside the limits.
#pragma once

#include <string>
#include <vector>

#include "engine/block.hpp"
#include "engine/limiter.hpp"
#include "engine/schedule.hpp"
#include "machines/governor_tgov1_params.hpp"

namespace tcsim::machines {

class GovernorTgov1 : public engine::Block<GovernorTgov1, 4, 3> {
 public:
  enum Local { X1, X2, PM, OMEGA };

  GovernorTgov1(std::string gen_id, Tgov1Params p);
  std::string kind() const override { return "governor"; }
  void declare(engine::Layout& l) override;
  void connect(const engine::Layout& l) override;
  int init_rank() const override { return 2; }
  void initialise(double t0, double* y, double* yp) override;

  template <class S>
  void eval(double t, const S* x, const S* xp, S* f) const;

  int num_roots() const override { return 2; }
  void roots(double t, const double* y, const double* yp, double* g) const override;
  int root_direction(int i) const override;
  bool on_root(int i, int direction, double t, double* y, double* yp) override;
  // Its valve limit switches where both modes agree (engine/limiter.hpp).
  bool root_keeps_consistency(int) const override { return true; }
  bool settle_modes(double t, const double* y, const double* yp) override;
  double next_event_time(double t) const override { return steps_.next_after(t); }
  bool on_time_event(double t, double* y, double* yp) override;

  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override;

  void add_pref_step(double t, double delta_pu) { steps_.add(t, delta_pu); }
  double pref() const { return pref_; }
  engine::Lim valve_mode() const { return valve_dyn() ? valve_nw_.mode : valve_st_.mode; }

 private:
  bool valve_dyn() const { return p_.T1 > 0; }
  bool ll_dyn() const { return p_.T3 > 0; }
  template <class S>
  S demand(const S* x) const {  // valve demand u = Pref - dw/R
    return pref_ - (x[OMEGA] - 1.0) / p_.R;
  }
  double demand_at(const double* y) const;

  std::string gen_id_;
  Tgov1Params p_;
  double pref_ = 0;
  engine::NonWindup valve_nw_;
  engine::StaticClamp valve_st_;
  engine::Schedule<double> steps_;  // Pref steps, pu
};

template <class S>
void GovernorTgov1::eval(double, const S* x, const S* xp, S* f) const {
  const S u = demand(x);
  if (valve_dyn()) {
    // Held at a limit the lag relaxes onto it (x1' = 0 exactly where on_root left it).
    f[X1] = valve_nw_.held() ? S(p_.T1 * xp[X1] - (valve_nw_.limit(p_.VMAX, p_.VMIN) - x[X1]))
                             : S(p_.T1 * xp[X1] - (u - x[X1]));
  } else {
    f[X1] = x[X1] - valve_st_.out(u, p_.VMAX, p_.VMIN);
  }
  f[X2] = ll_dyn() ? S(p_.T3 * xp[X2] - (x[X1] - x[X2])) : S(x[X2] - x[X1]);
  const S y = ll_dyn() ? S(p_.T2 / p_.T3 * x[X1] + (1 - p_.T2 / p_.T3) * x[X2]) : x[X1];
  f[PM] = x[PM] - (y - p_.Dt * (x[OMEGA] - 1.0));
}

}  // namespace tcsim::machines
