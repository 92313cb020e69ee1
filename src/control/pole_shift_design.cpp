#include "control/pole_shift_design.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tcsim::control {

bool PoleShiftSolver::set_model(const double* a, int na, const double* b, int nb, double rcond_min) {
  na_ = na;
  nb_ = nb;
  for (int i = 0; i < na; ++i) a_[i] = a[i];
  const int n = size(), nf = nb - 1;
  M_.setZero(n, n);
  // Row k−1 holds the z^-k coefficient (k = 1..n) of A F + B G − A:
  //   f_j (j = 1..nf) multiplies a_{k−j} (a_0 = 1);  g_j (j = 0..ng) multiplies b_{k−j}.
  for (int k = 1; k <= n; ++k) {
    for (int j = 1; j <= nf; ++j) {
      const int i = k - j;
      M_(k - 1, j - 1) = i == 0 ? 1.0 : (i >= 1 && i <= na ? a[i - 1] : 0.0);
    }
    for (int j = 0; j <= na - 1; ++j) {
      const int i = k - j;
      M_(k - 1, nf + j) = (i >= 1 && i <= nb) ? b[i - 1] : 0.0;
    }
  }
  lu_.compute(M_);
  // Conditioning by the ratio of the smallest to the largest LU pivot: a cheap stand-in for
  // Eigen's rcond() (whose iterative estimate costs several solves per sample and returns
  // garbage on an exactly zero pivot).
  const auto piv = lu_.matrixLU().diagonal().cwiseAbs();
  const double pmax = piv.maxCoeff(), pmin = piv.minCoeff();
  rcond_ = pmax > 0 && std::isfinite(pmax) ? pmin / pmax : 0.0;
  return rcond_ > rcond_min;
}

void PoleShiftSolver::L(double alpha, WVec& out) const {
  out.setZero(size());
  double ak = 1;
  for (int k = 1; k <= na_; ++k) {
    ak *= alpha;
    out[k - 1] = a_[k - 1] * (ak - 1.0);
  }
}

void PoleShiftSolver::solve(double alpha, WVec& w) const {
  WVec l;
  L(alpha, l);
  w = lu_.solve(l);
}

Poly PoleShiftSolver::control_poly(const WVec& X) const {
  WVec h = lu_.transpose().solve(X);
  Poly u;
  u.deg = na_;
  for (int k = 1; k <= na_; ++k) {
    u.c[k] = a_[k - 1] * h[k - 1];
    u.c[0] -= u.c[k];
  }
  return u;
}

Poly a_pole_poly(const double* a, int na, double alpha) {
  Poly p;
  p.deg = na;
  p.c[na] = 1.0;
  double ak = 1;
  for (int k = 1; k <= na; ++k) {
    ak *= alpha;
    p.c[na - k] = a[k - 1] * ak;
  }
  return p;
}

namespace {

std::vector<std::complex<double>> sorted_roots(const Poly& p) {
  std::array<std::complex<double>, kMaxPolyDeg> r;
  const int n = poly_roots(p, r.data());
  std::vector<std::complex<double>> v(r.begin(), r.begin() + n);
  // Zero roots dropped by trimming (a_na α^na = 0) are still poles: pad back to the full degree.
  while (static_cast<int>(v.size()) < p.deg) v.emplace_back(0.0, 0.0);
  for (auto& z : v)
    if (std::abs(z.imag()) < 1e-14 * (1 + std::abs(z.real()))) z = {z.real(), 0.0};
  std::sort(v.begin(), v.end(), [](auto x, auto y) {
    return x.real() != y.real() ? x.real() < y.real() : x.imag() < y.imag();
  });
  return v;
}

}  // namespace

