#include "machines/exciter_dc.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace tcsim::machines {

using engine::Lim;
using engine::VarType;

QuadraticSaturation DcExciterParams::saturation() const {
  // SE(E1) = 0 read as no saturation (the default; exciter_dc.hpp).
  if (saturation_se1_zero == "none" && std::min(E1, E2) >= 0 && (E1 <= E2 ? SE1 : SE2) == 0)
    return {};
  return QuadraticSaturation::from_points(E1, SE1, E2, SE2);
}

void DcExciterParams::validate(const char* model) const {
  auto fail = [&](const std::string& m) {
    throw std::invalid_argument(fmt::format("{}: {}", model, m));
  };
  if (!(KA > 0)) fail(fmt::format("KA = {} must be positive", KA));
  if (!(TE > 0))
    fail(fmt::format("TE = {} must be positive (the exciter is an integrator 1/(s TE))", TE));
  if (TB == 0 && TC > 0) fail(fmt::format("TB = 0 with TC = {} is an improper lead", TC));
  if (KF != 0 && !(TF1 > 0)) fail("KF != 0 needs TF1 > 0 (the rate feedback s KF/(1 + s TF1))");
  if (Switch != 0) fail(fmt::format("Switch = {}: only Switch = 0 is defined", Switch));
  if (VRMAX != 0 && VRMIN >= VRMAX)
    fail(fmt::format("VRMIN = {} must be below VRMAX = {}", VRMIN, VRMAX));
  if (VRMAX == 0 && !(E2 > 0 && SE2 > 0))
    fail("VRMAX = 0 asks for VRMAX computed from the saturation at E2: give E2 and SE(E2) > 0");
  if (saturation_se1_zero != "none" && saturation_se1_zero != "quadratic")
    fail("saturation_se1_zero must be none or quadratic, not '" + saturation_se1_zero + "'");
  try {
    (void)saturation();
  } catch (const std::invalid_argument& e) {
    fail(std::string("exciter saturation: ") + e.what());
  }
}

ExciterDC::ExciterDC(std::string gen_id, std::string bus_id, const DcExciterParams& p, Type type,
                     bool limits_times_vt, DcExciterPorts ports)
    : Block(gen_id),
      gen_id_(std::move(gen_id)),
      bus_id_(std::move(bus_id)),
      p_(p),
      type_(type),
      limits_times_vt_(limits_times_vt),
      ports_(std::move(ports)) {
  p_.validate(type_ == Type::IEEEX1   ? IEEEX1Params::kDyrModel
              : type_ == Type::ESDC2A ? ESDC2AParams::kDyrModel
                                      : EXDC2Params::kDyrModel);
  sat_ = p_.saturation();
  ll_ = {p_.TC, p_.TB};
  rf_ = {p_.KF, p_.TF1};
}

ExciterDC::ExciterDC(std::string gen_id, std::string bus_id, const IEEEX1Params& p,
                     DcExciterPorts ports)
    : ExciterDC(std::move(gen_id), std::move(bus_id), p, Type::IEEEX1, p.vr_limits_times_vt,
                std::move(ports)) {}

ExciterDC::ExciterDC(std::string gen_id, std::string bus_id, const ESDC2AParams& p,
                     DcExciterPorts ports)
    : ExciterDC(std::move(gen_id), std::move(bus_id), p, Type::ESDC2A, true, std::move(ports)) {}

ExciterDC::ExciterDC(std::string gen_id, std::string bus_id, const EXDC2Params& p,
                     DcExciterPorts ports)
    : ExciterDC(std::move(gen_id), std::move(bus_id), p, Type::EXDC2, true, std::move(ports)) {}

void ExciterDC::declare(engine::Layout& l) {
  auto type = [](bool dyn) { return dyn ? VarType::Differential : VarType::Algebraic; };
  declare_own(l, {{"vc", type(p_.TR > 0)},
                  {"x_ll", type(ll_.dynamic())},
                  {"vr", type(TA_dyn())},
                  {"x_vf", type(rf_.active())}});
  // The field voltage is the exciter's integrator state; the machine reads it.
  var_[EFD] = l.add("gen." + gen_id_ + ".efd", VarType::Differential);
  eq_[EFD] = var_[EFD];
}

void ExciterDC::connect(const engine::Layout& l) {
  var_[VRB] = l.require("bus." + bus_id_ + ".vr", name());
  var_[VIB] = l.require("bus." + bus_id_ + ".vi", name());
  // An absent optional port points at Efd; sig() uses 0 for it.
  var_[VS] = ports_.vs.empty() ? var_[EFD] : l.require(ports_.vs, name());
}

