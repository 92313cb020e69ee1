// PSS/E GENROU: round-rotor generator with subtransient dynamics and equal mutual inductance
// rotor modelling, X''q = X''d, saturation on both axes through the subtransient (air-gap) flux
// |ψ''|. RMS (phasor) model by definition. Sources: PSS/E Program Application Guide Vol. II and
// PSS/E Model Library, GENROU (block diagram); the equations as the PowerWorld "GENROU" block
// diagram documentation draws them and as OpenIPSL's GENROU (verified against PSS/E; itesla/ipsl,
// OpenIPSL/Electrical/Machines/PSSE/GENROU.mo) writes them. With saturation: exponential the
// model is PSS/E's GENROE (machines/psse_saturation.hpp).
//
// Variables (kind "gen", gen.<id>.<name>), per unit on the machine base:
//   delta, omega            rotor angle (q axis, network frame) and speed (1 = synchronous)
//   eqp, edp                E'q, E'd: transient EMFs (field, q-axis transient circuit)
//   psikd, psikq            ψkd, ψkq: d- and q-axis damper fluxes
//   ir, ii                  terminal current, network frame, out of the machine
//   pe                      PELEC, terminal power
//   xadifd                  field current X_ad I_fd (Efd = XadIfd in steady state)
// Ports: gen.<id>.efd, gen.<id>.pm, bus.<b>.vr/vi.
//
// Block diagram in equations (i_d, i_q: rotor-frame current; K's of equal mutual inductance
// modelling, X'' = X''d):
//   K3d = (X'' − Xl)/(X'd − Xl), K4d = (X'd − X'')/(X'd − Xl), K1d = (X'd − X'')(Xd − X'd)/(X'd −
//   Xl)² K3q, K4q, K1q the same with X'q, Xq ψ''d = K3d E'q + K4d ψkd          (= E''q) −ψ''q = K3q
//   E'd + K4q ψkq         (= E''d),     |ψ''| = sqrt(ψ''d² + ψ''q²) T'do  dE'q/dt  = Efd − XadIfd
//   T''do dψkd/dt  = E'q − ψkd − (X'd − Xl) i_d
//   T'qo  dE'd/dt  = −XaqIlq
//   T''qo dψkq/dt  = E'd − ψkq + (X'q − Xl) i_q
//   XadIfd = E'q + (Xd − X'd) i_d + K1d (E'q − ψkd − (X'd − Xl) i_d) + S(|ψ''|) ψ''d
//   XaqIlq = E'd − (Xq − X'q) i_q + K1q (E'd − ψkq + (X'q − Xl) i_q) + S(|ψ''|) E''d (Xq − Xl)/(Xd
//   − Xl) T_e = ψ''d i_q + E''d i_d   (= Re(E'' I*), air-gap torque)
// and the stator, swing and network interface of machines/psse_machine.hpp. Saturation: S is
// PSS/E's quadratic B(x − A)²/x through S(1.0), S(1.2) (GENROU) or the exponential S(1.0) x^n
// (GENROE); the q axis saturates with the d-axis factor scaled by (Xq − Xl)/(Xd − Xl). At open
// circuit in steady state i = 0, ψkd = E'q = Vt and Efd = Vt (1 + S(Vt)): S(1.0), S(1.2) are the
// relative extra field current at 1.0 and 1.2 pu terminal voltage (test_genrou.cpp checks it).
//
// Initialisation from the power-flow point (exact, with saturation): E'' = V + (R_a + jX'') I;
// in steady state the q-axis equations give E''d (1 + S (Xq − Xl)/(Xd − Xl)) = (Xq − X'') i_q, so
// the q axis lies along (1 + S r) E'' + j(Xq − X'') I (r = (Xq − Xl)/(Xd − Xl), S = S(|E''|)),
// which is V + (R_a + jXq) I without saturation. Then E'q = E''q + (X'd − X'') i_d, ψkd = E'q −
// (X'd − Xl) i_d, E'd = E''d − (X'q − X'') i_q, ψkq = E'd + (X'q − Xl) i_q, Efd = XadIfd and
// P_m = T_e are written to y for the exciter/governor (or HeldValue) to back-solve from.
#pragma once

#include <string>
#include <vector>

#include "engine/block.hpp"
#include "machines/genrou_params.hpp"
#include "machines/psse_machine.hpp"
#include "machines/psse_saturation.hpp"

namespace tcsim::machines {

class Genrou : public engine::Block<Genrou, 14, 12> {
 public:
  enum Var : int { delta, omega, eqp, edp, psikd, psikq, ir, ii, pe, xadifd, efd, pm, vr, vi };
  enum Eq : int { bus_re = 10, bus_im = 11 };

  // Throws std::invalid_argument naming the offending parameters.
  Genrou(std::string id, const GenrouParams& params, const PsseMachineSetup& setup);

  std::string kind() const override { return "gen"; }
  void declare(engine::Layout& layout) override;
  void connect(const engine::Layout& layout) override;
  int init_rank() const override { return 1; }  // before exciter/governor/HeldValue (efd0, pm0)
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
    using std::sqrt;
    const S sd = sin(x[delta]), cd = cos(x[delta]);
    S id, iq;
    to_rotor(x[ir], x[ii], sd, cd, id, iq);
    const S epp_q = k3d_ * x[eqp] + k4d_ * x[psikd];  // ψ''d
    const S epp_d = k3q_ * x[edp] + k4q_ * x[psikq];  // −ψ''q
    S sat(0.0);
    if (sat_.active()) {
      const S psi2 = epp_d * epp_d + epp_q * epp_q;
      if (psi2 > 0.0) {
        const S psi = sqrt(psi2);
        sat = sat_(psi);
      }
    }
    const S dkd = x[eqp] - x[psikd] - (p_.Xd_p_pu - p_.Xl_pu) * id;
    const S dkq = x[edp] - x[psikq] + (p_.Xq_p_pu - p_.Xl_pu) * iq;
    const S xaq_ilq =
        x[edp] - (p_.Xq_pu - p_.Xq_p_pu) * iq + k1q_ * dkq + sat * epp_d * sat_q_ratio_;
    f[eqp] = p_.Tdo_p_s * xp[eqp] - (x[efd] - x[xadifd]);
    f[psikd] = p_.Tdo_pp_s * xp[psikd] - dkd;
    f[edp] = p_.Tqo_p_s * xp[edp] + xaq_ilq;
    f[psikq] = p_.Tqo_pp_s * xp[psikq] - dkq;
    f[xadifd] = x[xadifd] - (x[eqp] + (p_.Xd_pu - p_.Xd_p_pu) * id + k1d_ * dkd + sat * epp_q);

    subtransient_stator_and_swing<Genrou>(io_, speed_emf_, epp_d, epp_q, sd, cd, x, xp, f);
  }

  const GenrouParams& params() const { return p_; }
  const PsseMachineInterface& interface() const { return io_; }
  double efd0() const { return efd0_; }
  double pm0() const { return pm0_; }
  double delta0() const { return delta0_; }
  int var_index(Var v) const { return var_[v]; }

 private:
  GenrouParams p_;
  PsseMachineSetup setup_;
  PsseMachineInterface io_;
  MachineSaturation sat_;
  bool speed_emf_ = false;
  double k1d_ = 0, k3d_ = 0, k4d_ = 0, k1q_ = 0, k3q_ = 0, k4q_ = 0, sat_q_ratio_ = 0;
  double efd0_ = 0, pm0_ = 0, delta0_ = 0;
};

}  // namespace tcsim::machines
