// What the PSS/E generator models (GENROU, GENSAL, GENCLS) share: the source-impedance network
// interface, the swing equation and the operating point they initialise from. Each model writes
// its rotor equations and calls these for the rest, so the three read alike and the conventions
// below live in one place.
//
// Per unit on the machine base (PSS/E MBASE, the machine's rated kV). Frames:
//   network frame: the synchronously rotating frame of the phasor buses;
//   rotor frame:   q axis at angle δ in the network frame, d axis 90° behind it, so a network
//                  phasor X = (x_d + j x_q) e^{j(δ − π/2)} (the convention of SyncMachine and of
//                  PSS/E's GENROU as OpenIPSL's verified port writes it).
// Currents are positive out of the machine (generator convention).
//
// Stator (PSS/E's source representation, PSS/E Program Application Guide Vol. II, generator
// modelling: the machine is a voltage E'' behind ZSORCE = R_a + jX''d, X''q = X''d):
//   E'' − V = (R_a + jX'') I                              (network frame, machine base)
// with E'' = ψ'' (stator_emf: flux, PSS/E: the speed is left out of the stator voltage, OpenIPSL
// GENROU/GENSAL: u_d = −ψ_q − R_a i_d, u_q = ψ_d − R_a i_q) or E'' = ω ψ'' (stator_emf: speed).
// The machine adds its current injection −k_i I into the bus rows (SyncMachine's convention):
//   v_machine = v_bus / k_v,  i_bus = i_machine · (S_mva / S_system) / k_v,  k_v = V_kv / V_bus_kv.
//
// Swing equation (PSS/E GENROU/GENSAL/GENCLS; OpenIPSL baseMachine: dω/dt = ((P_m − D Δω)/ω −
// T_e) / 2H):
//   2H dω/dt = (P_m − D Δω)/ω − T_e     (mechanical_input: power, PSS/E)
//   2H dω/dt = (T_m − D Δω)   − T_e     (mechanical_input: torque)
//   dδ/dt    = ω_base Δω,   Δω = ω − 1
// T_e = Re(ψ'' I*) is the air-gap torque; with stator_emf: flux it equals the air-gap power
// P_e + R_a |I|² (no speed in the stator voltage), with stator_emf: speed the air-gap power is
// ω T_e. PELEC (gen.<id>.pe) is the terminal power Re(V I*).
#pragma once

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "engine/component.hpp"
#include "machines/psse_machine_params.hpp"
#include "model/terminal.hpp"

namespace tcsim::machines {

struct PsseMachineSetup {
  std::string bus;
  double s_system_mva = 100;
  double f_hz = 60;
  double bus_v_kv = 0;                        // nominal kV of the bus; 0 = the machine's V_kv
  std::complex<double> v_terminal{1.0, 0.0};  // power-flow point, system base
  std::complex<double> s_terminal{0.0, 0.0};
};

class PsseMachineInterface {
 public:
  // `who` prefixes error messages; x_source is X''d (GENROU, GENSAL) or X'd (GENCLS); H = 0
  // only where h_zero_allowed (GENCLS's infinite bus). Throws
  // std::invalid_argument on bad bases or options.
  PsseMachineInterface(const std::string& who, const PsseMachineCommonParams& p,
                       const PsseMachineSetup& setup, double x_source, bool h_zero_allowed = false);

  // The power-flow point on the machine base, network frame: terminal voltage and current.
  std::complex<double> v0() const { return v0_; }
  std::complex<double> i0() const { return i0_; }

  // Stator residuals (2): E'' − V/k_v − Z I = 0, with E'' the network-frame EMF (already
  // multiplied by ω when stator_emf is speed: the caller knows which it has).
  template <class S>
  void stator(const S& er, const S& ei, const S& ir, const S& ii, const S& vr_bus, const S& vi_bus,
              S& f_re, S& f_im) const {
    f_re = er - vr_bus / k_v_ - (ra_ * ir - xs_ * ii);
    f_im = ei - vi_bus / k_v_ - (xs_ * ir + ra_ * ii);
  }

  // PELEC residual: pe − Re(V I*) on the machine base.
  template <class S>
  S pelec(const S& pe, const S& ir, const S& ii, const S& vr_bus, const S& vi_bus) const {
    return pe - (vr_bus * ir + vi_bus * ii) / k_v_;
  }

  // Swing residuals: rotor angle and speed (see the header comment). te is the air-gap torque.
  template <class S>
  S angle(const S& delta_dot, const S& omega) const {
    return delta_dot - wb_ * (omega - 1.0);
  }
  template <class S>
  S speed(const S& omega_dot, const S& omega, const S& pm, const S& te) const {
    const S drive = pm - d_ * (omega - 1.0);
    const S tm = torque_input_ ? drive : S(drive / omega);
    return 2.0 * h_ * omega_dot - (tm - te);
  }

