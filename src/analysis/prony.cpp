#include "analysis/prony.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tcsim::analysis {

// ---------------------------------------------------------------- resampling

UniformSignal resample_uniform(const std::vector<double>& t, const std::vector<double>& x, double t0, double t1,
                               double dt) {
  const size_t n = t.size();
  if (x.size() != n) throw std::invalid_argument("resample_uniform: t and x differ in length");
  if (n < 2) throw std::invalid_argument("resample_uniform: fewer than two samples");
  std::vector<double> steps;
  for (size_t k = 1; k < n; ++k) {
    if (!(t[k] >= t[k - 1]))
      throw std::invalid_argument(fmt::format("resample_uniform: time decreases at sample {} (t = {})", k, t[k]));
    if (t[k] > t[k - 1]) steps.push_back(t[k] - t[k - 1]);
  }
  if (dt <= 0) {
    if (steps.empty()) throw std::invalid_argument("resample_uniform: all samples at one instant");
    std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
    dt = steps[steps.size() / 2];
  }
  // Tolerate round-off at the window ends (t1 = 10 recorded as 9.999999999).
  const double eps = 1e-9 * std::max(1.0, std::fabs(t1)) + 1e-6 * dt;
  if (t0 < t.front() - eps || t1 > t.back() + eps || !(t1 > t0))
    throw std::invalid_argument(fmt::format("resample_uniform: window [{}, {}] not inside the recording [{}, {}]",
                                            t0, t1, t.front(), t.back()));
  UniformSignal s;
  s.t0 = t0;
  s.dt = dt;
  const size_t m = static_cast<size_t>(std::floor((t1 - t0) / dt + 1e-6)) + 1;
  s.x.resize(m);
  for (size_t k = 0; k < m; ++k) {
    const double tau = std::clamp(t0 + static_cast<double>(k) * dt, t.front(), t.back());
    // Last sample at or before tau: at a repeated instant that is the post-jump sample, and for a
    // tau just before the instant the right neighbour is the pre-jump one.
    size_t i = static_cast<size_t>(std::upper_bound(t.begin(), t.end(), tau) - t.begin());
    i = i == 0 ? 0 : i - 1;
    if (i + 1 >= n || t[i] == tau) {
      s.x[k] = x[i];
      continue;
    }
    const double w = (tau - t[i]) / (t[i + 1] - t[i]);  // t[i+1] > tau ≥ t[i]: no zero division
    s.x[k] = (1 - w) * x[i] + w * x[i + 1];
  }
  return s;
}

UniformSignal resample_uniform(const io::TimeSeries& ts, const std::string& column, double t0, double t1,
                               double dt) {
  const int j = ts.column(column);
  if (j < 0) throw std::invalid_argument(fmt::format("resample_uniform: no signal '{}' in the recording", column));
  std::vector<double> x(ts.t.size());
  for (size_t k = 0; k < ts.t.size(); ++k) x[k] = ts.rows[k][j];
  return resample_uniform(ts.t, x, t0, t1, dt);
}

// ---------------------------------------------------------------- Prony

namespace {

using cd = std::complex<double>;

// One real term of the model: a real root, or a conjugate pair represented by its root with
// imag > 0. Columns of the real regression matrix: z^k (real), or Re z^k and Im z^k (pair).
struct Term {
  cd z;
  bool pair;
};

Eigen::MatrixXd regression(const std::vector<Term>& terms, int N) {
  int cols = 0;
  for (const auto& t : terms) cols += t.pair ? 2 : 1;
  Eigen::MatrixXd Z(N, cols);
  int c = 0;
  for (const auto& t : terms) {
    cd p = 1.0;
    for (int k = 0; k < N; ++k, p *= t.z) {
      Z(k, c) = p.real();
      if (t.pair) Z(k, c + 1) = p.imag();
    }
    c += t.pair ? 2 : 1;
  }
  return Z;
}

}  // namespace

