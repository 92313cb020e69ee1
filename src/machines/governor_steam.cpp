#include "machines/governor_steam.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace tcsim::machines {

using engine::VarType;

void SteamGovParams::validate() const {
  auto fail = [](const std::string& m) { throw std::invalid_argument("steam governor: " + m); };
  if (R <= 0) fail("droop R must be positive");
  if (T1 == 0 && T2 > 0) fail(fmt::format("T1 = 0 with T2 = {} is an improper lead", T2));
  if (T3 <= 0) fail("the servomotor integrates: T3 must be positive");
  if (!(Uc < 0 && Uo > 0)) fail(fmt::format("rate limits need Uc < 0 < Uo (Uc = {}, Uo = {})", Uc, Uo));
  if (Pmin >= Pmax) fail(fmt::format("Pmin = {} must be below Pmax = {}", Pmin, Pmax));
  if (std::fabs(k_sum()) < 1e-9) fail("K1 + ... + K8 is zero: no power reaches the shaft");
}

GovernorSteam::GovernorSteam(std::string gen_id, SteamGovParams p)
    : Block(gen_id), gen_id_(std::move(gen_id)), p_(p) {
  p_.validate();
  K_ = 1.0 / p_.R;
}

void GovernorSteam::declare(engine::Layout& l) {
  auto type = [](bool dyn) { return dyn ? VarType::Differential : VarType::Algebraic; };
  declare_own(l, {{"x_relay", type(relay_dyn())},
                  {"gv", VarType::Differential},
                  {"x_ch", type(p_.T4 > 0)},
                  {"x_rh", type(p_.T5 > 0)},
                  {"x_co", type(p_.T6 > 0)},
                  {"x_rh2", type(p_.T7 > 0)}});
  var_[PM] = l.add("gen." + gen_id_ + ".pm", VarType::Algebraic);
  eq_[PM] = var_[PM];
}

void GovernorSteam::connect(const engine::Layout& l) {
  var_[OMEGA] = l.require("gen." + gen_id_ + ".omega", name());
}

double GovernorSteam::rate_at(const double* y) const {
  std::array<double, kVars> x;
  for (int j = 0; j < kVars; ++j) x[j] = y[var_[j]];
  return rate(x.data());
}

void GovernorSteam::initialise(double /*t0*/, double* y, double* yp) {
  rate_ = {};
  gate_ = {};
  const double pm0 = y[var_[PM]];
  const double dw = y[var_[OMEGA]] - 1.0;
  const double gv = pm0 / p_.k_sum();
  if (gv > p_.Pmax || gv < p_.Pmin)
    throw std::runtime_error(fmt::format("{}: cannot initialise: pm0 = {:.6g} needs valve position {:.6g}, "
                                         "outside [Pmin, Pmax] = [{:.6g}, {:.6g}]",
                                         name(), pm0, gv, p_.Pmin, p_.Pmax));
  y[var_[XS]] = dw;
  y[var_[GV]] = gv;
  for (int k : {X1, X2, X3, X4}) y[var_[k]] = gv;
  P0_ = gv + K_ * dw;  // servo rate zero: P0 - K dw - gv = 0
  for (int k = 0; k < PM; ++k) yp[var_[k]] = 0.0;
}

// Roots: 0-1 servo rate limits (static), 2-3 valve position limits (non-windup).
void GovernorSteam::roots(double, const double* y, const double*, double* g) const {
  const double r = rate_at(y);
  rate_.roots(r, p_.Uo, p_.Uc, g);
  gate_.roots(y[var_[GV]], r, p_.Pmax, p_.Pmin, g + 2);
}

int GovernorSteam::root_direction(int i) const {
  switch (i) {
    case 0: return rate_.dir_hi();
    case 1: return rate_.dir_lo();
    case 2: return gate_.dir_hi();
    default: return gate_.dir_lo();
  }
}

bool GovernorSteam::on_root(int i, int dir, double, double* y, double* yp) {
  if (i < 2) return rate_.on_root(i, dir);
  if (!gate_.on_root(i - 2, dir)) return false;
  gate_.hold_on_limit(y[var_[GV]], yp[var_[GV]], p_.Pmax, p_.Pmin);  // on the limit, gv' = 0
  return true;
}

bool GovernorSteam::settle_modes(double, const double* y, const double*) {
  const double r = rate_at(y);
  bool changed = rate_.settle(r, p_.Uo, p_.Uc);
  changed = gate_.settle(y[var_[GV]], r, p_.Pmax, p_.Pmin) || changed;
  return changed;
}

double GovernorSteam::next_event_time(double t) const { return steps_.next_after(t); }

bool GovernorSteam::on_time_event(double t, double*, double*) {
  return steps_.apply_at(t, [&](double delta) { P0_ += delta; });
}

void GovernorSteam::signal_names(std::vector<std::string>& names) const {
  for (const char* n : {"pm_pu", "pref_pu", "gv_pu", "php_pu", "plp_pu"}) names.push_back(name() + "." + n);
}

void GovernorSteam::signals(double, const double* y, const double*, double* out) const {
  const double x1 = y[var_[X1]], x2 = y[var_[X2]], x3 = y[var_[X3]], x4 = y[var_[X4]];
  out[0] = y[var_[PM]];
  out[1] = P0_;
  out[2] = y[var_[GV]];
  out[3] = p_.K1 * x1 + p_.K3 * x2 + p_.K5 * x3 + p_.K7 * x4;
  out[4] = p_.K2 * x1 + p_.K4 * x2 + p_.K6 * x3 + p_.K8 * x4;
}

}  // namespace tcsim::machines