PoleShiftDesign design_pole_shift(std::span<const double> a, std::span<const double> b, double alpha) {
  if (a.empty() || b.empty() || a.size() > PoleShiftSolver::kMaxA || b.size() > PoleShiftSolver::kMaxB)
    throw std::invalid_argument("pole shift: need 1..6 coefficients each in a and b");
  if (!std::isfinite(alpha)) throw std::invalid_argument("pole shift: alpha must be finite");
  PoleShiftSolver s;
  const int na = static_cast<int>(a.size()), nb = static_cast<int>(b.size());
  if (!s.set_model(a.data(), na, b.data(), nb))
    throw std::invalid_argument(fmt::format(
        "pole shift: M is singular (rcond {:.3g}); A and B share a root or B = 0", s.rcond()));
  PoleShiftSolver::WVec w;
  s.solve(alpha, w);
  PoleShiftDesign d;
  d.F.push_back(1.0);
  for (int j = 0; j < s.nf(); ++j) d.F.push_back(w[j]);
  for (int j = 0; j <= s.ng(); ++j) d.G.push_back(w[s.nf() + j]);
  d.open_loop_poles = sorted_roots(a_pole_poly(a.data(), na));
  d.closed_loop_poles = sorted_roots(a_pole_poly(a.data(), na, alpha));
  d.rcond = s.rcond();
  return d;
}

namespace {

std::string num(double x) { return fmt::format("{:.10g}", x); }

std::string list(const std::vector<double>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "]";
}

std::string list(std::span<const double> v) { return list(std::vector<double>(v.begin(), v.end())); }

std::string poles(const std::vector<std::complex<double>>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i)
    s += fmt::format("{}[{}, {}]", i ? ", " : "", num(v[i].real()), num(v[i].imag()));
  return s + "]";
}

double max_abs(const std::vector<std::complex<double>>& v) {
  double m = 0;
  for (auto z : v) m = std::max(m, std::abs(z));
  return m;
}

std::string zpoly(const std::vector<double>& c) {
  std::string s;
  for (size_t i = 0; i < c.size(); ++i) {
    const double x = c[i];
    if (i == 0) s += fmt::format("{:.6g}", x);
    else s += fmt::format(" {} {:.6g} z^-{}", x < 0 ? '-' : '+', std::abs(x), i);
  }
  return s;
}

std::string pole_text(const std::vector<std::complex<double>>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) {
    const auto z = v[i];
    s += i ? ", " : "";
    s += z.imag() == 0 ? fmt::format("{:.6g}", z.real())
                       : fmt::format("{:.6g} {} j{:.6g}", z.real(), z.imag() < 0 ? '-' : '+', std::abs(z.imag()));
  }
  return s;
}

}  // namespace

std::string design_report_json(std::span<const double> a, std::span<const double> b, double alpha) {
  const PoleShiftDesign d = design_pole_shift(a, b, alpha);
  return fmt::format(
      "{{\n  \"a\": {},\n  \"b\": {},\n  \"alpha\": {},\n  \"F\": {},\n  \"G\": {},\n"
      "  \"open_loop_poles\": {},\n  \"closed_loop_poles\": {},\n"
      "  \"lambda_max_open\": {},\n  \"lambda_max_closed\": {}\n}}\n",
      list(a), list(b), num(alpha), list(d.F), list(d.G), poles(d.open_loop_poles),
      poles(d.closed_loop_poles), num(max_abs(d.open_loop_poles)), num(max_abs(d.closed_loop_poles)));
}

std::string design_report_text(std::span<const double> a, std::span<const double> b, double alpha) {
  const PoleShiftDesign d = design_pole_shift(a, b, alpha);
  std::vector<double> A{1.0}, B{0.0};
  A.insert(A.end(), a.begin(), a.end());
  B.insert(B.end(), b.begin(), b.end());
  std::vector<double> mG;
  for (double g : d.G) mG.push_back(-g);
  return fmt::format(
      "model       A(z^-1) = {}\n            B(z^-1) = {}\n"
      "alpha       {:.6g}   (stable for |alpha| < 1/lambda_max = {:.6g})\n"
      "controller  u/y = -G/F = ({}) / ({})\n"
      "            F(z^-1) = {}\n            G(z^-1) = {}\n"
      "open-loop poles    {}   (max |p| = {:.6g})\n"
      "closed-loop poles  {}   (max |p| = {:.6g}; = alpha x open loop)\n",
      zpoly(A), zpoly(B), alpha, 1.0 / max_abs(d.open_loop_poles), zpoly(mG), zpoly(d.F), zpoly(d.F),
      zpoly(d.G), pole_text(d.open_loop_poles), max_abs(d.open_loop_poles),
      pole_text(d.closed_loop_poles), max_abs(d.closed_loop_poles));
}

}  // namespace tcsim::control
