// Classical synchronous-machine model: a constant EMF E' behind the transient reactance X'_d
// (and R_a), with the swing equation (Kundur, Power System Stability and Control, 1994, §5.1,
// the classical model, and §12.3, the single machine on an infinite bus with the classical
// model, whose natural frequency ω_n = sqrt(ω_s K_s / 2H) the unit test checks). Per unit on the machine
// base, time in seconds.
//
// Variables (kind "gen", so gen.<id>.<name>, the same names as SyncMachine so that recorders,
// governors and controllers address either model alike):
//   delta [rad]  angle of E' in the synchronously rotating network frame
//   omega [pu]   rotor speed, 1 = synchronous
// Ports read: gen.<id>.pm (mechanical POWER, pu machine base, T_m = P_m / ω as SyncMachine;
// owned by a governor or an engine::HeldValue), bus.<b>.vr/vi. There is no field-voltage port:
// |E'| is constant (no exciter).
//
// Equations:
//   I = (E'∠δ − V/k_v) / (R_a + jX'_d)            (stator, algebraic, eliminated in closed form)
//   P_e = Re(E'∠δ · I*)                            (air-gap power = torque at ω = 1)
//   2H dω/dt = P_m/ω − P_e − D (ω − 1),  dδ/dt = ω_base (ω − 1)   (Kundur §3.9, as SyncMachine)
// Initialisation from the power-flow point: E' = V + (R_a + jX'_d) I, P_m = P_e.
// Bases as SyncMachine: v_machine = v_bus / k_v, i_bus = i_machine (S_mva / S_system) / k_v.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "engine/block.hpp"
#include "machines/classical_machine_params.hpp"

namespace tcsim::machines {

struct ClassicalMachineSetup {
  std::string bus;
  double s_system_mva = 100;
  double f_hz = 60;
  double bus_v_kv = 0;  // nominal kV of the bus; 0 = the machine's V_kv
  std::complex<double> v_terminal{1.0, 0.0};  // power-flow point, system base
  std::complex<double> s_terminal{0.0, 0.0};
};

// The checked data and base ratios both bindings (phasor, ClassicalMachineEmt) start from:
// voltage ratio machine/bus kV, current ratio (machine MVA / system MVA) / k_v, base angular
// frequency. Throws std::invalid_argument naming gen.<id> for data that cannot be a machine.
struct ClassicalMachineBases {
  double k_v = 1, k_i = 1, wb = 0;
};
ClassicalMachineBases classical_machine_bases(const std::string& id, const ClassicalMachineParams& p,
                                              const ClassicalMachineSetup& setup);

class ClassicalMachine : public engine::Block<ClassicalMachine, 5, 4> {
 public:
  enum Var : int { delta, omega, pm, vr, vi };
  enum Eq : int { eq_delta = 0, eq_omega = 1, bus_re = 2, bus_im = 3 };

  // Throws std::invalid_argument on bad data.
  ClassicalMachine(std::string id, const ClassicalMachineParams& params, const ClassicalMachineSetup& setup);

  std::string kind() const override { return "gen"; }
  void declare(engine::Layout& layout) override;
  void connect(const engine::Layout& layout) override;
  int init_rank() const override { return 1; }  // before the governor / HeldValue reading pm
  void initialise(double t0, double* y, double* yp) override;

  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override {
    picked_signals(t, y, yp, nullptr, out);
  }
  void picked_signals(double t, const double* y, const double* yp, const char* picked, double* out) const override;

  template <class S>
  void eval(double, const S* x, const S* xp, S* f) const {
    using std::cos;
    using std::sin;
    const S er = e_mag_ * cos(x[delta]), ei = e_mag_ * sin(x[delta]);
    const S dr = er - x[vr] / k_v_, di = ei - x[vi] / k_v_;
    const S ir = g_ * dr - b_ * di, ii = g_ * di + b_ * dr;  // machine-base injection
    const S pe = er * ir + ei * ii;
    f[eq_delta] = xp[delta] - wb_ * (x[omega] - 1.0);
    f[eq_omega] = 2 * p_.H_s * xp[omega] - (x[pm] / x[omega] - pe - p_.D_pu * (x[omega] - 1.0));
    f[bus_re] = -k_i_ * ir;
    f[bus_im] = -k_i_ * ii;
  }

  double e_mag() const { return e_mag_; }  // |E'|, machine base
  double pm0() const { return pm0_; }
  double delta0() const { return delta0_; }
  const ClassicalMachineParams& params() const { return p_; }

 private:
  ClassicalMachineParams p_;
  ClassicalMachineSetup setup_;
  double k_v_ = 1, k_i_ = 1, wb_ = 0;
  double g_ = 0, b_ = 0;  // 1 / (R_a + jX'_d) = g + jb
  double e_mag_ = 1, pm0_ = 0, delta0_ = 0;
};

}  // namespace tcsim::machines
