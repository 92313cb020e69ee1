// Positive-sequence equivalent of a shunt fault: the impedance Z_eq that, connected from the
// fault point to ground in the positive-sequence network, draws the positive-sequence fault
// current I1 = V1 / Z_eq, given the negative- and zero-sequence Thevenin impedances Z2, Z0 there
// (grid/sequence_network.hpp), and the ratios that recover the phase currents from I1.
//
// Connections of the sequence networks (Grainger & Stevenson, Power System Analysis, ch. 12;
// Anderson, Analysis of Faulted Power Systems, ch. 3, with Zf in each faulted phase and Zg in
// the common path to ground; Kundur §13.4):
//   three-phase (abc, abcg), Zf per phase:  Z_eq = Zf                 (balanced: no I2, I0)
//   SLG (ag, bg, cg), Zf to ground:         Z_eq = Z2 + Z0 + 3Zf,      I2 = I0 = I1
//   LL (bc, ca, ab), Zf between phases:     Z_eq = Z2 + Zf,            I2 = -I1, I0 = 0
//   LLG (bcg, cag, abg), Zf per phase, Zg:  Z_eq = Zf + (Z2 + Zf) ∥ (Z0 + Zf + 3Zg)
//       I2 = -I1 (Z0 + Zf + 3Zg) / (Z2 + Z0 + 2Zf + 3Zg),  I0 = -I1 (Z2 + Zf) / (same)
// (with Zf = 0 the LLG form is the textbook Z2 ∥ (Z0 + 3Zg); the leading Zf is the phase
// impedance the positive-sequence current also passes). For SLG the ground impedance Zg adds to
// Zf. The sequence quantities are those of the symmetric phase (a for ag, bc, bcg; b for bg,
// ca, cag; c for cg, ab, abg); which phase that is does not change Z_eq, so in the
// positive-sequence network every SLG (LL, LLG) looks the same. An empty Z2 or Z0 is an open
// sequence network (no path): an SLG without zero-sequence path draws nothing and an LLG
// becomes an LL through 2Zf. Negative-sequence braking torque on machines is not represented:
// the machines see only the positive-sequence effect of the fault.
#pragma once

#include <array>
#include <complex>
#include <optional>
#include <string>

namespace tcsim::grid {

enum class FaultKind { ThreePhase, LineGround, LineLine, LineLineGround };

struct FaultPhases {
  FaultKind kind = FaultKind::ThreePhase;
  int symmetric = 0;  // 0 = a, 1 = b, 2 = c
};

// "abc", "abcg", "ag", "bg", "cg", "ab", "bc", "ca", "abg", "bcg", "cag"; throws std::invalid_argument.
FaultPhases parse_fault_phases(const std::string& phases);

struct FaultEquivalent {
  std::complex<double> y{};        // admittance 1/Z_eq of the positive-sequence fault shunt
  std::array<double, 3> gain{};    // |I_a|, |I_b|, |I_c| = gain * |I1|
};

// zf: fault impedance (per phase; to ground for SLG; between phases for LL), zg: ground-path
// impedance. A three-phase fault keeps Zf as given, except that a bolted one (|Zf| < 1e-6 pu)
// uses 1e-6 pu, because the algebraic network equations need a finite admittance.
FaultEquivalent fault_equivalent(FaultPhases phases, std::complex<double> zf, std::complex<double> zg,
                                 std::optional<std::complex<double>> z2,
                                 std::optional<std::complex<double>> z0);

}  // namespace tcsim::grid
