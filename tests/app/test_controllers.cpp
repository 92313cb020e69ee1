// Controllers end to end (issue 4): the paper's plant through `tcsim run`, `tcsim poleshift`,
// lead-lag PSS on the Kundur system, and controller input errors.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/modal.hpp"
#include "app/model_builder.hpp"
#include "app/recorder.hpp"
#include "cli_helpers.hpp"
#include "engine/jacobian_check.hpp"
#include "engine/simulator.hpp"
#include "io/case_loader.hpp"
#include "io/timeseries.hpp"

using namespace tcsim;
using namespace tcsim::test;

namespace {

double col(const io::TimeSeries& ts, size_t k, const char* name) { return ts.rows[k][ts.column(name)]; }

// Damping ratio (%) of the slowest electromechanical (rotor-led, 0.2-2 Hz) mode.
double inter_area_damping(const std::string& case_file) {
  const auto spec = io::load_case(std::string(TCSIM_SOURCE_DIR) + "/cases/kundur_two_area/" + case_file);
  auto m = app::build_model(spec);
  const auto r = analysis::modal_analysis(analysis::linearise(*m.system, 0.0, m.y0));
  for (const auto& md : r.modes) {
    if (md.imag <= 0 || md.freq_hz < 0.2 || md.freq_hz > 2.0 || md.dominant.empty()) continue;
    const auto& s = r.states[md.dominant[0].state];
    if (s.find(".delta") != std::string::npos || s.find(".omega") != std::string::npos) return md.damping_pct;
  }
  ADD_FAILURE() << "no electromechanical mode in " << case_file;
  return NAN;
}

}  // namespace

