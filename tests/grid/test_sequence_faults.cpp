// Unbalanced faults in the positive-sequence formulation: the fault equivalents against the
// textbook sequence-network formulas and a phase-domain solution, and the negative/zero-sequence
// Thevenin impedances against a hand reduction of a small network.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "grid/fault_equivalent.hpp"
#include "grid/faulted_line.hpp"
#include "grid/network.hpp"
#include "grid/power_flow.hpp"
#include "grid/sequence_network.hpp"
#include "spec_builders.hpp"

using namespace tcsim::grid;
using cplx = std::complex<double>;

namespace {

const cplx a = std::polar(1.0, 2 * std::numbers::pi / 3), a2 = a * a;
const cplx E{1.02, 0.1};  // pre-fault (Thevenin) voltage at the fault point
const cplx Z1{0.01, 0.21}, Z2{0.015, 0.24}, Z0{0.03, 0.35};

// Phase currents |Ia|, |Ib|, |Ic| from the equivalent: I1 = E / (Z1 + Z_eq).
std::array<double, 3> phase_currents(const FaultEquivalent& eq) {
  const cplx i1 = eq.y == cplx{} ? cplx{} : E / (Z1 + 1.0 / eq.y);
  return {eq.gain[0] * std::abs(i1), eq.gain[1] * std::abs(i1), eq.gain[2] * std::abs(i1)};
}

// Independent check in the phase domain: Thevenin V = E_abc - Z_abc I with Z_abc = A diag(Z0,
// Z1, Z2) A^-1, and the fault as a phase-domain admittance Yf (I = Yf V):
// I = (1 + Yf Z_abc)^-1 Yf E_abc.
std::array<double, 3> phase_domain(const Eigen::Matrix3cd& yf) {
  Eigen::Matrix3cd A;
  A << 1, 1, 1, 1, a2, a, 1, a, a2;
  const Eigen::Matrix3cd zabc = A * Eigen::Vector3cd(Z0, Z1, Z2).asDiagonal() * A.inverse();
  const Eigen::Vector3cd eabc = A * Eigen::Vector3cd(0, E, 0);
  const Eigen::Matrix3cd m = Eigen::Matrix3cd::Identity() + yf * zabc;
  const Eigen::Vector3cd i = m.partialPivLu().solve(yf * eabc);
  return {std::abs(i[0]), std::abs(i[1]), std::abs(i[2])};
}

void expect_currents(const std::array<double, 3>& got, const std::array<double, 3>& want, const char* what) {
  for (int p = 0; p < 3; ++p) EXPECT_NEAR(got[p], want[p], 1e-12 * (1 + want[p])) << what << " phase " << "abc"[p];
}

}  // namespace

TEST(FaultEquivalent, BoltedFaultsMatchTheSequenceNetworkFormulas) {
  // SLG a-g (Grainger & Stevenson ch. 12): Ia1 = Ia2 = Ia0 = E/(Z1+Z2+Z0), Ia = 3 Ia1.
  const auto slg = phase_currents(fault_equivalent(parse_fault_phases("ag"), {}, {}, Z2, Z0));
  expect_currents(slg, {3 * std::abs(E / (Z1 + Z2 + Z0)), 0, 0}, "ag");
  // LL b-c: |Ib| = |Ic| = sqrt(3) |E| / |Z1 + Z2|, Ia = 0.
  const double ill = std::sqrt(3.0) * std::abs(E) / std::abs(Z1 + Z2);
  expect_currents(phase_currents(fault_equivalent(parse_fault_phases("bc"), {}, {}, Z2, Z0)), {0, ill, ill}, "bc");
  // LLG b-c-g: Ia1 = E/(Z1 + Z2 Z0/(Z2+Z0)), Ia2 = -Ia1 Z0/(Z2+Z0), Ia0 = -Ia1 Z2/(Z2+Z0).
  const cplx i1 = E / (Z1 + Z2 * Z0 / (Z2 + Z0)), i2 = -i1 * Z0 / (Z2 + Z0), i0 = -i1 * Z2 / (Z2 + Z0);
  expect_currents(phase_currents(fault_equivalent(parse_fault_phases("bcg"), {}, {}, Z2, Z0)),
                  {0, std::abs(i0 + a2 * i1 + a * i2), std::abs(i0 + a * i1 + a2 * i2)}, "bcg");
  // The faulted phases decide only where the currents appear.
  const auto cg = phase_currents(fault_equivalent(parse_fault_phases("cg"), {}, {}, Z2, Z0));
  expect_currents(cg, {0, 0, slg[0]}, "cg");
  const auto ab = phase_currents(fault_equivalent(parse_fault_phases("ab"), {}, {}, Z2, Z0));
  expect_currents(ab, {ill, ill, 0}, "ab");
  // Three-phase: Zf as given, 1e-6 pu when bolted (the historical bus_fault behaviour).
  EXPECT_EQ(fault_equivalent(parse_fault_phases("abc"), {}, {}, {}, {}).y, 1.0 / cplx(1e-6, 0.0));
  EXPECT_EQ(fault_equivalent(parse_fault_phases("abcg"), {0.0, 0.05}, {}, Z2, Z0).y, 1.0 / cplx(0.0, 0.05));
  EXPECT_THROW(parse_fault_phases("ac"), std::invalid_argument);
}