double PronyResult::evaluate(double t) const {
  const double k = (t - t0) / dt;
  cd sum = 0;
  for (size_t i = 0; i < roots.size(); ++i) sum += residues[i] * std::exp(k * std::log(roots[i]));
  return sum.real();
}

PronyResult prony(const std::vector<double>& xs, double dt, const PronyOptions& opt, double t0) {
  const int N = static_cast<int>(xs.size());
  if (!(dt > 0)) throw std::invalid_argument("prony: dt must be positive");
  if (N < 8) throw std::invalid_argument(fmt::format("prony: {} samples are too few", N));
  const Eigen::Map<const Eigen::VectorXd> x(xs.data(), N);
  if (!x.allFinite()) throw std::invalid_argument("prony: the signal has non-finite samples");

  PronyResult res;
  res.t0 = t0;
  res.dt = dt;
  const bool lp = opt.method == PronyMethod::LinearPrediction;
  int L = opt.prediction_order > 0 ? opt.prediction_order
          : lp                     ? std::min(std::max(N / 10, 2 * opt.max_order), N / 3)
                                   : std::min(N / 3, 100);
  L = std::max(L, opt.order + 1);
  if (N - L < std::max(L / 2, opt.order) || L < 2)
    throw std::invalid_argument(fmt::format("prony: {} samples are too few for prediction order {}", N, L));
  res.prediction_order = L;

  // Data matrix: forward linear prediction x[L + r] = Σ_j a_j x[L + r - j], r = 0..N-L-1
  // (Hauer 1990 eq. 6), or for the pencil the Hankel matrix [x_{r} ... x_{r+L}].
  const int R = N - L;
  Eigen::MatrixXd D(R, lp ? L : L + 1);
  for (int r = 0; r < R; ++r)
    for (int j = 0; j < D.cols(); ++j) D(r, j) = lp ? x[L + r - 1 - j] : x[r + j];
  Eigen::BDCSVD<Eigen::MatrixXd> svd(D, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  res.singular_values.assign(sv.data(), sv.data() + sv.size());
  if (!(sv[0] > 0)) throw std::invalid_argument("prony: the signal is identically zero");

  int M = opt.order;
  if (M <= 0) {
    // Largest gap in the singular values above the floor (Kumaresan & Tufts order estimate).
    const int cap = std::min<int>(opt.max_order, static_cast<int>(sv.size()) - 1);
    double best = 0;
    M = 1;
    for (int m = 1; m <= cap; ++m) {
      if (!(sv[m - 1] > opt.rel_tol * sv[0])) break;
      const double gap = sv[m - 1] / std::max(sv[m], 1e-300 * sv[0]);
      if (gap > best) {
        best = gap;
        M = m;
      }
    }
  }
  M = std::min(M, L);

  Eigen::VectorXcd z;
  if (lp) {
    // Rank-M least-squares solution a = V_M Σ_M^-1 U_M^T d.
    const Eigen::VectorXd d = x.segment(L, R);
    const Eigen::VectorXd a = svd.matrixV().leftCols(M) *
                              (svd.matrixU().leftCols(M).transpose() * d).cwiseQuotient(sv.head(M));
    // Roots of z^L - a_1 z^{L-1} - ... - a_L as eigenvalues of the companion matrix; the real
    // EigenSolver returns complex roots in exactly conjugate pairs.
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(L, L);
    C.row(0) = a.transpose();
    for (int i = 1; i < L; ++i) C(i, i - 1) = 1.0;
    z = Eigen::EigenSolver<Eigen::MatrixXd>(C, false).eigenvalues();
  } else {
    // The row space of the Hankel matrix is spanned by [1, z_i, ..., z_i^L]; with V_M a basis of
    // it, V_M minus its last row times T^-1 diag(z) T is V_M minus its first row, so z are the
    // eigenvalues of pinv(V_M[0:L)) V_M[1:L] (M x M: no extraneous roots to discard).
    const Eigen::MatrixXd V = svd.matrixV().leftCols(M);
    const Eigen::MatrixXd V1 = V.topRows(L), V2 = V.bottomRows(L);
    const Eigen::MatrixXd P = V1.completeOrthogonalDecomposition().solve(V2);
    z = Eigen::EigenSolver<Eigen::MatrixXd>(P, false).eigenvalues();
  }
  const int nz = static_cast<int>(z.size());

  std::vector<Term> all;
  for (int i = 0; i < nz; ++i) {
    if (std::abs(z[i]) < 1e-8) continue;  // contributes only to the first sample or two
    if (z[i].imag() > 0) all.push_back({z[i], true});
    else if (z[i].imag() == 0) all.push_back({z[i], false});
  }
  if (all.empty()) throw std::runtime_error("prony: no usable roots");

  // Energy of each term in a least-squares fit with all roots; keep the most energetic up to M.
  auto fit = [&](const std::vector<Term>& terms) {
    const Eigen::MatrixXd Z = regression(terms, N);
    return Eigen::VectorXd(Z.colPivHouseholderQr().solve(x));
  };
  auto term_energy = [&](const std::vector<Term>& terms, const Eigen::VectorXd& c) {
    std::vector<double> e;
    const Eigen::MatrixXd Z = regression(terms, N);
    int col = 0;
    for (const auto& t : terms) {
      Eigen::VectorXd v = Z.col(col) * c[col];
      if (t.pair) v += Z.col(col + 1) * c[col + 1];
      e.push_back(v.squaredNorm());
      col += t.pair ? 2 : 1;
    }
    return e;
  };
  std::vector<Term> kept;
  {
    const Eigen::VectorXd c = fit(all);
    const std::vector<double> e = term_energy(all, c);
    std::vector<int> idx(all.size());
    for (size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<int>(i);
    std::sort(idx.begin(), idx.end(), [&](int p, int q) { return e[p] > e[q]; });
    int count = 0;
    for (int i : idx) {
      const int w = all[i].pair ? 2 : 1;
      if (count + w > M) continue;
      kept.push_back(all[i]);
      count += w;
      if (count == M) break;
    }
    res.order = count;
  }

  const Eigen::VectorXd c = fit(kept);
  const Eigen::VectorXd xf = regression(kept, N) * c;
  const double rn = (x - xf).norm();
  res.snr_db = rn > 0 ? 20 * std::log10(x.norm() / rn) : INFINITY;
  const std::vector<double> e = term_energy(kept, c);

  int col = 0;
  for (size_t i = 0; i < kept.size(); ++i) {
    const auto& t = kept[i];
    PronyMode m;
    const cd lam = std::log(t.z) / dt;  // principal branch: |imag| ≤ π/dt (Nyquist)
    m.real = lam.real();
    m.imag = std::fabs(lam.imag());
    m.freq_hz = m.imag / (2 * M_PI);
    m.damping_pct = -100.0 * m.real / std::abs(lam);
    m.energy = e[i];
    if (t.pair) {
      // c1 Re z^k + c2 Im z^k = Re((c1 - j c2) z^k) = |..| |z|^k cos(kθ + arg(c1 - j c2)).
      const cd b(c[col], -c[col + 1]);
      m.amplitude = std::abs(b);
      m.phase = std::arg(b);
      res.roots.push_back(t.z);
      res.residues.push_back(b / 2.0);
      res.roots.push_back(std::conj(t.z));
      res.residues.push_back(std::conj(b) / 2.0);
    } else {
      m.amplitude = std::fabs(c[col]);
      m.phase = c[col] < 0 ? M_PI : 0.0;
      res.roots.push_back(t.z);
      res.residues.push_back(c[col]);
    }
    col += t.pair ? 2 : 1;
    res.modes.push_back(m);
  }
  std::sort(res.modes.begin(), res.modes.end(), [](const PronyMode& p, const PronyMode& q) { return p.energy > q.energy; });
  return res;
}

}  // namespace tcsim::analysis
