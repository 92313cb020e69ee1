// Terminal voltage magnitude as a component of its own, meas.<bus>.vt (model::terminal_voltage_var;
// pu of the bus's nominal
// voltage, system base), so that the devices that regulate a voltage (the exciters) read one
// variable whatever the formulation; model/terminal.hpp binds it to the bus.
//   phasor: vt = |v_r + j v_i|.
//   EMT:    vt = |v_α + j v_β| from the amplitude-invariant Clarke transform
//             v_α = 2/3 (v_a − (v_b + v_c)/2),  v_β = (v_b − v_c)/√3,
//           the magnitude of the space vector; it equals |v_d + j v_q| of the Park transform at any
//           angle (a rotation), so no angle is needed, and the zero sequence does not enter. For
//           balanced fundamental-frequency voltages it is constant and equal to the phasor
//           magnitude (pu of the rated peak). It is instantaneous, not filtered: a
//           negative-sequence component V_2 makes it ripple at twice the fundamental with amplitude
//           V_2 (to first order in V_2/V_1), a harmonic h with V_h at (h ∓ 1) times the
//           fundamental; the transducer lag of the exciter (T_R) is what filters it, as in a real
//           regulator.
// Algebraic; initialised from the bus voltages (rank 1, after the buses). No recorded signal: the
// bus records bus.<id>.v_pu already.
#pragma once

#include <string>

#include "engine/block.hpp"
#include "model/terminal.hpp"

namespace tcsim::grid {

template <class Terminal>
class TerminalVoltageMeter
    : public engine::Block<TerminalVoltageMeter<Terminal>, 1 + Terminal::kPorts, 1> {
  using Base = engine::Block<TerminalVoltageMeter<Terminal>, 1 + Terminal::kPorts, 1>;
  using Base::var_;

 public:
  explicit TerminalVoltageMeter(std::string bus) : Base(std::move(bus)) {}
  std::string kind() const override { return "meas"; }
  void declare(engine::Layout& l) override {
    this->declare_own(l, {{"vt", engine::VarType::Algebraic}}, abstol_scale_);
  }
  // Before finalise: the absolute-tolerance scale of vt, that of the bus voltages it measures
  // (an EMT stray node's, emt_bus.cpp, whose noise it carries).
  void set_abstol_scale(double s) { abstol_scale_ = s; }
  void connect(const engine::Layout& l) override;
  int init_rank() const override { return 1; }  // after the buses hold their voltages
  void initialise(double t0, double* y, double* yp) override;

  template <class S>
  void eval(double, const S* x, const S*, S* f) const {
    f[0] = x[0] - magnitude(x + 1);
  }

 private:
  double abstol_scale_ = 1.0;
  template <class S>
  static S magnitude(const S* v) {
    using std::sqrt;
    if constexpr (Terminal::kFormulation == model::Formulation::Phasor) {
      return sqrt(v[0] * v[0] + v[1] * v[1]);
    } else {
      const S a = (2.0 / 3.0) * (v[0] - 0.5 * (v[1] + v[2])), b = (v[1] - v[2]) / std::sqrt(3.0);
      return sqrt(a * a + b * b);
    }
  }
};

extern template class TerminalVoltageMeter<model::PhasorTerminal>;
extern template class TerminalVoltageMeter<model::EmtTerminal>;

}  // namespace tcsim::grid
