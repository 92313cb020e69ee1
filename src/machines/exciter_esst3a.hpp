// PSS/E ESST3A: IEEE Std 421.5-2005 §7.3 Type ST3A static exciter (potential or compound
// source, controlled rectifier, inner field-voltage loop), Figure 7-3, with the rectifier
// regulation FEX of Annex D (D.3). Our own implementation from the standard's equations; the
// PSS/E Model Library ESST3A has the same diagram and CONs (exciter_esst3a_params.hpp).
//
//   Vc  = Vt / (1 + s TR)                                      transducer
//   Vi  = Vref - Vc + Vs,      VIMIN <= Vi <= VIMAX             static (windup) limit
//   VA  = (1 + s TC)/(1 + s TB) Vi                              lead-lag
//   VR  = KA/(1 + s TA) VA,    VRMIN <= VR <= VRMAX             non-windup (TA = 0: static clamp)
//   VG  = KG Efd,              VG <= VGMAX                      static, upper only
//   VM  = KM/(1 + s TM) (VR - VG),  VMMIN <= VM <= VMMAX        non-windup (TM = 0: static clamp)
//   VE  = | KP' VT + j (KI + KP' XL) IT |,  KP' = KP e^{j THETAP}   compound power source
//   IN  = KC Ifd / VE,  FEX = FEX(IN)                           rectifier regulation (Annex D)
//   VB  = VE FEX,              VB <= VBMAX                      static, upper only
//   Efd = VB VM
//
// VT and IT are the terminal voltage and current phasors (IT positive out of the machine) on the
// machine base, in any common frame: VE is a magnitude. KP' multiplies XL as well as VT, as the
// standard writes it (KP' = KP at THETAP = 0, where the two readings agree).
//
// FEX (Annex D, Figure D.3), piecewise in IN with kinks at 0.433, 0.75 and 1 (and a corner at 0):
//   IN <= 0: 1;  IN <= 0.433: 1 - 0.577 IN;  IN < 0.75: sqrt(0.75 - IN^2);
//   IN <= 1: 1.732 (1 - IN);  IN > 1: 0.
// The region is a mode switched by root events at the breakpoints (the residual never branches
// on IN), with the same 1e-12 band as engine::StaticClamp so that an IN resting on a breakpoint
// (IN = 0 when Ifd = 0) never makes a root function identically zero. The standard's rounded
// constants leave steps of 1.5e-4 (at 0.433) and 1.3e-5 (at 0.75) in FEX; we keep them (they are
// the definition) and the event restart absorbs them. FEX does not feed IN back algebraically
// (IN depends on Ifd, Vt and It, not on Efd), so a switch cannot chatter.
//
// Efd is in the 421.5 / Kundur per unit (Efd = 1 gives 1 pu open-circuit voltage on the air-gap
// line), Ifd in XadIfd. A zero time constant makes its block algebraic; TB = TC (or both 0) is a
// pass-through; TB = 0 with TC > 0 (an improper lead) is rejected.
//
// Not modelled: the UEL input and its HV gate (VUEL = -inf), VOEL.
//
// Ports: reads bus.<b>.vr/vi (|Vt| on the machine base through vt_scale), the terminal current
// gen.<id>.ir/ii (needed when KI or XL is non-zero), the field current gen.<id>.xadifd (needed
// when KC is non-zero) and optionally a supplementary signal Vs; owns gen.<id>.efd. Initialises
// after the machine (init_rank 2): back-solves the states and Vref from Efd0 and Ifd0.
#pragma once

#include <string>
#include <vector>

#include "engine/block.hpp"
#include "engine/limiter.hpp"
#include "engine/schedule.hpp"
#include "machines/exciter_esst3a_params.hpp"