TEST(FaultEquivalent, FaultImpedancesMatchAPhaseDomainSolution) {
  const cplx zf{0.02, 0.01}, zg{0.05, 0.0};
  const cplx yf = 1.0 / zf, yg = 1.0 / zg;
  // SLG a-g through Zf: textbook I = 3E/(Z1+Z2+Z0+3Zf); phase domain Yf = diag(1/Zf, 0, 0).
  Eigen::Matrix3cd y = Eigen::Matrix3cd::Zero();
  y(0, 0) = yf;
  const auto slg = phase_currents(fault_equivalent(parse_fault_phases("ag"), zf, {}, Z2, Z0));
  expect_currents(slg, phase_domain(y), "ag, Zf");
  EXPECT_NEAR(slg[0], 3 * std::abs(E / (Z1 + Z2 + Z0 + 3.0 * zf)), 1e-12);
  // LL b-c through Zf between the phases: |Ib| = sqrt(3)|E|/|Z1+Z2+Zf|.
  y.setZero();
  y(1, 1) = y(2, 2) = yf;
  y(1, 2) = y(2, 1) = -yf;
  const auto ll = phase_currents(fault_equivalent(parse_fault_phases("bc"), zf, {}, Z2, Z0));
  expect_currents(ll, phase_domain(y), "bc, Zf");
  EXPECT_NEAR(ll[1], std::sqrt(3.0) * std::abs(E) / std::abs(Z1 + Z2 + zf), 1e-12);
  // LLG b-c-g: Zf in each phase to a common point, Zg from it to ground (Kron-reduced).
  y.setZero();
  const cplx k = yf * yf / (2.0 * yf + yg);
  y(1, 1) = y(2, 2) = yf - k;
  y(1, 2) = y(2, 1) = -k;
  expect_currents(phase_currents(fault_equivalent(parse_fault_phases("bcg"), zf, zg, Z2, Z0)), phase_domain(y), "bcg, Zf, Zg");
  // abg: the same currents on phases a, b.
  const auto abg = phase_currents(fault_equivalent(parse_fault_phases("abg"), zf, zg, Z2, Z0));
  const auto bcg = phase_currents(fault_equivalent(parse_fault_phases("bcg"), zf, zg, Z2, Z0));
  expect_currents(abg, {bcg[1], bcg[2], 0}, "abg");
}

TEST(FaultEquivalent, NoZeroSequencePath) {
  // SLG with an open zero-sequence network draws nothing; LLG becomes LL.
  const auto slg = fault_equivalent(parse_fault_phases("ag"), {}, {}, Z2, std::nullopt);
  EXPECT_EQ(slg.y, cplx{});
  expect_currents(phase_currents(slg), {0, 0, 0}, "ag, no Z0");
  const auto llg = fault_equivalent(parse_fault_phases("bcg"), {}, {}, Z2, std::nullopt);
  const auto ll = fault_equivalent(parse_fault_phases("bc"), {}, {}, Z2, Z0);
  EXPECT_EQ(llg.y, ll.y);
  expect_currents(phase_currents(llg), phase_currents(ll), "bcg = bc");
}

namespace {

// G (20 kV, machine on 200 MVA) - T1 (d on G, yn on H) - H - line HL (100 km) - L (load, grounded
// capacitor bank), 100 MVA base.
tcsim::io::CaseSpec rig(const std::string& from_winding = "d", bool gen_grounded = false) {
  using namespace tcsim::grid::test;
  tcsim::io::CaseSpec c;
  c.buses = {bus("G", 20), bus("H"), bus("L")};
  c.lines = {line_km("HL", "H", "L", 100, 0.0001, 0.001, 0.0002, 1)};
  auto t = transformer("T1", "G", "H", 100, 0.0, 0.1);
  t.from_winding = from_winding;
  c.transformers = {t};
  auto sh = shunt("C", "L", 10);
  sh.grounded = true;
  c.shunts = {sh};
  c.loads = {load("LD", "L", 50, 20)};
  auto g = generator("G1", "G", 0, 1.02, true);
  tcsim::machines::SyncMachineParams m;
  m.S_mva = 200;
  m.V_kv = 20;
  m.Ra_pu = 0.003;
  m.X2_pu = 0.3;
  m.neutral_grounded = gen_grounded;
  m.Xn_pu = 0.05;
  g.machine = m;
  c.generators = {g};
  return c;
}

cplx par(cplx a, cplx b) { return a * b / (a + b); }

}  // namespace