TEST(PlantCase, TracksTheSquareWaveWithinTheActuatorLimits) {
  const std::string out = fresh_dir("plant");
  auto r = run_cli("run cases/examples/third_order_plant.yaml --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto ts = io::read_csv(out + "/timeseries.csv");
  for (const char* c : {"plant.y", "plant.yr", "plant.u", "ctrl.ps.alpha", "ctrl.ps.a1", "ctrl.ps.a2", "ctrl.ps.a3",
                        "ctrl.ps.b1", "ctrl.ps.b2", "ctrl.ps.b3"})
    EXPECT_GE(ts.column(c), 0) << c;
  ASSERT_GE(ts.t.back(), 100.0);
  // Settled tracking: the second half of every half-period after the first period (the first half
  // of each is the slew-limited transition of a 2-unit step at 0.8 units/s).
  double se = 0;
  int n = 0;
  for (size_t k = 0; k < ts.t.size(); ++k) {
    const double t = ts.t[k];
    EXPECT_LE(std::fabs(col(ts, k, "plant.u")), 0.55 + 1e-12);
    EXPECT_LT(std::fabs(col(ts, k, "ctrl.ps.alpha")), 1.0);
    if (t < 20 || std::fmod(t, 10.0) < 5.0) continue;
    const double e = col(ts, k, "plant.y") - col(ts, k, "plant.yr");
    se += e * e;
    ++n;
  }
  EXPECT_LT(std::sqrt(se / n), 0.05);
  // Same seed, same bits.
  const std::string out2 = fresh_dir("plant2");
  ASSERT_EQ(run_cli("run cases/examples/third_order_plant.yaml --quiet --out " + out2).code, 0);
  EXPECT_EQ(slurp(out + "/timeseries.csv"), slurp(out2 + "/timeseries.csv"));
  // A different seed changes the noise, hence the run.
  const std::string out3 = fresh_dir("plant3");
  ASSERT_EQ(run_cli("run cases/examples/third_order_plant.yaml --quiet --set simulation.seed=7 --out " + out3).code, 0);
  EXPECT_NE(slurp(out + "/timeseries.csv"), slurp(out3 + "/timeseries.csv"));
}

TEST(PoleShiftCli, PrintsTheEq20Design) {
  auto r = run_cli("poleshift --a -1.374,0.457,0.096 --b 0.025,0.031,-0.076 --alpha 0.5952 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  // F = 1 + 0.647 z^-1 + 0.589 z^-2 (docs/design.md §6; the paper prints 0.644, 0.585 from
  // rounded a, b).
  EXPECT_NE(r.out.find("\"F\": [1, 0.6465"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"G\": [-3.614"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"closed_loop_poles\""), std::string::npos);
  EXPECT_EQ(run_cli("poleshift --a -1.374,0.457 --alpha 0.5").code, 1);  // --b missing
}

TEST(LeadLagPss, RaisesInterAreaDampingOfTheKundurSystem) {
  const double without = inter_area_damping("st1a.yaml");
  const double with = inter_area_damping("st1a_pss.yaml");
  // High-gain static excitation leaves the inter-area mode almost undamped (Kundur Example 12.6);
  // the speed-input PSS damps it well.
  EXPECT_LT(without, 2.0);
  EXPECT_GT(with, 10.0);
}

TEST(ControllerErrors, NameTheControllerAndField) {
  const std::string dir = fresh_dir("ctrl_err");
  std::filesystem::create_directories(dir);
  const std::string base = std::string(TCSIM_SOURCE_DIR) + "/cases/kundur_two_area/st1a.yaml";
  std::ofstream(dir + "/bad_input.yaml") << "extends: " << base << "\n"
                                         << "controllers:\n"
                                         << "  - {id: p1, type: lead_lag, input: gen.G9.omega, actuator: gen.G1.vs,\n"
                                         << "     lead_lag: {K: 20}}\n";
  auto r = run_cli("run " + dir + "/bad_input.yaml --out " + dir + "/o1");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("bad_input.yaml:3:5: controllers[p1].input"), std::string::npos) << r.err;
  std::ofstream(dir + "/bad_actuator.yaml") << "extends: " << base << "\n"
                                            << "controllers:\n"
                                            << "  - {id: p1, type: lead_lag, input: gen.G1.omega, actuator: bus.7,\n"
                                            << "     lead_lag: {K: 20}}\n";
  r = run_cli("run " + dir + "/bad_actuator.yaml --out " + dir + "/o2");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("controllers[p1].actuator"), std::string::npos) << r.err;
  std::ofstream(dir + "/no_block.yaml") << "extends: " << base << "\n"
                                        << "controllers:\n"
                                        << "  - {id: p1, type: pole_shift, input: gen.G1.omega, actuator: gen.G1.vs}\n";
  r = run_cli("run " + dir + "/no_block.yaml --out " + dir + "/o3");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("pole_shift"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/o1"));
}

TEST(BranchMeter, TieLineFlowIsAControllerInput) {
  // A lead-lag measuring the 7-8 tie flow (pu, scaled to MW) with a negligible gain, so the loop
  // hardly acts: its recorded input must equal the deviation of the line's own p_mw signal.
  const std::string base = std::string(TCSIM_SOURCE_DIR) + "/cases/kundur_two_area/fault.yaml";
  auto spec = io::load_case(base, {"controllers=[{id: tie, type: lead_lag, input: line.L7_8.p, input_scale: 100, "
                                   "actuator: gen.G1.vs, lead_lag: {K: 1.0e-6}}]",
                                   "simulation.t_end=3"});
  auto m = app::build_model(spec);
  const auto chk = engine::check_jacobian(*m.system, 0.0, m.y0, m.yp0, 5.0);
  EXPECT_LT(chk.max_rel_error, 1e-6) << chk.str(*m.system);
  app::Recorder rec(*m.system, {"line.L7_8.p_mw", "ctrl.tie.input"});
  engine::Simulator sim(*m.system, {.rtol = 1e-6, .atol = 1e-8, .record_dt = 0.01});
  const auto res = sim.run(0.0, 3.0, m.y0, m.yp0, rec.observer());
  ASSERT_TRUE(res.ok) << res.message;
  const auto& ts = rec.series();
  const double p0 = ts.rows[0][ts.column("line.L7_8.p_mw")];
  double p_pf = NAN;  // the tie flow the power flow found
  for (const auto& b : m.pf.branches)
    if (b.id == "L7_8") p_pf = b.p_from_mw;
  EXPECT_NEAR(p0, p_pf, 1e-6);
  double worst = 0;
  for (const auto& row : ts.rows)
    worst = std::max(worst, std::fabs(row[ts.column("ctrl.tie.input")] - (row[ts.column("line.L7_8.p_mw")] - p0)));
  // The meter is an algebraic variable solved to the integrator's tolerance (rtol 1e-6 of ~4 pu).
  EXPECT_LT(worst, 10 * 1e-6 * p0);
}
