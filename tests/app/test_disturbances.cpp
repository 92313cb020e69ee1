// Each disturbance type acts in the engine exactly when and where the case says (issue 3).
#include <gtest/gtest.h>

#include <cmath>

#include "app/model_builder.hpp"
#include "app/recorder.hpp"
#include "cli_helpers.hpp"
#include "engine/simulator.hpp"
#include "io/case_loader.hpp"

using namespace tcsim;

namespace {

struct Run {
  io::TimeSeries ts;
  engine::RunResult result;
  grid::PowerFlowResult pf;
  double pf_flow_mw(const std::string& branch) const {
    for (const auto& b : pf.branches)
      if (b.id == branch) return b.p_from_mw;
    ADD_FAILURE() << "no branch " << branch;
    return NAN;
  }
  double at(double t, const std::string& signal, bool after = true) const {
    return test::value_at(ts, t, signal, after);
  }
};

// The st1a case (t_end 3 s) with one disturbance added through --set-style overrides.
Run run_with(const std::string& disturbance, const std::vector<std::string>& signals) {
  const std::string base = std::string(TCSIM_SOURCE_DIR) + "/cases/kundur_two_area/st1a.yaml";
  auto spec = io::load_case(base, {"disturbances=[" + disturbance + "]", "simulation.t_end=3"});
  auto m = app::build_model(spec);
  app::Recorder rec(*m.system, signals);
  engine::Simulator sim(*m.system, {.rtol = 1e-6, .atol = 1e-8, .record_dt = 0.01});
  Run r;
  r.pf = m.pf;
  r.result = sim.run(0.0, 3.0, m.y0, m.yp0, rec.observer());
  r.ts = rec.series();
  return r;
}

}  // namespace

TEST(Disturbances, BranchTripAndRecloseSwitchTheFlow) {
  // Opening the 7-8 double circuit splits the areas (each keeps its own load); reclosed 0.2 s later.
  auto r = run_with("{id: T, type: branch_trip, branch: L7_8, t_s: 0.5, reclose_after_s: 0.2}",
                    {"line.L7_8.p_mw", "line.L8_9.p_mw"});
  ASSERT_TRUE(r.result.ok) << r.result.message;
  EXPECT_NEAR(r.at(0.5, "line.L7_8.p_mw", false), r.pf_flow_mw("L7_8"), 1e-6);  // tie flow before the trip
  EXPECT_EQ(r.at(0.5, "line.L7_8.p_mw"), 0.0);
  EXPECT_EQ(r.at(0.7, "line.L7_8.p_mw", false), 0.0);
  EXPECT_GT(std::fabs(r.at(0.7, "line.L7_8.p_mw")), 100.0);  // reclosed onto a larger angle
  // Bus 8 is fed from bus 9 only while the circuit is open: L8_9 then carries just its charging.
  EXPECT_LT(std::fabs(r.at(0.6, "line.L8_9.p_mw")), 1.0);
  EXPECT_EQ(r.result.stats.time_events, 2);
}

TEST(Disturbances, LoadStepAndRejectionChangeTheLoad) {
  // The case's loads: P constant current, Q constant impedance, so after a change of P0, Q0 the
  // load is P0 V/V0 and Q0 (V/V0)^2 at whatever voltage the network settles to at that instant.
  auto step = run_with("{id: S, type: load_step, load: LD7, t_s: 0.5, dp_mw: 100, dq_mvar: 20}",
                       {"load.LD7.*", "bus.7.v_pu"});
  ASSERT_TRUE(step.result.ok) << step.result.message;
  const double v0 = step.at(0.5, "bus.7.v_pu", false), v1 = step.at(0.5, "bus.7.v_pu");
  EXPECT_NEAR(step.at(0.5, "load.LD7.p_mw", false), 967.0, 1e-6);  // power-flow value
  EXPECT_NEAR(step.at(0.5, "load.LD7.p_mw"), 1067.0 * v1 / v0, 1e-6);
  EXPECT_NEAR(step.at(0.5, "load.LD7.q_mvar"), 120.0 * (v1 / v0) * (v1 / v0), 1e-6);
  EXPECT_LT(v1, v0);  // more load, lower voltage
  auto rej = run_with("{id: R, type: load_rejection, load: LD9, t_s: 0.5, fraction: 0.25}",
                      {"load.LD9.p_mw", "bus.9.v_pu"});
  ASSERT_TRUE(rej.result.ok) << rej.result.message;
  const double u0 = rej.at(0.5, "bus.9.v_pu", false), u1 = rej.at(0.5, "bus.9.v_pu");
  EXPECT_NEAR(rej.at(0.5, "load.LD9.p_mw", false), 1767.0, 1e-6);
  EXPECT_NEAR(rej.at(0.5, "load.LD9.p_mw"), 0.75 * 1767.0 * u1 / u0, 1e-6);
  EXPECT_GT(u1, u0);
}

