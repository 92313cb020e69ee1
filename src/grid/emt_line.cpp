#include "grid/emt_line.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <limits>
#include <stdexcept>

#include "engine/instant.hpp"

namespace tcsim::grid {

EmtLine::EmtLine(std::string id, std::string from, std::string to, const EmtLineData& d,
                 double omega_b, double s_base_mva, double v_kv)
    : EmtLinear(std::move(id)),
      from_(std::move(from)),
      to_(std::move(to)),
      data_(d),
      omega_(omega_b),
      s_base_(s_base_mva),
      i_base_ka_(peak_current_ka(s_base_mva, v_kv)) {
  if (d.sections < 1)
    throw std::invalid_argument(fmt::format("line '{}': sections must be >= 1", this->id()));
  if (!(d.z1.imag() > 0) || !(d.z0.imag() > 0) || d.z1.real() < 0 || d.z0.real() < 0)
    throw std::invalid_argument(
        fmt::format("line '{}': the EMT line needs a positive series inductance and a non-negative "
                    "resistance in both "
                    "sequences (x1 = {}, x0 = {})",
                    this->id(), d.z1.imag(), d.z0.imag()));
  if (d.sections > 1 && !(d.b1 > 0 && d.b0 > 0))
    throw std::invalid_argument(
        fmt::format("line '{}': {} sections need charging in both sequences for their internal "
                    "nodes (b1 = {}, b0 = {})",
                    this->id(), d.sections, d.b1, d.b0));
}

void EmtLine::declare(engine::Layout& l) {
  const int n = data_.sections;
  i_.clear();
  node_.assign(n + 1, Phases{});
  for (int k = 0; k < n; ++k)
    i_.push_back(declare_phases(l, k == 0 ? std::string("i") : fmt::format("s{}.i", k + 1),
                                engine::VarType::Differential));
  for (int k = 1; k < n; ++k)
    node_[k] = declare_phases(l, fmt::format("n{}.v", k), engine::VarType::Differential);
  // The snubber's capacitor voltage u reaches the network only through R_s = k_s X / n, k_s
  // times more weakly than the section's drop drives its series current through X / n: its
  // absolute tolerance is k_s times the nodes' (at theirs it took 5 % more steps).
  snub_.clear();
  if (data_.has_snubber())
    for (int k = 0; k < n; ++k)
      snub_.push_back(declare_phases(l, k == 0 ? std::string("u") : fmt::format("s{}.u", k + 1),
                                     engine::VarType::Differential, data_.snubber_r_over_x));
}

void EmtLine::connect(const engine::Layout& l) {
  const int n = data_.sections;
  node_[0] = require_bus(l, from_);
  node_[n] = require_bus(l, to_);
  const Mat3 r = phase_matrix(data_.z1.real(), data_.z0.real()) / n;
  const Mat3 ind = phase_matrix(data_.z1.imag(), data_.z0.imag()) / (n * omega_);
  const Mat3 cap = phase_matrix(data_.b1, data_.b0) / (n * omega_);
  const Mat3 zero = Mat3::Zero(), one = Mat3::Identity();
  c_half_ = cap / 2;
  terms_.clear();
  for (int k = 0; k < n; ++k) {
    // Series branch k between nodes k and k+1.
    add3(i_[k], i_[k], r, ind);
    add3(i_[k], node_[k], -one, zero);
    add3(i_[k], node_[k + 1], one, zero);
    // Its current leaves node k and enters node k+1.
    add3(node_[k], i_[k], one, zero);
    add3(node_[k + 1], i_[k], -one, zero);
  }
  // Every section's resistors first, then the snubbers; each term's index is kept for the breaker.
  damping_terms_.assign(n, {});
  auto across_sections = [&](auto add_phase) {
    for (int k = 0; k < n; ++k)
      for (int p = 0; p < 3; ++p) {
        const std::size_t first = terms_.size();
        add_phase(k, p, node_[k][p], node_[k + 1][p]);
        for (std::size_t j = first; j < terms_.size(); ++j)
          damping_terms_[k][p].push_back(static_cast<int>(j));
      }
  };
  if (const double g = data_.damping_g(); g > 0)
    across_sections([&](int, int, int a, int b) {
      add(a, a, g), add(a, b, -g), add(b, a, -g), add(b, b, g);
    });
  if (data_.has_snubber()) {
    const double gs = data_.snubber_g(), tau = snubber_tau();
    across_sections([&](int k, int p, int a, int b) {
      const int u = snub_[k][p];
      add(a, a, gs), add(a, b, -gs), add(a, u, -gs);
      add(b, a, -gs), add(b, b, gs), add(b, u, gs);
      add(u, a, -1.0), add(u, b, 1.0), add(u, u, 1.0, tau);
    });
  }
  if (data_.b1 > 0 || data_.b0 > 0)
    for (int k = 0; k <= n; ++k) add3(node_[k], node_[k], zero, (k == 0 || k == n) ? c_half_ : cap);
  closed_terms_ = terms_;
}

void EmtLine::add_switching(double t, bool closed, bool from_end, bool to_end) {
  if (!closed && data_.series_cap_x_pu > 0)
    throw std::invalid_argument(
        fmt::format("line '{}': a series-compensated line cannot trip in EMT yet", id()));
  switching_.add(t, {closed, {from_end, to_end}});
}

bool EmtLine::on_time_event(double t, double*, double*) {
  bool changed = false;
  switching_.apply_at(t, [&](const Command& c) {
    for (int e = 0; e < 2; ++e) {
      if (!c.ends[e]) continue;
      if (c.closed) {
        opening_[e] = false;
        for (int p = 0; p < 3; ++p) {
          open_[e][p] = false;
          opened_at_[e][p] = std::numeric_limits<double>::quiet_NaN();
        }
      } else {
        opening_[e] = true;  // the root functions change: the simulator restarts IDA
        if (data_.sections == 1)  // a current the other end's breaker already holds at zero
          for (int p = 0; p < 3; ++p)
            if (open_[1 - e][p]) open_[e][p] = true, opened_at_[e][p] = t;
      }
      changed = true;
    }
    if (c.closed)
      for (int e = 0; e < 2; ++e)
        for (int p = 0; p < 3; ++p) apply_row(e, p);
  });
  return changed;
}

void EmtLine::roots(double, const double* y, const double*, double* g) const {
  for (int e = 0; e < 2; ++e)
    for (int p = 0; p < 3; ++p)
      g[3 * e + p] = opening_[e] && !open_[e][p] ? y[i_[end_section(e)][p]] : 1.0;
}

bool EmtLine::on_root(int i, int, double t, double* y, double* yp) {
  const int e = i / 3, p = i % 3;
  if (!opening_[e] || open_[e][p]) return false;
  open_phase(e, p, t, y, yp);
  if (data_.sections == 1 && opening_[1 - e] && !open_[1 - e][p]) open_phase(1 - e, p, t, y, yp);
  return true;
}

void EmtLine::apply_row(int end, int p) {
  const bool open = section_open(end, p);
  const int row = i_[end_section(end)][p];
  for (std::size_t k = 0; k < terms_.size(); ++k) {
    if (terms_[k].row != row) continue;
    terms_[k] = closed_terms_[k];
    if (open && terms_[k].col != row) terms_[k].g = terms_[k].c = 0.0;
  }
  // Open, the damping resistor and the snubber carry no current and the snubber keeps its
  // charge: only tau u' is left of its row.
  for (int k : damping_terms_[end_section(end)][p]) terms_[k].g = open ? 0.0 : closed_terms_[k].g;
}

void EmtLine::open_phase(int end, int p, double t, double* y, double* yp) {
  open_[end][p] = true;
  opened_at_[end][p] = t;
  apply_row(end, p);
  const int row = i_[end_section(end)][p];
  y[row] = 0.0;
  yp[row] = 0.0;
}

Eigen::Matrix2cd EmtLine::abcd(const EmtLineData& d) {
  using cplx = std::complex<double>;
  const int n = d.sections;
  const cplx y{0.0, d.b1 / n};
  Eigen::Matrix2cd m = Eigen::Matrix2cd::Identity(), sec;
  for (int k = 0; k < n; ++k) {
    cplx z = d.z1 / static_cast<double>(n);
    if (k == n / 2) z += cplx{0.0, -d.series_cap_x_pu};
    if (d.damping_g() > 0 || d.has_snubber()) z = 1.0 / (1.0 / z + d.damping_y());
    sec << 1.0 + z * y / 2.0, z, y * (1.0 + z * y / 4.0), 1.0 + z * y / 2.0;
    m = m * sec;
  }
  return m;
}

void EmtLine::initialise(double t0, double* y, double* yp) {
  opening_ = {false, false};
  for (auto& e : open_) e.fill(false);
  for (auto& e : opened_at_) e.fill(std::numeric_limits<double>::quiet_NaN());
  terms_ = closed_terms_;
  // Positive-sequence phasor solution of the chain with its end voltages given.
  using cplx = std::complex<double>;
  const int n = data_.sections;
  std::vector<cplx> z(n, data_.z1 / static_cast<double>(n)), v(n + 1);
  z[cap_section()] += cplx{0.0, -data_.series_cap_x_pu};
  // The nodes see each section's series branch in parallel with its damping resistor and
  // snubber.
  std::vector<cplx> zn(n);
  for (int k = 0; k < n; ++k) zn[k] = 1.0 / (1.0 / z[k] + data_.damping_y());
  const cplx ysh{0.0, data_.b1 / n};
  v[0] = v_from0_;
  v[n] = v_to0_;
  if (n > 1) {
    Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(n - 1, n - 1);
    Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(n - 1);
    for (int j = 1; j < n; ++j) {
      a(j - 1, j - 1) = 1.0 / zn[j - 1] + 1.0 / zn[j] + ysh;
      if (j > 1)
        a(j - 1, j - 2) = -1.0 / zn[j - 1];
      else
        rhs(0) += v[0] / zn[0];
      if (j < n - 1)
        a(j - 1, j) = -1.0 / zn[j];
      else
        rhs(j - 1) += v[n] / zn[n - 1];
    }
    const Eigen::VectorXcd x = a.partialPivLu().solve(rhs);
    for (int j = 1; j < n; ++j) v[j] = x(j - 1);
  }
  for (int k = 0; k < n; ++k) {
    const cplx ik = (v[k] - v[k + 1]) / z[k];
    for (int p = 0; p < 3; ++p) {
      y[i_[k][p]] = instantaneous(ik, omega_, t0, p);
      yp[i_[k][p]] = instantaneous_dot(ik, omega_, t0, p);
    }
  }
  for (int k = 1; k < n; ++k)
    for (int p = 0; p < 3; ++p) {
      y[node_[k][p]] = instantaneous(v[k], omega_, t0, p);
      yp[node_[k][p]] = instantaneous_dot(v[k], omega_, t0, p);
    }
  // The snubber's capacitor voltage: the section's drop through the lag 1 / (1 + j omega0 tau).
  for (int k = 0; k < static_cast<int>(snub_.size()); ++k) {
    const cplx u = (v[k] - v[k + 1]) / cplx{1.0, omega_ * snubber_tau()};
    for (int p = 0; p < 3; ++p) {
      y[snub_[k][p]] = instantaneous(u, omega_, t0, p);
      yp[snub_[k][p]] = instantaneous_dot(u, omega_, t0, p);
    }
  }
}

double EmtLine::end_current(int p, bool to_end, const double* y, const double* yp) const {
  const int n = data_.sections;
  const Phases& v = node_[to_end ? n : 0];
  double i = to_end ? -y[i_[n - 1][p]] : y[i_[0][p]];
  for (int j = 0; j < 3; ++j) i += c_half_(p, j) * yp[v[j]];
  // The damping resistor's current (zero while its section's breaker is open).
  // The damping resistor's and the snubber's, (v_end - v_inner - u) / R_s with u signed from
  // node k to k+1; none while the end's section is open.
  if (section_open(to_end ? 1 : 0, p)) return i;
  const Phases& inner = node_[to_end ? n - 1 : 1];
  const double dv = y[v[p]] - y[inner[p]];
  if (data_.damping_g() > 0) i += data_.damping_g() * dv;
  if (data_.has_snubber()) {
    const double u = y[snub_[to_end ? n - 1 : 0][p]];
    i += data_.snubber_g() * (dv + (to_end ? u : -u));
  }
  return i;
}

void EmtLine::signal_names(std::vector<std::string>& names) const {
  for (int p = 0; p < 3; ++p) names.push_back(name() + ".i" + kPhaseNames[p] + "_ka");
  for (int p = 0; p < 3; ++p) names.push_back(name() + ".i" + kPhaseNames[p] + "_to_ka");
  names.push_back(name() + ".p_mw");
  names.push_back(name() + ".p_to_mw");
}

void EmtLine::picked_signals(double, const double* y, const double* yp, const char* picked, double* out) const {
  const auto want = [picked](int k) { return engine::signal_picked(picked, k); };
  const int n = data_.sections;
  // Each end's currents only when one of them or the end's power is asked for.
  for (const bool to_end : {false, true}) {
    const int o = to_end ? 3 : 0, power = to_end ? 7 : 6;
    if (!(want(o) || want(o + 1) || want(o + 2) || want(power))) continue;
    double pw = 0;
    for (int p = 0; p < 3; ++p) {
      const double i = end_current(p, to_end, y, yp);
      out[o + p] = i * i_base_ka_;
      pw += y[node_[to_end ? n : 0][p]] * i;
    }
    // Instantaneous three-phase power entering at the end: (2/3) S_base sum v i (emt_linear.hpp).
    out[power] = 2.0 / 3.0 * s_base_ * pw;
  }
}

}  // namespace tcsim::grid
