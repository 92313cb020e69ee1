// HYGOV hydro governor and turbine (PSS/E HYGOV without deadband; PES-TR1 2013 §3 "HYGOV";
// CIM GovHydro1; structure as in Dynawo HyGov.mo and ANDES hygov.py, ../shared/data/models.md):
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
// phase), then +1 in steady state. The flow divides by the gate: keep Gmin > 0 if the gate may
// close fully. Per unit on the machine base (turbine base = machine base).
//
// Ports: reads gen.<id>.omega, owns gen.<id>.pm. Initialises after the machine (init_rank 2):
// h0 = Hdam, q0 from pm0, g0 = c0 = xi0 = q0/sqrt(Hdam), e0 = 0, Pref = dw0 + R g0.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/block.hpp"
#include "io/fields.hpp"
#include "machines/exciter_governor_limits.hpp"

namespace tcsim::machines {

// Defaults: the CIM GovHydro1 typical values (../shared/data/models.md).
struct HygovParams {
  double R = 0.04, r = 0.3;  // permanent / temporary droop
  double Tr = 5.0, Tf = 0.05, Tg = 0.5;
  double VELM = 0.2;
  double Gmax = 1.0, Gmin = 0.0;
  double Tw = 1.0;
  double At = 1.2, Dturb = 0.5, qNL = 0.08, Hdam = 1.0;

  template <class V> void fields(V& v) {
    using io::Num;
    v.num("R_pu", R, Num{.def = 0.04, .min = 0, .min_open = true, .doc = "permanent droop"});
    v.num("r_pu", r, Num{.def = 0.3, .min = 0, .min_open = true, .doc = "temporary droop"});
    v.num("Tr_s", Tr, Num{.def = 5.0, .min = 0, .min_open = true, .doc = "governor (dashpot reset) time constant"});
    v.num("Tf_s", Tf, Num{.def = 0.05, .min = 0, .doc = "filter time constant"});
    v.num("Tg_s", Tg, Num{.def = 0.5, .min = 0, .doc = "gate servomotor time constant"});
    v.num("VELM_pu_s", VELM, Num{.def = 0.2, .min = 0, .min_open = true, .doc = "gate velocity limit"});
    v.num("Gmax_pu", Gmax, Num{.def = 1.0, .doc = "maximum gate opening"});
    v.num("Gmin_pu", Gmin, Num{.def = 0.0, .min = 0, .doc = "minimum gate opening"});
    v.num("Tw_s", Tw, Num{.def = 1.0, .min = 0, .min_open = true, .doc = "water inertia time constant"});
    v.num("At_pu", At, Num{.def = 1.2, .min = 0, .min_open = true, .doc = "turbine gain"});
    v.num("Dturb_pu", Dturb, Num{.def = 0.5, .min = 0, .doc = "turbine damping"});
    v.num("qNL_pu", qNL, Num{.def = 0.08, .min = 0, .doc = "no-load flow"});
    v.num("Hdam_pu", Hdam, Num{.def = 1.0, .min = 0, .min_open = true, .doc = "head at the dam"});
  }
  void validate() const;
};

class GovernorHydro : public engine::Block<GovernorHydro, 7, 6> {
 public:
  enum Local { E, XI, C, G, Q, PM, OMEGA };

  GovernorHydro(std::string gen_id, HygovParams p);
  std::string kind() const override { return "governor"; }
  void declare(engine::Layout& l) override;
  void connect(const engine::Layout& l) override;
  int init_rank() const override { return 2; }
  void initialise(double* y, double* yp) override;

  template <class S>
  void eval(double t, const S* x, const S* xp, S* f) const;

  int num_roots() const override { return 4; }
  void roots(double t, const double* y, const double* yp, double* g) const override;
  int root_direction(int i) const override;
  bool on_root(int i, int direction, double t, double* y, double* yp) override;
  bool settle_modes(double t, const double* y, const double* yp) override;
  double next_event_time(double t) const override;
  bool on_time_event(double t, double* y, double* yp) override;

  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override;

  void add_pref_step(double t, double delta_pu) { steps_.push_back({t, delta_pu}); }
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

  std::string gen_id_;
  HygovParams p_;
  double Pref_ = 0;
  StaticClamp vel_, pi_;
  struct Step {
    double t, delta;
  };
  std::vector<Step> steps_;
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
  const S h = (x[Q] / x[G]) * (x[Q] / x[G]);
  f[Q] = p_.Tw * xp[Q] - (p_.Hdam - h);
  f[PM] = x[PM] - (p_.At * h * (x[Q] - p_.qNL) - p_.Dturb * dw * x[G]);
}

}  // namespace tcsim::machines
