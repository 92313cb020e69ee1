// Steam unit: GE mechanical-hydraulic speed governor driving an IEEE type 2 tandem-compound
// single-reheat turbine (IEEE Committee Report, "Dynamic Models for Steam and Hydro Turbines in
// Power System Studies", IEEE Trans. PAS-92, 1973, Fig. 4 (governor) and Fig. 7/8 (turbine)),
// written in the IEEEG1 structure (PSS/E, ANDES ieeeg1.py, CIM GovSteamIEEE1) that contains both:
//
//   speed relay   ys  = K (1 + s T2)/(1 + s T1) (omega - 1),   K = 1/R   (T2 = 0 for the GE relay)
//   servo rate    r   = (P0 - ys - gv) / T3,       Uc <= r <= Uo         static rate limits
//   gate / valve  gv' = r,                        Pmin <= gv <= Pmax    non-windup position limits
//   turbine       T4 x1' = gv - x1  (steam chest), T5 x2' = x1 - x2 (reheater),
//                 T6 x3' = x2 - x3  (crossover),  T7 x4' = x3 - x4 (double reheat; 0: algebraic)
//   PHP = K1 x1 + K3 x2 + K5 x3 + K7 x4,  PLP = K2 x1 + K4 x2 + K6 x3 + K8 x4,  pm = PHP + PLP
//
// Mapping to the 1973 report's GE governor: T1 = TSR (speed relay), T3 = TSM (servomotor), rate
// limits Uo/Uc on the servomotor, position limits Pmax/Pmin on the valve; P0 is the load
// reference (Pref). Type 2 tandem reheat: K1 = F_HP, K3 = F_IP, K5 = F_LP with T4 = T_CH,
// T5 = T_RH, T6 = T_CO, T7 = 0. On a tandem-compound shaft the HP and LP parts add (the K's should
// sum to 1 so that pm = gv in steady state; they are used as given, not renormalised).
// Per unit on the machine base, speed deviation omega - 1 in pu.
//
// Ports: reads gen.<id>.omega, owns gen.<id>.pm. Initialises after the machine (init_rank 2):
// gv0 = pm0 / sum(K), P0 = gv0 + K (omega0 - 1).
#pragma once

#include <string>
#include <vector>

#include "engine/block.hpp"
#include "engine/schedule.hpp"
#include "machines/governor_steam_params.hpp"
#include "engine/limiter.hpp"

namespace tcsim::machines {

using engine::Lim;
using engine::NonWindup;
using engine::StaticClamp;

// Defaults: typical values of the 1973 report / Kundur Table 9.x for a tandem reheat unit, quoted
// from memory (F_HP 0.3, F_IP 0.3, F_LP 0.4, T_CH 0.3, T_RH 7, T_CO 0.5); a case should state its own.

class GovernorSteam : public engine::Block<GovernorSteam, 8, 7> {
 public:
  enum Local { XS, GV, X1, X2, X3, X4, PM, OMEGA };

  GovernorSteam(std::string gen_id, SteamGovParams p);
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
  // Static rate limits and the non-windup valve limit (engine/limiter.hpp): consistent.
  bool root_keeps_consistency(int) const override { return true; }
  bool settle_modes(double t, const double* y, const double* yp) override;
  double next_event_time(double t) const override;
  bool on_time_event(double t, double* y, double* yp) override;

  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override;

  void add_pref_step(double t, double delta_pu) { steps_.add(t, delta_pu); }
  double pref() const { return P0_; }
  Lim rate_mode() const { return rate_.mode; }
  Lim gate_mode() const { return gate_.mode; }

 private:
  template <class S>
  S rate(const S* x) const;  // unclamped servo rate r
  double rate_at(const double* y) const;
  bool relay_dyn() const { return p_.T1 > 0; }

  std::string gen_id_;
  SteamGovParams p_;
  double K_ = 20;  // 1/R
  double P0_ = 0;
  StaticClamp rate_;
  NonWindup gate_;
  engine::Schedule<double> steps_;  // set-point steps, pu
};

template <class S>
S GovernorSteam::rate(const S* x) const {
  const S dw = x[OMEGA] - 1.0;
  // Lead-lag K(1 + sT2)/(1 + sT1): ys = K (T2/T1 dw + (1 - T2/T1) xs), with T1 xs' = dw - xs.
  const S ys = relay_dyn() ? S(K_ * (p_.T2 / p_.T1 * dw + (1 - p_.T2 / p_.T1) * x[XS])) : S(K_ * x[XS]);
  return (P0_ - ys - x[GV]) / p_.T3;
}

template <class S>
void GovernorSteam::eval(double, const S* x, const S* xp, S* f) const {
  const S dw = x[OMEGA] - 1.0;
  f[XS] = relay_dyn() ? S(p_.T1 * xp[XS] - (dw - x[XS])) : S(x[XS] - dw);
  // Held at a position limit the valve relaxes onto it at the servo's own speed: gv' = 0 on the
  // limit exactly (on_root snaps it there), self-correcting after a re-initialisation.
  const S r = rate_.out(rate(x), p_.Uo, p_.Uc);
  f[GV] = gate_.held() ? S(xp[GV] - (gate_.limit(p_.Pmax, p_.Pmin) - x[GV]) / p_.T3) : S(xp[GV] - r);
  auto lag = [](double T, const S& y, const S& yd, const S& u) { return T > 0 ? S(T * yd - (u - y)) : S(y - u); };
  f[X1] = lag(p_.T4, x[X1], xp[X1], x[GV]);
  f[X2] = lag(p_.T5, x[X2], xp[X2], x[X1]);
  f[X3] = lag(p_.T6, x[X3], xp[X3], x[X2]);
  f[X4] = lag(p_.T7, x[X4], xp[X4], x[X3]);
  const S php = p_.K1 * x[X1] + p_.K3 * x[X2] + p_.K5 * x[X3] + p_.K7 * x[X4];
  const S plp = p_.K2 * x[X1] + p_.K4 * x[X2] + p_.K6 * x[X3] + p_.K8 * x[X4];
  f[PM] = x[PM] - (php + plp);
}

}  // namespace tcsim::machines
