#include "machines/sync_machine.hpp"

#include <cmath>


namespace tcsim::machines {

using cplx = std::complex<double>;
using engine::VarType;

template <class Terminal>
SynchronousMachine<Terminal>::SynchronousMachine(std::string id, const SyncMachineParams& params,
                                                 const SyncMachineSetup& setup)
    : Base(std::move(id)), p_(params), fp_(to_fundamental(params, setup.f_hz)), setup_(setup),
      form_(setup.formulation), term_(fp_.omega_base) {
  if (setup.s_system_mva <= 0) throw MachineDataError("gen." + this->id() + ": system MVA base must be > 0");
  // Instantaneous phase quantities need the stator transients: ω ψ with ω = 1 and p ψ = 0 (the
  // phasor simplifications) would leave the 60 Hz terms of the Park transform unbalanced.
  if (Terminal::kFormulation == Formulation::Emt && form_ != Formulation::Emt)
    throw MachineDataError("gen." + this->id() + ": the abc terminal needs the EMT stator equations");
  // Grounded neutral: ψ_0 = −(X_0 + 3 X_n) i_0 (pu inductance = pu reactance at rated frequency).
  l_0_ = p_.neutral_grounded ? p_.x0() + 3 * p_.Xn_pu : 0.0;
  k_v_ = setup.bus_v_kv > 0 ? p_.V_kv / setup.bus_v_kv : 1.0;
  k_i_ = (p_.S_mva / setup.s_system_mva) / k_v_;
  saturation_ = p_.Asat > 0;
  torque_input_ = p_.mechanical_input == "torque";
}

template <class Terminal>
void SynchronousMachine<Terminal>::set_operating_point(cplx v_terminal, cplx s_terminal) {
  setup_.v_terminal = v_terminal;
  setup_.s_terminal = s_terminal;
}

template <class Terminal>
void SynchronousMachine<Terminal>::declare(engine::Layout& l) {
  const VarType stator = form_ == Formulation::Phasor ? VarType::Algebraic : VarType::Differential;
  this->declare_own(l, {{"delta", VarType::Differential},
                  {"omega", VarType::Differential},
                  {"psi_d", stator},
                  {"psi_q", stator},
                  {"psi_0", stator},
                  {"psi_fd", VarType::Differential},
                  {"psi_1d", VarType::Differential},
                  {"psi_1q", VarType::Differential},
                  {"psi_2q", VarType::Differential},
                  {"psi_ad", VarType::Algebraic},
                  {"psi_aq", VarType::Algebraic}});
}

template <class Terminal>
void SynchronousMachine<Terminal>::connect(const engine::Layout& l) {
  const std::string who = this->name();
  var_[efd] = l.require(who + ".efd", who);
  var_[pm] = l.require(who + ".pm", who);
  const auto ports = Terminal::port_names(setup_.bus);
  for (int k = 0; k < Terminal::kPorts; ++k) {
    var_[term + k] = l.require(ports[k], who);
    eq_[bus_rows + k] = var_[term + k];
  }
}

template <class Terminal>
void SynchronousMachine<Terminal>::initialise(double /*t0*/, double* y, double* yp) {
  // The steady state is constant in the rotor frame, so it is the same through either terminal
  // and at any t0 (the network places the phase waveforms at t0).
  const FundamentalParams& m = fp_;
  // Terminal quantities on the machine base.
  const cplx v = setup_.v_terminal / k_v_;
  const cplx s = setup_.s_terminal * (setup_.s_system_mva / p_.S_mva);
  const cplx i = std::conj(s / v);  // injection

  // Air-gap flux: in steady state (ω = 1, no damper currents) ψ_a = V + (R_a + jL_l) I in
  // magnitude (ψ_ad = Im, ψ_aq = −Re in the rotor frame), so saturation is known before δ.
  const double psi_at0 = std::abs(v + cplx(m.R_a, m.L_l) * i);
  // The Flat segment has ψ_at = ψT1 exactly, so from a power-flow point it is Linear or Exp.
  sat_mode_ = saturation_ && psi_at0 > p_.psiT1_pu ? SatMode::Exp : SatMode::Linear;
  double K_sd = 1.0;
  if (sat_mode_ == SatMode::Exp) {
    const double psi_I = p_.Asat * std::exp(p_.Bsat * (psi_at0 - p_.psiT1_pu));
    K_sd = psi_at0 / (psi_at0 + psi_I);
  }
  const double K_sq = p_.saturate_q ? K_sd : 1.0;
  const double L_ads = K_sd * m.L_adu, L_aqs = K_sq * m.L_aqu;

  // The q axis lies along E_q = V + (R_a + jX_qs) I (Kundur §3.6, eq. 3.166 with saturated X_q).
  const cplx E_q = v + cplx(m.R_a, m.L_l + L_aqs) * i;
  const double d = std::arg(E_q);
  const double sd = std::sin(d), cd = std::cos(d);
  const double e_d = v.real() * sd - v.imag() * cd, e_q = v.real() * cd + v.imag() * sd;
  const double i_d = i.real() * sd - i.imag() * cd, i_q = i.real() * cd + i.imag() * sd;

  // Stator equations at ω = 1, p ψ = 0 (same in both formulations).
  const double psi_d0 = e_q + m.R_a * i_q;
  const double psi_q0 = -e_d - m.R_a * i_d;
  const double psi_ad0 = psi_d0 + m.L_l * i_d;
  const double psi_aq0 = psi_q0 + m.L_l * i_q;
  // No damper current in steady state; the field current carries the d-axis magnetisation.
  const double i_fd = psi_ad0 / L_ads + i_d;
  const double psi_fd0 = psi_ad0 + m.L_fd * i_fd;

  y[var_[delta]] = d;
  y[var_[omega]] = 1.0;
  y[var_[psi_d]] = psi_d0;
  y[var_[psi_q]] = psi_q0;
  y[var_[psi_0]] = 0.0;
  y[var_[psi_fd]] = psi_fd0;
  y[var_[psi_1d]] = psi_ad0;
  y[var_[psi_1q]] = psi_aq0;
  y[var_[psi_2q]] = psi_aq0;
  y[var_[psi_ad]] = psi_ad0;
  y[var_[psi_aq]] = psi_aq0;
  for (int k = 0; k < efd; ++k) yp[var_[k]] = 0.0;

  efd0_ = m.L_adu * i_fd;                      // E_fd = (L_adu / R_fd) e_fd, e_fd = R_fd i_fd
  pm0_ = psi_d0 * i_q - psi_q0 * i_d;          // T_e at ω = 1 (and D Δω = 0)
  delta0_ = d;
  y[var_[efd]] = efd0_;
  y[var_[pm]] = pm0_;
}

template <class Terminal>
double SynchronousMachine<Terminal>::psi_at(const double* y) const { return std::hypot(y[var_[psi_ad]], y[var_[psi_aq]]); }

template <class Terminal>
double SynchronousMachine<Terminal>::k_flat(const double* y) const {
  const Currents c = currents(y);
  const double i_1d = (y[var_[psi_1d]] - y[var_[psi_ad]]) / fp_.L_1d;
  const double i_1q = (y[var_[psi_1q]] - y[var_[psi_aq]]) / fp_.L_1q;
  const double i_2q = (y[var_[psi_2q]] - y[var_[psi_aq]]) / fp_.L_2q;
  return k_flat(fp_.L_adu * (-c.i_d + c.i_fd + i_1d), fp_.L_aqu * (-c.i_q + i_1q + i_2q));
}

template <class Terminal>
void SynchronousMachine<Terminal>::roots(double, const double* y, const double*, double* g) const {
  if (sat_mode_ == SatMode::Flat) {
    const double K = k_flat(y);
    g[0] = K - 1.0;                                   // rising: back to Linear
    g[1] = K - p_.psiT1_pu / (p_.psiT1_pu + p_.Asat);  // falling: on to Exp
  } else {
    g[0] = psi_at(y) - p_.psiT1_pu;  // Linear: rising -> Flat; Exp: falling -> Flat
    g[1] = 1.0;
  }
}

template <class Terminal>
bool SynchronousMachine<Terminal>::on_root(int i, int direction, double, double*, double*) {
  // Crossings in the other direction (e.g. a boundary just left at a restart) change nothing.
  const SatMode before = sat_mode_;
  if (sat_mode_ == SatMode::Linear && i == 0 && direction > 0) sat_mode_ = SatMode::Flat;
  else if (sat_mode_ == SatMode::Exp && i == 0 && direction < 0) sat_mode_ = SatMode::Flat;
  else if (sat_mode_ == SatMode::Flat && i == 0 && direction > 0) sat_mode_ = SatMode::Linear;
  else if (sat_mode_ == SatMode::Flat && i == 1 && direction < 0) sat_mode_ = SatMode::Exp;
  return sat_mode_ != before;
}

template <class Terminal>
bool SynchronousMachine<Terminal>::settle_modes(double, const double* y, const double*) {
  if (!saturation_) return false;
  // Only a clear violation moves the mode: right after a switch the point sits on the boundary.
  constexpr double tol = 1e-9;
  const SatMode before = sat_mode_;
  const double T1 = p_.psiT1_pu;
  switch (sat_mode_) {
    case SatMode::Linear:
      if (psi_at(y) > T1 * (1 + tol)) sat_mode_ = SatMode::Flat;
      break;
    case SatMode::Exp:
      if (psi_at(y) < T1 * (1 - tol)) sat_mode_ = SatMode::Flat;
      break;
    case SatMode::Flat: {
      const double K = k_flat(y);
      if (K > 1 + tol) sat_mode_ = SatMode::Linear;
      else if (K < T1 / (T1 + p_.Asat) - tol) sat_mode_ = SatMode::Exp;
      break;
    }
  }
  return sat_mode_ != before;
}

template <class Terminal>
typename SynchronousMachine<Terminal>::Currents SynchronousMachine<Terminal>::currents(const double* y) const {
  const FundamentalParams& m = fp_;
  Currents c{};
  c.i_d = (y[var_[psi_ad]] - y[var_[psi_d]]) / m.L_l;
  c.i_q = (y[var_[psi_aq]] - y[var_[psi_q]]) / m.L_l;
  c.i_0 = form_ == Formulation::Emt ? i_zero(y[var_[psi_0]]) : 0.0;
  c.i_fd = (y[var_[psi_fd]] - y[var_[psi_ad]]) / m.L_fd;
  c.T_e = y[var_[psi_d]] * c.i_q - y[var_[psi_q]] * c.i_d;
  return c;
}

template <class Terminal>
void SynchronousMachine<Terminal>::signal_names(std::vector<std::string>& names) const {
  for (const char* q : {".delta_deg", ".omega_pu", ".p_mw", ".q_mvar", ".pe_pu", ".efd_pu", ".vt_pu", ".ifd_pu"})
    names.push_back(this->name() + q);
  // Phase currents, pu of the rated peak phase current (the stator base of Kundur §3.4).
  if (form_ == Formulation::Emt)
    for (const char* q : {".ia_pu", ".ib_pu", ".ic_pu"}) names.push_back(this->name() + q);
}

template <class Terminal>
void SynchronousMachine<Terminal>::picked_signals(double t, const double* y, const double*, const char* picked,
                                                  double* out) const {
  const auto want = [picked](int k) { return engine::signal_picked(picked, k); };
  const Currents c = currents(y);
  const double d = y[var_[delta]], w = y[var_[omega]];
  double v_port[Terminal::kPorts];
  for (int k = 0; k < Terminal::kPorts; ++k) v_port[k] = y[var_[term + k]];
  if constexpr (Terminal::kFormulation == Formulation::Phasor) {
    const cplx v(v_port[0], v_port[1]);  // system base
    if (want(2) || want(3)) {
      // Injection in the network frame, converted to the system base (see header).
      const cplx i = cplx(c.i_d, c.i_q) * cplx(std::sin(d), -std::cos(d)) * k_i_;
      const cplx s = v * std::conj(i) * setup_.s_system_mva;
      out[2] = s.real();
      out[3] = s.imag();
    }
    if (want(6)) out[6] = std::abs(v) / k_v_;
  } else if (want(2) || want(3) || want(6)) {
    // Instantaneous power of the amplitude-invariant Park frame, p = v_d i_d + v_q i_q + 2 v_0 i_0
    // (Kundur eq. 3.80 in per unit), q = v_q i_d − v_d i_q; |v| = |v_d + j v_q|: for balanced
    // fundamental-frequency waveforms these are the phasor values, otherwise they carry the
    // unbalance (twice-fundamental ripple) and any harmonics.
    const model::Dq0<double> v = term_.to_dq(t, d, v_port);
    out[2] = (v.d * c.i_d + v.q * c.i_q + 2 * v.zero * c.i_0) * k_i_ * setup_.s_system_mva;
    out[3] = (v.q * c.i_d - v.d * c.i_q) * k_i_ * setup_.s_system_mva;
    out[6] = std::hypot(v.d, v.q) / k_v_;
  }
  out[0] = d * 180.0 / M_PI;
  out[1] = w;
  // Air-gap power: ω_emf T_e; in phasor mode ω_emf = 1, so it equals P_terminal + R_a I².
  out[4] = (form_ == Formulation::Phasor ? 1.0 : w) * c.T_e;
  out[5] = y[var_[efd]];
  out[7] = fp_.L_adu * c.i_fd;  // exciter base (X_ad i_fd): equals E_fd in steady state
  if (form_ == Formulation::Emt && (want(8) || want(9) || want(10))) {
    if constexpr (Terminal::kFormulation == Formulation::Emt) {
      const auto i_abc = term_.to_abc(t, d, c.i_d, c.i_q, c.i_0);
      for (int k = 0; k < 3; ++k) out[8 + k] = i_abc[k];
    } else {
      // Inverse Park (Kundur eq. 3.67, i_0 = 0 on the balanced phasor terminal): the d axis is
      // at theta = omega_base t + delta - pi/2 from phase a, the network frame turning at omega_base.
      const double th = fp_.omega_base * t + d - M_PI / 2;
      for (int k = 0; k < 3; ++k) {
        const double a = th - k * 2 * M_PI / 3;
        out[8 + k] = c.i_d * std::cos(a) - c.i_q * std::sin(a);
      }
    }
  }
}

template class SynchronousMachine<model::PhasorTerminal>;
template class SynchronousMachine<model::EmtTerminal>;

}  // namespace tcsim::machines
