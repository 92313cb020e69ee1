// Boost control of a thyristor-level TCSC module (EMT): the paper's PI (boost_control.hpp, the
// same code as the phasor model's) on a fundamental-frequency measurement of the boost, setting
// the firing angle that tcsc_emt_module.hpp fires at.
//
// Measurement: one-cycle Fourier integrals of the capacitor voltage and the line current,
// synchronised to the line-current angle theta = omega_0 t + phi (i ~ I cos theta, as in
// tcsc_emt_module.hpp), updated every half cycle:
//   S_v' = v_C e^{-j theta},  S_i' = i e^{-j theta}    (four real running integrals)
// At every theta = k pi (root of sin theta) the half-cycle integrals are banked and reset; the
// last two halves make one full cycle, V1/I1 = Z and kB = -Im(Z)/X_C. Between updates the
// measurement is held (a digital controller's sample), so it carries the one-cycle DFT's delay
// itself: the phasor model's lag Tm, which stands for it, and the firing lag Tf, which stands for
// the valves' discrete response, are not applied here (the valves are modelled).
//
//   kb_m  = the held measurement (kB_ref until a full cycle has been measured)
//   Tc xi' = e (+ back-calculation while the order is clamped), e = kB_ref + dkB - kb_m
//   alpha = clamp(alpha_0 - scale (Kp e + xi), alpha_min, alpha_max)
//
// Ports: the module's tcsc.<id>.vc, the line current, the phase phi, optionally a dkB variable.
// Owns tcsc.<id>.kb_m, .xi, .alpha and the four integrals.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "engine/block.hpp"
#include "tcsc/boost_control.hpp"
#include "tcsc/tcsc_circuit.hpp"

namespace tcsim::tcsc {

class TcscEmtBoost : public engine::Block<TcscEmtBoost, 11, 7> {
 public:
  enum Local { KBM, XI, ALPHA, SVC, SVS, SIC, SIS, VC, ILINE, PHASE, DKB };

  TcscEmtBoost(std::string id, const TcscCircuit& circuit, const BoostControlParams& p,
               double kb_ref, std::string vc_var, std::string line_current_var,
               std::string phase_var, std::string dkb_var = {});
  std::string kind() const override { return "tcsc"; }
  void declare(engine::Layout& l) override;
  void connect(const engine::Layout& l) override;
  int init_rank() const override { return 2; }  // after the module has its periodic state
  void initialise(double t0, double* y, double* yp) override;

  template <class S>
  void eval(double t, const S* x, const S* xp, S* f) const;

  int num_roots() const override { return BoostControl::kRoots + 1; }
  void roots(double t, const double* y, const double* yp, double* g) const override;
  int root_direction(int i) const override {
    return i < BoostControl::kRoots ? ctl_.root_direction(i) : 0;
  }
  bool on_root(int i, int direction, double t, double* y, double* yp) override;
  // Every root keeps the point consistent: the clamps switch where their modes agree, and the
  // half-cycle bank writes the jumps it causes (on_root).
  bool root_keeps_consistency(int) const override { return true; }
  bool settle_modes(double t, const double* y, const double* yp) override;

  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override;

  // The firing angle a module at kB_ref fires at (rad): the alpha_var it reads.
  double alpha0() const { return ctl_.alpha0(); }
  std::string alpha_var() const { return name() + ".alpha"; }
  int var(Local k) const { return var_[k]; }

 private:
  double dkb_at(const double* y) const { return dkb_var_.empty() ? 0.0 : y[var_[DKB]]; }

  TcscCircuit circuit_;
  BoostControl ctl_;
  std::string vc_var_, line_current_var_, phase_var_, dkb_var_;
  double kb_held_ = 1;
  std::complex<double> half_v_prev_, half_i_prev_;
  int halves_seen_ = 0;  // a full cycle is measured once two whole halves are banked
};

template <class S>
void TcscEmtBoost::eval(double t, const S* x, const S* xp, S* f) const {
  using std::cos;
  using std::sin;
  const S dkb_in = dkb_var_.empty() ? S(0.0) : x[DKB];
  const S e = ctl_.error(dkb_in, x[KBM]);
  f[KBM] = x[KBM] - kb_held_;
  f[XI] = ctl_.integrator_residual(e, x[XI], xp[XI]);
  f[ALPHA] = x[ALPHA] - ctl_.alpha_order(e, x[XI]);
  const S th = circuit_.omega() * t + x[PHASE];
  const S c = cos(th), s = sin(th);
  f[SVC] = xp[SVC] - x[VC] * c;
  f[SVS] = xp[SVS] + x[VC] * s;  // imaginary part of v e^{-j theta}
  f[SIC] = xp[SIC] - x[ILINE] * c;
  f[SIS] = xp[SIS] + x[ILINE] * s;
}

}  // namespace tcsim::tcsc
