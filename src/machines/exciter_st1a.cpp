#include "machines/exciter_st1a.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "model/terminal.hpp"

namespace tcsim::machines {

using engine::VarType;

void ST1AParams::validate(bool has_ifd) const {
  auto fail = [](const std::string& m) { throw std::invalid_argument("ST1A: " + m); };
  if (TB == 0 && TC > 0) fail(fmt::format("TB = 0 with TC = {} is an improper lead", TC));
  if (TB1 == 0 && TC1 > 0) fail(fmt::format("TB1 = 0 with TC1 = {} is an improper lead", TC1));
  if (KF != 0 && TF <= 0) fail("KF != 0 needs TF > 0 (the rate feedback sKF/(1+sTF))");
  if (VImin >= VImax) fail(fmt::format("VImin = {} must be below VImax = {}", VImin, VImax));
  if (VAmin >= VAmax) fail(fmt::format("VAmin = {} must be below VAmax = {}", VAmin, VAmax));
  if (VRmin >= VRmax) fail(fmt::format("VRmin = {} must be below VRmax = {}", VRmin, VRmax));
  if (!has_ifd && (KC != 0 || KLR != 0))
    fail("KC and KLR act on the field current: connect the Ifd port or set them to 0");
}

ExciterST1A::ExciterST1A(std::string gen_id, std::string bus_id, ST1AParams p, ST1APorts ports)
    : Block(gen_id), gen_id_(std::move(gen_id)), bus_id_(std::move(bus_id)), p_(p),
      ports_(std::move(ports)) {
  p_.validate(!ports_.ifd.empty());
}

void ExciterST1A::declare(engine::Layout& l) {
  auto type = [](bool dyn) { return dyn ? VarType::Differential : VarType::Algebraic; };
  declare_own(l, {{"vc", type(p_.TR > 0)},
                  {"x_ll1", type(ll1_dyn())},
                  {"x_ll2", type(ll2_dyn())},
                  {"va", type(TA_dyn())},
                  {"x_vf", type(p_.KF != 0)}});
  // The field voltage is the machine's input, owned here (without an exciter a HeldValue owns it).
  var_[EFD] = l.add("gen." + gen_id_ + ".efd", VarType::Algebraic);
  eq_[EFD] = var_[EFD];
}

void ExciterST1A::connect(const engine::Layout& l) {
  var_[VT] = l.require(ports_.vt.empty() ? model::terminal_voltage_var(bus_id_) : ports_.vt, name());
  // An absent optional port points at Efd; the residual multiplies it by nothing (sig() uses 0).
  var_[VS] = ports_.vs.empty() ? var_[EFD] : l.require(ports_.vs, name());
  var_[IFD] = ports_.ifd.empty() ? var_[EFD] : l.require(ports_.ifd, name());
}

ExciterST1A::Sig<double> ExciterST1A::sig_at(const double* y) const {
  std::array<double, kVars> x;
  for (int j = 0; j < kVars; ++j) x[j] = y[var_[j]];
  return sig(x.data());
}

void ExciterST1A::initialise(double /*t0*/, double* y, double* yp) {
  vi_ = {};
  va_st_ = {};
  efd_ = {};
  va_nw_ = {};
  const double efd0 = y[var_[EFD]];
  const double vt = ports_.vt_scale * y[var_[VT]];
  const double ifd = ports_.ifd.empty() ? 0.0 : y[var_[IFD]];
  const double vs = ports_.vs.empty() ? 0.0 : y[var_[VS]];
  auto fail = [&](const std::string& m) {
    throw std::runtime_error(fmt::format("{}: cannot initialise with Efd0 = {:.6g} at Vt = {:.6g}: {}",
                                         name(), efd0, vt, m));
  };
  if (efd0 > vt * p_.VRmax - p_.KC * ifd || efd0 < vt * p_.VRmin)
    fail(fmt::format("outside the output limits [{:.6g}, {:.6g}]", vt * p_.VRmin, vt * p_.VRmax - p_.KC * ifd));
  klr_on_ = p_.KLR != 0 && ifd > p_.ILR;
  const double va = efd0 + (klr_on_ ? p_.KLR * (ifd - p_.ILR) : 0.0);
  if (va > p_.VAmax || va < p_.VAmin)
    fail(fmt::format("VA0 = {:.6g} outside [VAmin, VAmax] = [{:.6g}, {:.6g}]", va, p_.VAmin, p_.VAmax));
  // In steady state every lead-lag passes its input and the rate feedback is zero.
  const double vi = va / p_.KA;
  if (vi > p_.VImax || vi < p_.VImin)
    fail(fmt::format("Vi0 = {:.6g} outside [VImin, VImax] = [{:.6g}, {:.6g}]", vi, p_.VImin, p_.VImax));
  y[var_[VC]] = vt;
  y[var_[X1]] = vi;
  y[var_[X2]] = vi;
  y[var_[VA]] = va;
  y[var_[XF]] = efd0;
  vref_ = vi + vt - vs;
  for (int k = 0; k < EFD; ++k) yp[var_[k]] = 0.0;
}

// Roots: 0-1 Vi limits, 2-3 VA limits, 4 KLR pickup, 5-6 Efd limits.
void ExciterST1A::roots(double, const double* y, const double*, double* g) const {
  const auto s = sig_at(y);
  vi_.roots(s.u, p_.VImax, p_.VImin, g);
  if (TA_dyn())
    va_nw_.roots(y[var_[VA]], s.ka_y2 - y[var_[VA]], p_.VAmax, p_.VAmin, g + 2);
  else
    va_st_.roots(s.ka_y2, p_.VAmax, p_.VAmin, g + 2);
  g[4] = (p_.KLR != 0 && !ports_.ifd.empty()) ? s.ifd - p_.ILR : 1.0;
  efd_.roots(s.vsum, s.efd_hi, s.efd_lo, g + 5);
}

int ExciterST1A::root_direction(int i) const {
  switch (i) {
    case 0: return vi_.dir_hi();
    case 1: return vi_.dir_lo();
    case 2: return TA_dyn() ? va_nw_.dir_hi() : va_st_.dir_hi();
    case 3: return TA_dyn() ? va_nw_.dir_lo() : va_st_.dir_lo();
    case 4: return 0;
    case 5: return efd_.dir_hi();
    default: return efd_.dir_lo();
  }
}

bool ExciterST1A::on_root(int i, int dir, double, double* y, double* yp) {
  switch (i) {
    case 0:
    case 1: return vi_.on_root(i, dir);
    case 2:
    case 3:
      if (!TA_dyn()) return va_st_.on_root(i - 2, dir);
      if (!va_nw_.on_root(i - 2, dir)) return false;
      va_nw_.hold_on_limit(y[var_[VA]], yp[var_[VA]], p_.VAmax, p_.VAmin);  // exactly on the limit
      return true;
    case 4: {
      const bool was = klr_on_;
      klr_on_ = dir > 0;
      return was != klr_on_;
    }
    default: return efd_.on_root(i - 5, dir);
  }
}

bool ExciterST1A::settle_modes(double, const double* y, const double*) {
  // Upstream first: each clamp's input depends on the modes before it.
  bool changed = vi_.settle(sig_at(y).u, p_.VImax, p_.VImin);
  auto s = sig_at(y);
  if (TA_dyn())
    changed = va_nw_.settle(y[var_[VA]], s.ka_y2 - y[var_[VA]], p_.VAmax, p_.VAmin) || changed;
  else
    changed = va_st_.settle(s.ka_y2, p_.VAmax, p_.VAmin) || changed;
  if (p_.KLR != 0 && !ports_.ifd.empty()) {
    const bool on = klr_on_ ? s.ifd >= p_.ILR : s.ifd > p_.ILR;  // the boundary keeps the mode
    changed = changed || on != klr_on_;
    klr_on_ = on;
  }
  s = sig_at(y);
  changed = efd_.settle(s.vsum, s.efd_hi, s.efd_lo) || changed;
  return changed;
}

double ExciterST1A::next_event_time(double t) const { return steps_.next_after(t); }

bool ExciterST1A::on_time_event(double t, double*, double*) {
  return steps_.apply_at(t, [&](double delta) { vref_ += delta; });
}

void ExciterST1A::signal_names(std::vector<std::string>& names) const {
  for (const char* n : {"efd_pu", "vref_pu", "vc_pu", "va_pu", "vi_pu"}) names.push_back(name() + "." + n);
}

void ExciterST1A::signals(double, const double* y, const double*, double* out) const {
  const auto s = sig_at(y);
  out[0] = y[var_[EFD]];
  out[1] = vref_;
  out[2] = y[var_[VC]];
  out[3] = y[var_[VA]];
  out[4] = s.vi;
}

}  // namespace tcsim::machines
