#include "machines/exciter_esst3a.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace tcsim::machines {

using engine::Lim;
using engine::StaticClamp;
using engine::VarType;

double esst3a_fex(double in) {
  if (in <= 0) return 1.0;
  if (in <= 0.433) return 1.0 - 0.577 * in;
  if (in < 0.75) return std::sqrt(0.75 - in * in);
  if (in <= 1.0) return 1.732 * (1.0 - in);
  return 0.0;
}

namespace {

void validate(const ESST3AParams& p, const ESST3APorts& ports) {
  auto fail = [](const std::string& m) { throw std::invalid_argument("ESST3A: " + m); };
  if (p.TB == 0 && p.TC > 0) fail(fmt::format("TB = 0 with TC = {} is an improper lead", p.TC));
  if (p.VIMIN >= p.VIMAX)
    fail(fmt::format("VIMIN = {} must be below VIMAX = {}", p.VIMIN, p.VIMAX));
  if (p.VRMIN >= p.VRMAX)
    fail(fmt::format("VRMIN = {} must be below VRMAX = {}", p.VRMIN, p.VRMAX));
  if (p.VMMIN >= p.VMMAX)
    fail(fmt::format("VMMIN = {} must be below VMMAX = {}", p.VMMIN, p.VMMAX));
  if (p.KP == 0 && p.KI == 0)
    fail("KP = KI = 0 leaves the rectifier without a power source (VE = 0)");
  if (p.KC != 0 && ports.ifd.empty())
    fail(fmt::format(
        "KC = {} acts on the field current: the machine must provide XadIfd (or set KC = 0)",
        p.KC));
  if ((p.KI != 0 || p.XL != 0) && (ports.ir.empty() || ports.ii.empty()))
    fail(
        fmt::format("KI = {} and XL = {} act on the terminal current: the machine must provide it "
                    "(or set both to 0)",
                    p.KI, p.XL));
}

}  // namespace

ExciterESST3A::ExciterESST3A(std::string gen_id, std::string bus_id, ESST3AParams p,
                             ESST3APorts ports)
    : Block(gen_id),
      gen_id_(std::move(gen_id)),
      bus_id_(std::move(bus_id)),
      p_(p),
      ports_(std::move(ports)) {
  validate(p_, ports_);
  const double th = p_.THETAP * std::numbers::pi / 180.0;
  kp_re_ = p_.KP * std::cos(th);
  kp_im_ = p_.KP * std::sin(th);
}

void ExciterESST3A::declare(engine::Layout& l) {
  auto type = [](bool dyn) { return dyn ? VarType::Differential : VarType::Algebraic; };
  declare_own(l, {{"vc", type(p_.TR > 0)},
                  {"x_ll", type(ll_dyn())},
                  {"vr", type(TA_dyn())},
                  {"vm", type(TM_dyn())}});
  // The field voltage is the machine's input, owned here (without an exciter a HeldValue owns it).
  var_[EFD] = l.add("gen." + gen_id_ + ".efd", VarType::Algebraic);
  eq_[EFD] = var_[EFD];
}

void ExciterESST3A::connect(const engine::Layout& l) {
  var_[VRB] = l.require("bus." + bus_id_ + ".vr", name());
  var_[VIB] = l.require("bus." + bus_id_ + ".vi", name());
  // An absent optional port points at Efd; sig() uses 0 for it, so the column stays unused.
  auto opt = [&](const std::string& v) { return v.empty() ? var_[EFD] : l.require(v, name()); };
  var_[IR] = opt(ports_.ir);
  var_[II] = opt(ports_.ii);
  var_[IFD] = opt(ports_.ifd);
  var_[VS] = opt(ports_.vs);
}

ExciterESST3A::Sig<double> ExciterESST3A::sig_at(const double* y) const {
  std::array<double, kVars> x;
  for (int j = 0; j < kVars; ++j) x[j] = y[var_[j]];
  return sig(x.data());
}

