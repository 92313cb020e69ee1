// Terminal bindings: how a device's rotor-frame (d, q, 0) quantities meet the network, chosen at
// build time as a template parameter of the device (docs/design.md §3, "One device, two
// formulations"). The device's equations are written once in its own d-q-0 frame; the terminal
// supplies the frame change and the bus rows, with every size a compile-time constant so that a
// Block's AD Jacobian covers the terminal too.
//
// Frame (Kundur 1994 §3.1, §3.3): the q axis is at θ = ω_b t + δ from the phase-a axis, the d axis
// 90° behind it, θ_d = θ − π/2; δ is the device angle in the frame rotating at ω_b.
//
//   PhasorTerminal: the positive-sequence phasor V = v_r + j v_i (frame rotating at ω_b, t drops
//     out) is V = (v_d + j v_q) e^{j(δ − π/2)}; ports bus.<id>.vr/vi, rows of the same names.
//   EmtTerminal: the instantaneous phase voltages v_a, v_b, v_c (pu of the rated peak phase
//     voltage); ports bus.<id>.va/vb/vc, rows of the same names (KCL, current out of the node
//     positive). Park transform, amplitude invariant (Kundur eqs. 3.43-3.45 with θ_d):
//       v_d = 2/3 [v_a cos θ_d + v_b cos(θ_d − 2π/3) + v_c cos(θ_d + 2π/3)]
//       v_q = −2/3 [v_a sin θ_d + v_b sin(θ_d − 2π/3) + v_c sin(θ_d + 2π/3)]
//       v_0 = (v_a + v_b + v_c) / 3
//     and the inverse (Kundur eq. 3.67) for the injected currents:
//       i_a = i_d cos θ_d − i_q sin θ_d + i_0,  b and c with θ_d − 2π/3, θ_d + 2π/3.
//   A balanced steady state gives the same (v_d, v_q) through either terminal, since
//   v_a = Re(V e^{j ω_b t}) (the phasor's magnitude is the peak). A bus the EMT network rotates
//   by r against the power flow (winding shifts, set_rotation) has θ = ω_b t + r + δ.
//
// Both terminals work in the per unit they are given: the device scales voltages and currents
// between its own base and the system base (k_v, k_i) before and after.
#pragma once

#include <array>
#include <cmath>
#include <string>

namespace tcsim::model {

// Variable names of bus `id`: the contract between the network and the devices on it.
inline std::string bus_vr(const std::string& id) {
  return "bus." + id + ".vr";
}
inline std::string bus_vi(const std::string& id) {
  return "bus." + id + ".vi";
}
inline std::string bus_va(const std::string& id) {
  return "bus." + id + ".va";
}
inline std::string bus_vb(const std::string& id) {
  return "bus." + id + ".vb";
}
inline std::string bus_vc(const std::string& id) {
  return "bus." + id + ".vc";
}
// The measured terminal voltage magnitude at bus `id` (grid/terminal_voltage_meter.hpp), pu of
// the bus's nominal voltage in either formulation: what voltage regulators read.
inline std::string terminal_voltage_var(const std::string& id) {
  return "meas." + id + ".vt";
}

enum class Formulation { Phasor, Emt };

// Rotor-frame terminal quantities.
template <class S>
struct Dq0 {
  S d, q, zero;
};

class PhasorTerminal {
 public:
  static constexpr int kPorts = 2;  // v_r, v_i; the rows are the same two variables
  static constexpr Formulation kFormulation = Formulation::Phasor;
  explicit PhasorTerminal(double /*omega_base*/ = 0) {}

  static std::array<std::string, kPorts> port_names(const std::string& bus) {
    return {bus_vr(bus), bus_vi(bus)};
  }

  template <class S>
  Dq0<S> to_dq(double /*t*/, const S& delta, const S* v) const {
    using std::cos;
    using std::sin;
    const S sd = sin(delta), cd = cos(delta);
    return {v[0] * sd - v[1] * cd, v[0] * cd + v[1] * sd, S(0.0)};
  }
  // Adds the current the device draws from the bus (minus its injection i_d, i_q, i_0) to the
  // rows; the zero sequence does not exist in the positive-sequence network.
  template <class S>
  void inject(double /*t*/, const S& delta, const S& i_d, const S& i_q, const S& /*i_0*/,
              S* rows) const {
    using std::cos;
    using std::sin;
    const S sd = sin(delta), cd = cos(delta);
    rows[0] -= i_d * sd + i_q * cd;
    rows[1] -= -i_d * cd + i_q * sd;
  }
};

class EmtTerminal {
 public:
  static constexpr int kPorts = 3;  // v_a, v_b, v_c; the rows are the same three variables
  static constexpr Formulation kFormulation = Formulation::Emt;
  explicit EmtTerminal(double omega_base) : wb_(omega_base) {}

  static std::array<std::string, kPorts> port_names(const std::string& bus) {
    return {bus_va(bus), bus_vb(bus), bus_vc(bus)};
  }

  template <class S>
  Dq0<S> to_dq(double t, const S& delta, const S* v) const {
    using std::cos;
    using std::sin;
    const S th = wb_ * t + rotation_ + delta - M_PI / 2;  // d axis
    constexpr double k = 2 * M_PI / 3;
    const S ca = cos(th), cb = cos(th - k), cc = cos(th + k);
    const S sa = sin(th), sb = sin(th - k), sc = sin(th + k);
    return {(2.0 / 3.0) * (v[0] * ca + v[1] * cb + v[2] * cc),
            (-2.0 / 3.0) * (v[0] * sa + v[1] * sb + v[2] * sc), (v[0] + v[1] + v[2]) / 3.0};
  }
  template <class S>
  void inject(double t, const S& delta, const S& i_d, const S& i_q, const S& i_0, S* rows) const {
    using std::cos;
    using std::sin;
    const S th = wb_ * t + rotation_ + delta - M_PI / 2;
    constexpr double k = 2 * M_PI / 3;
    rows[0] -= i_d * cos(th) - i_q * sin(th) + i_0;
    rows[1] -= i_d * cos(th - k) - i_q * sin(th - k) + i_0;
    rows[2] -= i_d * cos(th + k) - i_q * sin(th + k) + i_0;
  }
  // Phase quantities from rotor-frame ones at θ_d (inverse Park), for signals.
  std::array<double, 3> to_abc(double t, double delta, double d, double q, double zero) const {
    const double th = wb_ * t + rotation_ + delta - M_PI / 2;
    constexpr double k = 2 * M_PI / 3;
    return {d * std::cos(th) - q * std::sin(th) + zero,
            d * std::cos(th - k) - q * std::sin(th - k) + zero,
            d * std::cos(th + k) - q * std::sin(th + k) + zero};
  }
  double omega_base() const { return wb_; }
  // Constant angle r of the EMT network at this bus against the power-flow frame (the winding
  // shifts the case data leave out, grid::EmtNetworkInfo::bus_rotation_rad): the Park angle is
  // θ = ω_b t + r + δ, so δ stays the power-flow frame's angle, the same as in phasor mode.
  void set_rotation(double r) { rotation_ = r; }
  double rotation() const { return rotation_; }

 private:
  double wb_;
  double rotation_ = 0.0;
};

}  // namespace tcsim::model
