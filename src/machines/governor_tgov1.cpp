#include "machines/governor_tgov1.hpp"

#include <fmt/format.h>

#include <array>
#include <stdexcept>

namespace tcsim::machines {

using engine::VarType;

GovernorTgov1::GovernorTgov1(std::string gen_id, Tgov1Params p)
    : Block(gen_id), gen_id_(std::move(gen_id)), p_(p) {
  auto fail = [](const std::string& m) { throw std::invalid_argument("TGOV1: " + m); };
  if (p_.R <= 0) fail("droop R must be positive");
  if (p_.VMIN >= p_.VMAX) fail(fmt::format("VMIN = {} must be below VMAX = {}", p_.VMIN, p_.VMAX));
  if (p_.T3 == 0 && p_.T2 != 0)
    fail(fmt::format("T3 = 0 with T2 = {} is an improper lead (T3 = 0 needs T2 = 0)", p_.T2));
}

void GovernorTgov1::declare(engine::Layout& l) {
  auto type = [](bool dyn) { return dyn ? VarType::Differential : VarType::Algebraic; };
  declare_own(l, {{"valve", type(valve_dyn())}, {"x_ll", type(ll_dyn())}});
  var_[PM] = l.add("gen." + gen_id_ + ".pm", VarType::Algebraic);
  eq_[PM] = var_[PM];
}

void GovernorTgov1::connect(const engine::Layout& l) {
  var_[OMEGA] = l.require("gen." + gen_id_ + ".omega", name());
}

double GovernorTgov1::demand_at(const double* y) const {
  std::array<double, kVars> x;
  for (int j = 0; j < kVars; ++j) x[j] = y[var_[j]];
  return demand(x.data());
}

void GovernorTgov1::initialise(double /*t0*/, double* y, double* yp) {
  valve_nw_ = {};
  valve_st_ = {};
  const double pm0 = y[var_[PM]];
  const double dw = y[var_[OMEGA]] - 1.0;
  const double valve = pm0 + p_.Dt * dw;
  if (valve > p_.VMAX || valve < p_.VMIN)
    throw std::runtime_error(
        fmt::format("{}: cannot initialise: Pm0 = {:.6g} needs valve position {:.6g}, "
                    "outside [VMIN, VMAX] = [{:.6g}, {:.6g}]",
                    name(), pm0, valve, p_.VMIN, p_.VMAX));
  y[var_[X1]] = valve;
  y[var_[X2]] = valve;
  pref_ = valve + dw / p_.R;
  yp[var_[X1]] = 0.0;
  yp[var_[X2]] = 0.0;
}

// Roots 0-1: valve position limits (non-windup on the lag, static clamp when T1 = 0).
void GovernorTgov1::roots(double, const double* y, const double*, double* g) const {
  const double u = demand_at(y);
  if (valve_dyn())
    valve_nw_.roots(y[var_[X1]], u - y[var_[X1]], p_.VMAX, p_.VMIN, g);
  else
    valve_st_.roots(u, p_.VMAX, p_.VMIN, g);
}

int GovernorTgov1::root_direction(int i) const {
  if (valve_dyn()) return i == 0 ? valve_nw_.dir_hi() : valve_nw_.dir_lo();
  return i == 0 ? valve_st_.dir_hi() : valve_st_.dir_lo();
}

bool GovernorTgov1::on_root(int i, int dir, double, double* y, double* yp) {
  if (!valve_dyn()) return valve_st_.on_root(i, dir);
  if (!valve_nw_.on_root(i, dir)) return false;
  valve_nw_.hold_on_limit(y[var_[X1]], yp[var_[X1]], p_.VMAX, p_.VMIN);  // exactly on the limit
  return true;
}

bool GovernorTgov1::settle_modes(double, const double* y, const double*) {
  const double u = demand_at(y);
  if (!valve_dyn()) return valve_st_.settle(u, p_.VMAX, p_.VMIN);
  return valve_nw_.settle(y[var_[X1]], u - y[var_[X1]], p_.VMAX, p_.VMIN);
}

bool GovernorTgov1::on_time_event(double t, double*, double*) {
  return steps_.apply_at(t, [&](double delta) { pref_ += delta; });
}

void GovernorTgov1::signal_names(std::vector<std::string>& names) const {
  for (const char* n : {"pm_pu", "pref_pu", "valve_pu"}) names.push_back(name() + "." + n);
}

void GovernorTgov1::signals(double, const double* y, const double*, double* out) const {
  out[0] = y[var_[PM]];
  out[1] = pref_;
  out[2] = y[var_[X1]];
}

}  // namespace tcsim::machines
