// The quadratic saturation function of the PSS/E model library, shared by the machines (GENROU,
// GENSAL: S(ψ) from S(1.0) and S(1.2)) and the exciters (IEEEX1, ESDC2A...: SE(Efd) from
// SE(E1) and SE(E2)):
//
//   S(x) = B (x − A)² / x   for x > A,   0 otherwise,
//
// with A and B fitted through the two given points (x1, S1), (x2, S2):
//   x1 S1 = B (x1 − A)²,  x2 S2 = B (x2 − A)²
//   ⇒ r = sqrt(x2 S2 / (x1 S1)),  A = (x2 − r x1) / (1 − r),  B = x1 S1 / (x1 − A)².
// Both values zero means no saturation. One of them zero puts A at that point (the curve leaves
// zero there; (0, 0) gives A = 0, S(x) = S2 x / x2: the exciters decide whether to use this,
// exciter_dc.hpp). Equal products x1 S1 = x2 S2 have no quadratic through them and are rejected.
//
// The function is continuous with a continuous first derivative at x = A (both sides 0 there),
// so it needs no mode switching in the residual: the branch is taken on the value alone.
//
// The exponential function of PSS/E's GENROE and GENSAE (the same machines as GENROU and GENSAL
// with another fit through the same two data points S(1.0), S(1.2)):
//
//   S(x) = S1 (x / x1)^n,   n = ln(S2 / S1) / ln(x2 / x1),
//
// i.e. S(x) = S(1.0) x^n for the machines' points x1 = 1.0, x2 = 1.2 (the exponential fit of the
// PSS/E model library as OpenIPSL's verified GENROE/GENSAE reproduce it, OpenIPSL
// NonElectrical.Functions.SE_exp). It has no threshold: every flux saturates a little. Both
// values zero means no saturation; one zero has no exponential through it and is rejected, as
// is S2 <= S1 (n <= 0 would make S grow without bound towards x = 0). n > 0 keeps S and its
// derivative finite at x = 0 for n >= 1; for 0 < n < 1 the derivative is infinite there, which
// the machines never reach (their flux magnitude is bounded away from 0 while excited).
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace tcsim::machines {

struct QuadraticSaturation {
  double A = 0.0, B = 0.0;  // B = 0: no saturation

  static QuadraticSaturation from_points(double x1, double s1, double x2, double s2) {
    auto fail = [&](const std::string& why) {
      throw std::invalid_argument("saturation points (" + std::to_string(x1) + ", " + std::to_string(s1) +
                                  "), (" + std::to_string(x2) + ", " + std::to_string(s2) + "): " + why);
    };
    if (s1 < 0 || s2 < 0) fail("saturation values must be >= 0");
    if (s1 == 0 && s2 == 0) return {};
    // A point (0, 0) is allowed: the quadratic then starts at the origin (A = 0).
    const auto usable = [](double x, double s) { return x > 0 || (x == 0 && s == 0); };
    if (!usable(x1, s1) || !usable(x2, s2) || x1 == x2) fail("need two distinct positive abscissae");
    // Order the points so that the larger abscissa comes second.
    if (x1 > x2) return from_points(x2, s2, x1, s1);
    if (s1 == 0) return {x1, x2 * s2 / ((x2 - x1) * (x2 - x1))};
    if (s2 == 0) fail("S must not fall to zero at the larger abscissa");
    const double r = std::sqrt(x2 * s2 / (x1 * s1));
    if (!(r > 1.0)) fail("x2 S(x2) must exceed x1 S(x1) for the quadratic fit");
    const double a = (x2 - r * x1) / (1.0 - r);
    return {a, x1 * s1 / ((x1 - a) * (x1 - a))};
  }

  bool active() const { return B > 0; }

  // S(x); S is double or an AD scalar.
  template <class S>
  S operator()(const S& x) const {
    if (!(B > 0) || !(x > A)) return S(0.0);
    return B * (x - A) * (x - A) / x;
  }
};

struct ExponentialSaturation {
  double S1 = 0.0, x1 = 1.0, n = 0.0;  // S1 = 0: no saturation

  static ExponentialSaturation from_points(double x1, double s1, double x2, double s2) {
    auto fail = [&](const std::string& why) {
      throw std::invalid_argument("exponential saturation points (" + std::to_string(x1) + ", " +
                                  std::to_string(s1) + "), (" + std::to_string(x2) + ", " +
                                  std::to_string(s2) + "): " + why);
    };
    if (s1 < 0 || s2 < 0) fail("saturation values must be >= 0");
    if (s1 == 0 && s2 == 0) return {};
    if (!(x1 > 0) || !(x2 > 0) || x1 == x2) fail("need two distinct positive abscissae");
    if (x1 > x2) return from_points(x2, s2, x1, s1);
    if (s1 == 0 || s2 == 0) fail("an exponential cannot pass through S = 0: give both values or neither");
    if (!(s2 > s1)) fail("S must grow with x (S at the larger abscissa above the other)");
    return {s1, x1, std::log(s2 / s1) / std::log(x2 / x1)};
  }

  bool active() const { return S1 > 0; }

  template <class S>
  S operator()(const S& x) const {
    using std::pow;
    if (!(S1 > 0) || !(x > 0.0)) return S(0.0);
    const S r = x / x1;
    return S(S1 * pow(r, n));
  }
};

// The machine saturation of GENROU/GENSAL (quadratic) or GENROE/GENSAE (exponential), fitted
// through the machine's S(1.0) and S(1.2).
struct MachineSaturation {
  bool exponential = false;
  QuadraticSaturation quadratic;
  ExponentialSaturation exp_fit;

  static MachineSaturation fit(const std::string& kind, double s10, double s12) {
    MachineSaturation m;
    m.exponential = kind == "exponential";
    if (m.exponential)
      m.exp_fit = ExponentialSaturation::from_points(1.0, s10, 1.2, s12);
    else
      m.quadratic = QuadraticSaturation::from_points(1.0, s10, 1.2, s12);
    return m;
  }
  bool active() const { return exponential ? exp_fit.active() : quadratic.active(); }
  template <class S>
  S operator()(const S& x) const {
    return exponential ? exp_fit(x) : quadratic(x);
  }
};

}  // namespace tcsim::machines
