#include "grid/emt_fault.hpp"

#include <fmt/format.h>

#include <limits>
#include <stdexcept>

namespace tcsim::grid {

EmtFault::EmtFault(std::string id, std::string bus, const EmtFaultData& d, double t_on,
                   double t_off, double s_base_mva, double v_kv)
    : EmtLinear(std::move(id)),
      bus_(std::move(bus)),
      data_(d),
      i_base_ka_(peak_current_ka(s_base_mva, v_kv)) {
  if (!(d.r_phase_pu > 0) || d.r_ground_pu < 0)
    throw std::invalid_argument(
        fmt::format("fault '{}': needs r_phase > 0 and r_ground >= 0", this->id()));
  if (!(t_off > t_on))
    throw std::invalid_argument(
        fmt::format("fault '{}': cleared before it is applied", this->id()));
  switching_.add(t_on, true);
  switching_.add(t_off, false);
  opened_at_.fill(std::numeric_limits<double>::quiet_NaN());
}

void EmtFault::connect(const engine::Layout& l) {
  v_ = require_bus(l, bus_);
  terms_.clear();
  add3(v_, v_, Mat3::Zero(), Mat3::Zero(), true);  // all nine entries; values by mode
}

void EmtFault::initialise(double, double*, double*) {
  conducting_.fill(false);
  clearing_ = false;
  update_conductance();
}

void EmtFault::update_conductance() {
  const double g = 1.0 / data_.r_phase_pu;
  int n = 0;
  for (bool c : conducting_) n += c ? 1 : 0;
  y_.setZero();
  const bool solid = data_.grounded && data_.r_ground_pu == 0.0;
  const double gg = data_.grounded && !solid ? 1.0 / data_.r_ground_pu : 0.0;
  for (int p = 0; p < 3; ++p) {
    if (!conducting_[p]) continue;
    y_(p, p) = g;
    if (solid) continue;
    for (int j = 0; j < 3; ++j)
      if (conducting_[j]) y_(p, j) -= g * g / (n * g + gg);
  }
  for (int p = 0; p < 3; ++p)
    for (int j = 0; j < 3; ++j) terms_[3 * p + j].g = y_(p, j);
}

double EmtFault::current(int p, const double* y) const {
  double i = 0;
  for (int j = 0; j < 3; ++j) i += y_(p, j) * y[v_[j]];
  return i;
}

bool EmtFault::on_time_event(double t, double*, double*) {
  bool changed = false;
  switching_.apply_at(t, [&](bool apply) {
    if (apply) {
      conducting_ = data_.phases;
      clearing_ = false;
    } else {
      // The clearing command: from now on each phase's current zero opens it. The root functions
      // change here, so IDA must restart (report a change) to see them afresh.
      clearing_ = true;
    }
    changed = true;
  });
  update_conductance();
  return changed;
}

void EmtFault::roots(double, const double* y, const double*, double* g) const {
  for (int p = 0; p < 3; ++p) g[p] = clearing_ && conducting_[p] ? current(p, y) : 1.0;
}

bool EmtFault::on_root(int i, int, double t, double*, double*) {
  if (!clearing_ || !conducting_[i]) return false;
  conducting_[i] = false;
  opened_at_[i] = t;
  // An ungrounded fault left with one phase carries no current: that phase opens with it.
  int n = 0;
  for (bool c : conducting_) n += c ? 1 : 0;
  if (n == 1 && !data_.grounded)
    for (int p = 0; p < 3; ++p)
      if (conducting_[p]) conducting_[p] = false, opened_at_[p] = t;
  update_conductance();
  return true;
}

void EmtFault::signal_names(std::vector<std::string>& names) const {
  for (int p = 0; p < 3; ++p) names.push_back(name() + ".i" + kPhaseNames[p] + "_pu");
  for (int p = 0; p < 3; ++p) names.push_back(name() + ".i" + kPhaseNames[p] + "_ka");
}

void EmtFault::signals(double, const double* y, const double*, double* out) const {
  for (int p = 0; p < 3; ++p) {
    out[p] = current(p, y);
    out[3 + p] = out[p] * i_base_ka_;
  }
}

}  // namespace tcsim::grid