namespace tcsim::machines {

// Optional port variables (full names); empty = not connected (taken as 0).
struct ESST3APorts {
  std::string vs;         // supplementary signal at the error summing point (PSS output)
  std::string ifd;        // field current XadIfd, machine per unit (KC)
  std::string ir, ii;     // terminal current, network frame, machine base, out of the machine
  double vt_scale = 1.0;  // bus per unit -> machine per unit of the terminal voltage
};

// Rectifier regulation FEX(IN) of IEEE 421.5-2005 Annex D, region chosen by IN itself.
double esst3a_fex(double in);

class ExciterESST3A : public engine::Block<ExciterESST3A, 11, 5> {
 public:
  enum Local { VC, XLL, VR, VM, EFD, VRB, VIB, IR, II, IFD, VS };
  // FEX regions, in order of increasing IN.
  enum Fex : int { kFexOne, kFexLinear, kFexCircle, kFexSteep, kFexZero };

  ExciterESST3A(std::string gen_id, std::string bus_id, ESST3AParams p, ESST3APorts ports = {});
  std::string kind() const override { return "exciter"; }
  void declare(engine::Layout& l) override;
  void connect(const engine::Layout& l) override;
  int init_rank() const override { return 2; }
  void initialise(double t0, double* y, double* yp) override;

  template <class S>
  void eval(double t, const S* x, const S* xp, S* f) const;

  int num_roots() const override { return 14; }
  void roots(double t, const double* y, const double* yp, double* g) const override;
  int root_direction(int i) const override;
  bool on_root(int i, int direction, double t, double* y, double* yp) override;
  // Restarts without the consistency solve (Component::root_keeps_consistency): every limit
  // (static, or non-windup with the held lag's derivative written), and the FEX breakpoints at
  // IN = 0 and 1, where FEX is continuous. Not the breakpoints at 0.433 and 0.75: the standard's
  // rounded constants step FEX there (by 1.5e-4 and 1.3e-5), a jump of Efd.
  bool root_keeps_consistency(int i) const override { return i < 10 || i == 10 || i == 13; }
  bool settle_modes(double t, const double* y, const double* yp) override;
  double next_event_time(double t) const override { return steps_.next_after(t); }
  bool on_time_event(double t, double* y, double* yp) override;

  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override;

  void add_vref_step(double t, double delta_pu) { steps_.add(t, delta_pu); }
  double vref() const { return vref_; }
  const ESST3AParams& params() const { return p_; }
  int fex_region() const { return fex_; }
  engine::Lim vi_mode() const { return vi_.mode; }
  engine::Lim vr_mode() const { return TA_dyn() ? vr_nw_.mode : vr_st_.mode; }
  engine::Lim vm_mode() const { return TM_dyn() ? vm_nw_.mode : vm_st_.mode; }
  engine::Lim vb_mode() const { return vb_.mode; }
  engine::Lim vg_mode() const { return vg_.mode; }

 private:
  template <class S>
  struct Sig {
    S vt, ve, in, fex, vb_raw, vb, u, vi, va, ka_va, vg_raw, vg, vm_in;
  };
  template <class S>
  Sig<S> sig(const S* x) const;
  Sig<double> sig_at(const double* y) const;
  template <class S>
  static S fex_in(int region, const S& in);

  bool TA_dyn() const { return p_.TA > 0; }
  bool TM_dyn() const { return p_.TM > 0; }
  bool ll_dyn() const { return p_.TB > 0 && p_.TB != p_.TC; }
  bool fex_active() const { return p_.KC != 0; }

  // Upper-only limits (VB, VG) are StaticClamps with this as the unreachable lower limit.
  static constexpr double kNoLower = -1e30;
  static constexpr double kFexBreak[4] = {0.0, 0.433, 0.75, 1.0};