void ExciterESST3A::initialise(double /*t0*/, double* y, double* yp) {
  vi_ = vr_st_ = vm_st_ = vb_ = vg_ = StaticClamp{};
  vr_nw_ = vm_nw_ = engine::NonWindup{};
  fex_ = kFexOne;
  vref_ = 0;
  const double efd0 = y[var_[EFD]];
  // Modes that depend on the operating point only (FEX region, VB and VG ceilings) first; the
  // upstream signals are then back-solved through the remaining linear blocks.
  auto s = sig_at(y);
  auto fail = [&](const std::string& m) {
    throw std::runtime_error(
        fmt::format("{}: cannot initialise with Efd0 = {:.6g} at Vt = {:.6g}, VE = {:.6g}: {}",
                    name(), efd0, s.vt, s.ve, m));
  };
  if (fex_active()) {
    while (fex_ < kFexZero && s.in > kFexBreak[fex_]) ++fex_;
    s = sig_at(y);
  }
  vb_.settle(s.vb_raw, p_.VBMAX, kNoLower);
  vg_.settle(s.vg_raw, p_.VGMAX, kNoLower);
  s = sig_at(y);
  if (!(s.vb > 0))
    fail(
        fmt::format("the rectifier output VB = VE FEX(IN) = {:.6g} (IN = {:.6g}) cannot carry any "
                    "field voltage",
                    s.vb, s.in));
  const double vm = efd0 / s.vb;
  if (vm > p_.VMMAX || vm < p_.VMMIN)
    fail(fmt::format("VM0 = Efd0/VB = {:.6g} outside [VMMIN, VMMAX] = [{:.6g}, {:.6g}]", vm,
                     p_.VMMIN, p_.VMMAX));
  const double vr = vm / p_.KM + s.vg;
  if (vr > p_.VRMAX || vr < p_.VRMIN)
    fail(fmt::format("VR0 = VM0/KM + VG = {:.6g} outside [VRMIN, VRMAX] = [{:.6g}, {:.6g}]", vr,
                     p_.VRMIN, p_.VRMAX));
  const double vi = vr / p_.KA;  // the lead-lag passes its input in steady state
  if (vi > p_.VIMAX || vi < p_.VIMIN)
    fail(fmt::format("Vi0 = VR0/KA = {:.6g} outside [VIMIN, VIMAX] = [{:.6g}, {:.6g}]", vi,
                     p_.VIMIN, p_.VIMAX));
  const double vs = ports_.vs.empty() ? 0.0 : y[var_[VS]];
  y[var_[VC]] = s.vt;
  y[var_[XLL]] = vi;
  y[var_[VR]] = vr;
  y[var_[VM]] = vm;
  vref_ = vi + s.vt - vs;
  for (int k = 0; k < EFD; ++k) yp[var_[k]] = 0.0;
}

// Roots: 0-1 Vi, 2-3 VR, 4-5 VM, 6-7 VB, 8-9 VG, 10-13 the FEX breakpoints.
void ExciterESST3A::roots(double, const double* y, const double*, double* g) const {
  const auto s = sig_at(y);
  vi_.roots(s.u, p_.VIMAX, p_.VIMIN, g);
  if (TA_dyn())
    vr_nw_.roots(y[var_[VR]], s.ka_va - y[var_[VR]], p_.VRMAX, p_.VRMIN, g + 2);
  else
    vr_st_.roots(s.ka_va, p_.VRMAX, p_.VRMIN, g + 2);
  if (TM_dyn())
    vm_nw_.roots(y[var_[VM]], s.vm_in - y[var_[VM]], p_.VMMAX, p_.VMMIN, g + 4);
  else
    vm_st_.roots(s.vm_in, p_.VMMAX, p_.VMMIN, g + 4);
  vb_.roots(s.vb_raw, p_.VBMAX, kNoLower, g + 6);
  vg_.roots(s.vg_raw, p_.VGMAX, kNoLower, g + 8);
  // Breakpoint k separates regions k and k+1; the band keeps a resting IN off the root.
  for (int k = 0; k < 4; ++k) {
    const double b = kFexBreak[k], band = StaticClamp::band(b);
    g[10 + k] = fex_active() ? s.in - b + (fex_ > k ? band : -band) : 1.0;
  }
}

