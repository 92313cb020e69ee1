#include "machines/sync_machine_params.hpp"

#include <fmt/format.h>

#include <cmath>
#include <tuple>
#include <utility>

namespace tcsim::machines {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw MachineDataError("synchronous machine data: " + what);
}

// One axis of the equivalent circuit: mutual L_a, the slow rotor winding (fd or 1q) and the fast
// one (1d or 2q). Times in per unit (seconds × ω_base), so R = L / τ.
struct AxisCircuit {
  double L_a, L_slow, R_slow, L_fast, R_fast;
};

// Exact inversion of the operational inductance (header comment). X = synchronous, Xp, Xpp =
// transient, subtransient; t0p, t0pp = open-circuit time constants in pu time.
AxisCircuit axis_from_standard(const char* ax, double X, double Xp, double Xpp, double Xl, double t0p,
                               double t0pp) {
  const double l = Xl, L = X, a = X - Xl;
  const double tp = Xp * t0p / X;     // short-circuit transient:   L' = L T'/T'0       (Kundur eq. 4.14)
  const double tpp = Xpp * t0pp / Xp;  // short-circuit subtransient: L''/L' = T''/T''0 (4.15 / 4.14)
  // L_d(s) = L N(s)/D(s); denominator and numerator coefficients in s and s².
  const double d1 = t0p + t0pp, d2 = t0p * t0pp;
  const double n1 = tp + tpp, n2 = tp * tpp;
  // L_d(s) - L_l = L_a M(s)/D(s) with M = (L N - l D)/L_a = (1 + s τ_slow)(1 + s τ_fast).
  const double m1 = (L * n1 - l * d1) / a, m2 = (L * n2 - l * d2) / a;
  const double disc = m1 * m1 - 4 * m2;
  require(m2 > 0 && m1 > 0 && disc > 0,
          fmt::format("{}-axis reactances and time constants admit no two-winding rotor circuit "
                      "(T'{}0 > T'{} > T''{}0 > T''{} must interlace)", ax, ax, ax, ax, ax));
  const double tau_slow = 0.5 * (m1 + std::sqrt(disc)), tau_fast = m2 / tau_slow;
  // Rotor admittance (D - M)/(L_a M) = k_slow s/(1 + s τ_slow) + k_fast s/(1 + s τ_fast), where
  // each term is one winding s/(R + sL): k = 1/R, τ = L/R. Residues from D at s = -1/τ.
  auto D_scaled = [&](double tau) { return tau * tau - d1 * tau + d2; };  // τ² D(-1/τ)
  const double k_slow = -D_scaled(tau_slow) / (a * (tau_slow - tau_fast));
  const double k_fast = -D_scaled(tau_fast) / (a * (tau_fast - tau_slow));
  require(k_slow > 0 && k_fast > 0,
          fmt::format("{}-axis data give a negative rotor resistance (check X'{}, X''{}, T'{}0, T''{}0)", ax,
                      ax, ax, ax, ax));
  return {a, tau_slow / k_slow, 1 / k_slow, tau_fast / k_fast, 1 / k_fast};
}

// Kundur's classical approximations (eqs. 4.16-4.23), inverted: each open-circuit time constant
// is the one winding's own (the other's resistance taken as zero or infinite), L'  = L_l + L_a ‖
// L_slow and L'' = L_l + L_a ‖ L_slow ‖ L_fast.
AxisCircuit axis_classical(double X, double Xp, double Xpp, double Xl, double t0p, double t0pp) {
  const double a = X - Xl;
  const double L_slow = 1 / (1 / (Xp - Xl) - 1 / a);               // from L' - L_l = a ‖ L_slow
  const double L_fast = 1 / (1 / (Xpp - Xl) - 1 / a - 1 / L_slow);  // from L'' - L_l = a ‖ L_slow ‖ L_fast
  const double R_slow = (a + L_slow) / t0p;                          // T'_0 = T1 = (L_a + L_slow)/R_slow
  const double R_fast = (L_fast + a * L_slow / (a + L_slow)) / t0pp; // T''_0 = T3
  return {a, L_slow, R_slow, L_fast, R_fast};
}

// Roots of 1 + s c1 + s² c2 = (1 + s T_a)(1 + s T_b), T_a ≥ T_b.
std::pair<double, double> factor(double c1, double c2) {
  const double r = std::sqrt(c1 * c1 - 4 * c2);
  const double Ta = 0.5 * (c1 + r);
  return {Ta, c2 / Ta};
}

}  // namespace

