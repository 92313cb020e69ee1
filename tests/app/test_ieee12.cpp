// System tests on the reconstructed modified IEEE 12-bus system (Rai, Gokaraju & Faried, IEEE
// Trans. Power Delivery 28(3), 2013, §V-B; originally Jiang, Annakkage & Gole 2006),
// cases/ieee12 (issue 8): the power flow meets the dispatch, the undisturbed system holds flat,
// and Table IV's disturbances A, B, C run the paper's 10 s with each supplementary controller.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "app/model_builder.hpp"
#include "app/recorder.hpp"
#include "engine/simulator.hpp"
#include "flat_run.hpp"
#include "io/case_loader.hpp"

using namespace tcsim;
using namespace tcsim::test;

namespace {

std::string case_path(const std::string& name) { return std::string(TCSIM_SOURCE_DIR) + "/cases/ieee12/" + name; }

double bus_v(const grid::PowerFlowResult& pf, const std::string& id) {
  for (const auto& b : pf.buses)
    if (b.id == id) return b.v_pu;
  ADD_FAILURE() << "no bus " << id;
  return NAN;
}

}  // namespace

// The dispatch of the PowerWorld rebuild the case follows: G2 585, G3 250, G4 474 MW scheduled,
// G1 (the slack) 68.31 MW, which the reconstructed loads are sized to give (within ±10 MW: the
// losses depend on the reconstructed line data). Terminal voltages 1.0 pu; every bus within the
// band 0.95-1.10 pu.
TEST(Ieee12, PowerFlowMeetsTheDispatch) {
  const auto spec = io::load_case(case_path("network.yaml"));
  const auto m = app::build_model(spec);
  ASSERT_EQ(m.pf.generators.size(), 4u);
  const double sched[4] = {68.31, 585, 250, 474};
  EXPECT_NEAR(m.pf.generators[0].p_mw, sched[0], 10.0) << "slack G1";
  for (int k = 1; k < 4; ++k) EXPECT_NEAR(m.pf.generators[k].p_mw, sched[k], 1e-6) << spec.generators[k].id;
  for (const char* b : {"9", "10", "11", "12"}) EXPECT_NEAR(bus_v(m.pf, b), 1.0, 1e-8) << b;
  for (const auto& b : m.pf.buses) {
    EXPECT_GT(b.v_pu, 0.95) << b.id;
    EXPECT_LT(b.v_pu, 1.10) << b.id;
  }
}

TEST(Ieee12, UndisturbedHoldsFlatFor10s) {
  const auto spec = io::load_case(case_path("network.yaml"));
  expect_holds_flat(spec, {"gen.*.delta_deg", "gen.*.omega_pu", "line.L7_8.p_mw", "tcsc.*.kb", "bus.*.v_pu"}, 10.0);
}

// Table IV's disturbances with each controller on the TCSC run 10 s ([R] §V-B); the controller
// acts within the dkB limits; after A and B (the network as before) the 7-8 flow oscillates about
// its pre-disturbance value, after C (line 4-5 open) about a new one, but it stays bounded.
namespace {

struct Ieee12Case {
  const char* file;
  const char* controller;
};

void PrintTo(const Ieee12Case& c, std::ostream* os) { *os << c.file << " with " << c.controller; }

}  // namespace

class Ieee12Control : public ::testing::TestWithParam<Ieee12Case> {};

