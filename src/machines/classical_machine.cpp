#include "machines/classical_machine.hpp"

#include <cmath>
#include <stdexcept>

#include "model/terminal.hpp"

namespace tcsim::machines {

using cplx = std::complex<double>;
using engine::VarType;

ClassicalMachineBases classical_machine_bases(const std::string& id, const ClassicalMachineParams& p,
                                              const ClassicalMachineSetup& setup) {
  const std::string who = "gen." + id + ": ";
  if (setup.s_system_mva <= 0) throw std::invalid_argument(who + "system MVA base must be > 0");
  if (p.S_mva <= 0 || p.V_kv <= 0 || p.H_s <= 0 || p.Xd_p_pu <= 0)
    throw std::invalid_argument(who + "S_mva, V_kv, H_s and Xd_p_pu must be > 0");
  ClassicalMachineBases b;
  b.k_v = setup.bus_v_kv > 0 ? p.V_kv / setup.bus_v_kv : 1.0;
  b.k_i = (p.S_mva / setup.s_system_mva) / b.k_v;
  b.wb = 2 * M_PI * setup.f_hz;
  return b;
}

ClassicalMachine::ClassicalMachine(std::string id, const ClassicalMachineParams& params,
                                   const ClassicalMachineSetup& setup)
    : Block(std::move(id)), p_(params), setup_(setup) {
  const ClassicalMachineBases b = classical_machine_bases(this->id(), p_, setup);
  k_v_ = b.k_v;
  k_i_ = b.k_i;
  wb_ = b.wb;
  const cplx y = 1.0 / cplx(p_.Ra_pu, p_.Xd_p_pu);
  g_ = y.real();
  b_ = y.imag();
}

void ClassicalMachine::declare(engine::Layout& l) {
  declare_own(l, {{"delta", VarType::Differential}, {"omega", VarType::Differential}});
}

void ClassicalMachine::connect(const engine::Layout& l) {
  var_[pm] = l.require(name() + ".pm", name());
  var_[vr] = l.require(model::bus_vr(setup_.bus), name());
  var_[vi] = l.require(model::bus_vi(setup_.bus), name());
  eq_[bus_re] = var_[vr];
  eq_[bus_im] = var_[vi];
}

void ClassicalMachine::initialise(double /*t0*/, double* y, double* yp) {
  const cplx v = setup_.v_terminal / k_v_;
  const cplx s = setup_.s_terminal * (setup_.s_system_mva / p_.S_mva);
  const cplx i = std::conj(s / v);
  const cplx e = v + cplx(p_.Ra_pu, p_.Xd_p_pu) * i;
  e_mag_ = std::abs(e);
  delta0_ = std::arg(e);
  pm0_ = (e * std::conj(i)).real();
  y[var_[delta]] = delta0_;
  y[var_[omega]] = 1.0;
  yp[var_[delta]] = 0.0;
  yp[var_[omega]] = 0.0;
  y[var_[pm]] = pm0_;
}

void ClassicalMachine::signal_names(std::vector<std::string>& names) const {
  for (const char* q : {".delta_deg", ".omega_pu", ".p_mw", ".q_mvar", ".pe_pu", ".vt_pu"}) names.push_back(name() + q);
}

void ClassicalMachine::picked_signals(double, const double* y, const double*, const char* picked,
                                      double* out) const {
  const auto want = [picked](int k) { return engine::signal_picked(picked, k); };
  const double d = y[var_[delta]];
  const cplx v(y[var_[vr]], y[var_[vi]]);  // system base
  out[0] = d * 180.0 / M_PI;
  out[1] = y[var_[omega]];
  if (want(2) || want(3) || want(4)) {
    const cplx e = std::polar(e_mag_, d);
    const cplx i_m = (e - v / k_v_) * cplx(g_, b_);
    const cplx s = v * std::conj(i_m * k_i_) * setup_.s_system_mva;
    out[2] = s.real();
    out[3] = s.imag();
    out[4] = (e * std::conj(i_m)).real();
  }
  if (want(5)) out[5] = std::abs(v) / k_v_;
}

}  // namespace tcsim::machines
