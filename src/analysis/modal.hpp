// Small-signal analysis of the DAE F(t, y, y') = 0 at an equilibrium (y' = 0): linearise with the
// engine's exact Jacobians, eliminate the algebraic variables, eigen-decompose the state matrix and
// rank the states of each mode by participation (Kundur, Power System Stability and Control,
// §12.2). The phasor formulation is the one analysed (docs/design.md §3).
//
// Linearisation: split y into differential x and algebraic z (the engine's VarType). Every
// variable owns the residual row of the same index, so
//     Fyp_xx dx' + Fy_xx dx + Fy_xz dz = 0       (rows of x)
//                  Fy_zx dx + Fy_zz dz = 0       (rows of z: no y' terms allowed)
// and dz = -Fy_zz^-1 Fy_zx dx gives  E dx' = -(Fy_xx - Fy_xz Fy_zz^-1 Fy_zx) dx,  E = Fyp_xx,
//     A = -E^-1 (Fy_xx - Fy_xz Fy_zz^-1 Fy_zx).
// Fy_zz (the network) is factorised sparse (Eigen SparseLU); the rest is dense (nx is small).
#pragma once

#include <complex>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "engine/system.hpp"

namespace tcsim::analysis {

struct LinearisationOptions {
  // Linearising away from an equilibrium gives meaningless modes: max |F(t, y, 0)| above this
  // throws, naming the worst equations. Infinity disables the check.
  double equilibrium_tol = 1e-6;
  // |dF_z/dy'| entries above this in an algebraic row are an error (the row is not algebraic).
  double derivative_tol = 0.0;
};

struct Linearisation {
  Eigen::MatrixXd A;                   // state matrix, dx' = A dx
  std::vector<std::string> states;     // names of the differential variables, in system order
  std::vector<int> state_index;        // their indices in y
  std::vector<std::string> algebraic;  // names of the eliminated algebraic variables
  std::vector<int> algebraic_index;
  double residual_max = 0;  // max |F(t, y, 0)| at the linearisation point
};

// Linearises `sys` (finalised) at (t, y, y' = 0). Throws std::runtime_error on: a non-equilibrium
// point, y' terms in algebraic rows (or derivatives of algebraic variables anywhere), a singular
// Fy_zz or E, each message naming the variables involved.
Linearisation linearise(const engine::System& sys, double t, const std::vector<double>& y,
                        const LinearisationOptions& opt = {});

struct Participation {
  int state;     // index into ModalResult::states
  double value;  // normalised participation factor, in [0, 1]
};

struct Mode {
  std::complex<double> lambda;
  double real = 0, imag = 0;  // 1/s, rad/s
  double freq_hz = 0;         // |imag| / 2π
  double damping_pct = 0;     // -100 real / |λ| (NaN for λ = 0 exactly)
  bool near_zero = false;     // |λ| < ModalOptions::zero_tol, e.g. the rotor-angle reference mode
  std::vector<Participation> dominant;  // largest participations first
};

struct ModalOptions {
  int n_dominant = 3;             // states listed per mode
  double min_participation = 0.01;  // ... if at least this (the largest is always listed)
  // |λ| below this (rad/s) flags a mode as near-zero: a system without an infinite bus has a
  // rotor-angle reference mode at 0 (and, with no damping/governor, a speed one too), which
  // round-off moves off zero by about sqrt(eps ||A||) when the two form a Jordan block.
  double zero_tol = 1e-4;
  double oscillatory_tol = 1e-6;  // |imag| above this (rad/s) counts as oscillatory
};

struct ModalResult {
  std::vector<std::string> states;
  // Sorted by frequency, then real part descending, then imag descending (λ before conj(λ)).
  std::vector<Mode> modes;
  // Columns = modes in the order above: right eigenvectors φ (columns) and left eigenvectors ψ
  // (rows of Φ^-1, so ψ_i φ_i = 1), and P(k, i) = |φ_ki ψ_ik| / Σ_k |φ_ki ψ_ik|.
  Eigen::MatrixXcd right;
  Eigen::MatrixXcd left;  // row i = ψ_i
  Eigen::MatrixXd participation;
  // Reciprocal condition estimate of Φ: near 0 means nearly defective A (e.g. a Jordan block at
  // the reference mode), and participations of the modes involved are unreliable.
  double eigvec_rcond = 0;

  int num_oscillatory(double tol = 1e-6) const;
  int num_near_zero() const;
  int num_unstable(double tol = 1e-9) const;  // real > tol, near-zero modes excluded
};

ModalResult modal_analysis(const Eigen::MatrixXd& A, std::vector<std::string> states,
                           const ModalOptions& opt = {});
inline ModalResult modal_analysis(const Linearisation& lin, const ModalOptions& opt = {}) {
  return modal_analysis(lin.A, lin.states, opt);
}

// "name1:p1;name2:p2;..." as in modes.csv.
std::string dominant_string(const ModalResult& r, const Mode& m);

// modes.csv: index,real,imag,freq_hz,damping_pct,dominant,near_zero (index from 1);
// states.csv: index,name. Both written atomically (io::write_file_atomic).
void write_modes_csv(const ModalResult& r, const std::string& path);
void write_states_csv(const ModalResult& r, const std::string& path);
// Both into `dir` (which must exist).
void write_modal_results(const ModalResult& r, const std::string& dir);

struct SummaryOptions {
  double max_freq_hz = std::numeric_limits<double>::infinity();  // omit faster oscillatory modes
  int max_rows = 50;
};
// Human-readable mode table for stdout: counts, oscillatory modes (imag > 0, one per pair)
// sorted by frequency with damping and dominant states, then near-zero and unstable real modes.
std::string mode_summary(const ModalResult& r, const SummaryOptions& opt = {});

}  // namespace tcsim::analysis
