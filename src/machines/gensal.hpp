// PSS/E GENSAL: salient-pole generator with subtransient dynamics, X''q = X''d, one q-axis
// rotor (damper) circuit and saturation on the d axis only. RMS (phasor) model by definition.
// Sources: PSS/E Program Application Guide Vol. II and PSS/E Model Library, GENSAL (block
// diagram); the equations as the PowerWorld "GENSAL" documentation draws them and as OpenIPSL's
// GENSAL (verified against PSS/E; itesla/ipsl, OpenIPSL/Electrical/Machines/PSSE/GENSAL.mo)
// writes them. With saturation: exponential the model is PSS/E's GENSAE.
//
// Variables (kind "gen", gen.<id>.<name>), per unit on the machine base:
//   delta, omega     rotor angle (q axis, network frame) and speed
//   eqp              E'q, the field's transient EMF
//   psikd            ψkd, d-axis damper flux
//   psiqpp           ψ''q as E''d = −ψ''q, the q-axis subtransient EMF (PSS/E has no E'd/ψkq
//                    split on the salient-pole q axis: X'q = Xq, no T'qo)
//   ir, ii, pe, xadifd   as GENROU (machines/genrou.hpp)
// Ports: gen.<id>.efd, gen.<id>.pm, bus.<b>.vr/vi.
//
// Equations (K3d, K4d, K1d as GENROU; X'' = X''d):
//   ψ''d = K3d E'q + K4d ψkd                       (= E''q)
//   T'do  dE'q/dt  = Efd − XadIfd
//   T''do dψkd/dt  = E'q − ψkd − (X'd − Xl) i_d
//   T''qo dE''d/dt = −E''d + (Xq − X'') i_q
//   XadIfd = E'q (1 + S(E'q)) + (Xd − X'd) i_d + K1d (E'q − ψkd − (X'd − Xl) i_d)
//   T_e = Re(E'' I*)
// with the stator, swing and network interface of machines/psse_machine.hpp. Saturation is a
// function of E'q (PSS/E GENSAL, as OpenIPSL's verified port has it), not of |ψ''| as in GENROU;
// at open circuit in steady state E'q = Vt, so again Efd = Vt (1 + S(Vt)).
//
// Initialisation (exact): the q axis lies along V + (R_a + jXq) I (no q-axis saturation); then
// E''d = (Xq − X'') i_q, E'q = E''q + (X'd − X'') i_d, ψkd = E'q − (X'd − Xl) i_d and
// Efd = E'q (1 + S(E'q)) + (Xd − X'd) i_d, P_m = T_e written to y.
#pragma once

#include <string>
#include <vector>

#include "engine/block.hpp"
#include "machines/gensal_params.hpp"
#include "machines/psse_machine.hpp"
#include "machines/psse_saturation.hpp"

namespace tcsim::machines {

class Gensal : public engine::Block<Gensal, 13, 11> {
 public:
  enum Var : int { delta, omega, eqp, psikd, psiqpp, ir, ii, pe, xadifd, efd, pm, vr, vi };
  enum Eq : int { bus_re = 9, bus_im = 10 };

  // Throws std::invalid_argument naming the offending parameters.
  Gensal(std::string id, const GensalParams& params, const PsseMachineSetup& setup);

  std::string kind() const override { return "gen"; }
  void declare(engine::Layout& layout) override;
  void connect(const engine::Layout& layout) override;
  int init_rank() const override { return 1; }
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
    const S sd = sin(x[delta]), cd = cos(x[delta]);
    S id, iq;
    to_rotor(x[ir], x[ii], sd, cd, id, iq);
    const S epp_q = k3d_ * x[eqp] + k4d_ * x[psikd];
    const S& epp_d = x[psiqpp];
    const S dkd = x[eqp] - x[psikd] - (p_.Xd_p_pu - p_.Xl_pu) * id;
    f[eqp] = p_.Tdo_p_s * xp[eqp] - (x[efd] - x[xadifd]);
    f[psikd] = p_.Tdo_pp_s * xp[psikd] - dkd;
    f[psiqpp] = p_.Tqo_pp_s * xp[psiqpp] - (-epp_d + (p_.Xq_pu - p_.Xd_pp_pu) * iq);
    f[xadifd] =
        x[xadifd] - (x[eqp] * (1.0 + sat_(x[eqp])) + (p_.Xd_pu - p_.Xd_p_pu) * id + k1d_ * dkd);

    subtransient_stator_and_swing<Gensal>(io_, speed_emf_, epp_d, epp_q, sd, cd, x, xp, f);
  }

  const GensalParams& params() const { return p_; }
  const PsseMachineInterface& interface() const { return io_; }
  double efd0() const { return efd0_; }
  double pm0() const { return pm0_; }
  double delta0() const { return delta0_; }
  int var_index(Var v) const { return var_[v]; }

 private:
  GensalParams p_;
  PsseMachineSetup setup_;
  PsseMachineInterface io_;
  MachineSaturation sat_;
  bool speed_emf_ = false;
  double k1d_ = 0, k3d_ = 0, k4d_ = 0;
  double efd0_ = 0, pm0_ = 0, delta0_ = 0;
};

}  // namespace tcsim::machines
