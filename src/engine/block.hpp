// Block: a component whose residual is written once, as a template on the scalar type, over a
// fixed number of local variables (own states first, then port variables) and local equations.
// Instantiated with double it is the residual; with Eigen's forward-mode AutoDiffScalar it gives
// the exact local Jacobian a*dF/dy + b*dF/dy' (IDA: a = 1, b = cj), with no heap allocation
// because every size is a compile-time constant.
//
// A derived class provides
//   template <class S> void eval(double t, const S* x, const S* xp, S* f) const;
// where x, xp are the local variables and f the local residuals (zeroed before the call).
#pragma once

#include <array>
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "engine/component.hpp"

namespace tcsim::engine {

template <class Derived, int NV, int NE>
class Block : public Component {
 public:
  static constexpr int kVars = NV;
  static constexpr int kEqs = NE;
  using Component::Component;
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, NV, 1>>;

  void pattern(std::vector<std::pair<int, int>>& entries) const override {
    for (int i = 0; i < NE; ++i)
      for (int j = 0; j < NV; ++j) entries.emplace_back(eq_[i], var_[j]);
  }

  void residual(double t, const double* y, const double* yp, double* F) const override {
    std::array<double, NV> x, xd;
    std::array<double, NE> f{};
    for (int j = 0; j < NV; ++j) {
      x[j] = y[var_[j]];
      xd[j] = yp[var_[j]];
    }
    derived().eval(t, x.data(), xd.data(), f.data());
    for (int i = 0; i < NE; ++i) F[eq_[i]] += f[i];
  }

  void jacobian(double t, const double* y, const double* yp, double a, double b,
                double* values) const override {
    add_jacobian(
        t, y, yp, [a](int) { return a; }, [b](int) { return b; }, values);
  }

  bool jacobian_by_column(double t, const double* y, const double* yp, const double* a,
                          const double* b, double* values) const override {
    add_jacobian(
        t, y, yp, [a](int col) { return a[col]; }, [b](int col) { return b[col]; }, values);
    return true;
  }

 protected:
  // Global indices of the local variables and equations, filled by declare()/connect().
  std::array<int, NV> var_{};
  std::array<int, NE> eq_{};

  // Own variables: declares them in order as local variables 0..n-1 with rows 0..n-1.
  void declare_own(Layout& layout, std::initializer_list<std::pair<const char*, VarType>> vars,
                   double abstol_scale = 1.0) {
    int k = 0;
    for (const auto& [n, type] : vars) {
      var_[k] = layout.add(name() + "." + n, type, abstol_scale);
      eq_[k] = var_[k];
      ++k;
    }
  }

  const Derived& derived() const { return static_cast<const Derived&>(*this); }

 private:
  // Adds wy(j) dF/dy_j + wyp(j) dF/dy'_j at slots_, j the global column: the seeds of the
  // forward-mode derivatives carry the weights.
  template <class WeightY, class WeightYp>
  void add_jacobian(double t, const double* y, const double* yp, WeightY wy, WeightYp wyp,
                    double* values) const {
    std::array<AD, NV> x, xd;
    std::array<AD, NE> f;
    for (int j = 0; j < NV; ++j) {
      x[j] = AD(y[var_[j]], wy(var_[j]) * Eigen::Matrix<double, NV, 1>::Unit(j));
      xd[j] = AD(yp[var_[j]], wyp(var_[j]) * Eigen::Matrix<double, NV, 1>::Unit(j));
    }
    for (int i = 0; i < NE; ++i) f[i] = AD(0.0, Eigen::Matrix<double, NV, 1>::Zero());
    derived().eval(t, x.data(), xd.data(), f.data());
    for (int i = 0; i < NE; ++i)
      for (int j = 0; j < NV; ++j) values[slots_[i * NV + j]] += f[i].derivatives()[j];
  }
};

}  // namespace tcsim::engine