TEST(SequenceNetworks, TheveninImpedancesMatchAHandReduction) {
  const Network net = build_network(rig());
  const PowerFlowResult pf = solve_power_flow(net);
  const int G = net.bus("G"), H = net.bus("H"), L = net.bus("L");
  const cplx j{0, 1};
  // System base: machine z * 100/200; line 100 km: z1 = 0.01 + j0.1, b = 0.02; defaults
  // z0 = 3 z1, b0 = 0.6 b; transformer j0.1.
  const cplx zg2 = cplx(0.003, 0.3) * 0.5, zt = j * 0.1, zl = {0.01, 0.1}, zl0 = 3.0 * zl;
  const cplx bh = j * 0.01, bh0 = j * 0.006;
  const cplx yload = std::conj(cplx(0.5, 0.2)) / std::norm(pf.v[L]), ycap = j * 0.1;
  // Negative sequence at L: the machine through T1 and the line, charging at H, then the
  // line's far-end charging, the load and the bank at L.
  const cplx zh2 = par(zg2 + zt, 1.0 / bh);
  const cplx z2_l = 1.0 / (1.0 / (zl + zh2) + bh + yload + ycap);
  const auto neg = negative_sequence_network(net, pf.v);
  EXPECT_NEAR(std::abs(*thevenin_impedance(neg, L) - z2_l), 0, 1e-12);
  // At G: the machine in parallel with the network seen through T1.
  const cplx z2_g = par(zg2, zt + par(1.0 / bh, zl + 1.0 / (bh + yload + ycap)));
  EXPECT_NEAR(std::abs(*thevenin_impedance(neg, G) - z2_g), 0, 1e-12);
  // Zero sequence: the yn winding of T1 grounds H through its leakage; no load path.
  const auto zero = zero_sequence_network(net);
  const cplx z0_l = 1.0 / (1.0 / (zl0 + 1.0 / (1.0 / zt + bh0)) + bh0 + ycap);
  EXPECT_NEAR(std::abs(*thevenin_impedance(zero, L) - z0_l), 0, 1e-12);
  EXPECT_NEAR(std::abs(*thevenin_impedance(zero, H) - par(zt, 1.0 / (bh0 + 1.0 / (zl0 + 1.0 / (bh0 + ycap))))), 0, 1e-12);
  // The delta winding blocks the zero sequence: no path at the generator terminal.
  EXPECT_FALSE(thevenin_impedance(zero, G).has_value());
  // yn-yn passes it: at G, T1 in series with everything beyond H.
  const auto pass = zero_sequence_network(build_network(rig("yn")));
  EXPECT_NEAR(std::abs(*thevenin_impedance(pass, G) - (zt + 1.0 / (bh0 + 1.0 / (zl0 + 1.0 / (bh0 + ycap))))), 0, 1e-12);
  // Ungrounded wye: open both sides, H grounded only through the line's charging and the bank.
  const auto open = zero_sequence_network(build_network(rig("y")));
  EXPECT_FALSE(thevenin_impedance(open, G).has_value());
  EXPECT_NEAR(std::abs(*thevenin_impedance(open, H) - 1.0 / (bh0 + 1.0 / (zl0 + 1.0 / (bh0 + ycap)))), 0, 1e-12);
  // A grounded machine neutral gives the terminal bus a path: Ra + j(X0 + 3Xn), X0 = Xl (0.2 default).
  const auto grounded = zero_sequence_network(build_network(rig("d", true)));
  EXPECT_NEAR(std::abs(*thevenin_impedance(grounded, G) - cplx(0.003, 0.2 + 3 * 0.05) * 0.5), 0, 1e-12);
}

TEST(SequenceNetworks, SplitLineIsTheLineWhenUnfaulted) {
  // With the fault node reduced away, the split line's two-port is the original pi.
  const Network net = build_network(rig());
  const int hl = net.branch("HL");
  const Network split = with_split(net, split_line(net, hl, 0.4), "HL@40");
  const auto y = net.ybus(), ys = split.ybus();
  const int n = static_cast<int>(net.buses.size()), f = n;  // the node is the last bus
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const cplx kron = ys.coeff(r, c) - ys.coeff(r, f) * ys.coeff(f, c) / ys.coeff(f, f);
      EXPECT_NEAR(std::abs(kron - y.coeff(r, c)), 0, 1e-12) << r << "," << c;
    }
  EXPECT_EQ(split.branches[hl].in_service, false);  // replaced by its sections
  EXPECT_THROW(split_line(net, net.branch("T1"), 0.5), NetworkError);
  EXPECT_THROW(split_line(net, hl, 1.0), NetworkError);
}