  std::string gen_id_, bus_id_;
  ESST3AParams p_;
  ESST3APorts ports_;
  double kp_re_ = 0, kp_im_ = 0;  // KP e^{j THETAP}
  double vref_ = 0;
  engine::StaticClamp vi_, vr_st_, vm_st_, vb_, vg_;
  engine::NonWindup vr_nw_, vm_nw_;
  int fex_ = kFexOne;
  engine::Schedule<double> steps_;  // set-point steps, pu
};

template <class S>
S ExciterESST3A::fex_in(int region, const S& in) {
  using std::sqrt;
  switch (region) {
    case kFexOne:
      return S(1.0);
    case kFexLinear:
      return S(1.0 - 0.577 * in);
    case kFexCircle:
      return S(sqrt(0.75 - in * in));
    case kFexSteep:
      return S(1.732 * (1.0 - in));
    default:
      return S(0.0);
  }
}

template <class S>
ExciterESST3A::Sig<S> ExciterESST3A::sig(const S* x) const {
  using std::sqrt;
  Sig<S> s;
  const double k = ports_.vt_scale;
  s.vt = k * sqrt(x[VRB] * x[VRB] + x[VIB] * x[VIB]);
  // Compound source: KP' VT + j (KI + KP' XL) IT, with w = KI + KP' XL.
  const S vtr = k * x[VRB], vti = k * x[VIB];
  const S ir = ports_.ir.empty() ? S(0.0) : x[IR], ii = ports_.ii.empty() ? S(0.0) : x[II];
  const double wr = p_.KI + kp_re_ * p_.XL, wi = kp_im_ * p_.XL;
  const S er = kp_re_ * vtr - kp_im_ * vti - wi * ir - wr * ii;
  const S ei = kp_re_ * vti + kp_im_ * vtr + wr * ir - wi * ii;
  s.ve = sqrt(er * er + ei * ei);
  s.in = fex_active() ? S(p_.KC * x[IFD] / s.ve) : S(0.0);
  s.fex = fex_in(fex_, s.in);
  s.vb_raw = s.ve * s.fex;
  s.vb = vb_.out(s.vb_raw, p_.VBMAX, kNoLower);
  const S vs = ports_.vs.empty() ? S(0.0) : x[VS];
  s.u = vref_ - x[VC] + vs;
  s.vi = vi_.out(s.u, p_.VIMAX, p_.VIMIN);
  s.va = ll_dyn() ? S(p_.TC / p_.TB * s.vi + (1 - p_.TC / p_.TB) * x[XLL]) : x[XLL];
  s.ka_va = p_.KA * s.va;
  s.vg_raw = p_.KG * x[EFD];
  s.vg = vg_.out(s.vg_raw, p_.VGMAX, kNoLower);
  s.vm_in = p_.KM * (x[VR] - s.vg);
  return s;
}

template <class S>
void ExciterESST3A::eval(double, const S* x, const S* xp, S* f) const {
  const Sig<S> s = sig(x);
  f[VC] = p_.TR > 0 ? S(p_.TR * xp[VC] - (s.vt - x[VC])) : S(x[VC] - s.vt);
  f[XLL] = ll_dyn() ? S(p_.TB * xp[XLL] - (s.vi - x[XLL])) : S(x[XLL] - s.vi);
  // Non-windup lags: held at a limit the state relaxes onto it (x' = 0 exactly on the limit).
  if (TA_dyn()) {
    const S target = vr_nw_.held() ? S(vr_nw_.limit(p_.VRMAX, p_.VRMIN)) : s.ka_va;
    f[VR] = p_.TA * xp[VR] - (target - x[VR]);
  } else {
    f[VR] = x[VR] - vr_st_.out(s.ka_va, p_.VRMAX, p_.VRMIN);
  }
  if (TM_dyn()) {
    const S target = vm_nw_.held() ? S(vm_nw_.limit(p_.VMMAX, p_.VMMIN)) : s.vm_in;
    f[VM] = p_.TM * xp[VM] - (target - x[VM]);
  } else {
    f[VM] = x[VM] - vm_st_.out(s.vm_in, p_.VMMAX, p_.VMMIN);
  }
  f[EFD] = x[EFD] - s.vb * x[VM];
}

}  // namespace tcsim::machines
