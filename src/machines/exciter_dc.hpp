// PSS/E DC-commutator exciters IEEEX1, ESDC2A and EXDC2 (PSS/E Program Application Guide Vol. 2
// / Model Library: IEEEX1 "1979 IEEE Type 1 and 1981 IEEE Type DC1", ESDC2A "IEEE 421.5-2005
// DC2A", EXDC2 "1981 IEEE Type DC2"; block diagrams IEEE Std 421.5-2005 §5.1 Fig. 5-1 and §5.2
// Fig. 5-2, IEEE Committee Report, "Excitation System Models for Power System Stability Studies",
// IEEE Trans. PAS-100(2), 1981, Type DC2):
//
//   Vc  = Vt / (1 + s TR)                                         transducer
//   Vi  = Vref - Vc + Vs - VF                                     error (Vs: supplementary input)
//   y1  = (1 + s TC)/(1 + s TB) Vi                                lead-lag
//   VR  = KA/(1 + s TA) y1,  VRMIN' <= VR <= VRMAX'               non-windup
//           IEEEX1: VRMAX' = VRMAX, VRMIN' = VRMIN
//           ESDC2A, EXDC2: VRMAX' = VRMAX Vt, VRMIN' = VRMIN Vt (DC2/DC2A: "proportional to Vt")
//   TE Efd' = VR - (KE + SE(Efd)) Efd                             DC exciter, no output limit
//   VF  = s KF/(1 + s TF1) Efd                                    rate feedback
//
// SE is the PSS/E quadratic saturation through (E1, SE(E1)), (E2, SE(E2)) (psse_saturation.hpp),
// taken as 0 for Efd below its threshold A (negative Efd included). SE(E1) = 0 at the lower point
// (the Kundur EXDC2 data: E1 = 0, SE(E1) = 0, E2 = 1, SE(E2) = 1) is read two ways, an option
// (saturation_se1_zero): "none" (default) = no saturation, as OpenIPSL's "PTI PSS/E" saturation
// function SE (returns 0 when SE1 = 0) and ANDES's ExcQuadSat (a = sqrt(SE1 E1/(SE2 E2)) = 0 makes
// B = 0; its EXDC2 notes that E1 = SE1 = 0, E2 = SE2 = 1 disables saturation) do; "quadratic" =
// the quadratic through both points, A = E1 (E1 = 0: SE(Efd) = SE(E2) Efd/E2, for the Kundur data
// SE = Efd, which cannot initialise: VR0 = Efd0 (KE + Efd0) is above VRMAX Vt). What PSS/E itself
// does could not be confirmed from a public PSS/E text.
//
// EXDC2 is ESDC2A's component with the same CONs: the 1981 DC2 and the 2005 DC2A differ only in
// the UEL input (an HV gate in DC2A), which neither models, so EXDC2 maps one to one onto the
// ESDC2A equations here (ANDES's EXDC2 keeps the limits constant and multiplies Efd by the speed;
// the 1981 report's DC2 and OPAL-RT's EXDC2, "similar to DC2A, the regulator output limits are
// proportional to the machine terminal voltage", scale the limits by Vt, as here; the PSS/E
// diagram itself was not at hand).
//
// PSS/E's initialisation rules (PAG Vol. 2 §15.2.4, as cited and applied by OpenIPSL's PSS/E
// DC exciter models; ANDES differs: it takes VRMAX = 0 as 999, unlimited, and KE as given):
//   - VRMAX = 0: VRMAX = (KE + SE(E2)) E2 when KE > 0, else SE(E2) E2 (the regulator output that
//     holds Efd = E2), and VRMIN = -VRMAX (the entered VRMIN is not used).
//     (OpenIPSL's calculate_dc_exciter_params writes SE(E2) + KE without the factor E2 for KE > 0;
//     its IEEET1 and the physics give the product, which is what is done here.)
//   - KE = 0: KE = VRMAX/(10 Efd0) - SE(Efd0), so that VR0 = VRMAX/10; a non-zero KE is used as
//     given (negative: self-excited shunt field).
// The effective VRMAX, VRMIN, KE are fixed at initialisation and reported by vrmax(), ke().
//
// Option (IEEEX1 only): ANDES (ieeex1.py) multiplies the IEEEX1 regulator limits by Vt as for
// ESDC2A; PSS/E's IEEEX1 diagram and 421.5 DC1A have constant limits, the default here
// (vr_limits_times_vt = false).
//
// Not modelled: the load compensator (Vc measures Vt, PSS/E's ECOMP without a compensator
// model), the UEL/OEL inputs and ESDC2A's HV gate (without a UEL signal the gate passes y1),
// PSS/E's Switch CON (only 0 accepted). A zero TR, TA makes its block algebraic (TA = 0: static
// clamp of KA y1); TB = 0 with TC > 0 is improper and rejected, as is KF > 0 with TF1 = 0.
//
// Ports: reads bus.<b>.vr, bus.<b>.vi (|Vt| on the machine base via vt_scale), optionally a Vs
// variable; owns gen.<id>.efd (a differential state here: the exciter's TE integrator).
// Initialises after the machine (init_rank 2): reads Efd0 from y, back-solves states and Vref,
// throws if VR0 lies outside the regulator limits.
#pragma once