TEST(Disturbances, VrefAndPrefStepsReachTheControls) {
  auto v = run_with("{id: V, type: vref_step, generator: G1, t_s: 0.5, delta_pu: 0.02}",
                    {"exciter.G1.vref_pu", "gen.G1.vt_pu"});
  ASSERT_TRUE(v.result.ok) << v.result.message;
  EXPECT_NEAR(v.at(0.5, "exciter.G1.vref_pu") - v.at(0.5, "exciter.G1.vref_pu", false), 0.02, 1e-12);
  EXPECT_GT(v.at(3.0, "gen.G1.vt_pu"), v.at(0.5, "gen.G1.vt_pu", false) + 0.005);
  // No governor: the held mechanical power steps, and G1 accelerates relative to the others.
  auto p = run_with("{id: P, type: pref_step, generator: G1, t_s: 0.5, delta_pu: 0.05}",
                    {"gen.G1.delta_deg", "gen.G3.delta_deg", "gen.G1.p_mw"});
  ASSERT_TRUE(p.result.ok) << p.result.message;
  const double d0 = p.at(0.5, "gen.G1.delta_deg") - p.at(0.5, "gen.G3.delta_deg");
  const double d1 = p.at(1.5, "gen.G1.delta_deg") - p.at(1.5, "gen.G3.delta_deg");
  EXPECT_GT(d1, d0 + 1.0);
}

TEST(Disturbances, FaultDurationInCyclesIsExact) {
  auto r = run_with("{id: F, type: bus_fault, bus: \"8\", t_s: 1.0, duration_cycles: 6}", {"bus.8.v_pu"});
  ASSERT_TRUE(r.result.ok) << r.result.message;
  EXPECT_GT(r.at(1.0, "bus.8.v_pu", false), 0.9);
  EXPECT_LT(r.at(1.0, "bus.8.v_pu"), 1e-3);  // bolted: 1e-6 pu fault resistance
  EXPECT_LT(r.at(1.1, "bus.8.v_pu", false), 1e-3);  // 6 cycles at 60 Hz end at exactly 1.1 s
  EXPECT_GT(r.at(1.1, "bus.8.v_pu"), 0.5);
}

TEST(Governors, LoadStepSettlesOnTheDroopLine) {
  const auto spec = io::load_case(std::string(TCSIM_SOURCE_DIR) + "/cases/kundur_two_area/load_step_governors.yaml");
  auto m = app::build_model(spec);
  app::Recorder rec(*m.system, {"gen.*.omega_pu", "governor.*.pm_pu"});
  engine::Simulator sim(*m.system, {.rtol = 1e-6, .atol = 1e-8, .record_dt = 0.1});
  const auto res = sim.run(0.0, spec.simulation.t_end, m.y0, m.yp0, rec.observer());
  ASSERT_TRUE(res.ok) << res.message;
  const auto& ts = rec.series();
  const auto& first = ts.rows.front();
  const auto& last = ts.rows.back();
  const double R = 0.04, S = 900;  // the case's droop and machine rating
  double dpm_total_mw = 0;
  for (const char* g : {"G1", "G2", "G3", "G4"}) {
    const double dw = last[ts.column(std::string("gen.") + g + ".omega_pu")] - 1.0;
    const int jp = ts.column(std::string("governor.") + g + ".pm_pu");
    const double dpm = last[jp] - first[jp];
    // Steady state of the GE governor (T2 = 0): valve = P0 - dw/R, and the turbine passes it on.
    EXPECT_NEAR(dpm, -dw / R, 0.01 * std::fabs(dw / R)) << g;
    dpm_total_mw += dpm * S;
  }
  // System droop: the common frequency falls by about dP / sum(S/R) (100 MW over 4 x 900 MVA at
  // 4 %); the load's voltage dependence and the change of losses shift it by a few percent.
  const double dw = last[ts.column("gen.G1.omega_pu")] - 1.0;
  EXPECT_NEAR(dw, -100.0 / (4 * S / R), 0.05 * 100.0 / (4 * S / R));
  EXPECT_NEAR(dpm_total_mw, 100.0, 5.0);
}