void validate(const SyncMachineParams& p) {
  require(p.S_mva > 0 && p.V_kv > 0, "S_mva and V_kv must be > 0");
  require(p.H_s > 0, fmt::format("H_s = {} must be > 0", p.H_s));
  require(p.D_pu >= 0 && p.Ra_pu >= 0, "D_pu and Ra_pu must be >= 0");
  require(p.Xl_pu > 0, "Xl_pu must be > 0");
  require(p.Xd_pu > p.Xd_p_pu && p.Xd_p_pu > p.Xd_pp_pu && p.Xd_pp_pu > p.Xl_pu,
          fmt::format("need Xd_pu > Xd_p_pu > Xd_pp_pu > Xl_pu, got {} > {} > {} > {}", p.Xd_pu, p.Xd_p_pu,
                      p.Xd_pp_pu, p.Xl_pu));
  require(p.Xq_pu > p.Xq_p_pu && p.Xq_p_pu > p.Xq_pp_pu && p.Xq_pp_pu > p.Xl_pu,
          fmt::format("need Xq_pu > Xq_p_pu > Xq_pp_pu > Xl_pu, got {} > {} > {} > {}", p.Xq_pu, p.Xq_p_pu,
                      p.Xq_pp_pu, p.Xl_pu));
  require(p.Td0_p_s > 0 && p.Td0_pp_s > 0 && p.Tq0_p_s > 0 && p.Tq0_pp_s > 0, "time constants must be > 0");
  require(p.Td0_p_s > p.Td0_pp_s,
          fmt::format("need Td0_p_s > Td0_pp_s, got {} <= {}", p.Td0_p_s, p.Td0_pp_s));
  require(p.Tq0_p_s > p.Tq0_pp_s,
          fmt::format("need Tq0_p_s > Tq0_pp_s, got {} <= {}", p.Tq0_p_s, p.Tq0_pp_s));
  require(p.Asat >= 0 && p.Bsat >= 0 && p.psiT1_pu > 0, "Asat, Bsat must be >= 0 and psiT1_pu > 0");
  require(p.mechanical_input == "power" || p.mechanical_input == "torque",
          fmt::format("mechanical_input '{}' must be power or torque", p.mechanical_input));
  require(p.parameter_conversion == "exact" || p.parameter_conversion == "classical",
          fmt::format("parameter_conversion '{}' must be exact or classical", p.parameter_conversion));
}

FundamentalParams to_fundamental(const SyncMachineParams& p, double f_hz) {
  validate(p);
  require(f_hz > 0, "nominal frequency must be > 0");
  FundamentalParams f;
  f.omega_base = 2 * M_PI * f_hz;
  f.L_l = p.Xl_pu;
  f.R_a = p.Ra_pu;
  const double wb = f.omega_base;
  const bool classical = p.parameter_conversion == "classical";
  const auto d = classical ? axis_classical(p.Xd_pu, p.Xd_p_pu, p.Xd_pp_pu, p.Xl_pu, wb * p.Td0_p_s, wb * p.Td0_pp_s)
                           : axis_from_standard("d", p.Xd_pu, p.Xd_p_pu, p.Xd_pp_pu, p.Xl_pu, wb * p.Td0_p_s, wb * p.Td0_pp_s);
  const auto q = classical ? axis_classical(p.Xq_pu, p.Xq_p_pu, p.Xq_pp_pu, p.Xl_pu, wb * p.Tq0_p_s, wb * p.Tq0_pp_s)
                           : axis_from_standard("q", p.Xq_pu, p.Xq_p_pu, p.Xq_pp_pu, p.Xl_pu, wb * p.Tq0_p_s, wb * p.Tq0_pp_s);
  f.L_adu = d.L_a;
  f.L_fd = d.L_slow;
  f.R_fd = d.R_slow;
  f.L_1d = d.L_fast;
  f.R_1d = d.R_fast;
  f.L_aqu = q.L_a;
  f.L_1q = q.L_slow;
  f.R_1q = q.R_slow;
  f.L_2q = q.L_fast;
  f.R_2q = q.R_fast;
  return f;
}

StandardParams to_standard(const FundamentalParams& f) {
  const double wb = f.omega_base, l = f.L_l;
  StandardParams s{};
  // One axis through Kundur's T1..T6 (eq. 4.12, times in pu), then the exact poles and zeros.
  auto axis = [&](double a, double Lf, double Rf, double L1, double R1, double& X, double& Xp, double& Xpp,
                  double& T0p, double& T0pp, double& Tp, double& Tpp) {
    const double T1 = (a + Lf) / Rf;
    const double T2 = (a + L1) / R1;
    const double T3 = (L1 + a * Lf / (a + Lf)) / R1;
    const double T4 = (Lf + a * l / (a + l)) / Rf;
    const double T5 = (L1 + a * l / (a + l)) / R1;
    const double T6 = (L1 + a * Lf * l / (a * l + a * Lf + Lf * l)) / R1;
    std::tie(T0p, T0pp) = factor(T1 + T2, T1 * T3);  // poles  (Kundur eq. 4.13, denominator)
    std::tie(Tp, Tpp) = factor(T4 + T5, T4 * T6);    // zeros  (numerator)
    X = a + l;
    Xp = X * Tp / T0p;                                      // Kundur eq. 4.14
    Xpp = l + a * Lf * L1 / (a * Lf + a * L1 + Lf * L1);   // L_d(s → ∞) of the circuit
    T0p /= wb;
    T0pp /= wb;
    Tp /= wb;
    Tpp /= wb;
  };
  axis(f.L_adu, f.L_fd, f.R_fd, f.L_1d, f.R_1d, s.Xd, s.Xd_p, s.Xd_pp, s.Td0_p_s, s.Td0_pp_s, s.Td_p_s, s.Td_pp_s);
  axis(f.L_aqu, f.L_1q, f.R_1q, f.L_2q, f.R_2q, s.Xq, s.Xq_p, s.Xq_pp, s.Tq0_p_s, s.Tq0_pp_s, s.Tq_p_s, s.Tq_pp_s);
  return s;
}

}  // namespace tcsim::machines
