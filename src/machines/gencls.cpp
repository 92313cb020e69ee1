#include "machines/gencls.hpp"

#include <cmath>


namespace tcsim::machines {

using cplx = std::complex<double>;
using engine::VarType;

Gencls::Gencls(std::string id, const GenclsParams& params, const PsseMachineSetup& setup)
    : Block(std::move(id)),
      p_(params),
      setup_(setup),
      io_("gen." + this->id() + ": ", params, setup, params.Xd_p_pu, true),
      infinite_(params.H_s == 0) {}

void Gencls::declare(engine::Layout& l) {
  const auto D = VarType::Differential, A = VarType::Algebraic;
  // H = 0: angle and speed are held, so they are algebraic.
  const auto R = infinite_ ? A : D;
  declare_own(l, {{"delta", R}, {"omega", R}, {"ir", A}, {"ii", A}, {"pe", A}});
}

void Gencls::connect(const engine::Layout& l) { connect_psse_ports<Gencls>(l, name(), setup_.bus, var_, eq_); }

void Gencls::initialise(double /*t0*/, double* y, double* yp) {
  const cplx v = io_.v0(), i = io_.i0();
  const cplx e = v + cplx(p_.Ra_pu, p_.Xd_p_pu) * i;
  e_mag_ = std::abs(e);
  delta0_ = std::arg(e);
  pm0_ = (e * std::conj(i)).real();
  y[var_[delta]] = delta0_;
  y[var_[omega]] = 1.0;
  y[var_[ir]] = i.real();
  y[var_[ii]] = i.imag();
  y[var_[pe]] = (v * std::conj(i)).real();
  for (int k = 0; k < pm; ++k) yp[var_[k]] = 0.0;
  y[var_[pm]] = pm0_;
}

void Gencls::signal_names(std::vector<std::string>& names) const {
  PsseMachineInterface::common_signal_names(name(), names);
}

void Gencls::picked_signals(double, const double* y, const double*, const char* picked, double* out) const {
  io_.common_signals(y[var_[delta]], y[var_[omega]], {y[var_[vr]], y[var_[vi]]},
                     {y[var_[ir]], y[var_[ii]]}, picked, out);
}

}  // namespace tcsim::machines
