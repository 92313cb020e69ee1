// IEEE ST1A static (potential-source, controlled-rectifier) exciter, IEEE Std 421.5-2005 §7.1,
// Figure 7-1 (same block diagram as PES-TR1 2013 and ANDES esst1a.py):
//
//   Vc  = Vt / (1 + s TR)                                   transducer
//   Vi  = Vref - Vc - VF + Vs,  VImin <= Vi <= VImax         static (windup) limit
//   y1  = (1 + s TC)/(1 + s TB) Vi,  y2 = (1 + s TC1)/(1 + s TB1) y1
//   VA  = KA/(1 + s TA) y2,  VAmin <= VA <= VAmax            non-windup (TA = 0: static clamp)
//   Efd = VA - KLR max(0, Ifd - ILR),
//         Vt VRmin <= Efd <= Vt VRmax - KC Ifd                static limit on the output
//   VF  = s KF/(1 + s TF) Efd                               rate feedback
//
// Efd is in the Kundur / 421.5 per unit (Efd = 1 gives 1 pu open-circuit voltage on the air-gap
// line). A zero time constant makes its block algebraic (the variable stays, its equation becomes
// y = u), TB = TC (or TB = TC = 0) is a pass-through; TB = 0 with TC > 0 is an improper lead and
// is rejected, as is KF != 0 with TF = 0.
//
// Transient gain reduction (TGR) is just the first lead-lag. Kundur Example 12.6 (data from
// PES-TR18 Table 4 via CRESYM colib; docs/data-sources.md): KA = 200, TR = 0.01, TA = 0,
//   "no TGR"  : TB = TC (e.g. both 0)  -> steady and transient gain 200;
//   "with TGR": TB = 10, TC = 1        -> transient gain KA TC/TB = 20.
//
// Not modelled: the UEL/OEL gates (HV/LV gates of Figure 7-1), Vs at the output (VOS = 2). The
// field current Ifd (non-reciprocal per unit, XadIfd) is an optional port; KC and KLR need it and
// are rejected without one.
//
// Ports: reads the measured terminal voltage magnitude meas.<b>.vt (grid/terminal_voltage_meter.hpp,
// the same variable in the phasor and EMT formulations; bus per unit, scaled here to the machine's
// base), optionally a Vs variable and an Ifd variable; owns gen.<id>.efd (the machine reads it). Initialises after the machine
// (init_rank 2): reads Efd0 (and Ifd0) from y, back-solves states and Vref.
#pragma once

#include <string>
#include <vector>

#include "engine/block.hpp"
#include "engine/schedule.hpp"
#include "machines/exciter_st1a_params.hpp"
#include "engine/limiter.hpp"

namespace tcsim::machines {

using engine::Lim;
using engine::NonWindup;
using engine::StaticClamp;


// Optional port variables (full names); empty = not connected (taken as 0).
struct ST1APorts {
  std::string vt;   // measured terminal voltage magnitude; empty = meas.<bus>.vt
  std::string vs;   // supplementary signal added at the error summing point (PSS output)
  std::string ifd;  // field current XadIfd, machine per unit
  // Bus per unit -> machine per unit of the terminal voltage (bus kV / machine kV): the
  // transducer measures V_t on the machine's base, on which Vref and the ceilings are defined.
  double vt_scale = 1.0;
};

class ExciterST1A : public engine::Block<ExciterST1A, 9, 6> {
 public:
  enum Local { VC, X1, X2, VA, XF, EFD, VT, VS, IFD };

  ExciterST1A(std::string gen_id, std::string bus_id, ST1AParams p, ST1APorts ports = {});
  std::string kind() const override { return "exciter"; }
  void declare(engine::Layout& l) override;
  void connect(const engine::Layout& l) override;
  int init_rank() const override { return 2; }
  void initialise(double t0, double* y, double* yp) override;

  template <class S>
  void eval(double t, const S* x, const S* xp, S* f) const;

  int num_roots() const override { return 7; }
  void roots(double t, const double* y, const double* yp, double* g) const override;
  int root_direction(int i) const override;
  bool on_root(int i, int direction, double t, double* y, double* yp) override;
  // The clamps and the non-windup VA limit switch where both modes agree (engine/limiter.hpp),
  // the field current limiter where ifd = ILR, at which its term is zero: no consistent
  // initialisation after any of its roots.
  bool root_keeps_consistency(int) const override { return true; }
  bool settle_modes(double t, const double* y, const double* yp) override;
  double next_event_time(double t) const override;
  bool on_time_event(double t, double* y, double* yp) override;

  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override;

