// PSS/E GENCLS: classical generator, a constant-magnitude EMF E' behind the source impedance
// R_a + jX'd (the RAW generator's ZSORCE) with the swing equation. RMS (phasor) model. Sources:
// PSS/E Program Application Guide Vol. II / Model Library, GENCLS (DYR data H, D only); OpenIPSL
// GENCLS (itesla/ipsl, OpenIPSL/Electrical/Machines/PSSE/GENCLS.mo, verified against PSS/E);
// Kundur 1994 §5.1 and §12.3 for the classical model and its linearised swing mode.
//
// Its own model rather than a mapping onto machines::ClassicalMachine: the PSS/E machines own the
// contract's PELEC and terminal-current variables (gen.<id>.pe, ir, ii) that stabilisers and
// compound-source exciters read, and take PSS/E's damping (P_m − D Δω)/ω; the interface and
// swing equation are the ones GENROU and GENSAL use (machines/psse_machine.hpp), so GENCLS adds
// only its constant EMF.
//
// H = 0 is PSS/E's infinite bus: the swing equation is dropped, δ and ω stay at their initial
// values (OpenIPSL GENCLS: "setting [H] to zero is equivalent to removing the swing equation").
//
// Variables (kind "gen"): delta (angle of E' in the network frame), omega, ir, ii, pe.
// Ports: gen.<id>.pm, bus.<b>.vr/vi; no field-voltage port (|E'| is constant: no exciter).
// Equations:
//   E' e^{jδ} − V = (R_a + jX'd) I,   T_e = Re(E' e^{jδ} I*),   swing of psse_machine.hpp.
// Initialisation: E' = V + (R_a + jX'd) I from the power-flow point, P_m = T_e.
// References differ on the speed in the swing equation: OpenIPSL's GENCLS has 2H dω/dt =
// P_m − P_e − D Δω (no 1/ω, where its GENROU has one); mechanical_input: torque gives that form,
// the default (power) is the form of GENROU/GENSAL.
// The linearised electromechanical mode on an infinite bus through X_e (Kundur §12.3):
//   ω_n = sqrt(ω_0 K_s / 2H),  K_s = E' E_B cos δ_0 / (X'd + X_e),
//   ζ = D_eff / (4 H ω_n),  D_eff = D + P_m (mechanical_input: power, from the 1/ω) or D (torque).
#pragma once

#include <string>
#include <vector>

#include "engine/block.hpp"
#include "machines/gencls_params.hpp"
#include "machines/psse_machine.hpp"

namespace tcsim::machines {

class Gencls : public engine::Block<Gencls, 8, 7> {
 public:
  enum Var : int { delta, omega, ir, ii, pe, pm, vr, vi };
  enum Eq : int { bus_re = 5, bus_im = 6 };

  // Throws std::invalid_argument on bad data.
  Gencls(std::string id, const GenclsParams& params, const PsseMachineSetup& setup);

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
    io_.stator(er, ei, x[ir], x[ii], x[vr], x[vi], f[ir], f[ii]);
    f[pe] = io_.pelec(x[pe], x[ir], x[ii], x[vr], x[vi]);
    if (infinite_) {  // PSS/E H = 0: constant angle and speed
      f[delta] = x[delta] - delta0_;
      f[omega] = x[omega] - 1.0;
    } else {
      f[delta] = io_.angle(xp[delta], x[omega]);
      const S te = er * x[ir] + ei * x[ii];
      f[omega] = io_.speed(xp[omega], x[omega], x[pm], te);
    }
    f[bus_re] = io_.bus_injection(x[ir]);
    f[bus_im] = io_.bus_injection(x[ii]);
  }

  const GenclsParams& params() const { return p_; }
  double e_mag() const { return e_mag_; }  // |E'|, machine base
  double pm0() const { return pm0_; }
  double delta0() const { return delta0_; }
  int var_index(Var v) const { return var_[v]; }

 private:
  GenclsParams p_;
  PsseMachineSetup setup_;
  PsseMachineInterface io_;
  bool infinite_ = false;  // H = 0
  double e_mag_ = 1, pm0_ = 0, delta0_ = 0;
};

}  // namespace tcsim::machines