  // Bus rows: the machine's injection, system base.
  template <class S>
  S bus_injection(const S& i_machine) const {
    return -k_i_ * i_machine;
  }

  double k_v() const { return k_v_; }
  double k_i() const { return k_i_; }
  double omega_base() const { return wb_; }

  // Signals shared by the three (names as SyncMachine's so comparisons work): delta_deg,
  // omega_pu, p_mw, q_mvar, pe_pu (PELEC), vt_pu. `out` receives the 6 values, or those of them
  // `picked` asks for (engine::Component::picked_signals).
  static void common_signal_names(const std::string& prefix, std::vector<std::string>& names);
  void common_signals(double delta, double omega, std::complex<double> v_bus,
                      std::complex<double> i_machine, const char* picked, double* out) const;

 private:
  double k_v_ = 1, k_i_ = 1, wb_ = 0;
  double ra_ = 0, xs_ = 0, h_ = 0, d_ = 0;
  bool torque_input_ = false;
  double s_system_ = 100;
  std::complex<double> v0_, i0_;
};

// Rotor-frame components of a network-frame phasor, and back (see the frames above).
inline std::complex<double> to_rotor(std::complex<double> x, double delta) {
  return x * std::complex<double>(std::sin(delta), std::cos(delta));
}
template <class S>
void to_network(const S& xd, const S& xq, const S& sin_d, const S& cos_d, S& xr, S& xi) {
  xr = xd * sin_d + xq * cos_d;
  xi = xq * sin_d - xd * cos_d;
}
template <class S>
void to_rotor(const S& xr, const S& xi, const S& sin_d, const S& cos_d, S& xd, S& xq) {
  xd = xr * sin_d - xi * cos_d;
  xq = xr * cos_d + xi * sin_d;
}

// The ports every PSS/E machine M reads (gen.<id>.efd when M has one, gen.<id>.pm, the phasor
// terminal) and its two bus rows; M names the local indices (its Var/Eq enums).
template <class M, class VarIndex, class EqIndex>
void connect_psse_ports(const engine::Layout& l, const std::string& name, const std::string& bus, VarIndex& var,
                        EqIndex& eq) {
  if constexpr (requires { M::efd; }) var[M::efd] = l.require(name + ".efd", name);
  var[M::pm] = l.require(name + ".pm", name);
  var[M::vr] = l.require(model::bus_vr(bus), name);
  var[M::vi] = l.require(model::bus_vi(bus), name);
  eq[M::bus_re] = var[M::vr];
  eq[M::bus_im] = var[M::vi];
}

// The signals of the machines with a field (GENROU, GENSAL): the common ones, then efd_pu and
// ifd_pu (XadIfd); `var` maps M's Var enum to system indices.
inline void field_machine_signal_names(const std::string& name, std::vector<std::string>& names) {
  PsseMachineInterface::common_signal_names(name, names);
  for (const char* q : {".efd_pu", ".ifd_pu"}) names.push_back(name + q);
}
template <class M, class VarIndex>
void field_machine_signals(const PsseMachineInterface& io, const VarIndex& var, const double* y, const char* picked,
                           double* out) {
  io.common_signals(y[var[M::delta]], y[var[M::omega]], {y[var[M::vr]], y[var[M::vi]]},
                    {y[var[M::ir]], y[var[M::ii]]}, picked, out);
  out[6] = y[var[M::efd]];
  out[7] = y[var[M::xadifd]];
}

// What the subtransient machines (GENROU, GENSAL) share after their rotor equations: E'' from
// the rotor frame into the network frame, the air-gap torque Re(E'' I*), the stator (with the
// speed factor when speed_emf), PELEC, the swing equation and the bus injection.
template <class M, class S>
void subtransient_stator_and_swing(const PsseMachineInterface& io, bool speed_emf, const S& epp_d, const S& epp_q,
                                   const S& sin_d, const S& cos_d, const S* x, const S* xp, S* f) {
  S er, ei;
  to_network(epp_d, epp_q, sin_d, cos_d, er, ei);
  const S te = er * x[M::ir] + ei * x[M::ii];
  if (speed_emf) {
    er = er * x[M::omega];
    ei = ei * x[M::omega];
  }
  io.stator(er, ei, x[M::ir], x[M::ii], x[M::vr], x[M::vi], f[M::ir], f[M::ii]);
  f[M::pe] = io.pelec(x[M::pe], x[M::ir], x[M::ii], x[M::vr], x[M::vi]);
  f[M::delta] = io.angle(xp[M::delta], x[M::omega]);
  f[M::omega] = io.speed(xp[M::omega], x[M::omega], x[M::pm], te);
  f[M::bus_re] = io.bus_injection(x[M::ir]);
  f[M::bus_im] = io.bus_injection(x[M::ii]);
}

}  // namespace tcsim::machines
