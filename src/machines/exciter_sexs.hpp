// PSS/E SEXS simplified excitation system (PSS/E Program Application Guide Vol. 2 / Model
// Library, SEXS; the same diagram in the PowerWorld and ANDES model documentation):
//
//   Vi  = Vref - Vt + Vs                                   error (no transducer lag)
//   y1  = (1 + s TA)/(1 + s TB) Vi,  TA = (TA/TB) TB        lead-lag
//   Efd = K/(1 + s TE) y1,  EMIN <= Efd <= EMAX             non-windup
//
// TE = 0 makes the exciter algebraic: Efd = K y1 clamped statically to [EMIN, EMAX]. TA/TB = 1 is
// a pass-through lead-lag. The limits are absolute (not multiplied by Vt).
//
// Ports: reads bus.<b>.vr, bus.<b>.vi (|Vt| on the machine base via vt_scale), optionally a Vs
// variable; owns gen.<id>.efd. Initialises after the machine (init_rank 2): reads Efd0 from y,
// back-solves the lead-lag state and Vref, throws if Efd0 is outside [EMIN, EMAX].
#pragma once

#include <string>
#include <vector>

#include "engine/block.hpp"
#include "engine/limiter.hpp"
#include "engine/schedule.hpp"
#include "machines/exciter_blocks.hpp"
#include "machines/exciter_dc.hpp"
#include "machines/exciter_sexs_params.hpp"

namespace tcsim::machines {

class ExciterSEXS : public engine::Block<ExciterSEXS, 5, 2> {
 public:
  enum Local { XLL, EFD, VRB, VIB, VS };

  ExciterSEXS(std::string gen_id, std::string bus_id, SEXSParams p, DcExciterPorts ports = {});
  std::string kind() const override { return "exciter"; }
  void declare(engine::Layout& l) override;
  void connect(const engine::Layout& l) override;
  int init_rank() const override { return 2; }
  void initialise(double t0, double* y, double* yp) override;

  template <class S>
  void eval(double t, const S* x, const S* xp, S* f) const;

  int num_roots() const override { return 2; }
  void roots(double t, const double* y, const double* yp, double* g) const override;
  int root_direction(int i) const override;
  bool on_root(int i, int direction, double t, double* y, double* yp) override;
  // Its field voltage limit switches where both modes agree (engine/limiter.hpp).
  bool root_keeps_consistency(int) const override { return true; }
  bool settle_modes(double t, const double* y, const double* yp) override;
  double next_event_time(double t) const override { return steps_.next_after(t); }
  bool on_time_event(double t, double* y, double* yp) override;

  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override;

  void add_vref_step(double t, double delta_pu) { steps_.add(t, delta_pu); }
  double vref() const { return vref_; }
  engine::Lim efd_mode() const { return TE_dyn() ? efd_nw_.mode : efd_st_.mode; }

 private:
  template <class S>
  S k_y1(const S* x) const;
  double k_y1_at(const double* y) const;
  bool TE_dyn() const { return p_.TE > 0; }

  std::string gen_id_, bus_id_;
  SEXSParams p_;
  DcExciterPorts ports_;
  blocks::LeadLag ll_;
  double vref_ = 0;
  engine::NonWindup efd_nw_;
  engine::StaticClamp efd_st_;
  engine::Schedule<double> steps_;
};

template <class S>
S ExciterSEXS::k_y1(const S* x) const {
  using std::sqrt;
  const S vt = ports_.vt_scale * sqrt(x[VRB] * x[VRB] + x[VIB] * x[VIB]);
  const S vs = ports_.vs.empty() ? S(0.0) : x[VS];
  const S vi = vref_ - vt + vs;
  return S(p_.K * ll_.out(x[XLL], vi));
}

template <class S>
void ExciterSEXS::eval(double, const S* x, const S* xp, S* f) const {
  using std::sqrt;
  const S vt = ports_.vt_scale * sqrt(x[VRB] * x[VRB] + x[VIB] * x[VIB]);
  const S vs = ports_.vs.empty() ? S(0.0) : x[VS];
  f[XLL] = ll_.residual(x[XLL], xp[XLL], S(vref_ - vt + vs));
  f[EFD] =
      blocks::nonwindup_lag(p_.TE, efd_nw_, efd_st_, x[EFD], xp[EFD], k_y1(x), p_.EMAX, p_.EMIN);
}

}  // namespace tcsim::machines