ExciterDC::Sig<double> ExciterDC::sig_at(const double* y) const {
  std::array<double, kVars> x;
  for (int j = 0; j < kVars; ++j) x[j] = y[var_[j]];
  return sig(x.data());
}

void ExciterDC::initialise(double /*t0*/, double* y, double* yp) {
  vr_nw_ = {};
  vr_st_ = {};
  const double efd0 = y[var_[EFD]];
  const double vt = ports_.vt_scale * std::hypot(y[var_[VRB]], y[var_[VIB]]);
  const double vs = ports_.vs.empty() ? 0.0 : y[var_[VS]];
  auto fail = [&](const std::string& m) {
    throw std::runtime_error(fmt::format(
        "{}: cannot initialise with Efd0 = {:.6g} at Vt = {:.6g}: {}", name(), efd0, vt, m));
  };
  // PSS/E's rules for VRMAX = 0 and KE = 0 (see the header).
  const double se0 = sat_(efd0);
  vrmax_ = p_.VRMAX;
  vrmin_ = p_.VRMIN;
  if (p_.VRMAX == 0) {
    vrmax_ = (p_.KE > 0 ? p_.KE + p_.SE2 : p_.SE2) * p_.E2;
    vrmin_ = -vrmax_;
  }
  ke_ = p_.KE;
  if (p_.KE == 0) {
    if (!(efd0 > 0)) fail("KE = 0 is computed from VRMAX/(10 Efd0), which needs Efd0 > 0");
    ke_ = vrmax_ / (10 * efd0) - se0;
  }
  // Steady state: TE Efd' = 0 gives VR0; the lead-lag passes its input and VF = 0.
  const double vr0 = efd0 * (ke_ + se0);
  const double hi = limits_times_vt_ ? vrmax_ * vt : vrmax_,
               lo = limits_times_vt_ ? vrmin_ * vt : vrmin_;
  if (vr0 > hi || vr0 < lo)
    fail(fmt::format(
        "VR0 = Efd0 (KE + SE(Efd0)) = {:.6g} outside the regulator limits [{:.6g}, {:.6g}]", vr0,
        lo, hi));
  const double vi0 = vr0 / p_.KA;
  y[var_[VC]] = vt;
  y[var_[XLL]] = vi0;
  y[var_[VR]] = vr0;
  y[var_[XF]] = efd0;
  vref_ = vi0 + vt - vs;
  for (int k = 0; k <= EFD; ++k) yp[var_[k]] = 0.0;
}

// Roots 0-1: the regulator limits (non-windup with TA > 0, static clamp of KA y1 with TA = 0),
// at their present value (ESDC2A: times the present Vt).
void ExciterDC::roots(double, const double* y, const double*, double* g) const {
  const auto s = sig_at(y);
  if (TA_dyn())
    vr_nw_.roots(y[var_[VR]], s.ka_y1 - y[var_[VR]], s.hi, s.lo, g);
  else
    vr_st_.roots(s.ka_y1, s.hi, s.lo, g);
}

int ExciterDC::root_direction(int i) const {
  if (TA_dyn()) return i == 0 ? vr_nw_.dir_hi() : vr_nw_.dir_lo();
  return i == 0 ? vr_st_.dir_hi() : vr_st_.dir_lo();
}

bool ExciterDC::on_root(int i, int dir, double, double* y, double* yp) {
  if (!TA_dyn()) return vr_st_.on_root(i, dir);
  if (!vr_nw_.on_root(i, dir)) return false;
  const auto s = sig_at(y);
  vr_nw_.hold_on_limit(y[var_[VR]], yp[var_[VR]], s.hi, s.lo);  // exactly on the limit
  return true;
}

bool ExciterDC::settle_modes(double, const double* y, const double*) {
  const auto s = sig_at(y);
  if (TA_dyn()) return vr_nw_.settle(y[var_[VR]], s.ka_y1 - y[var_[VR]], s.hi, s.lo);
  return vr_st_.settle(s.ka_y1, s.hi, s.lo);
}

bool ExciterDC::on_time_event(double t, double*, double*) {
  return steps_.apply_at(t, [&](double delta) { vref_ += delta; });
}

void ExciterDC::signal_names(std::vector<std::string>& names) const {
  for (const char* n : {"efd_pu", "vref_pu", "vc_pu", "vr_pu", "vf_pu"})
    names.push_back(name() + "." + n);
}

void ExciterDC::signals(double, const double* y, const double*, double* out) const {
  const auto s = sig_at(y);
  out[0] = y[var_[EFD]];
  out[1] = vref_;
  out[2] = y[var_[VC]];
  out[3] = y[var_[VR]];
  out[4] = s.vf;
}

}  // namespace tcsim::machines
