// PSS/E ST2CUT dual-input stabiliser (PSS/E Model Library, ST2CUT; the same diagram on the
// PowerWorld and ANDES ST2CUT pages):
//
//   u1 = signal ICS1 (bus IB1),  u2 = signal ICS2 (bus IB2)     codes in pss_input.hpp, 0: none
//   t1 = K1/(1 + s T1) u1,  t2 = K2/(1 + s T2) u2                input transducers (T = 0: gain)
//   yW = s T3/(1 + s T4) (t1 + t2)                               washout
//   y  = (1 + s T5)/(1 + s T6) (1 + s T7)/(1 + s T8) (1 + s T9)/(1 + s T10) yW    three lead-lags
//   VSS = clamp(y, LSMIN, LSMAX)                                 static limit
//   vs  = VSS while VCL < VCT < VCU, else 0   (VCU = 0 / VCL = 0: that side not used)
//
// Zero lags make their block algebraic (T1/T2: a pure gain; T6, T8, T10: the lead-lag passes its
// input, with its lead necessarily 0, else it is rejected as improper). T4 > 0 is the washout's
// pole. The DYR order (ICS1, IB1, ICS2, IB2, K1, K2, T1..T10, LSMAX, LSMIN, VCU, VCL) was checked
// against ieee14.dyr and wecc_full.dyr of the ANDES cases (e.g. WECC bus 8: K1 = 10, T3 = T4 = 3,
// T5..T10 = 0.15/0.05 three times, limits +-0.05).
//
// Ports: owns pss.<id>.vs; reads the generator's omega/pe/pm and bus voltages as its codes need
// them and its own bus for VCT. Initialises after the machine (init_rank 2, added before the
// exciter): transducers at K u0, washout state at t1 + t2, lead-lags at 0, output 0.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/block.hpp"
#include "engine/limiter.hpp"
#include "machines/pss_input.hpp"
#include "machines/pss_st2cut_params.hpp"

namespace tcsim::machines {

class PssSt2cut : public engine::Block<PssSt2cut, 16, 7> {
 public:
  enum Local { T1S, T2S, W, LL1, LL2, LL3, VS, OMEGA, PE, PM, VR1, VI1, VR2, VI2, VRT, VIT };

  PssSt2cut(std::string gen_id, std::string bus, St2cutParams p);
  std::string kind() const override { return "pss"; }
  static std::string output(const std::string& gen_id) { return "pss." + gen_id + ".vs"; }
  void declare(engine::Layout& l) override;
  void connect(const engine::Layout& l) override;
  int init_rank() const override { return 2; }
  void initialise(double t0, double* y, double* yp) override;

  template <class S>
  void eval(double t, const S* x, const S* xp, S* f) const;

  int num_roots() const override { return PssOutputStage::kRoots; }
  void roots(double t, const double* y, const double* yp, double* g) const override;
  int root_direction(int i) const override;
  bool on_root(int i, int direction, double t, double* y, double* yp) override;
  bool root_keeps_consistency(int i) const override { return PssOutputStage::keeps_consistency(i); }
  bool settle_modes(double t, const double* y, const double* yp) override;

  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override;

  engine::Lim limit_mode() const { return out_.clamp.mode; }
  bool cut_off() const { return out_.is_cut(); }

 private:
  template <class S>
  struct Sig {
    S u1, u2, t1, t2, yw, y1, y2, y3, vct;
  };
  template <class S>
  Sig<S> sig(const S* x) const;
  Sig<double> sig_at(const double* y) const;

  std::string gen_id_, bus_, bus1_, bus2_;
  St2cutParams p_;
  PssSignal in1_ = PssSignal::Speed, in2_ = PssSignal::None;
  PssOutputStage out_;
};

template <class S>
PssSt2cut::Sig<S> PssSt2cut::sig(const S* x) const {
  using std::sqrt;
  Sig<S> s;
  s.u1 = pss_signal_value(in1_, x[OMEGA], x[PE], x[PM], x[VR1], x[VI1]);
  s.u2 = pss_signal_value(in2_, x[OMEGA], x[PE], x[PM], x[VR2], x[VI2]);
  s.t1 = p_.T1 > 0 ? x[T1S] : S(p_.K1 * s.u1);
  s.t2 = p_.T2 > 0 ? x[T2S] : S(p_.K2 * s.u2);
  s.yw = p_.T3 / p_.T4 * (s.t1 + s.t2 - x[W]);
  s.y1 = lead_lag_output(p_.T5, p_.T6, s.yw, x[LL1]);
  s.y2 = lead_lag_output(p_.T7, p_.T8, s.y1, x[LL2]);
  s.y3 = lead_lag_output(p_.T9, p_.T10, s.y2, x[LL3]);
  s.vct = sqrt(x[VRT] * x[VRT] + x[VIT] * x[VIT]);
  return s;
}

template <class S>
void PssSt2cut::eval(double, const S* x, const S* xp, S* f) const {
  const Sig<S> s = sig(x);
  f[T1S] = p_.T1 > 0 ? S(p_.T1 * xp[T1S] - (p_.K1 * s.u1 - x[T1S])) : S(x[T1S] - p_.K1 * s.u1);
  f[T2S] = p_.T2 > 0 ? S(p_.T2 * xp[T2S] - (p_.K2 * s.u2 - x[T2S])) : S(x[T2S] - p_.K2 * s.u2);
  f[W] = p_.T4 * xp[W] - (s.t1 + s.t2 - x[W]);
  f[LL1] = lead_lag_residual(p_.T6, s.yw, x[LL1], xp[LL1]);
  f[LL2] = lead_lag_residual(p_.T8, s.y1, x[LL2], xp[LL2]);
  f[LL3] = lead_lag_residual(p_.T10, s.y2, x[LL3], xp[LL3]);
  f[VS] = out_.is_cut() ? S(x[VS]) : S(x[VS] - out_.out(s.y3));
}

}  // namespace tcsim::machines
