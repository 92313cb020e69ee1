// TCSC boost control (paper Fig. 8, Rai, Gokaraju & Faried 2013): the error
//   e = kB_ref + clamp(dkB, dkB_min, dkB_max) - kB_measured
// drives a PI, Kp + 1/(s Tc), whose output advances the firing: alpha_order = alpha_0 - PI(e)
// (a larger boost needs a wider conduction, i.e. a smaller firing angle), clamped to
// [alpha_min, alpha_max]. Anti-windup by back-calculation (Astrom & Hagglund, Advanced PID
// Control, ISA 2006, §3.5): while the order is clamped the integrator is driven towards the value
// that puts the PI output on the limit, Tc xi' = e + (Tc/Tt)(y_sat - y), so there is no wind-up to
// unwind when the error reverses. Unlike freezing the integrator (conditional integration), this
// has no sliding regime: with a persistent demand the unclamped order rests just beyond the limit
// (by Tt e / Tc) instead of chattering across it.
//
// The same control serves both formulations: the phasor model measures kB from its own firing
// angle through a lag, the EMT model from a fundamental-frequency measurement of the capacitor
// voltage and line current. Both limits are modes switched by root events (engine/limiter.hpp).
#pragma once

#include <fmt/format.h>

#include <stdexcept>

#include "engine/limiter.hpp"
#include "tcsc/tcsc_circuit.hpp"
#include "tcsc/tcsc_params.hpp"

namespace tcsim::tcsc {

// The firing angle alpha_0 = pi - beta(kB_ref) (rad) a module starts at, after checking the
// control data against the circuit: the firing limits ordered and outside the parallel
// resonance, the dkB limits around 0, alpha_0 within the limits. One check for both
// formulations; throws std::invalid_argument naming the field.
inline double initial_firing_angle(const TcscSpec& spec, const TcscCircuit& circuit) {
  const BoostControlParams& p = spec.control;
  auto fail = [](const std::string& what) { throw std::invalid_argument(what); };
  if (!(p.alpha_min_deg < p.alpha_max_deg)) fail("control.alpha_min_deg must be below alpha_max_deg");
  const double a_res = circuit.alpha_resonance() * 180 / M_PI;
  if (!(p.alpha_min_deg > a_res))
    fail(fmt::format("control.alpha_min_deg = {} is at or inside the parallel resonance (alpha = {:.2f} deg for "
                     "this C and L): the capacitive vernier region is alpha > {:.2f} deg",
                     p.alpha_min_deg, a_res, a_res));
  if (!(p.dkb_min <= 0 && p.dkb_max >= 0)) fail("control: dkb_min <= 0 <= dkb_max is required");
  const double alpha0 = M_PI - circuit.beta_for_kb(spec.kb_ref);
  const double a_min = p.alpha_min_deg * M_PI / 180, a_max = p.alpha_max_deg * M_PI / 180;
  if (alpha0 < a_min || alpha0 > a_max)
    fail(fmt::format("kb_ref = {} needs alpha = {:.3f} deg, outside [alpha_min_deg, alpha_max_deg] = [{}, {}]",
                     spec.kb_ref, alpha0 * 180 / M_PI, p.alpha_min_deg, p.alpha_max_deg));
  return alpha0;
}

class BoostControl {
 public:
  BoostControl() = default;
  BoostControl(const BoostControlParams& p, double kb_ref, double alpha0_rad)
      : p_(p), kb_ref_(kb_ref), alpha0_(alpha0_rad), scale_(p.angle_scale_rad()),
        a_min_(p.alpha_min_deg * M_PI / 180), a_max_(p.alpha_max_deg * M_PI / 180) {}

  template <class S>
  S dkb(const S& dkb_in) const {
    return dkb_lim_.out(dkb_in, p_.dkb_max, p_.dkb_min);
  }
  template <class S>
  S error(const S& dkb_in, const S& kb_meas) const {
    return kb_ref_ + dkb(dkb_in) - kb_meas;
  }
  // Unclamped firing-angle order, rad, from the error and the PI integrator state xi (in the PI's
  // angle unit).
  template <class S>
  S alpha_order_free(const S& e, const S& xi) const {
    return alpha0_ - scale_ * (p_.Kp * e + xi);
  }
  template <class S>
  S alpha_order(const S& e, const S& xi) const {
    return order_lim_.out(alpha_order_free(e, xi), a_max_, a_min_);
  }
  // Residual of the integrator, Tc xi' = e + (Tc/Tt)(y_sat - y) with y = Kp e + xi the PI output
  // and y_sat the output that gives the clamped order (y_sat = y while free).
  template <class S>
  S integrator_residual(const S& e, const S& xi, const S& xi_dot) const {
    if (order_lim_.mode == engine::Lim::Free) return p_.Tc * xi_dot - e;
    const double y_sat = (alpha0_ - (order_lim_.mode == engine::Lim::High ? a_max_ : a_min_)) / scale_;
    return p_.Tc * xi_dot - e - p_.Tc / p_.Tt * (y_sat - (p_.Kp * e + xi));
  }

  // Root functions: [0,1] the dkB clamp, [2,3] the firing-order clamp.
  static constexpr int kRoots = 4;
  void roots(double dkb_in, double kb_meas, double xi, double* g) const {
    dkb_lim_.roots(dkb_in, p_.dkb_max, p_.dkb_min, g);
    order_lim_.roots(alpha_order_free(error(dkb_in, kb_meas), xi), a_max_, a_min_, g + 2);
  }
  int root_direction(int i) const {
    const engine::LimitModes& m = i < 2 ? static_cast<const engine::LimitModes&>(dkb_lim_) : order_lim_;
    return i % 2 == 0 ? m.dir_hi() : m.dir_lo();
  }
  bool on_root(int i, int dir) { return (i < 2 ? dkb_lim_ : order_lim_).on_root(i % 2, dir); }
  // Upstream first: the order clamp sees the error through the (re-settled) dkB clamp.
  bool settle(double dkb_in, double kb_meas, double xi) {
    const bool a = dkb_lim_.settle(dkb_in, p_.dkb_max, p_.dkb_min);
    const bool b = order_lim_.settle(alpha_order_free(error(dkb_in, kb_meas), xi), a_max_, a_min_);
    return a || b;
  }

  engine::Lim dkb_mode() const { return dkb_lim_.mode; }
  engine::Lim order_mode() const { return order_lim_.mode; }
  double kb_ref() const { return kb_ref_; }
  double alpha0() const { return alpha0_; }
  const BoostControlParams& params() const { return p_; }

 private:
  BoostControlParams p_;
  double kb_ref_ = 1, alpha0_ = M_PI, scale_ = 1, a_min_ = 0, a_max_ = M_PI;
  engine::StaticClamp dkb_lim_, order_lim_;
};

}  // namespace tcsim::tcsc