#include <string>
#include <vector>

#include "engine/block.hpp"
#include "engine/limiter.hpp"
#include "engine/schedule.hpp"
#include "machines/exciter_blocks.hpp"
#include "machines/exciter_dc_params.hpp"
#include "machines/psse_saturation.hpp"

namespace tcsim::machines {

// Optional port variables (full names); empty = not connected (taken as 0).
struct DcExciterPorts {
  std::string vs;         // supplementary signal at the error summing point (PSS output)
  double vt_scale = 1.0;  // bus per unit -> machine per unit of |Vt| (bus kV / machine kV)
};

class ExciterDC : public engine::Block<ExciterDC, 8, 5> {
 public:
  enum Local { VC, XLL, VR, XF, EFD, VRB, VIB, VS };
  enum class Type { IEEEX1, ESDC2A, EXDC2 };

  ExciterDC(std::string gen_id, std::string bus_id, const IEEEX1Params& p,
            DcExciterPorts ports = {});
  ExciterDC(std::string gen_id, std::string bus_id, const ESDC2AParams& p,
            DcExciterPorts ports = {});
  ExciterDC(std::string gen_id, std::string bus_id, const EXDC2Params& p,
            DcExciterPorts ports = {});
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
  // Its limits switch where both modes agree (engine/limiter.hpp): no consistent initialisation.
  bool root_keeps_consistency(int) const override { return true; }
  bool settle_modes(double t, const double* y, const double* yp) override;
  double next_event_time(double t) const override { return steps_.next_after(t); }
  bool on_time_event(double t, double* y, double* yp) override;

  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override;

  void add_vref_step(double t, double delta_pu) { steps_.add(t, delta_pu); }
  Type type() const { return type_; }
  double vref() const { return vref_; }
  // Effective values after PSS/E's initialisation rules (VRMAX = 0, KE = 0).
  double vrmax() const { return vrmax_; }
  double vrmin() const { return vrmin_; }
  double ke() const { return ke_; }
  const QuadraticSaturation& saturation() const { return sat_; }
  engine::Lim vr_mode() const { return TA_dyn() ? vr_nw_.mode : vr_st_.mode; }

 private:
  ExciterDC(std::string gen_id, std::string bus_id, const DcExciterParams& p, Type type,
            bool limits_times_vt, DcExciterPorts ports);

  template <class S>
  struct Sig {
    S vt, vf, vi, y1, ka_y1, hi, lo;
  };
  template <class S>
  Sig<S> sig(const S* x) const;
  Sig<double> sig_at(const double* y) const;
  bool TA_dyn() const { return p_.TA > 0; }

  std::string gen_id_, bus_id_;
  DcExciterParams p_;
  Type type_;
  bool limits_times_vt_;
  DcExciterPorts ports_;
  QuadraticSaturation sat_;
  blocks::LeadLag ll_;
  blocks::RateFeedback rf_;
  double vref_ = 0, vrmax_ = 0, vrmin_ = 0, ke_ = 0;
  engine::NonWindup vr_nw_;
  engine::StaticClamp vr_st_;
  engine::Schedule<double> steps_;
};

template <class S>
ExciterDC::Sig<S> ExciterDC::sig(const S* x) const {
  using std::sqrt;
  Sig<S> s;
  s.vt = ports_.vt_scale * sqrt(x[VRB] * x[VRB] + x[VIB] * x[VIB]);
  s.vf = rf_.out(x[XF], x[EFD]);
  const S vs = ports_.vs.empty() ? S(0.0) : x[VS];
  s.vi = vref_ - x[VC] + vs - s.vf;
  s.y1 = ll_.out(x[XLL], s.vi);
  s.ka_y1 = p_.KA * s.y1;
  s.hi = limits_times_vt_ ? S(vrmax_ * s.vt) : S(vrmax_);
  s.lo = limits_times_vt_ ? S(vrmin_ * s.vt) : S(vrmin_);
  return s;
}

template <class S>
void ExciterDC::eval(double, const S* x, const S* xp, S* f) const {
  const Sig<S> s = sig(x);
  f[VC] = blocks::lag(p_.TR, x[VC], xp[VC], s.vt);
  f[XLL] = ll_.residual(x[XLL], xp[XLL], s.vi);
  f[VR] = blocks::nonwindup_lag(p_.TA, vr_nw_, vr_st_, x[VR], xp[VR], s.ka_y1, s.hi, s.lo);
  f[XF] = rf_.residual(x[XF], xp[XF], x[EFD]);
  f[EFD] = blocks::dc_exciter(p_.TE, ke_, sat_, x[EFD], xp[EFD], x[VR]);
}

}  // namespace tcsim::machines
