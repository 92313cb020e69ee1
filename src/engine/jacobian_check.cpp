#include "engine/jacobian_check.hpp"

#include <fmt/format.h>

#include <cmath>

namespace tcsim::engine {

std::vector<double> dense_jacobian(const System& s, double t, const std::vector<double>& y,
                                   const std::vector<double>& yp, double a, double b) {
  const int n = s.size();
  std::vector<double> vals(s.nnz());
  s.jacobian(t, y.data(), yp.data(), a, b, vals.data());
  std::vector<double> J(static_cast<size_t>(n) * n, 0.0);  // row-major
  for (int c = 0; c < n; ++c)
    for (int k = s.col_ptr()[c]; k < s.col_ptr()[c + 1]; ++k) J[s.row_idx()[k] * n + c] += vals[k];
  return J;
}

JacobianCheck check_jacobian(const System& s, double t, const std::vector<double>& y,
                             const std::vector<double>& yp, double cj) {
  const int n = s.size();
  const auto J = dense_jacobian(s, t, y, yp, 1.0, cj);
  std::vector<bool> in_pattern(static_cast<size_t>(n) * n, false);
  for (int c = 0; c < n; ++c)
    for (int k = s.col_ptr()[c]; k < s.col_ptr()[c + 1]; ++k) in_pattern[s.row_idx()[k] * n + c] = true;

  JacobianCheck chk;
  std::vector<double> yy = y, yyp = yp, Fp(n), Fm(n);
  for (int c = 0; c < n; ++c) {
    // Perturb y_c by h and y'_c by cj*h together: the column of dF/dy + cj dF/dy'.
    const double h = 1e-6 * std::max(1.0, std::fabs(y[c]));
    yy[c] = y[c] + h;
    yyp[c] = yp[c] + cj * h;
    s.residual(t, yy.data(), yyp.data(), Fp.data());
    yy[c] = y[c] - h;
    yyp[c] = yp[c] - cj * h;
    s.residual(t, yy.data(), yyp.data(), Fm.data());
    yy[c] = y[c];
    yyp[c] = yp[c];
    for (int r = 0; r < n; ++r) {
      const double fd = (Fp[r] - Fm[r]) / (2 * h);
      const double an = J[r * n + c];
      const double abs_err = std::fabs(an - fd);
      const double rel = abs_err / std::max(1.0, std::fabs(fd));
      if (!in_pattern[r * n + c] && std::fabs(fd) > 1e-7) ++chk.missing_entries;
      if (rel > chk.max_rel_error) {
        chk.max_rel_error = rel;
        chk.worst_row = r;
        chk.worst_col = c;
      }
      chk.max_abs_error = std::max(chk.max_abs_error, abs_err);
    }
  }
  return chk;
}

std::string JacobianCheck::str(const System& s) const {
  if (worst_row < 0) return "exact";
  return fmt::format("max rel error {:.2e} at d({})/d({}); {} entries missing from the pattern",
                     max_rel_error, s.variables()[worst_row].name, s.variables()[worst_col].name,
                     missing_entries);
}

}  // namespace tcsim::engine
