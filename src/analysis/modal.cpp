#include "analysis/modal.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <stdexcept>

#include "io/timeseries.hpp"

namespace tcsim::analysis {

namespace {

using SpMat = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using Triplets = std::vector<Eigen::Triplet<double, int>>;

// Names of up to `max` entries of v with the largest magnitudes (relative to the largest > 1e-3).
std::string largest_entries(const Eigen::VectorXd& v, const std::vector<std::string>& names,
                            int max = 6) {
  std::vector<int> idx(v.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](int a, int b) { return std::fabs(v[a]) > std::fabs(v[b]); });
  const double vmax = idx.empty() ? 0.0 : std::fabs(v[idx[0]]);
  std::string s;
  for (int k = 0; k < std::min<int>(max, static_cast<int>(idx.size())); ++k) {
    if (std::fabs(v[idx[k]]) < 1e-3 * vmax) break;
    s += fmt::format("{}{}", k ? ", " : "", names[idx[k]]);
  }
  return s;
}

// Explains why the square matrix M (rows = equations of `row_names`, columns = `col_names`) is
// singular: structurally empty rows/columns first, else the null directions of a dense rank
// revealing LU (for the sizes where that is affordable).
std::string explain_singular(const Eigen::MatrixXd& M, const std::vector<std::string>& row_names,
                             const std::vector<std::string>& col_names) {
  std::string s;
  for (int i = 0; i < M.rows(); ++i)
    if (M.row(i).cwiseAbs().maxCoeff() == 0.0) s += fmt::format("\n  equation of {} depends on none of them", row_names[i]);
  for (int j = 0; j < M.cols(); ++j)
    if (M.col(j).cwiseAbs().maxCoeff() == 0.0) s += fmt::format("\n  {} appears in none of their equations", col_names[j]);
  if (!s.empty()) return s;
  Eigen::FullPivLU<Eigen::MatrixXd> lu(M);
  lu.setThreshold(1e-10);
  s += fmt::format("\n  numerical rank {} of {}", lu.rank(), M.rows());
  const Eigen::MatrixXd ker = lu.kernel();
  for (int c = 0; c < std::min<int>(3, static_cast<int>(ker.cols())); ++c)
    if (ker.col(c).norm() > 0) s += fmt::format("\n  free combination of: {}", largest_entries(ker.col(c), col_names));
  Eigen::FullPivLU<Eigen::MatrixXd> lut(M.transpose());
  lut.setThreshold(1e-10);
  const Eigen::MatrixXd lker = lut.kernel();
  for (int c = 0; c < std::min<int>(3, static_cast<int>(lker.cols())); ++c)
    if (lker.col(c).norm() > 0)
      s += fmt::format("\n  dependent equations (rows of): {}", largest_entries(lker.col(c), row_names));
  return s;
}

}  // namespace

