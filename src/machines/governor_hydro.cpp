#include "machines/governor_hydro.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tcsim::machines {

using engine::VarType;

void HygovParams::validate() const {
  auto fail = [](const std::string& m) { throw std::invalid_argument("HYGOV: " + m); };
  if (R <= 0 || r <= 0) fail("droops R and r must be positive");
  if (Tr <= 0) fail("the PI integrates: Tr must be positive");
  if (Tw <= 0) fail("the water column integrates: Tw must be positive");
  if (VELM <= 0) fail("VELM must be positive");
  if (Gmin >= Gmax) fail(fmt::format("Gmin = {} must be below Gmax = {}", Gmin, Gmax));
  if (At <= 0 || Hdam <= 0) fail("At and Hdam must be positive");
}

GovernorHydro::GovernorHydro(std::string gen_id, HygovParams p)
    : Block(gen_id), gen_id_(std::move(gen_id)), p_(p) {
  p_.validate();
}

void GovernorHydro::declare(engine::Layout& l) {
  auto type = [](bool dyn) { return dyn ? VarType::Differential : VarType::Algebraic; };
  declare_own(l, {{"e", type(p_.Tf > 0)},
                  {"xi", VarType::Differential},
                  {"c", VarType::Algebraic},
                  {"g", type(p_.Tg > 0)},
                  {"q", VarType::Differential}});
  var_[PM] = l.add("gen." + gen_id_ + ".pm", VarType::Algebraic);
  eq_[PM] = var_[PM];
}

void GovernorHydro::connect(const engine::Layout& l) {
  var_[OMEGA] = l.require("gen." + gen_id_ + ".omega", name());
}

std::array<double, 7> GovernorHydro::local(const double* y) const {
  std::array<double, kVars> x;
  for (int j = 0; j < kVars; ++j) x[j] = y[var_[j]];
  return x;
}

void GovernorHydro::initialise(double /*t0*/, double* y, double* yp) {
  vel_ = {};
  pi_ = {};
  const double pm0 = y[var_[PM]];
  const double dw = y[var_[OMEGA]] - 1.0;
  const double h0 = p_.Hdam, sh = std::sqrt(h0);
  // pm0 = At h0 (q0 - qNL) - Dturb dw g0 with h0 = (q0/g_h(g0))^2 = Hdam: g_h(g0) = q0/sqrt(h0).
  // Fixed point in q0 (the Dturb dw term is a contraction by Dturb |dw| / (At h0 sqrt(h0)) << 1;
  // one pass is exact at dw = 0).
  double q0 = (pm0 + p_.At * h0 * p_.qNL) / (p_.At * h0);
  double g0 = gate_for_hydraulic(q0 / sh);
  for (int k = 0; k < 20 && dw != 0.0; ++k) {
    const double q1 = (pm0 + p_.At * h0 * p_.qNL + p_.Dturb * dw * g0) / (p_.At * h0);
    g0 = gate_for_hydraulic(q1 / sh);
    if (q1 == q0) break;
    q0 = q1;
  }
  if (!(g0 <= p_.Gmax && g0 >= p_.Gmin))
    throw std::runtime_error(fmt::format("{}: cannot initialise: pm0 = {:.6g} needs gate {:.6g}, outside "
                                         "[Gmin, Gmax] = [{:.6g}, {:.6g}]",
                                         name(), pm0, g0, p_.Gmin, p_.Gmax));
  y[var_[E]] = 0.0;
  y[var_[XI]] = g0;
  y[var_[C]] = g0;
  y[var_[G]] = g0;
  y[var_[Q]] = q0;
  Pref_ = dw + p_.R * g0;
  for (int k = 0; k < PM; ++k) yp[var_[k]] = 0.0;
}

// Roots: 0-1 velocity limit on e (static), 2-3 gate limits on the PI output.
void GovernorHydro::roots(double, const double* y, const double*, double* g) const {
  const auto x = local(y);
  vel_.roots(x[E], p_.VELM, -p_.VELM, g);
  pi_.roots(pi_out(x.data()), p_.Gmax, p_.Gmin, g + 2);
}

int GovernorHydro::root_direction(int i) const {
  switch (i) {
    case 0: return vel_.dir_hi();
    case 1: return vel_.dir_lo();
    case 2: return pi_.dir_hi();
    default: return pi_.dir_lo();
  }
}

bool GovernorHydro::on_root(int i, int dir, double, double* y, double* yp) {
  if (i < 2 ? !vel_.on_root(i, dir) : !pi_.on_root(i - 2, dir)) return false;
  // The integrator freezes at a gate limit and runs again when released: its derivative jumps,
  // and is written here for the new mode (Tr xi' = el / r free, 0 clamped) so that the point
  // stays consistent (root_keeps_consistency). So is the gate order's, c' = el' / r + xi' free
  // and 0 clamped (el' = e' inside the velocity limit, 0 on it): c is algebraic, so its y'
  // does not enter the residual, but a restart that keeps IDA's history (simulator.cpp, "Warm
  // restarts") goes by it.
  const auto x = local(y);
  const bool free = pi_.mode == Lim::Free;
  yp[var_[XI]] = free ? vel_.out(x[E], p_.VELM, -p_.VELM) / (p_.r * p_.Tr) : 0.0;
  const double el_rate = vel_.mode == Lim::Free ? yp[var_[E]] : 0.0;
  yp[var_[C]] = free ? el_rate / p_.r + yp[var_[XI]] : 0.0;
  // Clamped, c is the limit itself from the root on (the root is located to IDA's time
  // tolerance, c to within its rounding of it: 1e-12 off, which the history would carry on).
  if (!free) y[var_[C]] = pi_.mode == Lim::High ? p_.Gmax : p_.Gmin;
  return true;
}

bool GovernorHydro::settle_modes(double, const double* y, const double*) {
  const auto x = local(y);
  bool changed = vel_.settle(x[E], p_.VELM, -p_.VELM);
  changed = pi_.settle(pi_out(x.data()), p_.Gmax, p_.Gmin) || changed;
  return changed;
}

double GovernorHydro::next_event_time(double t) const { return steps_.next_after(t); }

bool GovernorHydro::on_time_event(double t, double*, double*) {
  return steps_.apply_at(t, [&](double delta) { Pref_ += delta; });
}

void GovernorHydro::signal_names(std::vector<std::string>& names) const {
  for (const char* n : {"pm_pu", "pref_pu", "gate_pu", "flow_pu", "head_pu"}) names.push_back(name() + "." + n);
}

void GovernorHydro::signals(double, const double* y, const double*, double* out) const {
  const double q = y[var_[Q]], g = y[var_[G]];
  out[0] = y[var_[PM]];
  out[1] = Pref_;
  out[2] = g;
  out[3] = q;
  const double gh = hydraulic_gate(g);
  out[4] = (q / gh) * (q / gh);
}

}  // namespace tcsim::machines
