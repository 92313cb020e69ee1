// Unbalanced faults and faults along a line, end to end: the fault currents recorded by a
// running simulation against the sequence-network formulas, a line_fault against a bus fault on a
// manually split line, the Kundur case through the CLI, and the input errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "app/model_builder.hpp"
#include "app/recorder.hpp"
#include "cli_helpers.hpp"
#include "engine/simulator.hpp"
#include "io/case_loader.hpp"
#include "io/input_error.hpp"

using namespace tcsim;
using cplx = std::complex<double>;

namespace {

// G (20 kV, machine on 200 MVA, X''d = X''q = 0.25, X2 = 0.3) - T1 (d on G, yn on H, j0.1) - H -
// line HL (100 km, explicit zero-sequence data) - L: constant-impedance load and a grounded
// 10 Mvar bank. No exciter, no governor, no saturation: at the instant a fault is applied the
// machine is E'' behind Ra + jX''d and the whole network is linear.
const char* kRigHead = R"(name: seq_rig
base: {s_mva: 100, f_hz: 60}
buses:
  - {id: G, v_kv: 20}
  - {id: H, v_kv: 230}
  - {id: L, v_kv: 230}
transformers:
  - {id: T1, from: G, to: H, s_mva: 100, x_pu: 0.1, from_winding: d, to_winding: yn}
loads:
  - {id: LD, bus: L, p_mw: 50, q_mvar: 20, p_model: {z: 1, p: 0}, q_model: {z: 1, p: 0}}
generators:
  - id: G1
    bus: G
    slack: true
    v_pu: 1.02
    machine: {S_mva: 200, V_kv: 20, H_s: 5, Ra_pu: 0.003, Xd_pu: 1.8, Xq_pu: 1.7, Xl_pu: 0.15,
              Xd_p_pu: 0.3, Xq_p_pu: 0.55, Xd_pp_pu: 0.25, Xq_pp_pu: 0.25, Td0_p_s: 8,
              Tq0_p_s: 0.4, Td0_pp_s: 0.03, Tq0_pp_s: 0.05, X2_pu: 0.3}
simulation: {t_end: 0.3}
)";
const char* kRigLine = R"(lines:
  - {id: HL, from: H, to: L, length_km: 100, r_pu_per_km: 0.0001, x_pu_per_km: 0.001, b_pu_per_km: 0.0002,
     r0_pu_per_km: 0.0003, x0_pu_per_km: 0.003, b0_pu_per_km: 0.0002}
shunts:
  - {id: C, bus: L, q_mvar: 10, grounded: true}
)";
// The same line split by hand at 40 km from H: its charging moved to grounded banks at its ends.
const char* kRigSplit = R"(lines:
  - {id: HM, from: H, to: M, length_km: 40, r_pu_per_km: 0.0001, x_pu_per_km: 0.001,
     r0_pu_per_km: 0.0003, x0_pu_per_km: 0.003, b0_pu_per_km: 0}
  - {id: ML, from: M, to: L, length_km: 60, r_pu_per_km: 0.0001, x_pu_per_km: 0.001,
     r0_pu_per_km: 0.0003, x0_pu_per_km: 0.003, b0_pu_per_km: 0}
shunts:
  - {id: C, bus: L, q_mvar: 10, grounded: true}
  - {id: CH, bus: H, q_mvar: 1, grounded: true}
  - {id: CL, bus: L, q_mvar: 1, grounded: true}
)";

// The rig with bus M of the manual split.
std::string split_head() {
  std::string h = kRigHead;
  const std::string l = "  - {id: L, v_kv: 230}\n";
  return h.replace(h.find(l), l.size(), l + "  - {id: M, v_kv: 230}\n");
}