Linearisation linearise(const engine::System& sys, double t, const std::vector<double>& y,
                        const LinearisationOptions& opt) {
  const int n = sys.size();
  if (static_cast<int>(y.size()) != n)
    throw std::invalid_argument(fmt::format("linearise: y has {} entries, the system {}", y.size(), n));
  const auto& vars = sys.variables();
  const std::vector<double> yp(n, 0.0);

  Linearisation lin;
  {
    const auto rep = sys.residual_report(t, y.data(), yp.data(), 5);
    lin.residual_max = rep.max_abs;
    if (!(rep.max_abs <= opt.equilibrium_tol))
      throw std::runtime_error(fmt::format(
          "linearise: (t = {}, y, y' = 0) is not an equilibrium: max |F| = {:.3e} > {:.1e}; worst:\n{}", t,
          rep.max_abs, opt.equilibrium_tol, rep.str(5)));
  }

  // Partition: local index within x or z for every variable.
  std::vector<int> local(n);
  std::vector<bool> is_x(n);
  for (int i = 0; i < n; ++i) {
    is_x[i] = vars[i].type == engine::VarType::Differential;
    auto& idx = is_x[i] ? lin.state_index : lin.algebraic_index;
    local[i] = static_cast<int>(idx.size());
    idx.push_back(i);
    (is_x[i] ? lin.states : lin.algebraic).push_back(vars[i].name);
  }
  const int nx = static_cast<int>(lin.state_index.size());
  const int nz = static_cast<int>(lin.algebraic_index.size());

  std::vector<double> jy(sys.nnz()), jyp(sys.nnz());
  sys.jacobian(t, y.data(), yp.data(), 1.0, 0.0, jy.data());
  sys.jacobian(t, y.data(), yp.data(), 0.0, 1.0, jyp.data());

  Eigen::MatrixXd Fxx = Eigen::MatrixXd::Zero(nx, nx), E = Eigen::MatrixXd::Zero(nx, nx);
  Triplets txz, tzx, tzz;
  const auto& cp = sys.col_ptr();
  const auto& ri = sys.row_idx();
  for (int c = 0; c < n; ++c) {
    for (int k = cp[c]; k < cp[c + 1]; ++k) {
      const int r = ri[k];
      const double d = jyp[k];
      if (std::fabs(d) > opt.derivative_tol) {
        if (!is_x[r])
          throw std::runtime_error(fmt::format(
              "linearise: the equation of algebraic variable {} contains the derivative of {} "
              "(dF/dy' = {:.3e}); declare it differential or remove the y' term",
              vars[r].name, vars[c].name, d));
        if (!is_x[c])
          throw std::runtime_error(fmt::format(
              "linearise: the equation of {} contains the derivative of algebraic variable {} "
              "(dF/dy' = {:.3e})",
              vars[r].name, vars[c].name, d));
        E(local[r], local[c]) += d;
      }
      const double v = jy[k];
      if (v == 0.0) continue;
      if (is_x[r] && is_x[c]) Fxx(local[r], local[c]) += v;
      else if (is_x[r]) txz.emplace_back(local[r], local[c], v);
      else if (is_x[c]) tzx.emplace_back(local[r], local[c], v);
      else tzz.emplace_back(local[r], local[c], v);
    }
  }

  // Schur complement S = Fxx - Fxz Fzz^-1 Fzx.
  Eigen::MatrixXd S = Fxx;
  if (nz > 0 && nx > 0) {
    SpMat Fxz(nx, nz), Fzx(nz, nx), Fzz(nz, nz);
    Fxz.setFromTriplets(txz.begin(), txz.end());
    Fzx.setFromTriplets(tzx.begin(), tzx.end());
    Fzz.setFromTriplets(tzz.begin(), tzz.end());
    Fzz.makeCompressed();
    auto singular = [&](const std::string& why) {
      std::string detail;
      if (nz <= 3000) detail = explain_singular(Eigen::MatrixXd(Fzz), lin.algebraic, lin.algebraic);
      return std::runtime_error(fmt::format(
          "linearise: dF/dz of the algebraic equations is singular ({}): the algebraic variables are "
          "not determined by the states{}",
          why, detail));
    };
    Eigen::SparseLU<SpMat, Eigen::COLAMDOrdering<int>> lu;
    lu.analyzePattern(Fzz);
    lu.factorize(Fzz);
    if (lu.info() != Eigen::Success) throw singular(lu.lastErrorMessage());
    const Eigen::MatrixXd rhs = Eigen::MatrixXd(Fzx);
    const Eigen::MatrixXd X = lu.solve(rhs);  // dz = -X dx
    // SparseLU only stops at an exactly zero pivot; a nearly singular Fzz shows up as a solution
    // that does not satisfy its own equations.
    const double scale = 1e-8 * (std::sqrt(Fzz.squaredNorm()) * X.norm() + rhs.norm()) + 1e-300;
    if (!X.allFinite() || (Fzz * X - rhs).norm() > scale) throw singular("ill-conditioned");
    S.noalias() -= Fxz * X;
  }

  if (nx > 0) {
    Eigen::FullPivLU<Eigen::MatrixXd> elu(E);
    if (!elu.isInvertible()) {
      std::string detail;
      for (int i = 0; i < nx; ++i)
        if (E.row(i).cwiseAbs().maxCoeff() == 0.0)
          detail += fmt::format("\n  {} is declared differential but its equation has no y' term", lin.states[i]);
      if (detail.empty()) detail = explain_singular(E, lin.states, lin.states);
      throw std::runtime_error(fmt::format("linearise: the derivative matrix E = dF_x/dx' is singular{}", detail));
    }
    lin.A = -elu.solve(S);
  } else {
    lin.A.resize(0, 0);
  }
  return lin;
}