  void add_vref_step(double t, double delta_pu) { steps_.add(t, delta_pu); }
  double vref() const { return vref_; }
  const ST1AParams& params() const { return p_; }
  Lim vi_mode() const { return vi_.mode; }
  Lim va_mode() const { return TA_dyn() ? va_nw_.mode : va_st_.mode; }
  Lim efd_mode() const { return efd_.mode; }
  bool klr_active() const { return klr_on_; }

 private:
  // Intermediate signals of the block diagram, computed once from the local variables for the
  // residual (S = AD) and for roots/signals (S = double).
  template <class S>
  struct Sig {
    S vt, vf, u, vi, y1, y2, ka_y2, ifd, vsum, efd_hi, efd_lo;
  };
  template <class S>
  Sig<S> sig(const S* x) const;
  Sig<double> sig_at(const double* y) const;

  bool TA_dyn() const { return p_.TA > 0; }
  bool ll1_dyn() const { return p_.TB > 0 && p_.TB != p_.TC; }
  bool ll2_dyn() const { return p_.TB1 > 0 && p_.TB1 != p_.TC1; }

  std::string gen_id_, bus_id_;
  ST1AParams p_;
  ST1APorts ports_;
  double vref_ = 0;
  StaticClamp vi_, va_st_, efd_;
  NonWindup va_nw_;
  bool klr_on_ = false;
  engine::Schedule<double> steps_;  // set-point steps, pu
};

template <class S>
ExciterST1A::Sig<S> ExciterST1A::sig(const S* x) const {
  Sig<S> s;
  s.vt = ports_.vt_scale * x[VT];
  s.vf = p_.KF != 0 ? S(p_.KF * (x[EFD] - x[XF]) / p_.TF) : S(0.0);
  const S vs = ports_.vs.empty() ? S(0.0) : x[VS];
  s.u = vref_ - x[VC] - s.vf + vs;
  s.vi = vi_.out(s.u, p_.VImax, p_.VImin);
  s.y1 = ll1_dyn() ? S(p_.TC / p_.TB * s.vi + (1 - p_.TC / p_.TB) * x[X1]) : x[X1];
  s.y2 = ll2_dyn() ? S(p_.TC1 / p_.TB1 * s.y1 + (1 - p_.TC1 / p_.TB1) * x[X2]) : x[X2];
  s.ka_y2 = p_.KA * s.y2;
  s.ifd = ports_.ifd.empty() ? S(0.0) : x[IFD];
  s.vsum = klr_on_ ? S(x[VA] - p_.KLR * (s.ifd - p_.ILR)) : x[VA];
  s.efd_hi = s.vt * p_.VRmax - p_.KC * s.ifd;
  s.efd_lo = s.vt * p_.VRmin;
  return s;
}

template <class S>
void ExciterST1A::eval(double, const S* x, const S* xp, S* f) const {
  const Sig<S> s = sig(x);
  f[VC] = p_.TR > 0 ? S(p_.TR * xp[VC] - (s.vt - x[VC])) : S(x[VC] - s.vt);
  f[X1] = ll1_dyn() ? S(p_.TB * xp[X1] - (s.vi - x[X1])) : S(x[X1] - s.vi);
  f[X2] = ll2_dyn() ? S(p_.TB1 * xp[X2] - (s.y1 - x[X2])) : S(x[X2] - s.y1);
  if (TA_dyn()) {
    // Held at a limit the lag relaxes onto it (TA VA' = limit - VA): x' = 0 when VA sits exactly
    // on the limit (as on_root leaves it), and self-correcting if a re-initialisation did not.
    const double lim = va_nw_.limit(p_.VAmax, p_.VAmin);
    f[VA] = va_nw_.held() ? S(p_.TA * xp[VA] - (lim - x[VA])) : S(p_.TA * xp[VA] - (s.ka_y2 - x[VA]));
  } else {
    f[VA] = x[VA] - va_st_.out(s.ka_y2, p_.VAmax, p_.VAmin);
  }
  f[XF] = p_.KF != 0 ? S(p_.TF * xp[XF] - (x[EFD] - x[XF])) : S(x[XF] - x[EFD]);
  f[EFD] = x[EFD] - efd_.out(s.vsum, s.efd_hi, s.efd_lo);
}

}  // namespace tcsim::machines
