// TCSC module in the phasor (RMS) formulation: a series element between two buses whose
// reactance is the steady-state fundamental-frequency value X(beta) of the module's circuit
// (tcsc_circuit.hpp), beta = pi - alpha following the boost control (boost_control.hpp):
//
//   Tm kB_m' = kB(alpha) - kB_m                   measured boost (kB = X(pi - alpha)/X_C)
//   Tc xi'   = e,  e = kB_ref + dkB - kB_m        PI integrator (back-calculation at an order limit)
//   Tf alpha' = alpha_order - alpha                firing/response lag
//   I_from = (V_from - V_to) / (-j X),  I_to = -I_from     currents drawn from the buses
//
// Tm = 0 or Tf = 0 makes that lag algebraic. The circuit is assumed at nominal frequency (the
// phasor network's frame). Initialised at kB = kB_ref (the power flow placed it at kB_ref X_C).
//
// Ports: bus.<from>.vr/vi, bus.<to>.vr/vi, optionally the dkB variable of a supplementary
// controller. Owns tcsc.<id>.kb_m, .xi, .alpha.
#pragma once

#include <string>
#include <vector>

#include "engine/block.hpp"
#include "tcsc/boost_control.hpp"
#include "tcsc/tcsc_params.hpp"

namespace tcsim::tcsc {

class TcscPhasor : public engine::Block<TcscPhasor, 8, 7> {
 public:
  enum Local { KBM, XI, ALPHA, VFR, VFI, VTR, VTI, DKB };

  // z_base_ohm: impedance base of the buses (kV^2 / S_base); dkb_var: full variable name of the
  // supplementary input, empty for none.
  TcscPhasor(const TcscSpec& spec, std::string from_bus, std::string to_bus, double f_hz,
             double z_base_ohm, double s_base_mva, std::string dkb_var = {});
  std::string kind() const override { return "tcsc"; }
  void declare(engine::Layout& l) override;
  void connect(const engine::Layout& l) override;
  int init_rank() const override { return 1; }  // after the buses, before controllers read dkB
  void initialise(double t0, double* y, double* yp) override;

  template <class S>
  void eval(double t, const S* x, const S* xp, S* f) const;

  int num_roots() const override { return BoostControl::kRoots; }
  void roots(double t, const double* y, const double* yp, double* g) const override;
  int root_direction(int i) const override { return ctl_.root_direction(i); }
  bool on_root(int i, int dir, double, double*, double*) override { return ctl_.on_root(i, dir); }
  // Both clamps are static and the back-calculation term is zero on the limit (y_sat = y), so
  // the two modes agree at every root (Component::root_keeps_consistency).
  bool root_keeps_consistency(int) const override { return true; }
  bool settle_modes(double t, const double* y, const double* yp) override;

  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override;

  const TcscCircuit& circuit() const { return circuit_; }
  const BoostControl& control() const { return ctl_; }

 private:
  double dkb_at(const double* y) const { return dkb_var_.empty() ? 0.0 : y[var_[DKB]]; }

  TcscCircuit circuit_;
  BoostControl ctl_;
  std::string from_, to_, dkb_var_;
  double z_base_, s_base_;
};

template <class S>
void TcscPhasor::eval(double, const S* x, const S* xp, S* f) const {
  const BoostControlParams& p = ctl_.params();
  const S dkb_in = dkb_var_.empty() ? S(0.0) : x[DKB];
  const S kb = circuit_.kb(S(M_PI - x[ALPHA]));
  const S e = ctl_.error(dkb_in, x[KBM]);
  f[KBM] = p.Tm > 0 ? S(p.Tm * xp[KBM] - (kb - x[KBM])) : S(x[KBM] - kb);
  f[XI] = ctl_.integrator_residual(e, x[XI], xp[XI]);
  const S order = ctl_.alpha_order(e, x[XI]);
  f[ALPHA] = p.Tf > 0 ? S(p.Tf * xp[ALPHA] - (order - x[ALPHA])) : S(x[ALPHA] - order);
  // Series admittance 1/(-jX) = j/X (X capacitive positive, pu on the bus base).
  const S b = z_base_ / (kb * circuit_.xc_ohm());
  const S dvr = x[VFR] - x[VTR], dvi = x[VFI] - x[VTI];
  f[3] = -b * dvi;  // Re(j b dV)
  f[4] = b * dvr;   // Im(j b dV)
  f[5] = b * dvi;
  f[6] = -b * dvr;
}

}  // namespace tcsim::tcsc
