// Conventional lead-lag damping controller as a continuous DAE block (docs/design.md §5,
// "Models and where they live"). Structure of Kundur's PSS (Power System Stability and Control,
// Fig. 12.13) and of the paper's conventional TCSC controller (Rai et al. 2013):
//
//   v  = input_scale · (x_in − x_in0)                         deviation from the t = 0 value
//   w  = sTw/(1 + sTw) v        = v − xw,   Tw xw' = v − xw   washout
//   y1 = (1 + sT1)/(1 + sT2) w  = T1/T2 w + (1 − T1/T2) x1,   T2 x1' = w − x1
//   y2 = (1 + sT3)/(1 + sT4) y1 (same form, state x2)
//   u  = limit(K y2, u_min, u_max)
//
// A stage with T1 = T2 (including both 0) is a pass-through: its state variable stays but
// becomes algebraic (x = input), as in the ST1A exciter. T2 = 0 with T1 > 0 is an improper lead
// and is rejected. The limit is the IEEE PSS output limit: static (windup) — the states run free
// and only the output clamps — with its modes switched by root events (engine::StaticClamp).
//
// Owns ctrl.<id>.xw, .x1, .x2 (states) and ctrl.<id>.u (algebraic output); reads `input_var`.
// init_rank 4 (after machines, exciters, the network and its meters, the input sum and the
// transducer, whose values it measures): captures x_in0 from y; every state is then at zero
// deviation and u = 0.
#pragma once

#include <string>
#include <vector>

#include "control/lead_lag_params.hpp"
#include "engine/block.hpp"
#include "engine/limiter.hpp"

namespace tcsim::control {

class LeadLag : public engine::Block<LeadLag, 5, 4> {
 public:
  enum Local { XW, X1, X2, U, IN };

  // Throws std::invalid_argument for inconsistent parameters (naming the keys).
  LeadLag(std::string id, const LeadLagParams& p, std::string input_var, double input_scale = 1.0);
  std::string kind() const override { return "ctrl"; }
  void declare(engine::Layout& l) override;
  void connect(const engine::Layout& l) override;
  int init_rank() const override { return 4; }
  void initialise(double t0, double* y, double* yp) override;

  template <class S>
  void eval(double t, const S* x, const S* xp, S* f) const;

  // Roots: [0] = K y2 − u_max, [1] = K y2 − u_min.
  int num_roots() const override { return 2; }
  void roots(double t, const double* y, const double* yp, double* g) const override;
  int root_direction(int i) const override;
  bool on_root(int i, int direction, double t, double* y, double* yp) override;
  // Not declared consistent (Component::root_keeps_consistency), though the clamp's modes agree
  // at its roots: on the IEEE 12-bus cases the lead-lag's output limit equals the TCSC's dkB
  // limit, and after a restart without the solve at the output's release (at the limit less the
  // 1e-12 band, which leaves the TCSC's dkB clamp exactly on its own root) IDA's error test
  // failed down to h = 8e-10 at t = 1.18 s (cases A, B, C). Not understood yet.
  bool settle_modes(double t, const double* y, const double* yp) override;

  // ctrl.<id>.u, .u_unlimited (K y2), .washout (w), .input (v).
  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override;

  const LeadLagParams& params() const { return p_; }
  engine::Lim mode() const { return lim_.mode; }
  double input0() const { return x_in0_; }
  // K y2 from the global state, for tests and roots.
  double u_unlimited(const double* y) const;

 private:
  template <class S>
  struct Sig {
    S v, w, y1, y2;
  };
  template <class S>
  Sig<S> sig(const S* x) const;
  bool st1_dyn() const { return p_.T2_s > 0 && p_.T1_s != p_.T2_s; }
  bool st2_dyn() const { return p_.T4_s > 0 && p_.T3_s != p_.T4_s; }

  LeadLagParams p_;
  std::string input_var_;
  double scale_;
  double x_in0_ = 0;
  engine::StaticClamp lim_;
};

}  // namespace tcsim::control
