#include "tcsc/tcsc_phasor.hpp"

#include <fmt/format.h>

#include <complex>
#include <stdexcept>

#include "model/terminal.hpp"

namespace tcsim::tcsc {

TcscPhasor::TcscPhasor(const TcscSpec& spec, std::string from_bus, std::string to_bus, double f_hz,
                       double z_base_ohm, double s_base_mva, std::string dkb_var)
    : Block(spec.id), circuit_(spec.circuit(f_hz)), from_(std::move(from_bus)),
      to_(std::move(to_bus)), dkb_var_(std::move(dkb_var)), z_base_(z_base_ohm), s_base_(s_base_mva) {
  circuit_.validate();
  const double alpha0 = initial_firing_angle(spec, circuit_);
  ctl_ = BoostControl(spec.control, spec.kb_ref, alpha0);
}

void TcscPhasor::declare(engine::Layout& l) {
  // A zero lag makes its variable algebraic (same variable, equation y = u).
  auto type = [](double T) { return T > 0 ? engine::VarType::Differential : engine::VarType::Algebraic; };
  const auto& p = ctl_.params();
  declare_own(l, {{"kb_m", type(p.Tm)}, {"xi", engine::VarType::Differential}, {"alpha", type(p.Tf)}});
}

void TcscPhasor::connect(const engine::Layout& l) {
  var_[VFR] = l.require(model::bus_vr(from_), name());
  var_[VFI] = l.require(model::bus_vi(from_), name());
  var_[VTR] = l.require(model::bus_vr(to_), name());
  var_[VTI] = l.require(model::bus_vi(to_), name());
  var_[DKB] = dkb_var_.empty() ? var_[KBM] : l.require(dkb_var_, name());
  for (int k = 0; k < 4; ++k) eq_[3 + k] = var_[VFR + k];
}

void TcscPhasor::initialise(double /*t0*/, double* y, double* yp) {
  y[var_[KBM]] = ctl_.kb_ref();
  y[var_[XI]] = 0.0;
  y[var_[ALPHA]] = ctl_.alpha0();
  for (int k : {KBM, XI, ALPHA}) yp[var_[k]] = 0.0;
  ctl_.settle(dkb_at(y), y[var_[KBM]], 0.0);
}

void TcscPhasor::roots(double, const double* y, const double*, double* g) const {
  ctl_.roots(dkb_at(y), y[var_[KBM]], y[var_[XI]], g);
}

bool TcscPhasor::settle_modes(double, const double* y, const double*) {
  return ctl_.settle(dkb_at(y), y[var_[KBM]], y[var_[XI]]);
}

void TcscPhasor::signal_names(std::vector<std::string>& names) const {
  for (const char* q : {"kb", "kb_m", "dkb", "alpha_deg", "beta_deg", "x_ohm", "p_mw", "q_mvar", "p_to_mw"})
    names.push_back(name() + "." + q);
}

void TcscPhasor::signals(double, const double* y, const double*, double* out) const {
  const double alpha = y[var_[ALPHA]], beta = M_PI - alpha;
  const double x_ohm = circuit_.x_ohm(beta);
  const std::complex<double> vf(y[var_[VFR]], y[var_[VFI]]), vt(y[var_[VTR]], y[var_[VTI]]);
  const std::complex<double> i = (vf - vt) / std::complex<double>(0.0, -x_ohm / z_base_);
  const auto sf = vf * std::conj(i) * s_base_, st = vt * std::conj(-i) * s_base_;
  out[0] = x_ohm / circuit_.xc_ohm();
  out[1] = y[var_[KBM]];
  out[2] = ctl_.dkb(dkb_at(y));
  out[3] = alpha * 180 / M_PI;
  out[4] = beta * 180 / M_PI;
  out[5] = x_ohm;
  out[6] = sf.real();
  out[7] = sf.imag();
  out[8] = st.real();
}

}  // namespace tcsim::tcsc
