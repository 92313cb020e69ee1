#include "grid/emt_load.hpp"

#include <fmt/format.h>

#include <limits>
#include <stdexcept>

#include "engine/instant.hpp"

namespace tcsim::grid {

void EmtLoad::set_switched(std::complex<double> s_sw, bool closed_at_t0, double t,
                           bool closed_after) {
  if (has_switched_)
    throw std::invalid_argument(
        fmt::format("load '{}': one load_step or load_rejection per load in EMT", id()));
  if (s_sw.imag() < 0 || s_sw.real() < 0)
    throw std::invalid_argument(fmt::format(
        "load '{}': the EMT switched load part must draw P >= 0 and Q >= 0 (a capacitive or "
        "generating part would switch a charged capacitor or a source), got {} + j{} pu",
        id(), s_sw.real(), s_sw.imag()));
  has_switched_ = true;
  closed_at_t0_ = closed_at_t0;
  y_sw_ = std::conj(s_sw) / (v_pu_ * v_pu_);
  if (closed_at_t0)
    set_admittance(admittance() - y_sw_);  // a rejection: the fixed part keeps the rest
  switching_.add(t, closed_after);
  opened_at_.fill(std::numeric_limits<double>::quiet_NaN());
}

void EmtLoad::declare(engine::Layout& l) {
  EmtShunt::declare(l);
  if (has_switched_ && inductive_sw())
    isw_ = declare_phases(l, "isw", engine::VarType::Differential);
}

void EmtLoad::connect(const engine::Layout& l) {
  EmtShunt::connect(l);
  bus_ = require_bus(l, bus());
  if (!has_switched_) return;
  first_sw_term_ = terms_.size();
  for (int p = 0; p < 3; ++p) {
    add(bus_[p], bus_[p], 0.0);
    if (!inductive_sw()) continue;
    add(bus_[p], isw_[p], 0.0);
    add(isw_[p], isw_[p], 0.0, 1.0 / (omega_ * -y_sw_.imag()));
    add(isw_[p], bus_[p], 0.0);
  }
  for (int p = 0; p < 3; ++p) set_phase(p, closed_[p]);
}

void EmtLoad::set_phase(int p, bool closed) {
  closed_[p] = closed;
  const std::size_t k = first_sw_term_ + (inductive_sw() ? 4 : 1) * p;
  const double g = y_sw_.real();
  terms_[k].g = closed ? g : 0.0;  // G_s v in the node's KCL
  if (!inductive_sw()) return;
  terms_[k + 1].g = closed ? 1.0 : 0.0;                  // i_s in the node's KCL
  terms_[k + 2].g = closed || g == 0.0 ? 0.0 : 1.0 / g;  // open: L_s i_s' + i_s / G_s = 0
  terms_[k + 3].g = closed ? -1.0 : 0.0;                 // closed: L_s i_s' = v
}

void EmtLoad::initialise(double t0, double* y, double* yp) {
  EmtShunt::initialise(t0, y, yp);
  if (!has_switched_) return;
  opening_ = false;
  for (int p = 0; p < 3; ++p) set_phase(p, closed_at_t0_);
  if (!inductive_sw()) return;
  // Closed at t0: the inductor carries -j|B_s| V of the power-flow voltage (this bus's phasor).
  const std::complex<double> i = std::complex<double>(0.0, y_sw_.imag()) * initial_voltage();
  for (int p = 0; p < 3; ++p) {
    y[isw_[p]] = closed_at_t0_ ? instantaneous(i, omega_, t0, p) : 0.0;
    yp[isw_[p]] = closed_at_t0_ ? instantaneous_dot(i, omega_, t0, p) : 0.0;
  }
}

double EmtLoad::switched_current(int p, const double* y) const {
  if (!closed_[p]) return 0.0;
  return y_sw_.real() * y[bus_[p]] + (inductive_sw() ? y[isw_[p]] : 0.0);
}

bool EmtLoad::on_time_event(double t, double*, double*) {
  bool changed = false;
  switching_.apply_at(t, [&](bool close) {
    if (close) {
      opening_ = false;
      for (int p = 0; p < 3; ++p) set_phase(p, true);
    } else {
      opening_ = true;  // the root functions change: IDA restarts and sees them afresh
    }
    changed = true;
  });
  return changed;
}

void EmtLoad::roots(double, const double* y, const double*, double* g) const {
  for (int p = 0; p < 3; ++p) g[p] = opening_ && closed_[p] ? switched_current(p, y) : 1.0;
}

bool EmtLoad::on_root(int i, int, double t, double*, double*) {
  if (!opening_ || !closed_[i]) return false;
  set_phase(i, false);
  opened_at_[i] = t;
  return true;
}

void EmtLoad::signals(double t, const double* y, const double* yp, double* out) const {
  EmtShunt::signals(t, y, yp, out);  // the fixed part: i_a, i_b, i_c, p_mw
  if (!has_switched_) return;
  double pw = 0;
  for (int p = 0; p < 3; ++p) {
    const double i = switched_current(p, y);
    out[p] += i;
    pw += y[bus_[p]] * i;
  }
  out[3] += 2.0 / 3.0 * s_base_ * pw;
}

}  // namespace tcsim::grid
