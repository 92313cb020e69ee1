// Common ground of the three-phase EMT network devices (docs/design.md §3, "EMT network").
//
// Conventions:
//  - Node variables bus.<id>.va, .vb, .vc: instantaneous phase-to-ground voltage in pu of the
//    rated peak phase voltage sqrt(2/3) V_kv; their rows are the node's KCL, the sum of the
//    currents leaving the node into the devices = 0 (as the phasor bus rows).
//  - Currents in pu of the rated peak phase current sqrt(2) S_base / (sqrt(3) V_kv); with these
//    bases the impedance base is V_kv^2 / S_base, the phasor network's, and the instantaneous
//    three-phase power is p = (2/3) S_base (va ia + vb ib + vc ic).
//  - Time in seconds: an inductance X_pu is (X_pu / omega_b) di/dt, a capacitance B_pu is
//    (B_pu / omega_b) dv/dt.
//  - Phasors: V = |V| e^{j theta} (peak = rms pu value) is v_a(t) = |V| cos(omega_b t + theta),
//    v_b and v_c at -120 and +120 degrees (positive sequence a-b-c).
//
// Every device here is linear with constant coefficients in each of its modes, so, like
// control::SignalSum, it writes its equations as a list of terms
//   F[row] += g y[col] + c y'[col]
// (plus a known function of t for a source), and its Jacobian a g + b c, exactly, with no AD.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include "engine/component.hpp"

namespace tcsim::grid {

using Mat3 = Eigen::Matrix3d;
using Phases = std::array<int, 3>;  // global indices of the a, b, c variables of one quantity

inline constexpr const char* kPhaseNames[3] = {"a", "b", "c"};

// Angle of phase p (0 a, 1 b, 2 c) in the positive sequence: 0, -120, +120 degrees.
inline double phase_shift(int p) {
  return -2.0 * std::numbers::pi / 3.0 * p;
}

// Instantaneous value at t of phase p of a balanced positive-sequence set with phasor x, and its
// time derivative.
inline double instantaneous(std::complex<double> x, double omega, double t, int p) {
  return std::abs(x) * std::cos(omega * t + std::arg(x) + phase_shift(p));
}
inline double instantaneous_dot(std::complex<double> x, double omega, double t, int p) {
  return -omega * std::abs(x) * std::sin(omega * t + std::arg(x) + phase_shift(p));
}

// Phase-domain matrix of a balanced (transposed) element from its sequence values:
// self (z0 + 2 z1) / 3, mutual (z0 - z1) / 3.
inline Mat3 phase_matrix(double positive, double zero) {
  const double s = (zero + 2.0 * positive) / 3.0, m = (zero - positive) / 3.0;
  Mat3 a;
  a << s, m, m, m, s, m, m, m, s;
  return a;
}

// Names of the node variables of bus `id`: the contract between the EMT nodes and devices.
inline std::string emt_bus_var(const std::string& id, int p) {
  return "bus." + id + ".v" + kPhaseNames[p];
}

// Rated peak phase current of a bus, kA, for pu -> kA.
inline double peak_current_ka(double s_base_mva, double v_kv) {
  return std::sqrt(2.0) * s_base_mva / (std::sqrt(3.0) * v_kv);
}

class EmtLinear : public engine::Component {
 public:
  using Component::Component;

  void pattern(std::vector<std::pair<int, int>>& entries) const override;
  void residual(double t, const double* y, const double* yp, double* F) const override;
  void jacobian(double t, const double* y, const double* yp, double a, double b,
                double* values) const override;
  bool jacobian_by_column(double t, const double* y, const double* yp, const double* a,
                          const double* b, double* values) const override;

 protected:
  struct Term {
    int row, col;
    double g, c;  // F[row] += g y[col] + c y'[col]
  };
  std::vector<Term> terms_;

  // A known function of t added to the rows (an ideal source); none by default.
  virtual void forcing(double /*t*/, double* /*F*/) const {}

  void add(int row, int col, double g, double c = 0.0) { terms_.push_back({row, col, g, c}); }
  // F[rows] += G y[cols] + C y'[cols]. Entries zero in both G and C are left out (half of a
  // line's terms: the identities' off-diagonals), unless keep_zeros: a device whose modes fill
  // them later (EmtFault) keeps all nine, at fixed positions.
  void add3(const Phases& rows, const Phases& cols, const Mat3& g, const Mat3& c,
            bool keep_zeros = false);
  // Own variables <name()>.<quantity>a, b, c.
  Phases declare_phases(engine::Layout& l, const std::string& quantity, engine::VarType type,
                        double abstol_scale = 1.0);
  Phases require_bus(const engine::Layout& l, const std::string& bus_id) const;
};

}  // namespace tcsim::grid