TEST(Disturbances, TripIntoVoltageCollapseRecoversThroughConstantImpedanceLoads) {
  // Opening L9_10 leaves the 1767 MW load at bus 9 fed over the 220 km corridor from area 1: with
  // constant-current P there is no network solution at the trip instant. The restart retries with
  // loads at constant impedance; LD9 stays there (its bus collapses below the 0.7 pu threshold),
  // LD7 returns to its normal characteristic.
  auto r = run_with("{id: T, type: branch_trip, branch: L9_10, t_s: 0.5}", {"bus.9.v_pu", "bus.7.v_pu", "load.LD9.p_mw"});
  ASSERT_TRUE(r.result.ok) << r.result.message;
  const double v9 = r.at(0.5, "bus.9.v_pu"), v9_0 = r.at(0.5, "bus.9.v_pu", false);
  EXPECT_LT(v9, 0.7);
  EXPECT_GT(r.at(0.5, "bus.7.v_pu"), 0.7);
  // Constant impedance from the threshold down: P = P0 (Vth/V0) (V/Vth)^2 for the I part.
  const double vth = 0.7;
  EXPECT_NEAR(r.at(0.5, "load.LD9.p_mw"), 1767.0 * (vth / v9_0) * (v9 / vth) * (v9 / vth), 1e-6);
}

TEST(Disturbances, RejectionDropsTheLoadConnectedAtThatInstant) {
  // +100 MW at 0.5 s, then the whole load rejected at 1 s: nothing of the step may remain.
  auto r = run_with("{id: S, type: load_step, load: LD7, t_s: 0.5, dp_mw: 100}, "
                    "{id: R, type: load_rejection, load: LD7, t_s: 1.0, fraction: 1.0}",
                    {"load.LD7.p_mw"});
  ASSERT_TRUE(r.result.ok) << r.result.message;
  EXPECT_GT(r.at(1.0, "load.LD7.p_mw", false), 1000.0);
  EXPECT_EQ(r.at(1.0, "load.LD7.p_mw"), 0.0);
  EXPECT_EQ(r.at(2.0, "load.LD7.p_mw"), 0.0);
}

TEST(Disturbances, EventsOfDifferentComponentsAFewUlpsApartFireAtOneInstant) {
  // The fault is cleared at 0.7 + 0.1 = 0.7999999999999999 s and L8_9 opens at 0.8 s: one
  // instant for the engine, so both act together and no sliver of a step is left between them
  // (today: IDA_ILL_INPUT, the stop time too close to the current time).
  ASSERT_NE(0.7 + 0.1, 0.8);
  auto r = run_with("{id: F, type: bus_fault, bus: \"8\", t_s: 0.7, duration_s: 0.1}, "
                    "{id: T, type: branch_trip, branch: L8_9, t_s: 0.8}",
                    {"bus.8.v_pu", "line.L8_9.p_mw"});
  ASSERT_TRUE(r.result.ok) << r.result.message;
  EXPECT_LT(r.at(0.8, "bus.8.v_pu", false), 1e-3);  // still faulted just before
  EXPECT_GT(r.at(0.8, "bus.8.v_pu"), 0.5);          // cleared ...
  EXPECT_EQ(r.at(0.8, "line.L8_9.p_mw"), 0.0);      // ... and the line open, at the same row
  EXPECT_EQ(r.result.stats.time_events, 2);         // fault on; clearing + trip together
}
