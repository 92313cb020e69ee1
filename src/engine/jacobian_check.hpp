// Derivative checking as a first-class tool (after Ceres' GradientChecker): the assembled
// a*dF/dy + b*dF/dy' against central finite differences of the residual, entry by entry.
#pragma once

#include <string>
#include <vector>

#include "engine/system.hpp"

namespace tcsim::engine {

struct JacobianCheck {
  double max_abs_error = 0;  // over all entries
  double max_rel_error = 0;  // |J - J_fd| / max(1, |J_fd|)
  int worst_row = -1, worst_col = -1;
  // Entries the finite differences see but the declared pattern lacks (must be zero).
  int missing_entries = 0;
  std::string str(const System& s) const;
};

JacobianCheck check_jacobian(const System& s, double t, const std::vector<double>& y,
                             const std::vector<double>& yp, double cj = 10.0);

// Dense a*dF/dy + b*dF/dy' from the analytic sparse Jacobian (for small systems and analysis).
std::vector<double> dense_jacobian(const System& s, double t, const std::vector<double>& y,
                                   const std::vector<double>& yp, double a, double b);

}  // namespace tcsim::engine
