// System tests on the reconstructed three-area six-machine system of Rai, Gokaraju & Faried
// (IEEE Trans. Power Delivery 28(3), 2013), cases/three_area (issue 7): the power flow of each
// case meets the paper's Table II 7-9 flows and the 1 ± 0.03 pu voltage band of Section III, the
// undisturbed system holds flat, and the linearisation has Table I's modal structure.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iostream>

#include "analysis/modal.hpp"
#include "modal_helpers.hpp"
#include "app/model_builder.hpp"
#include "app/recorder.hpp"
#include "engine/simulator.hpp"
#include "flat_run.hpp"
#include "io/case_loader.hpp"

using namespace tcsim;
using namespace tcsim::test;

namespace {

std::string case_path(const std::string& name) {
  return std::string(TCSIM_SOURCE_DIR) + "/cases/three_area/" + name;
}

double branch_p_from(const grid::PowerFlowResult& pf, const std::string& id) {
  for (const auto& b : pf.branches)
    if (b.id == id) return b.p_from_mw;
  ADD_FAILURE() << "no branch " << id;
  return NAN;
}

double branch_p_to(const grid::PowerFlowResult& pf, const std::string& id) {
  for (const auto& b : pf.branches)
    if (b.id == id) return b.p_to_mw;
  ADD_FAILURE() << "no branch " << id;
  return NAN;
}

double bus_v(const grid::PowerFlowResult& pf, const std::string& id) {
  for (const auto& b : pf.buses)
    if (b.id == id) return b.v_pu;
  ADD_FAILURE() << "no bus " << id;
  return NAN;
}


struct FlowCase {
  const char* file;
  double flow_mw;  // paper Table II, "approximate power flow on line 7-9"
};

}  // namespace

class ThreeAreaPowerFlow : public ::testing::TestWithParam<FlowCase> {};

