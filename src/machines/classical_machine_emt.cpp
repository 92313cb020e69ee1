#include "machines/classical_machine_emt.hpp"

#include <cmath>
#include <stdexcept>

namespace tcsim::machines {

using cplx = std::complex<double>;
using engine::VarType;

ClassicalMachineEmt::ClassicalMachineEmt(std::string id, const ClassicalMachineParams& params,
                                         const ClassicalMachineSetup& setup)
    : Block(std::move(id)), p_(params), setup_(setup), term_(2 * M_PI * setup.f_hz) {
  const ClassicalMachineBases b = classical_machine_bases(this->id(), p_, setup);
  k_v_ = b.k_v;
  k_i_ = b.k_i;
  wb_ = b.wb;
  l_ = p_.Xd_p_pu;  // pu inductance = pu reactance at rated frequency
}

void ClassicalMachineEmt::declare(engine::Layout& l) {
  declare_own(l, {{"delta", VarType::Differential},
                  {"omega", VarType::Differential},
                  {"i_d", VarType::Differential},
                  {"i_q", VarType::Differential}});
}

void ClassicalMachineEmt::connect(const engine::Layout& l) {
  var_[pm] = l.require(name() + ".pm", name());
  const auto ports = model::EmtTerminal::port_names(setup_.bus);
  for (int k = 0; k < 3; ++k) {
    var_[va + k] = l.require(ports[k], name());
    eq_[4 + k] = var_[va + k];
  }
}

void ClassicalMachineEmt::initialise(double /*t0*/, double* y, double* yp) {
  // The phasor model's point (classical_machine.cpp): E' = V + (R_a + jX'_d) I at δ = arg E';
  // in the rotor frame (q axis along E') the stator at ω = 1, p = 0 gives ψ'.
  const cplx v = setup_.v_terminal / k_v_;
  const cplx s = setup_.s_terminal * (setup_.s_system_mva / p_.S_mva);
  const cplx i = std::conj(s / v);
  const cplx e = v + cplx(p_.Ra_pu, p_.Xd_p_pu) * i;
  const double d = std::arg(e), sd = std::sin(d), cd = std::cos(d);
  const double vd = v.real() * sd - v.imag() * cd, vq = v.real() * cd + v.imag() * sd;
  const double id = i.real() * sd - i.imag() * cd, iq = i.real() * cd + i.imag() * sd;
  psi_d_p_ = vq + p_.Ra_pu * iq + l_ * id;   // ψ_d = e_q + R_a i_q, ψ' = ψ + L' i
  psi_q_p_ = -vd - p_.Ra_pu * id + l_ * iq;  // ψ_q = −e_d − R_a i_d (= 0 up to round-off)
  y[var_[delta]] = d;
  y[var_[omega]] = 1.0;
  y[var_[i_d]] = id;
  y[var_[i_q]] = iq;
  for (int k = 0; k < 4; ++k) yp[var_[k]] = 0.0;
  y[var_[pm]] = psi_d_p_ * iq - psi_q_p_ * id;  // T_e at ω = 1
}

void ClassicalMachineEmt::signal_names(std::vector<std::string>& names) const {
  for (const char* q : {".delta_deg", ".omega_pu", ".p_mw", ".q_mvar", ".pe_pu", ".vt_pu", ".ia_pu",
                        ".ib_pu", ".ic_pu"})
    names.push_back(name() + q);
}

void ClassicalMachineEmt::picked_signals(double t, const double* y, const double*, const char* picked,
                                         double* out) const {
  const auto want = [picked](int k) { return engine::signal_picked(picked, k); };
  const double d = y[var_[delta]], w = y[var_[omega]], id = y[var_[i_d]], iq = y[var_[i_q]];
  out[0] = d * 180.0 / M_PI;
  out[1] = w;
  if (want(2) || want(3) || want(5)) {
    const double vp[3] = {y[var_[va]], y[var_[vb]], y[var_[vc]]};
    const model::Dq0<double> v = term_.to_dq(t, d, vp);
    // Instantaneous power of the amplitude-invariant Park frame (SyncMachine's signals).
    out[2] = (v.d * id + v.q * iq) * k_i_ * setup_.s_system_mva;
    out[3] = (v.q * id - v.d * iq) * k_i_ * setup_.s_system_mva;
    out[5] = std::hypot(v.d, v.q) / k_v_;
  }
  out[4] = w * (psi_d_p_ * iq - psi_q_p_ * id);  // air-gap power ω T_e
  if (want(6) || want(7) || want(8)) {
    const auto i_abc = term_.to_abc(t, d, id, iq, 0.0);
    for (int k = 0; k < 3; ++k) out[6 + k] = i_abc[k];
  }
}

}  // namespace tcsim::machines
