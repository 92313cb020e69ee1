#include "machines/exciter_sexs.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <stdexcept>

namespace tcsim::machines {

using engine::Lim;
using engine::VarType;

void SEXSParams::validate() const {
  auto fail = [](const std::string& m) { throw std::invalid_argument("SEXS: " + m); };
  if (!(TB > 0)) fail(fmt::format("TB = {} must be positive", TB));
  if (!(K > 0)) fail(fmt::format("K = {} must be positive", K));
  if (TA_TB < 0) fail(fmt::format("TA/TB = {} must not be negative", TA_TB));
  if (TE < 0) fail(fmt::format("TE = {} must not be negative", TE));
  if (EMIN >= EMAX) fail(fmt::format("EMIN = {} must be below EMAX = {}", EMIN, EMAX));
}

ExciterSEXS::ExciterSEXS(std::string gen_id, std::string bus_id, SEXSParams p, DcExciterPorts ports)
    : Block(gen_id),
      gen_id_(std::move(gen_id)),
      bus_id_(std::move(bus_id)),
      p_(p),
      ports_(std::move(ports)) {
  p_.validate();
  ll_ = {p_.TA_TB * p_.TB, p_.TB};
}

void ExciterSEXS::declare(engine::Layout& l) {
  declare_own(l, {{"x_ll", ll_.dynamic() ? VarType::Differential : VarType::Algebraic}});
  var_[EFD] =
      l.add("gen." + gen_id_ + ".efd", TE_dyn() ? VarType::Differential : VarType::Algebraic);
  eq_[EFD] = var_[EFD];
}

void ExciterSEXS::connect(const engine::Layout& l) {
  var_[VRB] = l.require("bus." + bus_id_ + ".vr", name());
  var_[VIB] = l.require("bus." + bus_id_ + ".vi", name());
  var_[VS] = ports_.vs.empty() ? var_[EFD] : l.require(ports_.vs, name());
}

double ExciterSEXS::k_y1_at(const double* y) const {
  std::array<double, kVars> x;
  for (int j = 0; j < kVars; ++j) x[j] = y[var_[j]];
  return k_y1(x.data());
}

void ExciterSEXS::initialise(double /*t0*/, double* y, double* yp) {
  efd_nw_ = {};
  efd_st_ = {};
  const double efd0 = y[var_[EFD]];
  const double vt = ports_.vt_scale * std::hypot(y[var_[VRB]], y[var_[VIB]]);
  const double vs = ports_.vs.empty() ? 0.0 : y[var_[VS]];
  if (efd0 > p_.EMAX || efd0 < p_.EMIN)
    throw std::runtime_error(
        fmt::format("{}: cannot initialise with Efd0 = {:.6g} at Vt = {:.6g}: outside "
                    "[EMIN, EMAX] = [{:.6g}, {:.6g}]",
                    name(), efd0, vt, p_.EMIN, p_.EMAX));
  // Steady state: the lead-lag passes its input, Efd = K Vi.
  const double vi0 = efd0 / p_.K;
  y[var_[XLL]] = vi0;
  vref_ = vi0 + vt - vs;
  yp[var_[XLL]] = 0.0;
  yp[var_[EFD]] = 0.0;
}

void ExciterSEXS::roots(double, const double* y, const double*, double* g) const {
  const double ku = k_y1_at(y);
  if (TE_dyn())
    efd_nw_.roots(y[var_[EFD]], ku - y[var_[EFD]], p_.EMAX, p_.EMIN, g);
  else
    efd_st_.roots(ku, p_.EMAX, p_.EMIN, g);
}

int ExciterSEXS::root_direction(int i) const {
  if (TE_dyn()) return i == 0 ? efd_nw_.dir_hi() : efd_nw_.dir_lo();
  return i == 0 ? efd_st_.dir_hi() : efd_st_.dir_lo();
}

bool ExciterSEXS::on_root(int i, int dir, double, double* y, double* yp) {
  if (!TE_dyn()) return efd_st_.on_root(i, dir);
  if (!efd_nw_.on_root(i, dir)) return false;
  efd_nw_.hold_on_limit(y[var_[EFD]], yp[var_[EFD]], p_.EMAX, p_.EMIN);  // exactly on the limit
  return true;
}

bool ExciterSEXS::settle_modes(double, const double* y, const double*) {
  const double ku = k_y1_at(y);
  if (TE_dyn()) return efd_nw_.settle(y[var_[EFD]], ku - y[var_[EFD]], p_.EMAX, p_.EMIN);
  return efd_st_.settle(ku, p_.EMAX, p_.EMIN);
}

bool ExciterSEXS::on_time_event(double t, double*, double*) {
  return steps_.apply_at(t, [&](double delta) { vref_ += delta; });
}

void ExciterSEXS::signal_names(std::vector<std::string>& names) const {
  for (const char* n : {"efd_pu", "vref_pu", "k_y1_pu"}) names.push_back(name() + "." + n);
}

void ExciterSEXS::signals(double, const double* y, const double*, double* out) const {
  out[0] = y[var_[EFD]];
  out[1] = vref_;
  out[2] = k_y1_at(y);
}

}  // namespace tcsim::machines
