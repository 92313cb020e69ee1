#include "grid/emt_linear.hpp"

namespace tcsim::grid {

void EmtLinear::pattern(std::vector<std::pair<int, int>>& entries) const {
  for (const auto& t : terms_) entries.emplace_back(t.row, t.col);
}

void EmtLinear::residual(double t, const double* y, const double* yp, double* F) const {
  for (const auto& k : terms_) F[k.row] += k.g * y[k.col] + k.c * yp[k.col];
  forcing(t, F);
}

void EmtLinear::jacobian(double, const double*, const double*, double a, double b,
                         double* values) const {
  for (std::size_t k = 0; k < terms_.size(); ++k)
    values[slots_[k]] += a * terms_[k].g + b * terms_[k].c;
}

bool EmtLinear::jacobian_by_column(double, const double*, const double*, const double* a,
                                   const double* b, double* values) const {
  for (std::size_t k = 0; k < terms_.size(); ++k)
    values[slots_[k]] += a[terms_[k].col] * terms_[k].g + b[terms_[k].col] * terms_[k].c;
  return true;
}

void EmtLinear::add3(const Phases& rows, const Phases& cols, const Mat3& g, const Mat3& c,
                     bool keep_zeros) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (keep_zeros || g(i, j) != 0.0 || c(i, j) != 0.0) add(rows[i], cols[j], g(i, j), c(i, j));
}

Phases EmtLinear::declare_phases(engine::Layout& l, const std::string& quantity,
                                 engine::VarType type, double abstol_scale) {
  Phases p;
  for (int k = 0; k < 3; ++k)
    p[k] = l.add(name() + "." + quantity + kPhaseNames[k], type, abstol_scale);
  return p;
}

Phases EmtLinear::require_bus(const engine::Layout& l, const std::string& bus_id) const {
  Phases p;
  for (int k = 0; k < 3; ++k) p[k] = l.require(emt_bus_var(bus_id, k), name());
  return p;
}

}  // namespace tcsim::grid
