// PSS/E IEEEST stabiliser (PSS/E Model Library, IEEEST; IEEE Std 421.5-1981 / the PSS/E "IEEE
// stabilizing model"; the same diagram on the PowerWorld and ANDES IEEEST pages):
//
//   u   = input signal by ICS (pss_input.hpp), IB the remote bus of a bus-voltage input
//   yF  = (1 + A5 s + A6 s^2) / ((1 + A1 s + A2 s^2)(1 + A3 s + A4 s^2)) u     4th-order filter
//   y1  = (1 + s T1)/(1 + s T2) yF,   y2 = (1 + s T3)/(1 + s T4) y1             two lead-lags
//   yW  = KS s T5/(1 + s T6) y2                                                 washout
//   VSS = clamp(yW, LSMIN, LSMAX)                                               static limit
//   vs  = VSS while VCL < VCT < VCU, else 0     (VCU = 0 / VCL = 0: that side not used)
//
// The filter is realised as one transfer function N(s)/D(s), D = (1 + A1 s + A2 s^2)(1 + A3 s
// + A4 s^2) multiplied out, in controllable canonical form: with n = deg D, states z1..zn,
// z_k' = z_(k+1), d_n z_n' = u - sum_k d_k z_(k+1), output sum_k N_k z1^(k). A zero coefficient
// lowers the order instead of dividing by zero (all A's zero: yF = u, PSS/E's "filter not
// used"); only deg N > deg D, an improper filter, is rejected. Zero lags (T2, T4) make their
// lead-lag algebraic; T2 = 0 with T1 != 0 is an improper lead and rejected (likewise T4/T3).
// T6 > 0: the washout's pole (T5 = 0 gives a zero output, as the formula says).
//
// The output limit is static (LSMAX/LSMIN clamp the washout output; nothing upstream holds), as
// PSS/E draws it. The cut-off switches the output to 0 and back by root events on VCT; the
// states run on while it is cut.
//
// Ports: owns pss.<id>.vs (the exciter's supplementary input Vs); reads gen.<id>.omega,
// gen.<id>.pe, gen.<id>.pm as its code needs them, the input bus bus.<IB or own>.vr/vi and the
// generator's bus for VCT. Initialises after the machine (init_rank 2, added before the
// exciter): every state at its steady state for the input's initial value, output 0.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/block.hpp"
#include "engine/limiter.hpp"
#include "machines/pss_ieeest_params.hpp"
#include "machines/pss_input.hpp"

namespace tcsim::machines {

class PssIeeest : public engine::Block<PssIeeest, 15, 8> {
 public:
  enum Local { Z1, Z2, Z3, Z4, L1, L2, W, VS, OMEGA, PE, PM, VRS, VIS, VRT, VIT };

  // `bus` is the generator's bus id; a nonzero IB names the input bus of a bus-voltage input.
  PssIeeest(std::string gen_id, std::string bus, IeeestParams p);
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

  int filter_order() const { return n_; }
  engine::Lim limit_mode() const { return out_.clamp.mode; }
  bool cut_off() const { return out_.is_cut(); }

 private:
  template <class S>
  struct Sig {
    S u, zdot_n, yf, y1, y2, in_w, yw, vct;
  };
  template <class S>
  Sig<S> sig(const S* x) const;
  Sig<double> sig_at(const double* y) const;

  std::string gen_id_, bus_, input_bus_;
  IeeestParams p_;
  PssSignal input_ = PssSignal::Speed;
  int n_ = 0, m_ = 0;            // filter denominator and numerator degrees
  std::array<double, 5> d_{};    // D(s) coefficients, d_[0] = 1
  std::array<double, 3> num_{};  // N(s) coefficients, num_[0] = 1
  PssOutputStage out_;
};

template <class S>
PssIeeest::Sig<S> PssIeeest::sig(const S* x) const {
  using std::sqrt;
  Sig<S> s;
  s.u = pss_signal_value(input_, x[OMEGA], x[PE], x[PM], x[VRS], x[VIS]);
  if (n_ == 0) {
    s.zdot_n = S(0.0);
    s.yf = s.u;
  } else {
    S acc = s.u;
    for (int k = 0; k < n_; ++k) acc -= d_[k] * x[Z1 + k];
    s.zdot_n = acc / d_[n_];
    s.yf = S(0.0);
    for (int k = 0; k <= m_ && k < n_; ++k) s.yf += num_[k] * x[Z1 + k];
    if (m_ == n_) s.yf += num_[m_] * s.zdot_n;
  }
  s.y1 = lead_lag_output(p_.T1, p_.T2, s.yf, x[L1]);
  s.y2 = lead_lag_output(p_.T3, p_.T4, s.y1, x[L2]);
  s.in_w = p_.KS * s.y2;
  s.yw = p_.T5 / p_.T6 * (s.in_w - x[W]);
  s.vct = sqrt(x[VRT] * x[VRT] + x[VIT] * x[VIT]);
  return s;
}

template <class S>
void PssIeeest::eval(double, const S* x, const S* xp, S* f) const {
  const Sig<S> s = sig(x);
  for (int k = 0; k < 4; ++k) {
    if (k + 1 < n_)
      f[Z1 + k] = xp[Z1 + k] - x[Z1 + k + 1];
    else if (k + 1 == n_)
      f[Z1 + k] = xp[Z1 + k] - s.zdot_n;
    else
      f[Z1 + k] = x[Z1 + k];  // beyond the filter's order: identically 0
  }
  f[L1] = lead_lag_residual(p_.T2, s.yf, x[L1], xp[L1]);
  f[L2] = lead_lag_residual(p_.T4, s.y1, x[L2], xp[L2]);
  f[W] = p_.T6 * xp[W] - (s.in_w - x[W]);
  f[VS] = out_.is_cut() ? S(x[VS]) : S(x[VS] - out_.out(s.yw));
}

}  // namespace tcsim::machines
