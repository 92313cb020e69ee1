#include "machines/psse_machine.hpp"

#include <stdexcept>

namespace tcsim::machines {

using cplx = std::complex<double>;

PsseMachineInterface::PsseMachineInterface(const std::string& who, const PsseMachineCommonParams& p,
                                           const PsseMachineSetup& setup, double x_source,
                                           bool h_zero_allowed)
    : ra_(p.Ra_pu), xs_(x_source), h_(p.H_s), d_(p.D_pu), s_system_(setup.s_system_mva) {
  if (!(setup.s_system_mva > 0)) throw std::invalid_argument(who + "system MVA base must be > 0");
  if (!(p.S_mva > 0) || !(p.V_kv > 0))
    throw std::invalid_argument(who + "S_mva and V_kv must be > 0");
  if (!(p.H_s > 0) && !(h_zero_allowed && p.H_s == 0))
    throw std::invalid_argument(who + (h_zero_allowed ? "H_s must be >= 0" : "H_s must be > 0"));
  if (!(x_source > 0) && !(p.Ra_pu > 0))
    throw std::invalid_argument(who + "the source impedance Ra + jX is zero");
  if (p.mechanical_input != "power" && p.mechanical_input != "torque")
    throw std::invalid_argument(who + "mechanical_input must be power or torque, not '" +
                                p.mechanical_input + "'");
  torque_input_ = p.mechanical_input == "torque";
  k_v_ = setup.bus_v_kv > 0 ? p.V_kv / setup.bus_v_kv : 1.0;
  k_i_ = (p.S_mva / setup.s_system_mva) / k_v_;
  wb_ = 2 * M_PI * setup.f_hz;
  v0_ = setup.v_terminal / k_v_;
  i0_ = std::conj(setup.s_terminal * (setup.s_system_mva / p.S_mva) / v0_);
}

void PsseMachineInterface::common_signal_names(const std::string& prefix,
                                               std::vector<std::string>& names) {
  for (const char* q : {".delta_deg", ".omega_pu", ".p_mw", ".q_mvar", ".pe_pu", ".vt_pu"})
    names.push_back(prefix + q);
}

void PsseMachineInterface::common_signals(double delta, double omega, cplx v_bus, cplx i_machine,
                                          const char* picked, double* out) const {
  using engine::signal_picked;
  out[0] = delta * 180.0 / M_PI;
  out[1] = omega;
  if (signal_picked(picked, 2) || signal_picked(picked, 3)) {
    const cplx s = v_bus * std::conj(i_machine * k_i_) * s_system_;
    out[2] = s.real();
    out[3] = s.imag();
  }
  if (signal_picked(picked, 4)) out[4] = (v_bus / k_v_ * std::conj(i_machine)).real();  // PELEC, machine base
  if (signal_picked(picked, 5)) out[5] = std::abs(v_bus) / k_v_;
}

}  // namespace tcsim::machines
