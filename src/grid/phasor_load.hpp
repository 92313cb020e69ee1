// ZIP load in the phasor network. Per P and per Q, fractions z, i, p of the power-flow value are
// constant impedance, constant current and constant power:
//   P(V) = P0 [ z (V/V0)^2 + i (V/V0) + p ],   likewise Q(V),
// with V0 the power-flow voltage. Below v_threshold the current and power parts turn into
// constant impedance (their value at the threshold times (V/Vth)^2): a constant-power load cannot
// draw finite current at zero voltage, and the switch keeps a close-in fault solvable. The switch
// is a mode changed by root events, not a min() in the residual, with hysteresis: the load goes
// low when |V| falls through Vth and back when it rises through Vth + v_hysteresis, so a voltage
// sitting at the threshold does not chatter.
// Staged recovery (relax_for_consistency, after an event with no consistent point): a load with a
// current or power part becomes a constant impedance drawing, at its pre-event voltage V_e, what
// it drew there: P = P(V_e) (V/V_e)^2 (likewise Q). Constant-impedance loads and loads already in
// low-voltage mode need no relaxing and are left alone. The relaxed mode only lasts for one
// consistent initialisation: settle_modes() then puts the load in its normal or low-voltage mode
// by its new voltage, leaving it (like the low-voltage mode) for normal only above Vth +
// v_hysteresis (phasor_load.cpp, mode_for).
// Load steps and rejection scale P0 and Q0 at commanded instants.
#pragma once

#include <complex>
#include <vector>

#include "engine/block.hpp"
#include "engine/schedule.hpp"
#include "io/case_spec.hpp"

namespace tcsim::grid {

class PhasorLoad : public engine::Block<PhasorLoad, 2, 2> {
 public:
  PhasorLoad(std::string id, std::string bus, std::complex<double> s0_pu, double v0_pu,
             const io::ZipSpec& p_model, const io::ZipSpec& q_model, double v_threshold_pu,
             double s_base_mva, double v_hysteresis_pu = kDefaultHysteresisPu);
  // Band above v_threshold the voltage must rise through to leave low-voltage mode.
  static constexpr double kDefaultHysteresisPu = 0.02;
  std::string kind() const override { return "load"; }
  void declare(engine::Layout&) override {}
  void connect(const engine::Layout& l) override;
  void initialise(double t0, double* y, double* yp) override;

  // At t, P0 and Q0 change by dp_pu, dq_pu (system base).
  void add_step(double t, double dp_pu, double dq_pu) { steps_.add(t, {1.0, {dp_pu, dq_pu}}); }
  // At t, a fraction of the load then connected is dropped (P0 and Q0 scale by 1 - fraction).
  void add_rejection(double t, double fraction) { steps_.add(t, {1.0 - fraction, {0.0, 0.0}}); }
  double next_event_time(double t) const override;
  bool on_time_event(double t, double* y, double* yp) override;

  int num_roots() const override { return 1; }
  void roots(double t, const double* y, const double* yp, double* g) const override;
  bool on_root(int i, int direction, double t, double* y, double* yp) override;
  // Asked after on_root: going low where |V| falls through Vth keeps the point consistent (both
  // characteristics draw the same current at Vth, where the low mode's impedance is fitted); going
  // back at Vth + hysteresis is a jump of the load current, which needs the consistency solve.
  bool root_keeps_consistency(int) const override { return mode_ == Mode::Low; }
  bool settle_modes(double t, const double* y, const double* yp) override;
  int root_direction(int i) const override;
  bool relax_for_consistency(double t, const double* y, const double* yp) override;
  enum class Mode { Normal, Low, Relaxed };
  Mode mode() const { return mode_; }

  template <class S>
  void eval(double, const S* x, const S*, S* f) const {
    const S v2 = x[0] * x[0] + x[1] * x[1];
    const S v = sqrt_(v2);
    const S P = p0_ * zip(pm_, v, v2), Q = q0_ * zip(qm_, v, v2);
    // I = conj(S / V) = (P - jQ) V / |V|^2
    f[0] = (P * x[0] + Q * x[1]) / v2;
    f[1] = (P * x[1] - Q * x[0]) / v2;
  }

  void signal_names(std::vector<std::string>& names) const override;
  void signals(double t, const double* y, const double* yp, double* out) const override;

 private:
  template <class S>
  static S sqrt_(const S& s) {
    using std::sqrt;
    return sqrt(s);
  }
  // Voltage factor of one ZIP characteristic; in low-voltage mode the I and P parts are constant
  // impedance from the threshold down.
  template <class S>
  S zip(const io::ZipSpec& m, const S& v, const S& v2) const {
    if (mode_ == Mode::Low) return m.z * v2 / (v0_ * v0_) + (m.i * vth_ / v0_ + m.p) * v2 / (vth_ * vth_);
    if (mode_ == Mode::Relaxed) return zip_normal(m, v_relax_) * v2 / (v_relax_ * v_relax_);
    return m.z * v2 / (v0_ * v0_) + m.i * v / v0_ + m.p;
  }
  double zip_normal(const io::ZipSpec& m, double v) const { return m.z * v * v / (v0_ * v0_) + m.i * v / v0_ + m.p; }
  // The mode the voltage v asks for from mode `from` (hysteresis between Normal and Low).
  Mode mode_for(double v, Mode from) const;
  std::string bus_;
  double p0_, q0_, v0_;
  io::ZipSpec pm_, qm_;
  double vth_;
  double s_base_;
  double vhys_;
  Mode mode_ = Mode::Normal;
  double v_relax_ = 1.0;  // pre-event voltage of the relaxed mode
  struct Change {
    double keep;               // P0, Q0 scale by this first ...
    std::complex<double> ds;   // ... then change by this (pu)
  };
  engine::Schedule<Change> steps_;
};

}  // namespace tcsim::grid