TEST_P(Ieee12Control, RunsTenSecondsWithTheController) {
  const auto c = GetParam();
  const auto spec = io::load_case(case_path(c.file), {std::string("controllers.pod.type=") + c.controller});
  auto m = app::build_model(spec);
  app::Recorder rec(*m.system, {"line.L7_8.p_mw", "tcsc.*.dkb", "tcsc.*.kb", "gen.*.omega_pu"});
  engine::Simulator sim(*m.system, {.rtol = spec.simulation.rtol, .atol = spec.simulation.atol, .record_dt = 0.02});
  const auto res = sim.run(0.0, spec.simulation.t_end, m.y0, m.yp0, rec.observer());
  ASSERT_TRUE(res.ok) << res.message;
  const auto ts = rec.series();
  EXPECT_DOUBLE_EQ(ts.t.back(), 10.0);
  const int p = ts.column("line.L7_8.p_mw"), d = ts.column("tcsc.TCSC7.dkb"), kb = ts.column("tcsc.TCSC7.kb");
  ASSERT_GE(p, 0);
  ASSERT_GE(d, 0);
  ASSERT_GE(kb, 0);
  double dkb_peak = 0, mean_late = 0;
  int n_late = 0;
  for (size_t k = 0; k < ts.t.size(); ++k) {
    const auto& row = ts.rows[k];
    EXPECT_LE(std::fabs(row[d]), 0.5 + 1e-6);
    dkb_peak = std::max(dkb_peak, std::fabs(row[d]));
    if (std::string(c.controller) == "none") {
      EXPECT_NEAR(row[kb], 1.75, 1e-6);
    }
    for (size_t j = 0; j < row.size(); ++j) ASSERT_TRUE(std::isfinite(row[j])) << ts.names[j] << " at " << ts.t[k];
    if (ts.t[k] >= 7.0) mean_late += row[p], ++n_late;
  }
  if (std::string(c.controller) != "none") {
    EXPECT_GT(dkb_peak, 0.005) << "the controller never acted";
  }
  const double p0 = ts.rows[0][p];
  const double tol = std::string(c.file) == "C.yaml" ? 0.5 : 0.1;
  EXPECT_NEAR(mean_late / n_late, p0, tol * std::fabs(p0)) << "not back about the operating point";
}

INSTANTIATE_TEST_SUITE_P(
    Cases, Ieee12Control,
    ::testing::Values(Ieee12Case{"A.yaml", "none"}, Ieee12Case{"A.yaml", "lead_lag"}, Ieee12Case{"A.yaml", "pole_shift"},
                      Ieee12Case{"B.yaml", "none"}, Ieee12Case{"B.yaml", "lead_lag"}, Ieee12Case{"B.yaml", "pole_shift"},
                      Ieee12Case{"C.yaml", "none"}, Ieee12Case{"C.yaml", "lead_lag"}, Ieee12Case{"C.yaml", "pole_shift"}),
    [](const auto& info) { return std::string(1, info.param.file[0]) + "_" + info.param.controller; });

// The classical machine's sub-block: exclusive with `machine`, and it takes no exciter (its EMF
// is constant); both are input errors that name the generator.
TEST(Ieee12, ClassicalMachineBlockIsCheckedAgainstItsNeighbours) {
  const std::string st1a = "generators.G1.exciter_st1a={KA: 50, TR_s: 0.01, TC_s: 1, TB_s: 10, VRmax_pu: 9, VRmin_pu: -9}";
  try {
    app::build_model(io::load_case(case_path("network.yaml"), {st1a}));
    ADD_FAILURE() << "an exciter on a classical machine was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("takes no exciter"), std::string::npos) << e.what();
  }
  const std::string both =
      "generators.G1.machine={S_mva: 900, V_kv: 15.5, H_s: 6.5, Xd_pu: 1.8, Xq_pu: 1.7, Xl_pu: 0.2, Xd_p_pu: 0.3,"
      " Xq_p_pu: 0.55, Xd_pp_pu: 0.25, Xq_pp_pu: 0.25, Td0_p_s: 8.0, Tq0_p_s: 0.4, Td0_pp_s: 0.03, Tq0_pp_s: 0.05}";
  try {
    app::build_model(io::load_case(case_path("network.yaml"), {both}));
    ADD_FAILURE() << "machine and machine_classical together were accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("machine or machine_classical, not both"), std::string::npos) << e.what();
  }
}