// Table II's "approximate power flow on line 7-9" is, in the reconstruction, the area-2 balance:
// Table III's bus-9 load against G3 + G4 = 1420 MW plus area 2's own losses. That is the flow
// received at bus 9 (both circuits), and it must come within ±15 MW of Table II. At bus 7 the
// flow is larger by the corridor's series losses ([R]'s r = 0.053 Ω/km over 400 km: ~47 MW at
// 415 MW), so there it must lie between Table II - 10 MW and Table II + 50 MW.
TEST_P(ThreeAreaPowerFlow, MeetsTableIIFlowAndVoltageBand) {
  const auto c = GetParam();
  const auto spec = io::load_case(case_path(c.file));
  const auto m = app::build_model(spec);
  const double at7 = branch_p_from(m.pf, "L7_9a") + branch_p_from(m.pf, "L7_9b");
  const double at9 = -(branch_p_to(m.pf, "L7_9a") + branch_p_to(m.pf, "L7_9b"));
  EXPECT_NEAR(at9, c.flow_mw, 15.0) << c.file;
  EXPECT_GT(at7, c.flow_mw - 10.0) << c.file;
  EXPECT_LT(at7, c.flow_mw + 50.0) << c.file;
  EXPECT_GT(at7, at9) << "the corridor has losses";
  EXPECT_NEAR(branch_p_from(m.pf, "L7_9a"), branch_p_from(m.pf, "L7_9b"), 1e-6) << "identical circuits";
  for (const char* b : {"7", "9", "14"}) {
    EXPECT_NEAR(bus_v(m.pf, b), 1.0, 0.03) << c.file << " bus " << b;
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, ThreeAreaPowerFlow,
                         ::testing::Values(FlowCase{"A.yaml", 415}, FlowCase{"B.yaml", 415},
                                           FlowCase{"C.yaml", 220}, FlowCase{"D.yaml", -180},
                                           FlowCase{"E.yaml", 415}),
                         [](const auto& info) { return std::string(1, info.param.file[0]); });

TEST(ThreeArea, UndisturbedHoldsFlatFor20s) {
  const auto spec = io::load_case(case_path("network.yaml"));
  expect_holds_flat(spec, {"gen.*.delta_deg", "gen.*.omega_pu", "line.L7_9a.p_mw",
                                "line.L7_9b.p_mw", "line.L14_7.p_mw", "bus.*.v_pu"}, 20.0);
}

// Paper Table I: three local modes 1.06-1.22 Hz, inter-area mode 1 at 0.78 Hz and mode 2 at
// 0.47 Hz (area 2 against areas 1 + 3). Bands here are wide enough for a reconstruction and
// narrow enough to keep the structure: local 0.95-1.35 Hz, mode 1 0.65-0.95 Hz, mode 2
// 0.35-0.60 Hz, every one of them damped.
TEST(ThreeArea, ModalStructureOfTableI) {
  const auto spec = io::load_case(case_path("network.yaml"));
  auto m = app::build_model(spec);
  const auto modes = analysis::modal_analysis(analysis::linearise(*m.system, 0.0, m.y0));
  const auto em = electromechanical(modes);
  auto w = [&](int i, const char* g) { return speed_shape(modes, i, g); };
  // TCSIM_PRINT_MODES=1 prints the speed mode shapes (magnitude relative to the largest, phase
  // relative to G1), for the case notes.
  if (std::getenv("TCSIM_PRINT_MODES")) {
    for (int i : em) {
      const auto& md = modes.modes[i];
      std::cout << md.real << " " << md.imag << " " << md.freq_hz << " Hz " << md.damping_pct << " %:";
      double big = 0;
      for (const char* g : {"G1", "G2", "G3", "G4", "G5", "G6"}) big = std::max(big, std::abs(w(i, g)));
      for (const char* g : {"G1", "G2", "G3", "G4", "G5", "G6"})
        std::cout << " " << g << " " << std::abs(w(i, g)) / big << "∠"
                  << std::arg(w(i, g) / w(i, "G1")) * 180 / 3.141592653589793;
      std::cout << "\n";
    }
  }
  ASSERT_EQ(em.size(), 5u) << analysis::mode_summary(modes);
  const auto& slow = modes.modes[em[0]];
  const auto& mid = modes.modes[em[1]];
  EXPECT_GT(slow.freq_hz, 0.35);
  EXPECT_LT(slow.freq_hz, 0.60);
  EXPECT_GT(mid.freq_hz, 0.65);
  EXPECT_LT(mid.freq_hz, 0.95);
  for (int k = 2; k < 5; ++k) {
    EXPECT_GT(modes.modes[em[k]].freq_hz, 0.95);
    EXPECT_LT(modes.modes[em[k]].freq_hz, 1.35);
  }
  for (int i : em) EXPECT_LT(modes.modes[i].real, 0.0) << modes.modes[i].freq_hz << " Hz";

  // Mode 2 (slowest): led by area 2, G3 and G4 together, each swinging at least 4 times as much
  // as any machine of areas 1 and 3. [R] Table I / Fig. 7 have area 2 against areas 1 + 3; in the
  // reconstruction (Kundur's constant-current P loads) areas 1 and 3 take part only weakly and
  // 25-85° off G3 rather than in opposition: area 2 swings mostly against its own
  // voltage-dependent load at bus 9. With constant-power P loads the shape becomes area 2 against
  // areas 1 + 3 (0.48 Hz, 37 %), but case A then loses synchronism; see network.yaml.
  const int s = em[0];
  EXPECT_GT(phase_cos(w(s, "G3"), w(s, "G4")), 0.9);
  for (const char* g : {"G1", "G2", "G5", "G6"}) {
    EXPECT_LT(4 * std::abs(w(s, g)), std::abs(w(s, "G3"))) << g;
    EXPECT_LT(4 * std::abs(w(s, g)), std::abs(w(s, "G4"))) << g;
  }
  // Mode 1: area 1 against area 3, each area's machines together.
  const int q = em[1];
  EXPECT_GT(phase_cos(w(q, "G1"), w(q, "G2")), 0.7);
  EXPECT_GT(phase_cos(w(q, "G5"), w(q, "G6")), 0.7);
  EXPECT_LT(phase_cos(w(q, "G1"), w(q, "G5")), -0.7);
  // Local modes: one per area, its two machines against each other.
  int per_area[3] = {0, 0, 0};
  const char* pairs[3][2] = {{"G1", "G2"}, {"G3", "G4"}, {"G5", "G6"}};
  for (int k = 2; k < 5; ++k) {
    int a = 0;
    double best = 0;
    for (int p = 0; p < 3; ++p) {
      const double mag = std::abs(w(em[k], pairs[p][0])) + std::abs(w(em[k], pairs[p][1]));
      if (mag > best) best = mag, a = p;
    }
    ++per_area[a];
    EXPECT_LT(phase_cos(w(em[k], pairs[a][0]), w(em[k], pairs[a][1])), -0.7) << "local mode " << k;
  }
  EXPECT_EQ(per_area[0], 1);
  EXPECT_EQ(per_area[1], 1);
  EXPECT_EQ(per_area[2], 1);
}

// Every disturbance of Table II with each supplementary controller on the TCSCs runs the paper's
// 20 s: the controller acts on both modules within the dkB limits, and after the disturbance
// (A-D leave the network as it was) the 7-9 flow oscillates about its pre-disturbance value.
struct ControlCase {
  const char* file;
  const char* controller;
};

void PrintTo(const ControlCase& c, std::ostream* os) { *os << c.file << " with " << c.controller; }

class ThreeAreaControl : public ::testing::TestWithParam<ControlCase> {};

TEST_P(ThreeAreaControl, RunsTwentySecondsWithTheController) {
  const auto c = GetParam();
  const auto spec = io::load_case(case_path(c.file), {std::string("controllers.pod.type=") + c.controller});
  auto m = app::build_model(spec);
  app::Recorder rec(*m.system, {"line.L7_9a.p_mw", "line.L7_9b.p_mw", "tcsc.*.dkb", "tcsc.*.kb"});
  engine::Simulator sim(*m.system, {.rtol = spec.simulation.rtol, .atol = spec.simulation.atol, .record_dt = 0.02});
  const auto res = sim.run(0.0, spec.simulation.t_end, m.y0, m.yp0, rec.observer());
  ASSERT_TRUE(res.ok) << res.message;
  const auto ts = rec.series();
  EXPECT_DOUBLE_EQ(ts.t.back(), 20.0);
  const int pa = ts.column("line.L7_9a.p_mw"), pb = ts.column("line.L7_9b.p_mw");
  const int da = ts.column("tcsc.TCSC_a.dkb"), db = ts.column("tcsc.TCSC_b.dkb");
  const int ka = ts.column("tcsc.TCSC_a.kb");
  double dkb_peak = 0, mean_late = 0;
  int n_late = 0;
  for (size_t k = 0; k < ts.t.size(); ++k) {
    const auto& row = ts.rows[k];
    EXPECT_NEAR(row[pa], row[pb], 1e-6);   // the two circuits and modules are identical
    EXPECT_NEAR(row[da], row[db], 1e-12);  // one controller drives both modules
    EXPECT_LE(std::fabs(row[da]), 0.5 + 1e-6);
    dkb_peak = std::max(dkb_peak, std::fabs(row[da]));
    if (std::string(c.controller) == "none") {
      EXPECT_NEAR(row[ka], 1.75, 1e-6);
    }
    if (ts.t[k] >= 15.0) mean_late += row[pa] + row[pb], ++n_late;
  }
  if (std::string(c.controller) != "none") {
    EXPECT_GT(dkb_peak, 0.01) << "the controller never acted";
  }
  if (std::string(c.file) != std::string("E.yaml")) {
    const double p0 = ts.rows[0][pa] + ts.rows[0][pb];
    EXPECT_NEAR(mean_late / n_late, p0, 0.1 * std::fabs(p0)) << "not back about the operating point";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ThreeAreaControl,
    ::testing::Values(ControlCase{"A.yaml", "none"}, ControlCase{"A.yaml", "lead_lag"}, ControlCase{"A.yaml", "pole_shift"},
                      ControlCase{"B.yaml", "none"}, ControlCase{"B.yaml", "lead_lag"}, ControlCase{"B.yaml", "pole_shift"},
                      ControlCase{"C.yaml", "none"}, ControlCase{"C.yaml", "lead_lag"}, ControlCase{"C.yaml", "pole_shift"},
                      ControlCase{"D.yaml", "none"}, ControlCase{"D.yaml", "lead_lag"}, ControlCase{"D.yaml", "pole_shift"},
                      ControlCase{"E.yaml", "none"}, ControlCase{"E.yaml", "lead_lag"}, ControlCase{"E.yaml", "pole_shift"}),
    [](const auto& info) {
      return std::string(1, info.param.file[0]) + "_" + info.param.controller;
    });