// ---------------------------------------------------------------- modes

int ModalResult::num_oscillatory(double tol) const {
  return static_cast<int>(std::count_if(modes.begin(), modes.end(), [&](const Mode& m) { return m.imag > tol; }));
}
int ModalResult::num_near_zero() const {
  return static_cast<int>(std::count_if(modes.begin(), modes.end(), [](const Mode& m) { return m.near_zero; }));
}
int ModalResult::num_unstable(double tol) const {
  return static_cast<int>(
      std::count_if(modes.begin(), modes.end(), [&](const Mode& m) { return !m.near_zero && m.real > tol; }));
}

ModalResult modal_analysis(const Eigen::MatrixXd& A, std::vector<std::string> states, const ModalOptions& opt) {
  const int n = static_cast<int>(A.rows());
  if (A.cols() != n || static_cast<int>(states.size()) != n)
    throw std::invalid_argument("modal_analysis: A must be square with one name per state");
  if (!A.allFinite()) throw std::runtime_error("modal_analysis: the state matrix has non-finite entries");
  ModalResult r;
  r.states = std::move(states);
  if (n == 0) return r;

  Eigen::EigenSolver<Eigen::MatrixXd> es(A, true);
  if (es.info() != Eigen::Success) throw std::runtime_error("modal_analysis: the eigenvalue iteration did not converge");
  const Eigen::VectorXcd lam = es.eigenvalues();
  const Eigen::MatrixXcd V = es.eigenvectors();
  // Left eigenvectors as the rows of Φ^-1, so that ψ_i φ_j = δ_ij (Kundur eq. 12.30 ff.).
  Eigen::PartialPivLU<Eigen::MatrixXcd> vlu(V);
  r.eigvec_rcond = vlu.rcond();
  const Eigen::MatrixXcd W = vlu.inverse();

  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  auto fq = [&](int i) { return std::fabs(lam[i].imag()); };
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    // Compare frequencies with a tolerance so conjugates (equal up to round-off) stay adjacent.
    const double fa = fq(a), fb = fq(b);
    if (std::fabs(fa - fb) > 1e-9 * std::max({1.0, fa, fb})) return fa < fb;
    if (lam[a].real() != lam[b].real()) return lam[a].real() > lam[b].real();
    return lam[a].imag() > lam[b].imag();
  });

  r.right.resize(n, n);
  r.left.resize(n, n);
  r.participation.resize(n, n);
  for (int m = 0; m < n; ++m) {
    const int i = order[m];
    r.right.col(m) = V.col(i);
    r.left.row(m) = W.row(i);
    // Participation p_ki = φ_ki ψ_ik (Kundur eq. 12.46); magnitudes normalised to sum 1 per mode so
    // a state that is the whole mode reads 1 and an uncoupled one 0.
    Eigen::VectorXd p(n);
    for (int k = 0; k < n; ++k) p[k] = std::abs(V(k, i) * W(i, k));
    const double sum = p.sum();
    if (sum > 0) p /= sum;
    r.participation.col(m) = p;

    Mode md;
    md.lambda = lam[i];
    md.real = lam[i].real();
    md.imag = lam[i].imag();
    md.freq_hz = std::fabs(md.imag) / (2 * M_PI);
    const double mag = std::abs(lam[i]);
    md.damping_pct = mag > 0 ? -100.0 * md.real / mag : std::nan("");
    md.near_zero = mag < opt.zero_tol;
    std::vector<int> k_order(n);
    std::iota(k_order.begin(), k_order.end(), 0);
    const int nd = std::min(opt.n_dominant, n);
    std::partial_sort(k_order.begin(), k_order.begin() + nd, k_order.end(),
                      [&](int a, int b) { return p[a] > p[b] || (p[a] == p[b] && a < b); });
    for (int k = 0; k < nd; ++k)
      if (k == 0 || p[k_order[k]] >= opt.min_participation) md.dominant.push_back({k_order[k], p[k_order[k]]});
    r.modes.push_back(std::move(md));
  }
  return r;
}

