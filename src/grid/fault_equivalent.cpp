#include "grid/fault_equivalent.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace tcsim::grid {
namespace {

using cplx = std::complex<double>;

// Phase-current magnitudes per unit |I1| from the sequence ratios I2/I1, I0/I1 of the symmetric
// phase s: I_s = I0 + I1 + I2, I_s+1 = I0 + a² I1 + a I2, I_s+2 = I0 + a I1 + a² I2 (phases in
// the order a, b, c, a, ...), a = 1∠120°.
std::array<double, 3> gains(int s, cplx r2, cplx r0) {
  const cplx a = std::polar(1.0, 2.0 * std::numbers::pi / 3.0), a2 = a * a;
  std::array<double, 3> g{};
  g[s] = std::abs(r0 + 1.0 + r2);
  g[(s + 1) % 3] = std::abs(r0 + a2 + a * r2);
  g[(s + 2) % 3] = std::abs(r0 + a + a2 * r2);
  return g;
}

}  // namespace

FaultPhases parse_fault_phases(const std::string& p) {
  if (p == "abc" || p == "abcg") return {FaultKind::ThreePhase, 0};
  if (p == "ag") return {FaultKind::LineGround, 0};
  if (p == "bg") return {FaultKind::LineGround, 1};
  if (p == "cg") return {FaultKind::LineGround, 2};
  if (p == "bc") return {FaultKind::LineLine, 0};
  if (p == "ca") return {FaultKind::LineLine, 1};
  if (p == "ab") return {FaultKind::LineLine, 2};
  if (p == "bcg") return {FaultKind::LineLineGround, 0};
  if (p == "cag") return {FaultKind::LineLineGround, 1};
  if (p == "abg") return {FaultKind::LineLineGround, 2};
  throw std::invalid_argument("unknown fault phases '" + p + "'");
}

FaultEquivalent fault_equivalent(FaultPhases ph, cplx zf, cplx zg, std::optional<cplx> z2,
                                 std::optional<cplx> z0) {
  FaultEquivalent e;
  const int s = ph.symmetric;
  switch (ph.kind) {
    case FaultKind::ThreePhase: {
      cplx z = zf;
      if (std::abs(z) < 1e-6) z = {1e-6, 0.0};
      e.y = 1.0 / z;
      e.gain = {1.0, 1.0, 1.0};
      return e;
    }
    case FaultKind::LineGround:
      if (!z2 || !z0) return e;  // no return path: no fault current
      e.y = 1.0 / (*z2 + *z0 + 3.0 * (zf + zg));
      e.gain = gains(s, 1.0, 1.0);
      return e;
    case FaultKind::LineLine:
      if (!z2) return e;
      e.y = 1.0 / (*z2 + zf);
      e.gain = gains(s, -1.0, 0.0);
      return e;
    case FaultKind::LineLineGround: {
      if (!z2) return e;  // without a negative-sequence path no unbalanced current flows
      const cplx zn = *z2 + zf;
      if (!z0) {  // open zero sequence: phases b, c in series through 2Zf, as an LL fault
        e.y = 1.0 / (zn + zf);
        e.gain = gains(s, -1.0, 0.0);
        return e;
      }
      const cplx zz = *z0 + zf + 3.0 * zg, sum = zn + zz;
      e.y = 1.0 / (zf + zn * zz / sum);
      e.gain = gains(s, -zz / sum, -zn / sum);
      return e;
    }
  }
  return e;
}

}  // namespace tcsim::grid