int ExciterESST3A::root_direction(int i) const {
  switch (i) {
    case 0:
      return vi_.dir_hi();
    case 1:
      return vi_.dir_lo();
    case 2:
      return TA_dyn() ? vr_nw_.dir_hi() : vr_st_.dir_hi();
    case 3:
      return TA_dyn() ? vr_nw_.dir_lo() : vr_st_.dir_lo();
    case 4:
      return TM_dyn() ? vm_nw_.dir_hi() : vm_st_.dir_hi();
    case 5:
      return TM_dyn() ? vm_nw_.dir_lo() : vm_st_.dir_lo();
    case 6:
      return vb_.dir_hi();
    case 7:
      return vb_.dir_lo();
    case 8:
      return vg_.dir_hi();
    case 9:
      return vg_.dir_lo();
    default:
      return fex_ > i - 10 ? -1 : +1;  // above the breakpoint: watch it fall back
  }
}

bool ExciterESST3A::on_root(int i, int dir, double, double* y, double* yp) {
  switch (i) {
    case 0:
    case 1:
      return vi_.on_root(i, dir);
    case 2:
    case 3:
      if (!TA_dyn()) return vr_st_.on_root(i - 2, dir);
      if (!vr_nw_.on_root(i - 2, dir)) return false;
      vr_nw_.hold_on_limit(y[var_[VR]], yp[var_[VR]], p_.VRMAX, p_.VRMIN);  // on it, VR' = 0
      return true;
    case 4:
    case 5:
      if (!TM_dyn()) return vm_st_.on_root(i - 4, dir);
      if (!vm_nw_.on_root(i - 4, dir)) return false;
      vm_nw_.hold_on_limit(y[var_[VM]], yp[var_[VM]], p_.VMMAX, p_.VMMIN);
      return true;
    case 6:
    case 7:
      return vb_.on_root(i - 6, dir);
    case 8:
    case 9:
      return vg_.on_root(i - 8, dir);
    default: {
      const int k = i - 10, old = fex_;
      if (dir > 0 && fex_ <= k) fex_ = k + 1;
      if (dir < 0 && fex_ > k) fex_ = k;
      return fex_ != old;
    }
  }
}

bool ExciterESST3A::settle_modes(double, const double* y, const double*) {
  // Upstream first: each limit's input depends on the modes before it.
  bool changed = vi_.settle(sig_at(y).u, p_.VIMAX, p_.VIMIN);
  auto s = sig_at(y);
  if (TA_dyn())
    changed = vr_nw_.settle(y[var_[VR]], s.ka_va - y[var_[VR]], p_.VRMAX, p_.VRMIN) || changed;
  else
    changed = vr_st_.settle(s.ka_va, p_.VRMAX, p_.VRMIN) || changed;
  if (fex_active()) {
    // The region IN calls for; inside the band around a breakpoint the region is kept.
    const int old = fex_;
    while (fex_ < kFexZero && s.in > kFexBreak[fex_] + StaticClamp::band(kFexBreak[fex_])) ++fex_;
    while (fex_ > kFexOne && s.in < kFexBreak[fex_ - 1] - StaticClamp::band(kFexBreak[fex_ - 1]))
      --fex_;
    changed = changed || fex_ != old;
  }
  s = sig_at(y);
  changed = vb_.settle(s.vb_raw, p_.VBMAX, kNoLower) || changed;
  changed = vg_.settle(s.vg_raw, p_.VGMAX, kNoLower) || changed;
  s = sig_at(y);
  if (TM_dyn())
    changed = vm_nw_.settle(y[var_[VM]], s.vm_in - y[var_[VM]], p_.VMMAX, p_.VMMIN) || changed;
  else
    changed = vm_st_.settle(s.vm_in, p_.VMMAX, p_.VMMIN) || changed;
  return changed;
}

bool ExciterESST3A::on_time_event(double t, double*, double*) {
  return steps_.apply_at(t, [&](double delta) { vref_ += delta; });
}

void ExciterESST3A::signal_names(std::vector<std::string>& names) const {
  for (const char* n : {"efd_pu", "vref_pu", "vc_pu", "vr_pu", "vm_pu", "ve_pu", "in_pu", "fex_pu",
                        "vb_pu", "vg_pu"})
    names.push_back(name() + "." + n);
}

void ExciterESST3A::signals(double, const double* y, const double*, double* out) const {
  const auto s = sig_at(y);
  out[0] = y[var_[EFD]];
  out[1] = vref_;
  out[2] = y[var_[VC]];
  out[3] = y[var_[VR]];
  out[4] = y[var_[VM]];
  out[5] = s.ve;
  out[6] = s.in;
  out[7] = s.fex;
  out[8] = s.vb;
  out[9] = s.vg;
}

}  // namespace tcsim::machines