// ---------------------------------------------------------------- output

std::string dominant_string(const ModalResult& r, const Mode& m) {
  std::string s;
  for (size_t k = 0; k < m.dominant.size(); ++k)
    s += fmt::format("{}{}:{:.3f}", k ? ";" : "", r.states[m.dominant[k].state], m.dominant[k].value);
  return s;
}

void write_modes_csv(const ModalResult& r, const std::string& path) {
  std::string s = "index,real,imag,freq_hz,damping_pct,dominant,near_zero\n";
  for (size_t i = 0; i < r.modes.size(); ++i) {
    const auto& m = r.modes[i];
    s += fmt::format("{},{:.10g},{:.10g},{:.10g},{:.10g},{},{}\n", i + 1, m.real, m.imag, m.freq_hz, m.damping_pct,
                     dominant_string(r, m), m.near_zero ? 1 : 0);
  }
  io::write_file_atomic(path, s);
}

void write_states_csv(const ModalResult& r, const std::string& path) {
  std::string s = "index,name\n";
  for (size_t i = 0; i < r.states.size(); ++i) s += fmt::format("{},{}\n", i + 1, r.states[i]);
  io::write_file_atomic(path, s);
}

void write_modal_results(const ModalResult& r, const std::string& dir) {
  const std::filesystem::path d(dir);
  write_modes_csv(r, (d / "modes.csv").string());
  write_states_csv(r, (d / "states.csv").string());
}

std::string mode_summary(const ModalResult& r, const SummaryOptions& opt) {
  const int n = static_cast<int>(r.modes.size());
  std::string s = fmt::format("{} states: {} oscillatory pairs, {} near-zero, {} unstable\n", n,
                              r.num_oscillatory(), r.num_near_zero(), r.num_unstable());
  std::vector<int> osc;
  for (int i = 0; i < n; ++i)
    if (r.modes[i].imag > 1e-6 && !r.modes[i].near_zero && r.modes[i].freq_hz <= opt.max_freq_hz) osc.push_back(i);
  // Already in frequency order (modal_analysis sorts by |imag|).
  if (!osc.empty()) {
    s += fmt::format("  {:>4}  {:>11}  {:>11}  {:>9}  {:>9}  {}\n", "#", "real 1/s", "imag rad/s", "freq Hz",
                     "damp %", "dominant states");
    int rows = 0;
    for (int i : osc) {
      if (rows++ == opt.max_rows) {
        s += fmt::format("  ... {} more\n", osc.size() - opt.max_rows);
        break;
      }
      const auto& m = r.modes[i];
      s += fmt::format("  {:>4}  {:>11.4f}  {:>11.4f}  {:>9.4f}  {:>9.2f}  {}{}\n", i + 1, m.real, m.imag, m.freq_hz,
                       m.damping_pct, dominant_string(r, m), m.real > 1e-9 ? "  UNSTABLE" : "");
    }
  }
  for (int i = 0; i < n; ++i) {
    const auto& m = r.modes[i];
    if (m.near_zero)
      s += fmt::format("  near-zero mode #{}: {:.3e}{:+.3e}j ({})\n", i + 1, m.real, m.imag, dominant_string(r, m));
    else if (m.real > 1e-9 && m.imag <= 1e-6 && m.imag >= -1e-6)
      s += fmt::format("  unstable real mode #{}: {:.4f} 1/s ({})\n", i + 1, m.real, dominant_string(r, m));
  }
  if (r.eigvec_rcond < 1e-10)
    s += fmt::format("  note: eigenvectors nearly dependent (rcond {:.1e}); participation factors of repeated "
                     "eigenvalues are unreliable\n",
                     r.eigvec_rcond);
  return s;
}

}  // namespace tcsim::analysis