// One directory per test: ctest runs the tests of this file in parallel processes.
std::string write_case(const std::string& name, const std::string& text) {
  const std::string dir =
      test::fresh_dir(std::string("unbalanced_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::create_directories(dir);
  const std::string p = dir + "/" + name;
  std::ofstream(p) << text;
  return p;
}

struct Run {
  io::TimeSeries ts;
  engine::RunResult result;
  app::Model model;
  double at(double t, const std::string& signal, bool after = true) const {
    return test::value_at(ts, t, signal, after);
  }
};

Run run(const std::string& yaml, const std::string& disturbances, const std::vector<std::string>& signals) {
  auto spec = io::load_case(write_case("rig.yaml", yaml), {"disturbances=[" + disturbances + "]"});
  Run r;
  r.model = app::build_model(spec);
  app::Recorder rec(*r.model.system, signals);
  engine::Simulator sim(*r.model.system, {.rtol = 1e-8, .atol = 1e-10, .record_dt = 0.01});
  r.result = sim.run(0.0, spec.simulation.t_end, r.model.y0, r.model.yp0, rec.observer());
  r.ts = rec.series();
  return r;
}

cplx par(cplx a, cplx b) { return a * b / (a + b); }

}  // namespace

TEST(UnbalancedFaults, RecordedCurrentsMatchTheSequenceNetworkFormulas) {
  const std::string yaml = std::string(kRigHead) + kRigLine;
  const cplx j{0, 1};
  const auto fault = [&](const std::string& bus, const std::string& phases, const std::string& z = "") {
    return run(yaml, "{id: F, type: bus_fault, bus: " + bus + ", phases: " + phases + ", t_s: 0.1, duration_s: 0.05" + z + "}",
               {"fault.F.*", "bus.*.v_pu"});
  };
  // Hand reduction at L (system base; machine impedances * 100/200).
  auto r0 = fault("L", "ag");
  ASSERT_TRUE(r0.result.ok) << r0.result.message;
  const auto& pf = r0.model.pf;
  const int L = r0.model.net.bus("L");
  const cplx e = pf.v[L];  // linear network: the pre-fault voltage is the Thevenin voltage
  const cplx zt = j * 0.1, zl = {0.01, 0.1}, zl0 = {0.03, 0.3}, bh = j * 0.01, bh0 = j * 0.01;
  const cplx yl = std::conj(cplx(0.5, 0.2)) / std::norm(e) + j * 0.1;  // load + bank
  auto z_at_l = [&](cplx zgen, cplx yh, cplx zline, cplx yend) { return 1.0 / (1.0 / (zline + par(zgen, 1.0 / yh)) + yend); };
  const cplx z1 = z_at_l(cplx(0.003, 0.25) * 0.5 + zt, bh, zl, bh + yl);
  const cplx z2 = z_at_l(cplx(0.003, 0.3) * 0.5 + zt, bh, zl, bh + yl);
  const cplx z0 = z_at_l(zt, bh0, zl0, bh0 + j * 0.1);  // T1's yn winding grounds H; no load path
  const double tol = 1e-5;
  // Bolted SLG: Ia = 3|E/(Z1 + Z2 + Z0)|.
  const double slg = 3 * std::abs(e / (z1 + z2 + z0));
  EXPECT_NEAR(r0.at(0.1, "fault.F.ia_pu"), slg, tol * slg);
  EXPECT_NEAR(r0.at(0.1, "fault.F.ib_pu"), 0, 1e-9);
  EXPECT_EQ(r0.at(0.1, "fault.F.ia_pu", false), 0.0);  // not yet on
  EXPECT_EQ(r0.at(0.15, "fault.F.ia_pu"), 0.0);        // cleared
  // SLG through Zf = 0.05 + j0.02: Ia = 3|E/(Z1 + Z2 + Z0 + 3Zf)|.
  auto rz = fault("L", "bg", ", r_pu: 0.05, x_pu: 0.02");
  ASSERT_TRUE(rz.result.ok) << rz.result.message;
  const double slgz = 3 * std::abs(e / (z1 + z2 + z0 + 3.0 * cplx(0.05, 0.02)));
  EXPECT_NEAR(rz.at(0.1, "fault.F.ib_pu"), slgz, tol * slgz);
  // Bolted LL b-c: |Ib| = |Ic| = sqrt(3)|E|/|Z1 + Z2|.
  auto rll = fault("L", "bc");
  ASSERT_TRUE(rll.result.ok) << rll.result.message;
  const double ll = std::sqrt(3.0) * std::abs(e) / std::abs(z1 + z2);
  EXPECT_NEAR(rll.at(0.1, "fault.F.ib_pu"), ll, tol * ll);
  EXPECT_NEAR(rll.at(0.1, "fault.F.ic_pu"), ll, tol * ll);
  EXPECT_NEAR(rll.at(0.1, "fault.F.ia_pu"), 0, 1e-9);
  // Bolted LLG b-c-g: I1 = E/(Z1 + Z2 Z0/(Z2 + Z0)), I2 = -I1 Z0/(Z2+Z0), I0 = -I1 Z2/(Z2+Z0).
  auto rllg = fault("L", "bcg");
  ASSERT_TRUE(rllg.result.ok) << rllg.result.message;
  const cplx a = std::polar(1.0, 2 * std::numbers::pi / 3);
  const cplx i1 = e / (z1 + par(z2, z0)), i2 = -i1 * z0 / (z2 + z0), i0 = -i1 * z2 / (z2 + z0);
  const double ib = std::abs(i0 + a * a * i1 + a * i2), ic = std::abs(i0 + a * i1 + a * a * i2);
  EXPECT_NEAR(rllg.at(0.1, "fault.F.ib_pu"), ib, tol * ib);
  EXPECT_NEAR(rllg.at(0.1, "fault.F.ic_pu"), ic, tol * ic);
  // The positive-sequence voltage at the fault: V1 = E (Z2 ∥ Z0)/(Z1 + Z2 ∥ Z0).
  EXPECT_NEAR(rllg.at(0.1, "bus.L.v_pu"), std::abs(e * par(z2, z0) / (z1 + par(z2, z0))), tol);
}

TEST(UnbalancedFaults, DeltaWindingBlocksTheZeroSequence) {
  const std::string yaml = std::string(kRigHead) + kRigLine;
  // At the generator terminal (delta side of T1, ungrounded machine): no zero-sequence path.
  auto slg = run(yaml, "{id: F, type: bus_fault, bus: G, phases: ag, t_s: 0.1, duration_s: 0.05}", {"fault.F.*", "bus.G.v_pu"});
  ASSERT_TRUE(slg.result.ok) << slg.result.message;
  EXPECT_EQ(slg.at(0.1, "fault.F.ia_pu"), 0.0);
  EXPECT_NEAR(slg.at(0.12, "bus.G.v_pu"), slg.at(0.1, "bus.G.v_pu", false), 1e-9);  // nothing happens
  auto llg = run(yaml, "{id: F, type: bus_fault, bus: G, phases: bcg, t_s: 0.1, duration_s: 0.05}", {"fault.F.*", "bus.G.v_pu"});
  auto ll = run(yaml, "{id: F, type: bus_fault, bus: G, phases: bc, t_s: 0.1, duration_s: 0.05}", {"fault.F.*", "bus.G.v_pu"});
  ASSERT_TRUE(llg.result.ok && ll.result.ok);
  EXPECT_GT(ll.at(0.1, "fault.F.ib_pu"), 1.0);
  EXPECT_EQ(llg.ts.rows, ll.ts.rows);  // LLG = LL, bit for bit
}

TEST(UnbalancedFaults, ThreePhaseSpellingsAreOneFault) {
  // phases: abc is the default and the historical bus fault; abcg is the same shunt.
  const std::string yaml = std::string(kRigHead) + kRigLine;
  auto dflt = run(yaml, "{id: F, type: bus_fault, bus: L, t_s: 0.1, duration_cycles: 3}", {"bus.*.v_pu", "fault.F.*"});
  auto abc = run(yaml, "{id: F, type: bus_fault, bus: L, phases: abc, t_s: 0.1, duration_cycles: 3}", {"bus.*.v_pu", "fault.F.*"});
  auto abcg = run(yaml, "{id: F, type: bus_fault, bus: L, phases: abcg, t_s: 0.1, duration_cycles: 3}", {"bus.*.v_pu", "fault.F.*"});
  ASSERT_TRUE(dflt.result.ok && abc.result.ok && abcg.result.ok);
  EXPECT_EQ(dflt.ts.rows, abc.ts.rows);
  EXPECT_EQ(abc.ts.rows, abcg.ts.rows);
  EXPECT_LT(abc.at(0.1, "bus.L.v_pu"), 1e-3);
  EXPECT_NEAR(abc.at(0.1, "fault.F.ia_pu"), abc.at(0.1, "fault.F.ib_pu"), 1e-12);
}

TEST(LineFaults, MatchABusFaultOnAManuallySplitLine) {
  const std::vector<std::string> sig = {"fault.F.ia_pu", "fault.F.ib_pu", "fault.F.ic_pu", "bus.L.v_pu", "bus.H.v_pu", "gen.G1.p_mw"};
  for (const std::string phases : {"ag", "bcg", "abc"}) {
    auto lf = run(std::string(kRigHead) + kRigLine,
                  "{id: F, type: line_fault, branch: HL, distance_km: 40, phases: " + phases + ", r_pu: 0.01, t_s: 0.1, duration_s: 0.08}", sig);
    auto bf = run(split_head() + kRigSplit,
                  "{id: F, type: bus_fault, bus: M, phases: " + phases + ", r_pu: 0.01, t_s: 0.1, duration_s: 0.08}", sig);
    ASSERT_TRUE(lf.result.ok && bf.result.ok) << phases;
    ASSERT_EQ(lf.ts.t.size(), bf.ts.t.size());
    EXPECT_GT(lf.at(0.1, "fault.F.ia_pu") + lf.at(0.1, "fault.F.ib_pu"), 1.0) << phases;
    for (const auto& s : sig) {
      const int jl = lf.ts.column(s), jb = bf.ts.column(s);
      ASSERT_GE(jl, 0);
      ASSERT_GE(jb, 0);
      for (size_t k = 0; k < lf.ts.t.size(); ++k)
        EXPECT_NEAR(lf.ts.rows[k][jl], bf.ts.rows[k][jb], 1e-6 * (1 + std::fabs(bf.ts.rows[k][jb])))
            << phases << " " << s << " t = " << lf.ts.t[k];
    }
  }
}

TEST(LineFaults, LineSignalsAndTripOfTheWholeLine) {
  // A second, healthy line HL2 keeps L fed once HL is open.
  std::string lines = kRigLine;
  const std::string shunts = "shunts:\n";
  lines.insert(lines.find(shunts),
               "  - {id: HL2, from: H, to: L, length_km: 100, r_pu_per_km: 0.0001, x_pu_per_km: 0.001, b_pu_per_km: 0.0002}\n");
  auto r = run(std::string(kRigHead) + lines,
               "{id: F, type: line_fault, branch: HL, distance_pct: 40, phases: abg, t_s: 0.1, duration_cycles: 6},"
               "{id: T, type: branch_trip, branch: HL, t_s: 0.2}",
               {"line.HL.*", "line.HL2.p_mw", "fault.F.*", "bus.HL@40%.v_pu", "bus.L.v_pu"});
  ASSERT_TRUE(r.result.ok) << r.result.message;
  // Before the fault the line carries the load and the bank: flows at its two ends.
  const auto& pfb = r.model.pf.branches[r.model.net.branch("HL")];
  EXPECT_NEAR(r.at(0.1, "line.HL.p_mw", false), pfb.p_from_mw, 1e-6);
  EXPECT_NEAR(r.at(0.1, "line.HL.p_to_mw", false), pfb.p_to_mw, 1e-6);
  EXPECT_GT(r.at(0.15, "fault.F.ia_pu"), 1.0);
  EXPECT_NEAR(r.at(0.15, "fault.F.ic_pu"), 0.0, 1e-9);  // abg: the healthy phase c carries no fault current
  // Tripped: no flow at either end, the dead fault node at zero, HL2 carries the whole load.
  EXPECT_EQ(r.at(0.25, "line.HL.p_mw"), 0.0);
  EXPECT_EQ(r.at(0.25, "line.HL.p_to_mw"), 0.0);
  EXPECT_EQ(r.at(0.25, "bus.HL@40%.v_pu"), 0.0);
  EXPECT_GT(r.at(0.25, "bus.L.v_pu"), 0.9);
  EXPECT_GT(r.at(0.25, "line.HL2.p_mw"), 1.5 * r.at(0.1, "line.HL2.p_mw", false));
}

TEST(LineFaults, KundurLineFaultClearedByTrippingTheLineThroughTheCli) {
  // A two-phase-to-ground fault 100 km from bus 7 on the 7-8 double circuit, cleared after 9
  // cycles by opening the line (both circuits, both sections).
  const std::string out = test::fresh_dir("kundur_line_fault");
  auto r = test::run_cli(
      "run cases/kundur_two_area/st1a.yaml --quiet --out " + out +
      " --set 'disturbances=[{id: F, type: line_fault, branch: L7_8, distance_km: 100, phases: abg, t_s: 1.0, duration_cycles: 9},"
      "{id: T, type: branch_trip, branch: L7_8, t_s: 1.15}]' --set simulation.t_end=3"
      " --set 'record.signals=[fault.F.*, line.L7_8.p_mw, bus.L7_8@100.v_pu, gen.*.omega_pu]'");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto ts = io::read_csv(out + "/timeseries.csv");
  const int ia = ts.column("fault.F.ia_pu"), ic = ts.column("fault.F.ic_pu"), p = ts.column("line.L7_8.p_mw"),
            v = ts.column("bus.L7_8@100.v_pu");
  ASSERT_GE(ia, 0);
  ASSERT_GE(ic, 0);
  ASSERT_GE(p, 0);
  ASSERT_GE(v, 0);
  for (size_t k = 0; k < ts.t.size(); ++k) {
    const double t = ts.t[k];
    if (t > 1.005 && t < 1.145) {
      EXPECT_GT(ts.rows[k][ia], 5.0) << t;  // several pu of fault current on the faulted phases
      EXPECT_NEAR(ts.rows[k][ic], 0.0, 1e-9) << t;  // phase c is not faulted
    }
    if (t > 1.155) {
      EXPECT_EQ(ts.rows[k][ia], 0.0) << t;
      EXPECT_EQ(ts.rows[k][p], 0.0) << t;
      EXPECT_EQ(ts.rows[k][v], 0.0) << t;
    }
  }
}

TEST(LineFaults, InputErrorsNameTheField) {
  const std::string base = std::string(kRigHead) + kRigLine;
  auto error_of = [&](const std::string& disturbance) -> std::string {
    const std::string p = write_case("bad.yaml", base + "disturbances:\n  - " + disturbance + "\n");
    try {
      auto spec = io::load_case(p);
      app::build_model(spec);
    } catch (const io::InputError& e) {
      return e.what();
    }
    return "no error";
  };
  const int line = static_cast<int>(std::count(base.begin(), base.end(), '\n')) + 2;  // the disturbance's line
  const std::string at = "bad.yaml:" + std::to_string(line) + ":";
  auto e = error_of("{id: F, type: bus_fault, bus: L, phases: ac, duration_s: 0.1}");
  EXPECT_NE(e.find("bad.yaml:" + std::to_string(line) + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("disturbances[F].phases"), std::string::npos) << e;
  e = error_of("{id: F, type: line_fault, branch: HL, distance_km: 100, duration_s: 0.1}");
  EXPECT_NE(e.find(at), std::string::npos) << e;
  EXPECT_NE(e.find("disturbances[F].distance_km: must lie inside line 'HL'"), std::string::npos) << e;
  e = error_of("{id: F, type: line_fault, branch: T1, distance_pct: 50, duration_s: 0.1}");
  EXPECT_NE(e.find(at), std::string::npos) << e;
  EXPECT_NE(e.find("disturbances[F].branch: 'T1' is a transformer"), std::string::npos) << e;
  e = error_of("{id: F, type: line_fault, branch: HL, duration_s: 0.1}");
  EXPECT_NE(e.find("exactly one of distance_km and distance_pct"), std::string::npos) << e;
  e = error_of("{id: F, type: bus_fault, bus: L, distance_km: 3, duration_s: 0.1}");
  EXPECT_NE(e.find("disturbances[F].distance_km: only applies to line_fault"), std::string::npos) << e;
}
