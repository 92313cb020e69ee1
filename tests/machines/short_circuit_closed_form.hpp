// The sudden three-phase short circuit of an unloaded machine at its terminals, against the
// classical closed form (Kundur 1994 §3.7.3, eq. 3.161 and the armature time constant of
// eq. 3.165; also IEEE Std 115-2019, the sudden short-circuit test), in pu of the rated peak
// phase current, e0 the open-circuit voltage before the fault:
//   AC envelope  A(τ) = e0 [1/X_d + (1/X'_d − 1/X_d) e^{−τ/T'_d} + (1/X''_d − 1/X'_d) e^{−τ/T''_d}]
//   DC offset    D(τ) = (e0/2) (1/X''_d + 1/X''_q) e^{−τ/T_a},  T_a = X_2/(ω_b R_a),
//                X_2 = (X''_d + X''_q)/2 (Kundur's negative-sequence reactance)
// (the (1/X''_d − 1/X''_q) second harmonic averages out over each cycle). A phase's DC is
// D cos(θ0 − phase), θ0 the rotor position at the fault, so the three phases' offsets have the
// magnitude sqrt(2/3 Σ DC²) = D whatever the fault instant. T'_d, T''_d are the machine's own
// short-circuit time constants (to_standard() of its fundamental parameters). Shared by the
// machine test (tests/machines) and the case test (tests/app).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <vector>

#include "machines/sync_machine_params.hpp"

namespace tcsim::test {

struct ShortCircuitFit {
  double worst_ac = 0, worst_dc = 0;  // largest relative deviations over the cycles compared
  double Ta = 0;                      // the armature time constant used, s
};

// Per cycle after the fault (`cycles` of them): the mean of each phase (its DC offset) and the
// fundamental amplitude, each against the expression averaged over the same window (trapezoids
// over the recorded samples). The AC from the second cycle on: in the first the subtransient
// decays by half within the window and a one-cycle DFT of a fast-decaying sinusoid is not its
// mean envelope.
inline ShortCircuitFit compare_with_closed_form(const std::vector<double>& t,
                                                const std::vector<std::array<double, 3>>& i_abc,
                                                double t_fault, const machines::StandardParams& sp,
                                                double Ra_pu, double f_hz, double e0 = 1.0,
                                                int cycles = 30) {
  const double wb = 2 * M_PI * f_hz;
  const double x2 = 0.5 * (sp.Xd_pp + sp.Xq_pp);
  ShortCircuitFit fit;
  fit.Ta = x2 / (wb * Ra_pu);
  auto A = [&](double tau) {
    return e0 * (1.0 / sp.Xd + (1 / sp.Xd_p - 1 / sp.Xd) * std::exp(-tau / sp.Td_p_s) +
                 (1 / sp.Xd_pp - 1 / sp.Xd_p) * std::exp(-tau / sp.Td_pp_s));
  };
  auto D = [&](double tau) {
    return e0 / 2 * (1 / sp.Xd_pp + 1 / sp.Xq_pp) * std::exp(-tau / fit.Ta);
  };
  const double T = 1.0 / f_hz;
  for (int cyc = 0; cyc < cycles; ++cyc) {
    const double a = t_fault + cyc * T, b = a + T;
    std::array<double, 3> dc{};
    std::array<std::complex<double>, 3> f1{};
    double a_model = 0, d_model = 0, w = 0;
    for (std::size_t k = 1; k < t.size(); ++k) {
      if (t[k - 1] < a - 1e-9 || t[k] > b + 1e-9) continue;  // 1e-9: a CSV's 10 digits
      const double h = t[k] - t[k - 1];
      if (h <= 0) continue;
      const double tm = 0.5 * (t[k] + t[k - 1]);
      for (int ph = 0; ph < 3; ++ph) {
        const double im = 0.5 * (i_abc[k][ph] + i_abc[k - 1][ph]);
        dc[ph] += im * h;
        f1[ph] += im * std::polar(1.0, -wb * tm) * h;
      }
      a_model += A(tm - t_fault) * h;
      d_model += D(tm - t_fault) * h;
      w += h;
    }
    double dc2 = 0, ac = 0;
    for (int ph = 0; ph < 3; ++ph) {
      dc2 += (dc[ph] / w) * (dc[ph] / w);
      ac += std::abs(2.0 * f1[ph] / w) / 3;
    }
    const double dc_mag = std::sqrt(2.0 / 3.0 * dc2);
    if (cyc >= 1) fit.worst_ac = std::max(fit.worst_ac, std::abs(ac / (a_model / w) - 1));
    fit.worst_dc = std::max(fit.worst_dc, std::abs(dc_mag / (d_model / w) - 1));
  }
  return fit;
}

}  // namespace tcsim::test
