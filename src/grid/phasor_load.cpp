#include "grid/phasor_load.hpp"

#include <cmath>

#include "grid/phasor_bus.hpp"

namespace tcsim::grid {

PhasorLoad::PhasorLoad(std::string id, std::string bus, std::complex<double> s0_pu, double v0_pu,
                       const io::ZipSpec& p_model, const io::ZipSpec& q_model, double v_threshold_pu,
                       double s_base_mva, double v_hysteresis_pu)
    : Block(std::move(id)), bus_(std::move(bus)), p0_(s0_pu.real()), q0_(s0_pu.imag()), v0_(v0_pu),
      pm_(p_model), qm_(q_model), vth_(v_threshold_pu), s_base_(s_base_mva), vhys_(v_hysteresis_pu) {
  // Fractions are normalised so that P(V0) = P0 whatever the user's z + i + p sums to.
  for (io::ZipSpec* m : {&pm_, &qm_}) {
    const double sum = m->z + m->i + m->p;
    if (sum > 0) {
      m->z /= sum;
      m->i /= sum;
      m->p /= sum;
    } else {
      m->p = 1;
    }
  }
}

void PhasorLoad::connect(const engine::Layout& l) {
  var_[0] = l.require(bus_vr(bus_), name());
  var_[1] = l.require(bus_vi(bus_), name());
  eq_ = var_;
}

void PhasorLoad::initialise(double /*t0*/, double* y, double*) {
  mode_ = std::hypot(y[var_[0]], y[var_[1]]) < vth_ ? Mode::Low : Mode::Normal;
}

// The relaxed mode ends as the low-voltage mode does, through Vth + hysteresis: it is a constant
// impedance fitted at the pre-event voltage V_e, which draws less than the load's own
// characteristic at every V below V_e, so the load's true solution lies below the relaxed
// voltage V_r. A V_r just above Vth is then no sign that the constant-power mode has a solution
// (the Kundur bolted fault at bus 8: V_r = 0.7007 at bus 7; going back to Normal there, the next
// consistent initialisation found no constant-power point), while the low-voltage mode is
// consistent anywhere below Vth + hysteresis by its own definition.
PhasorLoad::Mode PhasorLoad::mode_for(double v, Mode from) const {
  if (from == Mode::Low || from == Mode::Relaxed) return v > vth_ + vhys_ ? Mode::Normal : Mode::Low;
  return v < vth_ ? Mode::Low : Mode::Normal;
}

double PhasorLoad::next_event_time(double t) const { return steps_.next_after(t); }

bool PhasorLoad::on_time_event(double t, double*, double*) {
  return steps_.apply_at(t, [&](const Change& c) {
    p0_ = c.keep * p0_ + c.ds.real();
    q0_ = c.keep * q0_ + c.ds.imag();
  });
}

void PhasorLoad::roots(double, const double* y, const double*, double* g) const {
  g[0] = std::hypot(y[var_[0]], y[var_[1]]) - (mode_ == Mode::Low ? vth_ + vhys_ : vth_);
}

int PhasorLoad::root_direction(int) const {
  switch (mode_) {
    case Mode::Normal: return -1;  // falling through Vth
    case Mode::Low: return 1;      // rising through Vth + hysteresis
    default: return 0;
  }
}

bool PhasorLoad::on_root(int, int direction, double, double*, double*) {
  const Mode before = mode_;
  if (mode_ == Mode::Normal && direction < 0) mode_ = Mode::Low;
  else if (mode_ == Mode::Low && direction > 0) mode_ = Mode::Normal;
  return mode_ != before;
}

bool PhasorLoad::settle_modes(double, const double* y, const double*) {
  const Mode before = mode_;
  mode_ = mode_for(std::hypot(y[var_[0]], y[var_[1]]), mode_);
  return mode_ != before;
}

bool PhasorLoad::relax_for_consistency(double, const double* y, const double*) {
  // Constant impedance already: nothing to relax.
  if (mode_ == Mode::Low || (pm_.i == 0 && pm_.p == 0 && qm_.i == 0 && qm_.p == 0)) return false;
  const double v = std::hypot(y[var_[0]], y[var_[1]]);
  if (v < vth_) {  // cannot happen from Normal at a consistent pre-event point; be safe
    mode_ = Mode::Low;
    return true;
  }
  v_relax_ = v;
  mode_ = Mode::Relaxed;
  return true;
}

void PhasorLoad::signal_names(std::vector<std::string>& names) const {
  names.push_back(name() + ".p_mw");
  names.push_back(name() + ".q_mvar");
}

void PhasorLoad::signals(double t, const double* y, const double* yp, double* out) const {
  double x[2] = {y[var_[0]], y[var_[1]]}, f[2] = {0, 0};
  eval(t, x, yp, f);
  // S = V conj(I)
  out[0] = (x[0] * f[0] + x[1] * f[1]) * s_base_;
  out[1] = (x[1] * f[0] - x[0] * f[1]) * s_base_;
}

}  // namespace tcsim::grid
