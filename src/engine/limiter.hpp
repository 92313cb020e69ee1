// Limiter modes shared by every model with limits (exciters, governors, controllers, TCSC): limits are
// modes switched by root events, never min/max inside the residual (docs/design.md).
//
// Two kinds, as IEEE 421.5-2005 Annex E distinguishes them (and the 1973 PAS-92 governor report
// draws them):
//  - StaticClamp: a windup (static) limit on a signal u: the output is u, max or min; nothing
//    upstream is held, so the output comes off the limit as soon as u re-enters the band.
//    Roots: u - max and u - min, in both modes.
//  - NonWindup: a limit on a lag or integrator state x: at a limit with the derivative pushing
//    outward the state is held there (x' = 0); it is released as soon as the unclamped derivative
//    points back inside, so there is no wind-up to unwind. Roots: free, x - max / x - min; held,
//    the unclamped derivative d (released where it falls through zero at max, rises at min).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace tcsim::engine {

enum class Lim : std::int8_t { Free, High, Low };

// settle() re-checks a mode against the consistent point after a restart. Strict comparisons:
// a point on the wrong side of a limit, by however little, has its root function already past
// zero, so IDA would never report the crossing and the mode has to change here. A point exactly
// on the boundary keeps its mode: that is where the root that just fired left it (the root
// function is often exactly 0 there, and IDA then looks ahead along y' to arm it).

// The two-sided mode machine both limiters share: root [0] watches the upper limit, root [1]
// the lower; a free signal enters a limit crossing outward and leaves it crossing back.
// on_root() returns true if the mode changed (a non-windup caller then snaps x onto the limit).
struct LimitModes {
  Lim mode = Lim::Free;
  int dir_hi() const { return mode == Lim::High ? -1 : +1; }
  int dir_lo() const { return mode == Lim::Low ? +1 : -1; }
  bool on_root(int which, int dir) {
    const Lim old = mode;
    if (which == 0) {
      if (mode == Lim::Free && dir > 0) mode = Lim::High;
      else if (mode == Lim::High && dir < 0) mode = Lim::Free;
    } else {
      if (mode == Lim::Free && dir < 0) mode = Lim::Low;
      else if (mode == Lim::Low && dir > 0) mode = Lim::Free;
    }
    return mode != old;
  }
};

struct StaticClamp : LimitModes {
  // A tiny hysteresis band around each limit (relative 1e-12): a signal that sits exactly on the
  // limit for a while (an upstream block clamped at the same value, a held sample equal to the
  // limit) would otherwise make the root function identically zero, which IDA's root finder
  // rejects ("root found at and very near t": it tests for exact zeros). Engaging 1e-12 late
  // changes nothing physical. (Regression: three-area case A with the pole-shift controller,
  // whose output limit equals the TCSC's dkB limit, stopped at t = 9.67 s without it.)
  static double band(double limit) { return 1e-12 * std::max(1.0, std::fabs(limit)); }

  template <class S, class H, class L>
  S out(const S& u, const H& hi, const L& lo) const {
    return mode == Lim::Free ? u : mode == Lim::High ? S(hi) : S(lo);
  }
  // Root pair: [0] = u - hi, [1] = u - lo, each shifted by the band away from the present mode.
  void roots(double u, double hi, double lo, double* g) const {
    g[0] = u - hi + (mode == Lim::High ? band(hi) : -band(hi));
    g[1] = u - lo + (mode == Lim::Low ? -band(lo) : band(lo));
  }
  // After a jump (timed event, re-initialisation): the mode the value of u calls for, with the
  // same band (inside it the mode is kept).
  bool settle(double u, double hi, double lo) {
    const Lim old = mode;
    const bool above = u > hi + band(hi), below = u < lo - band(lo);
    const bool inside = u < hi - band(hi) && u > lo + band(lo);
    if (above) mode = Lim::High;
    else if (below) mode = Lim::Low;
    else if (inside) mode = Lim::Free;
    return mode != old;
  }
};

struct NonWindup : LimitModes {
  // Root pair from the state x and its unclamped derivative d (any positive multiple will do).
  void roots(double x, double d, double hi, double lo, double* g) const {
    g[0] = mode == Lim::High ? d : x - hi;
    g[1] = mode == Lim::Low ? d : x - lo;
  }
  bool settle(double x, double d, double hi, double lo) {
    const Lim old = mode;
    if (mode == Lim::Free) {
      if (x >= hi && d > 0) mode = Lim::High;
      else if (x <= lo && d < 0) mode = Lim::Low;
    } else if ((mode == Lim::High && d < 0) || (mode == Lim::Low && d > 0)) {
      mode = Lim::Free;
    }
    return mode != old;
  }
  bool held() const { return mode != Lim::Free; }
  // After on_root engaged the limit: the state exactly on it, with the held block's derivative
  // (0: the lag held on its limit, T x' = limit - x = 0), so the residual stays zero and the
  // engine restarts without a consistent-initialisation solve (Component::root_keeps_consistency).
  // Releasing needs nothing: it happens where the unclamped derivative is zero, which both modes
  // then give.
  void hold_on_limit(double& x, double& xp, double hi, double lo) const {
    if (!held()) return;
    x = limit(hi, lo);
    xp = 0.0;
  }
  double limit(double hi, double lo) const { return mode == Lim::High ? hi : lo; }
};

}  // namespace tcsim::engine
