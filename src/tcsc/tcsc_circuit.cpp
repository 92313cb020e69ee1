#include "tcsc/tcsc_circuit.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace tcsim::tcsc {

double TcscCircuit::beta_for_kb(double kb_target) const {
  if (!(kb_target >= 1.0))
    throw std::invalid_argument(fmt::format("boost factor {} is below 1 (thyristors blocked give 1)", kb_target));
  double lo = 0.0, hi = beta_resonance();
  // kb(lo) = 1 <= target < kb(hi) = +inf; 200 halvings reach the double resolution long before.
  for (int k = 0; k < 200 && hi - lo > 1e-15; ++k) {
    const double mid = 0.5 * (lo + hi);
    (kb(mid) < kb_target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace tcsim::tcsc
