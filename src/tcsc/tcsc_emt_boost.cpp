#include "tcsc/tcsc_emt_boost.hpp"

#include <cmath>

namespace tcsim::tcsc {

TcscEmtBoost::TcscEmtBoost(std::string id, const TcscCircuit& circuit, const BoostControlParams& p,
                           double kb_ref, std::string vc_var, std::string line_current_var,
                           std::string phase_var, std::string dkb_var)
    : Block(std::move(id)),
      circuit_(circuit),
      ctl_(p, kb_ref, M_PI - circuit.beta_for_kb(kb_ref)),
      vc_var_(std::move(vc_var)),
      line_current_var_(std::move(line_current_var)),
      phase_var_(std::move(phase_var)),
      dkb_var_(std::move(dkb_var)),
      kb_held_(kb_ref) {}

void TcscEmtBoost::declare(engine::Layout& l) {
  declare_own(l, {{"kb_m", engine::VarType::Algebraic},
                  {"xi", engine::VarType::Differential},
                  {"alpha", engine::VarType::Algebraic},
                  {"dft_vc_re", engine::VarType::Differential},
                  {"dft_vc_im", engine::VarType::Differential},
                  {"dft_i_re", engine::VarType::Differential},
                  {"dft_i_im", engine::VarType::Differential}});
}

void TcscEmtBoost::connect(const engine::Layout& l) {
  var_[VC] = l.require(vc_var_, name());
  var_[ILINE] = l.require(line_current_var_, name());
  var_[PHASE] = l.require(phase_var_, name());
  var_[DKB] = dkb_var_.empty() ? var_[KBM] : l.require(dkb_var_, name());
}

void TcscEmtBoost::initialise(double t0, double* y, double* yp) {
  y[var_[KBM]] = kb_held_;
  y[var_[XI]] = 0.0;
  y[var_[ALPHA]] = ctl_.alpha0();
  for (Local k : {XI, SVC, SVS, SIC, SIS}) yp[var_[k]] = 0.0;
  for (Local k : {SVC, SVS, SIC, SIS}) y[var_[k]] = 0.0;
  // The integrals start mid half-cycle: the first bank is partial and is discarded.
  halves_seen_ = -1;
  ctl_.settle(dkb_at(y), y[var_[KBM]], 0.0);
  const double th = circuit_.omega() * t0 + y[var_[PHASE]];
  const double c = std::cos(th), s = std::sin(th);
  yp[var_[SVC]] = y[var_[VC]] * c;
  yp[var_[SVS]] = -y[var_[VC]] * s;
  yp[var_[SIC]] = y[var_[ILINE]] * c;
  yp[var_[SIS]] = -y[var_[ILINE]] * s;
}

void TcscEmtBoost::roots(double t, const double* y, const double*, double* g) const {
  ctl_.roots(dkb_at(y), y[var_[KBM]], y[var_[XI]], g);
  g[BoostControl::kRoots] = std::sin(circuit_.omega() * t + y[var_[PHASE]]);
}

bool TcscEmtBoost::on_root(int i, int direction, double, double* y, double* yp) {
  if (i < BoostControl::kRoots) return ctl_.on_root(i, direction);
  // Half-cycle boundary: bank this half's integrals, and with the previous half form the
  // one-cycle fundamentals.
  const std::complex<double> hv(y[var_[SVC]], y[var_[SVS]]), hi(y[var_[SIC]], y[var_[SIS]]);
  for (Local k : {SVC, SVS, SIC, SIS}) y[var_[k]] = 0.0;
  ++halves_seen_;
  if (halves_seen_ >= 2) {
    const std::complex<double> v1 = hv + half_v_prev_, i1 = hi + half_i_prev_;
    if (std::abs(i1) > 0) kb_held_ = -(v1 / i1).imag() / circuit_.xc_ohm();
  }
  if (halves_seen_ >= 1) {
    half_v_prev_ = hv;
    half_i_prev_ = hi;
  }
  // The reset is a jump of differential states with y' unchanged. The new measurement changes
  // the held kb_m's equation; kb_m, the order alpha (both algebraic) and the integrator's
  // derivative jump with it and are written here, so the point stays consistent
  // (root_keeps_consistency): Tc xi' - e is linear in xi', and its residual at xi' = 0 gives xi'.
  // A new order beyond a limit leaves the clamp to settle_modes, whose pass solves.
  y[var_[KBM]] = kb_held_;
  const double e = ctl_.error(dkb_at(y), kb_held_), xi = y[var_[XI]];
  y[var_[ALPHA]] = ctl_.alpha_order(e, xi);
  yp[var_[XI]] = -ctl_.integrator_residual(e, xi, 0.0) / ctl_.params().Tc;
  return true;
}

bool TcscEmtBoost::settle_modes(double, const double* y, const double*) {
  return ctl_.settle(dkb_at(y), y[var_[KBM]], y[var_[XI]]);
}

void TcscEmtBoost::signal_names(std::vector<std::string>& names) const {
  const std::string p = name() + ".";
  names.push_back(p + "kb");
  names.push_back(p + "alpha_deg");
  names.push_back(p + "dkb");
}

void TcscEmtBoost::signals(double, const double* y, const double*, double* out) const {
  out[0] = y[var_[KBM]];
  out[1] = y[var_[ALPHA]] * 180 / M_PI;
  out[2] = ctl_.dkb(dkb_at(y));
}

}  // namespace tcsim::tcsc
