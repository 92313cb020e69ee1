// One notion of "the same instant" for the whole engine: the simulator's record grid, timed
// events of every component and root events. Instants closer than the tolerance are one instant
// (a fault cleared at 0.7 + 0.1 s and a breaker opened at 0.8 s act together); never compare
// event instants with ==.
#pragma once

#include <algorithm>
#include <cmath>

namespace tcsim::engine {

// Relative to the instant, absolute below 1 s.
inline constexpr double kInstantRelTol = 1e-10;

inline double instant_tolerance(double t) { return kInstantRelTol * std::max(1.0, std::fabs(t)); }

inline bool same_instant(double a, double b) {
  if (!std::isfinite(a) || !std::isfinite(b)) return a == b;  // kNever is no instant
  return std::fabs(a - b) <= instant_tolerance(std::max(std::fabs(a), std::fabs(b)));
}

}  // namespace tcsim::engine
