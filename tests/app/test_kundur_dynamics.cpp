// System tests on the Kundur two-area cases (issue 3): steady state holds, the linearisation has
// the book's modal structure, and the fault response oscillates as the eigenvalues predict.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/modal.hpp"
#include "modal_helpers.hpp"
#include "analysis/prony.hpp"
#include "app/model_builder.hpp"
#include "app/recorder.hpp"
#include "engine/jacobian_check.hpp"
#include "engine/simulator.hpp"
#include "io/case_loader.hpp"

using namespace tcsim;
using namespace tcsim::test;

namespace {

std::string case_path(const std::string& name) {
  return std::string(TCSIM_SOURCE_DIR) + "/cases/kundur_two_area/" + name;
}

struct Run {
  app::Model model;
  io::TimeSeries ts;
  engine::RunResult result;
};

Run simulate(const std::string& name, const std::vector<std::string>& signals,
             const std::vector<std::string>& overrides = {}) {
  Run r;
  const auto spec = io::load_case(case_path(name), overrides);
  r.model = app::build_model(spec);
  app::Recorder rec(*r.model.system, signals);
  engine::SolverOptions opt;
  opt.rtol = spec.simulation.rtol;
  opt.atol = spec.simulation.atol;
  opt.record_dt = spec.record.dt;
  engine::Simulator sim(*r.model.system, opt);
  r.result = sim.run(0.0, spec.simulation.t_end, r.model.y0, r.model.yp0, rec.observer());
  r.ts = rec.series();
  return r;
}

double column_span(const io::TimeSeries& ts, int j) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& row : ts.rows) {
    lo = std::min(lo, row[j]);
    hi = std::max(hi, row[j]);
  }
  return hi - lo;
}


}  // namespace

class KundurSteadyState : public ::testing::TestWithParam<const char*> {};

TEST_P(KundurSteadyState, HoldsFlatFor20s) {
  auto r = simulate(GetParam(), {"gen.*.delta_deg", "gen.*.omega_pu", "bus.*.v_pu"});
  ASSERT_TRUE(r.result.ok) << r.result.message;
  EXPECT_DOUBLE_EQ(r.ts.t.back(), 20.0);
  for (size_t j = 0; j < r.ts.names.size(); ++j) {
    const std::string& n = r.ts.names[j];
    const double tol = n.find("delta") != std::string::npos ? 0.01 : 1e-6;  // deg; pu
    EXPECT_LT(column_span(r.ts, static_cast<int>(j)), tol) << n;
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, KundurSteadyState, ::testing::Values("manual_excitation.yaml", "st1a.yaml"));

TEST(KundurModel, InitialisationIsConsistentAndJacobianExact) {
  const auto spec = io::load_case(case_path("st1a.yaml"));
  auto m = app::build_model(spec);
  const auto rep = m.system->residual_report(0.0, m.y0.data(), m.yp0.data());
  EXPECT_LT(rep.max_abs, 1e-8) << rep.str();
  // Away from equilibrium too: perturb every variable a little.
  std::vector<double> y = m.y0, yp = m.yp0;
  for (size_t i = 0; i < y.size(); ++i) {
    y[i] += 1e-3 * std::sin(1.0 + static_cast<double>(i));
    yp[i] += 1e-3 * std::cos(2.0 + static_cast<double>(i));
  }
  const auto chk = engine::check_jacobian(*m.system, 0.0, y, yp, 7.0);
  EXPECT_LT(chk.max_rel_error, 1e-5) << chk.str(*m.system);
  EXPECT_EQ(chk.missing_entries, 0);
}

TEST(KundurModel, ModalStructureHasOneInterAreaAndTwoLocalModes) {
  for (const char* name : {"manual_excitation.yaml", "st1a.yaml"}) {
    const auto spec = io::load_case(case_path(name));
    auto m = app::build_model(spec);
    const auto modes = analysis::modal_analysis(analysis::linearise(*m.system, 0.0, m.y0));
    const auto em = electromechanical(modes);
    ASSERT_EQ(em.size(), 3u) << name << "\n" << analysis::mode_summary(modes);
    // Kundur Example 12.6: one inter-area mode near 0.5-0.65 Hz, two local modes near 1.0-1.2 Hz.
    const auto& inter = modes.modes[em[0]];
    EXPECT_GT(inter.freq_hz, 0.45) << name;
    EXPECT_LT(inter.freq_hz, 0.70) << name;
    for (int k = 1; k < 3; ++k) {
      EXPECT_GT(modes.modes[em[k]].freq_hz, 0.95) << name;
      EXPECT_LT(modes.modes[em[k]].freq_hz, 1.30) << name;
    }
    // Mode shapes (Kundur Fig. 12.x): in the inter-area mode the areas swing against each other,
    // the machines of one area together; in each local mode the two machines of one area swing
    // against each other.
    auto w = [&](int i, const char* g) { return speed_shape(modes, i, g); };
    EXPECT_GT(phase_cos(w(em[0], "G1"), w(em[0], "G2")), 0.9) << name;
    EXPECT_GT(phase_cos(w(em[0], "G3"), w(em[0], "G4")), 0.9) << name;
    EXPECT_LT(phase_cos(w(em[0], "G1"), w(em[0], "G3")), -0.9) << name;
    for (int k = 1; k < 3; ++k) {
      const bool area1 = std::abs(w(em[k], "G1")) > std::abs(w(em[k], "G3"));
      const char* a = area1 ? "G1" : "G3";
      const char* b = area1 ? "G2" : "G4";
      EXPECT_LT(phase_cos(w(em[k], a), w(em[k], b)), -0.9) << name << " local mode " << k;
    }
  }
}

TEST(KundurFault, InterAreaSwingMatchesTheEigenvalue) {
  const auto spec = io::load_case(case_path("fault.yaml"));
  auto m = app::build_model(spec);
  const auto modes = analysis::modal_analysis(analysis::linearise(*m.system, 0.0, m.y0));
  const auto em = electromechanical(modes);
  ASSERT_FALSE(em.empty());
  const auto inter = modes.modes[em[0]];

  auto r = simulate("fault.yaml", {"gen.*.delta_deg"});
  ASSERT_TRUE(r.result.ok) << r.result.message;
  // G1 - G3 angle difference after the fault has cleared: dominated by the inter-area mode.
  io::TimeSeries diff;
  diff.names = {"d13"};
  for (size_t k = 0; k < r.ts.t.size(); ++k)
    diff.add_row(r.ts.t[k], {r.ts.rows[k][r.ts.column("gen.G1.delta_deg")] - r.ts.rows[k][r.ts.column("gen.G3.delta_deg")]});
  const auto sig = analysis::resample_uniform(diff, "d13", 3.0, 20.0, 0.05);
  const auto fit = analysis::prony(sig, {});
  ASSERT_FALSE(fit.modes.empty());
  // The most energetic oscillatory mode.
  const analysis::PronyMode* best = nullptr;
  for (const auto& pm : fit.modes)
    if (pm.imag > 0.5 && (!best || pm.energy > best->energy)) best = &pm;
  ASSERT_NE(best, nullptr);
  EXPECT_NEAR(best->freq_hz, inter.freq_hz, 0.02 * inter.freq_hz)
      << "Prony " << best->freq_hz << " Hz vs eigenvalue " << inter.freq_hz << " Hz";
  EXPECT_NEAR(best->real, inter.real, 0.05) << "decay rates (1/s)";
}
