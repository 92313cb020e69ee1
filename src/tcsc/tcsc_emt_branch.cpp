#include "tcsc/tcsc_emt_branch.hpp"

#include <fmt/format.h>

#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include "engine/instant.hpp"
#include "model/terminal.hpp"
#include "tcsc/boost_control.hpp"
#include "tcsc/tcsc_emt_boost.hpp"

namespace tcsim::tcsc {
namespace {

constexpr const char* kPhase[3] = {"a", "b", "c"};

// Angle of phase p in the positive sequence (0, -120, +120 degrees), as the EMT network's.
double phase_shift(int p) {
  return -2.0 * M_PI / 3.0 * p;
}

// A gate pulse this close to the voltage zero (alpha = 180 degrees, kB = 1) conducts nothing:
// the valve stays blocked rather than switching twice for no current.
constexpr double kMinBeta = 1e-6;

std::string bus_var(const std::string& bus, int p) {
  return p == 0 ? model::bus_va(bus) : p == 1 ? model::bus_vb(bus) : model::bus_vc(bus);
}

}  // namespace

TcscEmtBranch::TcscEmtBranch(std::string id, const TcscCircuit& circuit, std::string from_bus,
                             std::string to_bus, const Bases& bases, double kb_ref,
                             std::string phase_var, std::string alpha_var,
                             bool start_periodic_capacitor, double alpha_guard_rad)
    : Block(std::move(id)),
      circuit_(circuit),
      from_(std::move(from_bus)),
      to_(std::move(to_bus)),
      phase_var_(std::move(phase_var)),
      alpha_var_(std::move(alpha_var)),
      has_alpha_(!alpha_var_.empty()),
      start_periodic_capacitor_(start_periodic_capacitor),
      kb_ref_(kb_ref),
      beta0_(circuit.beta_for_kb(kb_ref)),
      v_pk_kv_(std::sqrt(2.0 / 3.0) * bases.v_kv),
      i_pk_ka_(std::sqrt(2.0) * bases.s_base_mva / (std::sqrt(3.0) * bases.v_kv)),
      s_base_(bases.s_base_mva),
      alpha_guard_(alpha_guard_rad) {
  circuit_.validate();
}

std::string TcscEmtBranch::line_current_var(int p) const {
  return name() + ".i" + kPhase[p];
}

std::string TcscEmtBranch::capacitor_voltage_var(int p) const {
  return name() + ".vc" + kPhase[p];
}

void TcscEmtBranch::declare(engine::Layout& l) {
  auto add = [&](int local, const std::string& n, engine::VarType type) {
    var_[local] = l.add(name() + "." + n, type);
    eq_[local] = var_[local];
  };
  for (int p = 0; p < 3; ++p) {
    add(VC + p, std::string("vc") + kPhase[p], engine::VarType::Algebraic);
    add(IL + p, std::string("il") + kPhase[p], engine::VarType::Differential);
    add(I + p, std::string("i") + kPhase[p], engine::VarType::Algebraic);
  }
}

void TcscEmtBranch::connect(const engine::Layout& l) {
  for (int p = 0; p < 3; ++p) {
    var_[VF + p] = l.require(bus_var(from_, p), name());
    var_[VT + p] = l.require(bus_var(to_, p), name());
    eq_[9 + p] = var_[VF + p];
    eq_[12 + p] = var_[VT + p];
  }
  var_[PHASE] = l.require(phase_var_, name());
  // Without a firing order the local ALPHA stands on the phase: the residual never reads it.
  var_[ALPHA] = has_alpha_ ? l.require(alpha_var_, name()) : var_[PHASE];
}

double TcscEmtBranch::theta(double t, const double* y, int p) const {
  return circuit_.omega() * t + y[var_[PHASE]] + phase_shift(p);
}

void TcscEmtBranch::initialise(double t0, double* y, double* yp) {
  const double w = circuit_.omega();
  // Positive-sequence phasors of the node voltages at t0 (cosine reference at t0, pu), from the
  // nodes' instantaneous values and derivatives: v = Re(V), v' = Re(j omega V).
  std::complex<double> dv = 0;
  for (int p = 0; p < 3; ++p) {
    const std::complex<double> vf(y[var_[VF + p]], -yp[var_[VF + p]] / w),
        vt(y[var_[VT + p]], -yp[var_[VT + p]] / w);
    dv += (vf - vt) * std::polar(1.0, -phase_shift(p)) / 3.0;
  }
  // The power flow's line current through X = kB_ref X_C (capacitive): I = dV / (-j X), kA.
  const double x_ohm = kb_ref_ * circuit_.xc_ohm();
  const std::complex<double> i0 = dv * v_pk_kv_ / std::complex<double>(0.0, -x_ohm);
  const double i_peak = std::abs(i0);
  // theta = omega t0 + phi with i_a = I cos(theta): the PLL locks there (pll.hpp).
  const double theta0 = std::arg(i0);
  // At kB_ref: the boost control, initialised after this, starts its order there too.
  const double beta = beta0_;
  for (int p = 0; p < 3; ++p) {
    const double th = theta0 + phase_shift(p);
    const auto st = circuit_.periodic_state(beta, i_peak, th);
    const double i_line = i_peak * std::cos(th), di_line = -w * i_peak * std::sin(th);
    valve_[p].set_mode(!st.conducting ? ThyristorPair::Mode::Blocked
                       : st.i_l > 0   ? ThyristorPair::Mode::Forward
                                      : ThyristorPair::Mode::Reverse);
    // The last gate pulse: this crossing's if its interval has begun, else the previous one.
    const long k = std::lround(th / M_PI);
    last_fired_[p] = th - k * M_PI >= -beta ? k : k - 1;
    t_vzero_[p] = t0 - (th - std::floor(th / M_PI) * M_PI) / w;  // theta_p = k pi: v_C = 0
    held_[p] = false;
    y[var_[IL + p]] = st.i_l;
    yp[var_[IL + p]] = valve_[p].conducting() ? st.v_c / circuit_.l_h : 0.0;
    double vc = v_pk_kv_ * (y[var_[VF + p]] - y[var_[VT + p]]);
    double dvc = v_pk_kv_ * (yp[var_[VF + p]] - yp[var_[VT + p]]);
    if (start_periodic_capacitor_) {
      vc = st.v_c;
      dvc = (i_line - st.i_l) / circuit_.c_f;
      y[var_[VT + p]] = y[var_[VF + p]] - vc / v_pk_kv_;
      yp[var_[VT + p]] = yp[var_[VF + p]] - dvc / v_pk_kv_;
    }
    y[var_[VC + p]] = vc;
    yp[var_[VC + p]] = dvc;
    y[var_[I + p]] = circuit_.c_f * dvc + st.i_l;
    yp[var_[I + p]] = di_line;
  }
  // The PLL, initialised next from these currents, locks at the same angle theta0.
}

void TcscEmtBranch::roots(double t, const double* y, const double*, double* g) const {
  const double beta = beta_at(y);
  for (int p = 0; p < 3; ++p) {
    g[p] = std::sin(theta(t, y, p) + beta);
    g[3 + p] = valve_[p].conducting() ? y[var_[IL + p]] : 1.0;
    g[6 + p] = y[var_[VC + p]];
  }
}

bool TcscEmtBranch::gate_pulse(int p, double t, long k, const double* y) {
  if (alpha_guard_ > 0 && t < guard_release(p) && !engine::same_instant(t, guard_release(p))) {
    held_[p] = true;
    return false;
  }
  held_[p] = false;
  if (!valve_[p].fire(y[var_[VC + p]])) return false;
  last_fired_[p] = k;
  return true;
}

double TcscEmtBranch::next_event_time(double t) const {
  double next = engine::kNever;
  for (int p = 0; p < 3; ++p)
    if (held_[p] && guard_release(p) > t) next = std::min(next, guard_release(p));
  return next;
}

bool TcscEmtBranch::on_time_event(double t, double* y, double* yp) {
  bool fired = false;
  const double beta = beta_at(y);
  for (int p = 0; p < 3; ++p) {
    if (!held_[p] || !engine::same_instant(t, guard_release(p))) continue;
    held_[p] = false;
    if (valve_[p].conducting() || beta < kMinBeta) continue;
    if (gate_pulse(p, t, crossing(theta(t, y, p), beta), y)) {
      yp[var_[IL + p]] = y[var_[VC + p]] / circuit_.l_h;
      fired = true;
    }
  }
  return fired;
}

bool TcscEmtBranch::on_root(int i, int direction, double t, double* y, double* yp) {
  if (i < 3) {
    const double beta = beta_at(y);
    if (beta < kMinBeta || valve_[i].conducting()) return false;
    if (!gate_pulse(i, t, std::lround((theta(t, y, i) + beta) / M_PI), y)) return false;
    yp[var_[IL + i]] = y[var_[VC + i]] / circuit_.l_h;
    return true;
  }
  if (i >= 6) {  // the capacitor voltage's zero: what the guard counts from
    t_vzero_[i - 6] = t;
    return false;
  }
  const int p = i - 3;
  if (!valve_[p].current_zero(direction)) return false;
  y[var_[IL + p]] = 0.0;
  yp[var_[IL + p]] = 0.0;
  return true;
}

bool TcscEmtBranch::settle_modes(double t, const double* y, const double*) {
  // A gate pulse the order jumped over: theta_p is past k pi - beta but before the voltage zero
  // k pi, and crossing k has not been fired. A voltage zero within the instant tolerance of t
  // is reached: an event can be a few ps short of a crossing it gathered (engine/instant.hpp),
  // e.g. the DFT bank's theta = k pi that a blocked order (beta = 0) shares with the firing
  // function, where the new order must not fire the half cycle just ended.
  const double beta = beta_at(y);
  if (beta < kMinBeta) return false;
  const double th_tol = circuit_.omega() * engine::instant_tolerance(t);
  bool changed = false;
  for (int p = 0; p < 3; ++p) {
    if (valve_[p].conducting()) continue;
    const double th = theta(t, y, p);
    const long k = crossing(th, beta);
    if (k == last_fired_[p] || th >= k * M_PI - th_tol || held_[p]) continue;
    changed = gate_pulse(p, t, k, y) || changed;
  }
  return changed;
}

void TcscEmtBranch::signal_names(std::vector<std::string>& names) const {
  const std::string n = name() + ".";
  for (int p = 0; p < 3; ++p) names.push_back(n + "vc" + kPhase[p] + "_kv");
  for (int p = 0; p < 3; ++p) names.push_back(n + "i" + kPhase[p] + "_ka");
  for (int p = 0; p < 3; ++p) names.push_back(n + "il" + kPhase[p] + "_ka");
  for (int p = 0; p < 3; ++p) names.push_back(n + "valve" + kPhase[p]);
  names.push_back(n + "p_mw");
  names.push_back(n + "p_to_mw");
}

void TcscEmtBranch::signals(double, const double* y, const double*, double* out) const {
  // Instantaneous three-phase power, (2/3) S sum v i in the network's pu (grid/emt_linear.hpp).
  double pf = 0, pt = 0;
  for (int p = 0; p < 3; ++p) {
    out[p] = y[var_[VC + p]];
    out[3 + p] = y[var_[I + p]];
    out[6 + p] = y[var_[IL + p]];
    const double i_pu = y[var_[I + p]] / i_pk_ka_;
    pf += y[var_[VF + p]] * i_pu;
    pt -= y[var_[VT + p]] * i_pu;
  }
  for (int p = 0; p < 3; ++p)
    out[9 + p] = valve_[p].mode() == ThyristorPair::Mode::Forward   ? 1.0
                 : valve_[p].mode() == ThyristorPair::Mode::Reverse ? -1.0
                                                                    : 0.0;
  out[12] = 2.0 / 3.0 * s_base_ * pf;
  out[13] = 2.0 / 3.0 * s_base_ * pt;
}

EmtTcscParts add_emt_tcsc(engine::System& sys, const TcscSpec& spec, double v_kv, double s_base_mva,
                          double f_hz, const std::string& dkb_var, const EmtTcscOptions& options) {
  const TcscCircuit c = spec.circuit(f_hz);
  c.validate();
  initial_firing_angle(spec, c);  // the phasor model's checks of the control data
  EmtTcscParts parts;
  const std::string pll_id = spec.id;
  const std::string phase_var = "pll." + pll_id + ".phi";
  const std::string alpha_var = "tcsc." + spec.id + ".alpha";
  parts.branch = &sys.emplace<TcscEmtBranch>(
      spec.id, c, spec.from, spec.to, TcscEmtBranch::Bases{v_kv, s_base_mva}, spec.kb_ref,
      phase_var, alpha_var, options.start_periodic_capacitor,
      options.alpha_guard ? spec.control.alpha_min_deg * M_PI / 180 : 0.0);
  std::vector<std::string> currents;
  for (int p = 0; p < 3; ++p) currents.push_back(parts.branch->line_current_var(p));
  parts.pll = &sys.emplace<SrfPll>(pll_id, options.pll, c.omega(), currents);
  parts.boost = &sys.emplace<TcscEmtBoost>(spec.id, c, spec.control, spec.kb_ref,
                                           parts.branch->capacitor_voltage_var(0), currents[0],
                                           phase_var, dkb_var);
  return parts;
}

std::string make_emt_start_consistent(engine::System& sys, double t0, std::vector<double>& y,
                                      std::vector<double>& yp) {
  // Newton on z = (y' of the differential variables, y of the algebraic ones) with the system's
  // exact Jacobian: the column of a differential variable is dF/dy', of an algebraic one dF/dy.
  // Not IDACalcIC: it weighs a correction of y' by its pseudo-step h (1e-6 s here) and returns
  // at once when that is small, leaving node and PLL derivatives 1e-3 ... 1e-4 off.
  const int n = sys.size(), nnz = sys.nnz();
  const std::vector<double> id = sys.id_vector();
  std::vector<double> jy(nnz), jyp(nnz), f(n);
  using Sparse = Eigen::SparseMatrix<double>;
  // Converged at 1e-12, or where the iteration stops gaining below 1e-9: the rounding floor of
  // rows that carry kV and kA (the 12-bus start with line snubbers stalls at 1.1e-12).
  double last = std::numeric_limits<double>::infinity();
  for (int it = 0; it < 20; ++it) {
    std::fill(f.begin(), f.end(), 0.0);
    sys.residual(t0, y.data(), yp.data(), f.data());
    double worst = 0;
    for (double v : f) worst = std::max(worst, std::fabs(v));
    if (worst < 1e-12 || (worst < 1e-9 && worst > 0.5 * last)) return {};
    last = worst;
    std::fill(jy.begin(), jy.end(), 0.0);
    std::fill(jyp.begin(), jyp.end(), 0.0);
    sys.jacobian(t0, y.data(), yp.data(), 1.0, 0.0, jy.data());
    sys.jacobian(t0, y.data(), yp.data(), 0.0, 1.0, jyp.data());
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(nnz);
    for (int c = 0; c < n; ++c)
      for (int k = sys.col_ptr()[c]; k < sys.col_ptr()[c + 1]; ++k)
        entries.emplace_back(sys.row_idx()[k], c, id[c] > 0.5 ? jyp[k] : jy[k]);
    Sparse m(n, n);
    m.setFromTriplets(entries.begin(), entries.end());
    Eigen::SparseLU<Sparse> lu;
    lu.compute(m);
    if (lu.info() != Eigen::Success)
      return "the start's Jacobian in (y' differential, y algebraic) is singular";
    const Eigen::VectorXd dz = lu.solve(-Eigen::Map<const Eigen::VectorXd>(f.data(), n));
    for (int c = 0; c < n; ++c) (id[c] > 0.5 ? yp[c] : y[c]) += dz[c];
  }
  return fmt::format("the start's Newton iteration did not converge in 20 steps (max |F| = {:.3e})",
                     last);
}

}  // namespace tcsim::tcsc
