#include "machines/gensal.hpp"

#include <cmath>
#include <stdexcept>


namespace tcsim::machines {

using cplx = std::complex<double>;
using engine::VarType;

namespace {

void validate(const std::string& who, const GensalParams& p) {
  auto fail = [&](const std::string& why) { throw std::invalid_argument(who + why); };
  if (!(p.Xl_pu < p.Xd_pp_pu))
    fail("Xl_pu must be below Xd_pp_pu (X''d > Xl: the subtransient flux needs a rotor part)");
  if (!(p.Xd_pp_pu <= p.Xd_p_pu && p.Xd_p_pu <= p.Xd_pu))
    fail("need Xd_pp_pu <= Xd_p_pu <= Xd_pu (X''d <= X'd <= Xd)");
  if (!(p.Xd_pp_pu <= p.Xq_pu)) fail("need Xd_pp_pu <= Xq_pu (X''q = X''d <= Xq)");
  if (!(p.Tdo_pp_s < p.Tdo_p_s)) fail("need Tdo_pp_s < Tdo_p_s (T''do < T'do)");
  if (p.stator_emf != "flux" && p.stator_emf != "speed")
    fail("stator_emf must be flux or speed, not '" + p.stator_emf + "'");
  if (p.saturation != "quadratic" && p.saturation != "exponential")
    fail("saturation must be quadratic or exponential, not '" + p.saturation + "'");
}

}  // namespace

Gensal::Gensal(std::string id, const GensalParams& params, const PsseMachineSetup& setup)
    : Block(std::move(id)),
      p_(params),
      setup_(setup),
      io_("gen." + this->id() + ": ", params, setup, params.Xd_pp_pu) {
  const std::string who = "gen." + this->id() + ": ";
  validate(who, p_);
  try {
    sat_ = MachineSaturation::fit(p_.saturation, p_.S10, p_.S12);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(who + "S10, S12: " + e.what());
  }
  speed_emf_ = p_.stator_emf == "speed";
  const double xpp = p_.Xd_pp_pu, xdp_l = p_.Xd_p_pu - p_.Xl_pu;
  k3d_ = (xpp - p_.Xl_pu) / xdp_l;
  k4d_ = (p_.Xd_p_pu - xpp) / xdp_l;
  k1d_ = (p_.Xd_p_pu - xpp) * (p_.Xd_pu - p_.Xd_p_pu) / (xdp_l * xdp_l);
}

void Gensal::declare(engine::Layout& l) {
  const auto D = VarType::Differential, A = VarType::Algebraic;
  declare_own(l, {{"delta", D},
                  {"omega", D},
                  {"eqp", D},
                  {"psikd", D},
                  {"psiqpp", D},
                  {"ir", A},
                  {"ii", A},
                  {"pe", A},
                  {"xadifd", A}});
}

void Gensal::connect(const engine::Layout& l) { connect_psse_ports<Gensal>(l, name(), setup_.bus, var_, eq_); }

void Gensal::initialise(double /*t0*/, double* y, double* yp) {
  const cplx v = io_.v0(), i = io_.i0();
  const double xpp = p_.Xd_pp_pu;
  const cplx epp = v + cplx(p_.Ra_pu, xpp) * i;
  const double d = std::arg(v + cplx(p_.Ra_pu, p_.Xq_pu) * i);  // q axis (header comment)
  const cplx e_dq = to_rotor(epp, d), i_dq = to_rotor(i, d);
  const double epp_d = e_dq.real(), epp_q = e_dq.imag(), id = i_dq.real();
  const double eq_p = epp_q + (p_.Xd_p_pu - xpp) * id;
  efd0_ = eq_p * (1.0 + sat_(eq_p)) + (p_.Xd_pu - p_.Xd_p_pu) * id;
  pm0_ = (epp * std::conj(i)).real();
  delta0_ = d;

  y[var_[delta]] = d;
  y[var_[omega]] = 1.0;
  y[var_[eqp]] = eq_p;
  y[var_[psikd]] = eq_p - (p_.Xd_p_pu - p_.Xl_pu) * id;
  y[var_[psiqpp]] = epp_d;
  y[var_[ir]] = i.real();
  y[var_[ii]] = i.imag();
  y[var_[pe]] = (v * std::conj(i)).real();
  y[var_[xadifd]] = efd0_;
  for (int k = 0; k < efd; ++k) yp[var_[k]] = 0.0;
  y[var_[efd]] = efd0_;
  y[var_[pm]] = pm0_;
}

void Gensal::signal_names(std::vector<std::string>& names) const {
  field_machine_signal_names(name(), names);
}

void Gensal::picked_signals(double, const double* y, const double*, const char* picked, double* out) const {
  field_machine_signals<Gensal>(io_, var_, y, picked, out);
}

}  // namespace tcsim::machines
