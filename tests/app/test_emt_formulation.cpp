// The EMT formulation end to end (`simulation.formulation: emt`), built by app::build_model from
// the same case files as the phasor runs:
//   - EMT against phasor on Kundur's two-area system with ST1A exciters: a 2 % Vref step gives
//     the same rotor angles and tie flow, a bolted fault the same first swing;
//   - the sudden terminal short circuit of cases/examples/machine_short_circuit.yaml, run by the
//     CLI, against the closed form of X''d, X'd, Xd, T''d, T'd, Ta;
//   - every three-area and 12-bus case runs in EMT with its thyristor-level TCSCs and, with each
//     TCSC replaced by a short line, starts in its periodic steady state;
//   - the network's disturbances in EMT: a line fault on one circuit of a double line with a trip
//     and reclose, a load rejection opening at current zeros, a load step; the EMT line meter
//     line.<id>.p; what stays refused names file, line and field.
//
// The EMT runs use the case's tolerances (rtol 1e-6, atol 1e-8); EMT runs at about 2 000 IDA
// steps per cycle on Kundur (the engine's step count is another branch's work, emtspeed), so each
// simulates a few seconds at most; the run times are printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "../machines/short_circuit_closed_form.hpp"
#include "app/case_run.hpp"
#include "app/model_builder.hpp"
#include "app/recorder.hpp"
#include "case_trial.hpp"
#include "cli_helpers.hpp"
#include "engine/simulator.hpp"
#include "grid/emt_fault.hpp"
#include "grid/emt_line.hpp"
#include "grid/emt_load.hpp"
#include "io/case_loader.hpp"
#include "io/input_error.hpp"
#include "machines/sync_machine_params.hpp"

using namespace tcsim;

namespace {

const std::string kKundur = std::string(TCSIM_SOURCE_DIR) + "/cases/kundur_two_area/st1a.yaml";
const std::vector<std::string> kEmt = {"simulation.formulation=emt"};

// Kundur two-area with ST1A and its loads at constant impedance: the EMT load model
// (grid/emt_load.hpp), so that both formulations run the same loads (the shipped case has P
// constant current, Q constant impedance).
io::CaseSpec kundur(const std::string& extra, const std::vector<std::string>& overrides = {}) {
  const std::string text = "extends: " + kKundur +
                           "\nloads:\n"
                           "  - {id: LD7, p_model: {z: 1, i: 0, p: 0}, q_model: {z: 1, p: 0}}\n"
                           "  - {id: LD9, p_model: {z: 1, i: 0, p: 0}, q_model: {z: 1, p: 0}}\n" +
                           extra;
  return io::load_case_text(text, "emt_probe.yaml", overrides);
}

using EmtRunResult = test::CaseTrial;
EmtRunResult run(const io::CaseSpec& spec) { return test::run_trial(spec); }

// Signal j of `ts` at the recorded instants of `grid` (the last row at or before each instant:
// both runs record on the same record.dt grid, an event instant twice).
std::vector<double> on_grid(const io::TimeSeries& ts, const std::string& name,
                            const std::vector<double>& grid) {
  const int j = ts.column(name);
  EXPECT_GE(j, 0) << name;
  std::vector<double> out;
  std::size_t k = 0;
  for (double t : grid) {
    while (k + 1 < ts.t.size() && ts.t[k + 1] <= t + 1e-9) ++k;
    out.push_back(j >= 0 ? ts.rows[k][j] : NAN);
  }
  return out;
}

std::vector<double> difference(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> d(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) d[k] = a[k] - b[k];
  return d;
}

// Deviation from the initial value.
std::vector<double> deviation(std::vector<double> x) {
  const double x0 = x.front();
  for (double& v : x) v -= x0;
  return x;
}

double max_abs(const std::vector<double>& x) {
  double m = 0;
  for (double v : x) m = std::max(m, std::abs(v));
  return m;
}

std::vector<double> rotor_angle(const io::TimeSeries& ts, const std::string& a,
                                const std::string& b, const std::vector<double>& grid) {
  return deviation(difference(on_grid(ts, "gen." + a + ".delta_deg", grid),
                              on_grid(ts, "gen." + b + ".delta_deg", grid)));
}

}  // namespace

// A 2 % Vref step on G1 at 0.1 s, 3 s. Compared: the deviations of the rotor angles δ1 − δ3
// (inter-area), δ1 − δ2 (local) and of the 7-8 tie flow from their initial values (the two
// formulations start from slightly different power flows: the EMT chains' long-line correction,
// 0.08° in δ1 − δ3 and 0.016 MW on the tie). Measured: largest difference over the run / largest
// excursion = 4.7 % (δ13), 1.9 % (δ12), 9.1 % (tie flow); the EMT integration error is not in
// it (rtol 1e-6 against 1e-8: 3e-5°, 0.009 MW). The difference is the physics the phasor model
// drops, the stator transients together with ω in the stator EMFs (Kundur §5.1: the two
// simplifications are made together because their effects on the low-frequency response largely,
// not wholly, cancel), which act most on the electrical tie flow. Tolerances: 10 % for the
// angles and 15 % for the tie flow, a 1.6 to 2 times margin over what was measured.
TEST(EmtVsPhasor, VrefStepGivesTheSameRotorAnglesAndTieFlow) {
  const std::string extra =
      "disturbances:\n  - {id: V1, type: vref_step, generator: G1, t_s: 0.1, delta_pu: 0.02}\n"
      "simulation: {t_end: 3}\n"
      "record: {dt: 0.005, signals: ['gen.*.delta_deg', line.L7_8.p_mw]}\n";
  const EmtRunResult ph = run(kundur(extra));
  const EmtRunResult emt = run(kundur(extra, kEmt));
  ASSERT_TRUE(ph.result.ok) << ph.result.message;
  ASSERT_TRUE(emt.result.ok) << emt.result.message;
  std::printf("EMT 3 s: %ld steps (%.0f per cycle), wall %.1f s\n", emt.result.stats.steps,
              emt.result.stats.steps / (3.0 * 60), emt.wall_s);
  const auto& grid = ph.ts.t;
  struct Quantity {
    const char* what;
    std::vector<double> p, e;
    double tol;
  };
  std::vector<Quantity> qs = {
      {"d13", rotor_angle(ph.ts, "G1", "G3", grid), rotor_angle(emt.ts, "G1", "G3", grid), 0.10},
      {"d12", rotor_angle(ph.ts, "G1", "G2", grid), rotor_angle(emt.ts, "G1", "G2", grid), 0.10},
      {"tie", deviation(on_grid(ph.ts, "line.L7_8.p_mw", grid)),
       deviation(on_grid(emt.ts, "line.L7_8.p_mw", grid)), 0.15}};
  for (const auto& q : qs) {
    const double excursion = max_abs(q.p), diff = max_abs(difference(q.e, q.p));
    std::printf("%s: excursion %.3f, largest EMT - phasor difference %.3f (%.1f %%)\n", q.what,
                excursion, diff, 100 * diff / excursion);
    EXPECT_GT(excursion, q.what[0] == 't' ? 5.0 : 2.0) << q.what;  // the step moves them
    EXPECT_LT(diff, q.tol * excursion) << q.what;
  }
}

// A bolted three-phase fault at bus 8 at 0.1 s, commanded clear after 5 cycles. The EMT breaker
// model opens each phase at its current zero (emt_fault.hpp): the last phase opens about 0.3
// cycles after the command, so the EMT fault lasts longer than the phasor fault of 5 cycles and
// its first swing is larger (+15 % in the rise of δ1 − δ3 measured with the phasor fault at
// exactly 5 cycles). The same fault is the phasor fault lasting until the EMT fault's last phase
// opened; then the first swings agree: rise of δ1 − δ3 to its first maximum (~0.6 s) 3.1 %, the
// tie flow's first peak 0.3 %, the local swing δ1 − δ2 to its first minimum 7.5 % (the local
// mode feels the stator transients of the machines near the fault more). Tolerances: 5 % for the
// inter-area angle and the tie flow ("within a few percent"), 10 % for the local swing.
TEST(EmtVsPhasor, FaultGivesTheSameFirstSwing) {
  const std::string fault =
      "disturbances:\n  - {id: F8, type: bus_fault, bus: '8', t_s: 0.1, duration_cycles: 5, "
      "r_pu: 0.0, x_pu: 0.0}\n"
      "simulation: {t_end: 1.0}\n"
      "record: {dt: 0.002, signals: ['gen.*.delta_deg', line.L7_8.p_mw]}\n";
  const EmtRunResult emt = run(kundur(fault, kEmt));
  ASSERT_TRUE(emt.result.ok) << emt.result.message;
  const auto* f = dynamic_cast<const grid::EmtFault*>(emt.model.system->find_component("fault.F8"));
  ASSERT_NE(f, nullptr);
  const double t_clear = *std::max_element(f->opened_at().begin(), f->opened_at().end());
  const double t_command = 0.1 + 5.0 / 60;
  std::printf(
      "EMT 1 s: %ld steps, %ld root events, wall %.1f s; phases open %.5f %.5f %.5f s "
      "(command %.5f s)\n",
      emt.result.stats.steps, emt.result.stats.root_events, emt.wall_s, f->opened_at()[0],
      f->opened_at()[1], f->opened_at()[2], t_command);
  EXPECT_GT(t_clear, t_command);
  EXPECT_LT(t_clear, t_command + 0.5 / 60 + 1e-6);  // within half a cycle of the command

  auto with_duration = [&](double dur) {
    return kundur("disturbances:\n  - {id: F8, type: bus_fault, bus: '8', t_s: 0.1, duration_s: " +
                  std::to_string(dur) +
                  ", r_pu: 0.0, x_pu: 0.0}\nsimulation: {t_end: 1.0}\n"
                  "record: {dt: 0.002, signals: ['gen.*.delta_deg', line.L7_8.p_mw]}\n");
  };
  const EmtRunResult ph = run(with_duration(t_clear - 0.1));
  const EmtRunResult ph5 = run(with_duration(5.0 / 60));
  ASSERT_TRUE(ph.result.ok && ph5.result.ok);
  const auto& grid = ph.ts.t;
  auto first_max = [&](const std::vector<double>& x) {
    double m = -INFINITY;
    for (std::size_t k = 0; k < grid.size(); ++k)
      if (grid[k] > 0.1 && grid[k] < 0.9) m = std::max(m, x[k]);
    return m;
  };
  auto negate = [](std::vector<double> x) {
    for (double& v : x) v = -v;
    return x;
  };
  const double d13_p = first_max(rotor_angle(ph.ts, "G1", "G3", grid));
  const double d13_e = first_max(rotor_angle(emt.ts, "G1", "G3", grid));
  const double d13_5 = first_max(rotor_angle(ph5.ts, "G1", "G3", grid));
  const double d12_p = first_max(negate(rotor_angle(ph.ts, "G1", "G2", grid)));
  const double d12_e = first_max(negate(rotor_angle(emt.ts, "G1", "G2", grid)));
  // The tie flow's first peak after the fault's clearing (during the fault it collapses).
  auto tie_peak = [&](const io::TimeSeries& ts) {
    const auto x = deviation(on_grid(ts, "line.L7_8.p_mw", grid));
    double m = -INFINITY;
    for (std::size_t k = 0; k < grid.size(); ++k)
      if (grid[k] > 0.25 && grid[k] < 0.9) m = std::max(m, x[k]);
    return m;
  };
  const double tie_p = tie_peak(ph.ts), tie_e = tie_peak(emt.ts);
  std::printf(
      "first swing, phasor (same clearing) / EMT: d13 rise %.3f / %.3f deg (%.1f %%; "
      "phasor at 5.0 cycles %.3f, EMT %+.1f %%), d12 drop %.3f / %.3f (%.1f %%), tie peak "
      "%.2f / %.2f MW (%.1f %%)\n",
      d13_p, d13_e, 100 * (d13_e / d13_p - 1), d13_5, 100 * (d13_e / d13_5 - 1), d12_p, d12_e,
      100 * (d12_e / d12_p - 1), tie_p, tie_e, 100 * (tie_e / tie_p - 1));
  EXPECT_NEAR(d13_e / d13_p, 1.0, 0.05);
  EXPECT_NEAR(tie_e / tie_p, 1.0, 0.05);
  EXPECT_NEAR(d12_e / d12_p, 1.0, 0.10);
}

// cases/examples/machine_short_circuit.yaml through the CLI: the recorded phase currents against
// Kundur's closed form (the machine test's, short_circuit_closed_form.hpp), from the machine's
// own standard parameters (exact conversion of the case data, so they are the case's numbers).
// The machine is the case's real one (H = 3.5 s): the unloaded rotor slows by the stator losses
// (0.63 % by 0.6 s), which the constant-speed expression does not have.
TEST(EmtMachineShortCircuit, CaseCurrentsFollowTheAnalyticEnvelopeAndOffset) {
  const std::string out = test::fresh_dir("emt_machine_short_circuit");
  const auto r = test::run_cli("run cases/examples/machine_short_circuit.yaml -q --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  const io::TimeSeries ts = io::read_csv(out + "/timeseries.csv");
  const int ia = ts.column("gen.G1.ia_pu");
  ASSERT_GE(ia, 0);
  ASSERT_EQ(ts.column("gen.G1.ib_pu"), ia + 1);
  ASSERT_EQ(ts.column("gen.G1.ic_pu"), ia + 2);
  std::vector<std::array<double, 3>> i_abc;
  for (const auto& row : ts.rows) i_abc.push_back({row[ia], row[ia + 1], row[ia + 2]});
  const io::CaseSpec spec = io::load_case("cases/examples/machine_short_circuit.yaml");
  const auto& m = *spec.generators.at(0).machine;
  const auto sp = machines::to_standard(machines::to_fundamental(m, spec.base.f_hz));
  // Before the fault: the stray conductance's 10 kW, 1.8e-5 pu of the machine's rating.
  for (std::size_t k = 0; k < ts.t.size() && ts.t[k] < 0.1 - 1e-9; ++k)
    for (double i : i_abc[k]) ASSERT_LT(std::abs(i), 3e-5);
  const auto fit = test::compare_with_closed_form(ts.t, i_abc, 0.1, sp, m.Ra_pu, spec.base.f_hz);
  std::printf(
      "AC envelope worst %.4f, DC offset worst %.4f (relative); Td' %.3f s, Td'' %.4f s, "
      "Ta %.3f s\n",
      fit.worst_ac, fit.worst_dc, sp.Td_p_s, sp.Td_pp_s, fit.Ta);
  // The expression is approximate at the per-cent level (Kundur §3.7.3: decoupled d-axis
  // decrements, R_a left out of the AC decay, the ω ψ coupling out of the DC decay), and the
  // rotor here slows by 0.6 %: 3 %.
  EXPECT_LT(fit.worst_ac, 0.03);
  EXPECT_LT(fit.worst_dc, 0.03);
}

// Every three-area and 12-bus case builds in EMT with its thyristor-level TCSC modules
// (tcsc::add_emt_tcsc) and each of the three damping controllers on them (none, lead_lag,
// pole_shift), and runs 3 cycles from the power flow; without a controller: the speeds
// flat to 1e-6 and each module's measured kB within 0.5 % of the case's kB_ref. The terminal
// voltages are not held to the short-line bound below: the modules' periodic start puts the
// valve-current harmonics into the network at once, and the machine terminals (stray nodes) show
// them as a ripple of the space-vector magnitude, measured up to 0.037 pu in the first 3 cycles
// on three-area A, decaying (0.005 pu on G1 at 0.35-0.4 s, 0.011 pu on G2).
class EmtCase : public ::testing::TestWithParam<const char*> {};

TEST_P(EmtCase, RunsThreeCyclesWithItsThyristorTcscsAndEachController) {
  for (const char* ctrl : {"none", "lead_lag", "pole_shift"}) {
  SCOPED_TRACE(ctrl);
  io::CaseSpec spec = io::load_case(std::string("cases/") + GetParam() + ".yaml",
                                    {"simulation.formulation=emt", std::string("controllers.pod.type=") + ctrl});
  ASSERT_FALSE(spec.tcscs.empty());
  spec.simulation.t_end = 3.0 / 60;
  spec.record.dt = 1.0 / 600;
  spec.record.signals = {"gen.*.omega_pu", "tcsc.*.kb"};
  const EmtRunResult r = run(spec);
  ASSERT_TRUE(r.result.ok) << r.result.message;
  EXPECT_GT(r.result.stats.root_events, 0);  // the valves switch
  // With a controller the case only has to run: its input, the EMT line meter's instantaneous
  // power, carries the modules' harmonic ripple, which reaches the controllers through the
  // default transducer lag, 1/45 at 360 Hz (test_transducer_app.cpp). The 12-bus lead-lag still
  // swings dkB between its limits: its tuning has an unstable real mode, in phasor mode too.
  if (std::string(ctrl) != "none") continue;
  for (std::size_t j = 0; j < r.ts.names.size(); ++j) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& row : r.ts.rows) lo = std::min(lo, row[j]), hi = std::max(hi, row[j]);
    if (r.ts.names[j].find("omega") != std::string::npos) {
      EXPECT_LT(hi - lo, 1e-6) << r.ts.names[j];
    } else {
      const std::string id = r.ts.names[j].substr(5, r.ts.names[j].size() - 8);
      const auto tc = std::find_if(spec.tcscs.begin(), spec.tcscs.end(), [&](const auto& t) { return t.id == id; });
      ASSERT_NE(tc, spec.tcscs.end()) << r.ts.names[j];
      EXPECT_LT(std::max(std::abs(hi / tc->kb_ref - 1), std::abs(lo / tc->kb_ref - 1)), 5e-3) << r.ts.names[j];
    }
  }
  }
}

// The same cases with each TCSC module replaced by a short line (x = 1e-3 pu) and the controllers
// that drive a module switched off: the rest (machines and their controls, the classical machine
// of the 12-bus case, the network, its disturbances) builds in EMT and starts in its periodic
// steady state: 3 cycles with the speeds flat to 1e-6 and the terminal voltages to 5e-4 (the
// machine terminals are stray nodes, whose voltages carry the absolute tolerance atol / g_stray =
// 1e-4 pu, emt_bus.cpp; measured up to 2.4e-4).
TEST_P(EmtCase, StartsInSteadyStateWithTheTcscsAsShortLines) {
  io::CaseSpec spec = io::load_case(std::string("cases/") + GetParam() + ".yaml", kEmt);
  for (const auto& tc : spec.tcscs) {
    io::LineSpec l;
    l.id = tc.id, l.from = tc.from, l.to = tc.to, l.x_pu = 1e-3, l.where = tc.where;
    spec.lines.push_back(l);
  }
  spec.tcscs.clear();
  for (auto& c : spec.controllers)
    if (c.actuator.rfind("tcsc.", 0) == 0) c.type = "none";
  spec.simulation.t_end = 3.0 / 60;
  spec.record.dt = 1.0 / 600;
  spec.record.signals = {"gen.*.omega_pu", "gen.*.vt_pu"};
  app::Model m;
  std::vector<std::string> errors;
  ASSERT_EQ(app::build_checked_model(spec, GetParam(), m, errors), 0)
      << (errors.empty() ? "" : errors.front());
  const EmtRunResult r = run(spec);
  ASSERT_TRUE(r.result.ok) << r.result.message;
  for (std::size_t j = 0; j < r.ts.names.size(); ++j) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& row : r.ts.rows) lo = std::min(lo, row[j]), hi = std::max(hi, row[j]);
    const bool speed = r.ts.names[j].find("omega") != std::string::npos;
    EXPECT_LT(hi - lo, speed ? 1e-6 : 5e-4) << r.ts.names[j];
  }
}

INSTANTIATE_TEST_SUITE_P(ThreeAreaAnd12Bus, EmtCase,
                         ::testing::Values("three_area/A", "three_area/B", "three_area/C",
                                           "three_area/D", "three_area/E", "ieee12/A", "ieee12/B",
                                           "ieee12/C"),
                         [](const auto& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '/', '_');
                           return n;
                         });

// A line fault on one circuit of the double 7-8 line at 50 %, cleared by tripping the line's
// breakers at both ends 3 cycles later, reclosed 0.1 s after: the fault node is dead during the
// fault, each breaker pole opens at its own current zero within half a cycle of the command, the
// faulted circuit's outer ends and the healthy circuit's both ends open, and the reclosed line
// carries the tie flow again.
TEST(EmtDisturbances, LineFaultTripAndReclose) {
  const EmtRunResult r = run(kundur(
      "disturbances:\n"
      "  - {id: F78, type: line_fault, branch: L7_8, distance_pct: 50, phases: abcg, t_s: 0.05, "
      "duration_s: 0.2, r_pu: 0.0, x_pu: 0.0}\n"
      "  - {id: T78, type: branch_trip, branch: L7_8, t_s: 0.1, reclose_after_s: 0.1}\n"
      "  - {id: C78, type: branch_close, branch: L7_8, t_s: 0.3}\n"
      "simulation: {t_end: 0.4}\n"
      "record: {dt: 0.001, signals: ['bus.L7_8@50%.v_pu', 'line.L7_8*.p_mw']}\n",
      kEmt));
  ASSERT_TRUE(r.result.ok) << r.result.message;
  // The fault ends at 0.25 s; the line recloses at 0.2 s onto it, so that is a reclose onto a
  // fault until 0.25 s, then the close command at 0.3 s finds it closed.
  EXPECT_LT(test::value_at(r.ts, 0.08, "bus.L7_8@50%.v_pu"), 1e-3);
  auto line = [&](const std::string& id) {
    const auto* l =
        dynamic_cast<const grid::EmtLine*>(r.model.system->find_component("line." + id));
    EXPECT_NE(l, nullptr) << id;
    return l;
  };
  // Every pole reclosed at 0.2 s (opened_at is reset by the close); the healthy circuit and both
  // sections are in service at the end and carry the tie flow.
  for (const char* id : {"L7_8", "L7_8@near", "L7_8@far"})
    for (int e = 0; e < 2; ++e)
      for (int p = 0; p < 3; ++p) EXPECT_TRUE(std::isnan(line(id)->opened_at(e, p))) << id;
  const double p_healthy = test::value_at(r.ts, 0.399, "line.L7_8.p_mw");
  const double p_near = test::value_at(r.ts, 0.399, "line.L7_8@near.p_mw");
  EXPECT_GT(p_healthy, 50.0);
  EXPECT_GT(p_near, 50.0);
  // While open (0.1 + half a cycle to 0.2 s) the sections carry nothing at the breaker ends.
  EXPECT_NEAR(test::value_at(r.ts, 0.15, "line.L7_8.p_mw"), 0.0, 0.5);
}

// The opening instants of a trip alone (no reclose): each pole within half a cycle of the
// command, the faulted circuit's sections only at the line's outer ends.
TEST(EmtDisturbances, LineTripOpensEachPoleAtItsCurrentZero) {
  const EmtRunResult r = run(kundur(
      "disturbances:\n"
      "  - {id: F78, type: line_fault, branch: L7_8, distance_km: 30, phases: ag, t_s: 0.05, "
      "duration_cycles: 3, r_pu: 0.0, x_pu: 0.0}\n"
      "  - {id: T78, type: branch_trip, branch: L7_8, t_s: 0.1}\n"
      "simulation: {t_end: 0.15}\n"
      "record: {dt: 0.001, signals: ['bus.L7_8@30.v*_pu']}\n",
      kEmt));
  ASSERT_TRUE(r.result.ok) << r.result.message;
  const auto* near =
      dynamic_cast<const grid::EmtLine*>(r.model.system->find_component("line.L7_8@near"));
  const auto* far =
      dynamic_cast<const grid::EmtLine*>(r.model.system->find_component("line.L7_8@far"));
  const auto* healthy =
      dynamic_cast<const grid::EmtLine*>(r.model.system->find_component("line.L7_8"));
  ASSERT_TRUE(near && far && healthy);
  // A single-phase fault: phase a of the fault node collapses, b and c do not.
  EXPECT_LT(std::abs(test::value_at(r.ts, 0.07, "bus.L7_8@30.va_pu")), 1e-3);
  EXPECT_GT(std::abs(test::value_at(r.ts, 0.07, "bus.L7_8@30.vb_pu")) +
                std::abs(test::value_at(r.ts, 0.07, "bus.L7_8@30.vc_pu")),
            0.3);
  auto within_half_cycle = [](double t) { return t > 0.1 && t <= 0.1 + 0.5 / 60 + 1e-6; };
  for (int p = 0; p < 3; ++p) {
    EXPECT_TRUE(within_half_cycle(near->opened_at(0, p))) << p << " " << near->opened_at(0, p);
    EXPECT_TRUE(within_half_cycle(far->opened_at(1, p))) << p << " " << far->opened_at(1, p);
    for (int e = 0; e < 2; ++e) EXPECT_TRUE(within_half_cycle(healthy->opened_at(e, p))) << e << p;
  }
}

// A load rejection of 25 % of LD7 and a 50 MW load step at LD9, both at 0.05 s: the rejected
// part's poles open at their current zeros within half a cycle; afterwards LD7 draws 75 % of
// its constant-impedance power at the new voltage, and LD9 draws 50 MW more at its voltage.
TEST(EmtDisturbances, LoadRejectionAndLoadStep) {
  const EmtRunResult r =
      run(kundur("disturbances:\n"
                 "  - {id: R7, type: load_rejection, load: LD7, t_s: 0.05, fraction: 0.25}\n"
                 "  - {id: S9, type: load_step, load: LD9, t_s: 0.05, dp_mw: 50, dq_mvar: 10}\n"
                 "simulation: {t_end: 0.1}\n"
                 "record: {dt: 0.00025, signals: ['load.*.p_mw', 'bus.7.v_pu', 'bus.9.v_pu']}\n",
                 kEmt));
  ASSERT_TRUE(r.result.ok) << r.result.message;
  const auto* ld7 = dynamic_cast<const grid::EmtLoad*>(r.model.system->find_component("load.LD7"));
  ASSERT_NE(ld7, nullptr);
  for (int p = 0; p < 3; ++p) {
    EXPECT_GT(ld7->opened_at(p), 0.05);
    EXPECT_LE(ld7->opened_at(p), 0.05 + 0.5 / 60 + 1e-6);
    EXPECT_FALSE(ld7->switched_closed(p));
  }
  const double p7_0 = test::value_at(r.ts, 0.0, "load.LD7.p_mw"),
               v7_0 = test::value_at(r.ts, 0.0, "bus.7.v_pu");
  const double p7 = test::value_at(r.ts, 0.09, "load.LD7.p_mw"),
               v7 = test::value_at(r.ts, 0.09, "bus.7.v_pu");
  EXPECT_NEAR(p7_0, 967.0, 1e-3);
  EXPECT_NEAR(p7 / (p7_0 * (v7 / v7_0) * (v7 / v7_0)), 0.75, 2e-3);
  const double p9_0 = test::value_at(r.ts, 0.0, "load.LD9.p_mw"),
               v9_0 = test::value_at(r.ts, 0.0, "bus.9.v_pu");
  // The switched inductor closes at the command instant, so its current carries a DC offset
  // (the inrush of an R-L branch switched at an arbitrary point on wave); v times that DC is a
  // fundamental-frequency ripple in p, which a one-cycle mean removes.
  auto cycle_mean = [&](const std::string& sig) {
    double acc = 0;
    int n = 0;
    for (std::size_t k = 0; k < r.ts.t.size(); ++k)
      if (r.ts.t[k] >= 0.08 - 1e-9 && r.ts.t[k] < 0.08 + 1.0 / 60 - 1e-9)
        acc += r.ts.rows[k][r.ts.column(sig)], ++n;
    return acc / n;
  };
  const double p9 = cycle_mean("load.LD9.p_mw"), v9 = cycle_mean("bus.9.v_pu");
  const double k9 = (v9 / v9_0) * (v9 / v9_0);
  EXPECT_NEAR(p9, (p9_0 + 50.0) * k9, 0.5);
}

// A controller reading line.L7_8.p in EMT gets the EMT line meter: the instantaneous three-phase
// power at the from end, the power flow's value (and the line's p_mw signal) in the periodic
// steady state. Integrated with its default transducer lag in test_transducer_app.cpp; read raw
// (transducer none), IDA's error test fails at nearly every step (394 636 steps for 0.02 s,
// measured with tcsim run): the controller's states rest near 0 with atol 1e-8 while the
// instantaneous p carries the integration error of the phase currents it sums (rtol x ~12 pu),
// amplified by input_scale; with gen.G1.omega as input the same controller runs at the normal
// step count.
TEST(EmtDisturbances, LineMeterReadsThePowerFlowInSteadyState) {
  const io::CaseSpec spec = kundur(
      "controllers:\n"
      "  - {id: pod, type: lead_lag, input: line.L7_8.p, input_scale: 100, actuator: gen.G1.vs,\n"
      "     lead_lag: {K: 0.01, Tw_s: 1.0, T1_s: 0.1, T2_s: 0.1, T3_s: 0.1, T4_s: 0.1, u_min: -0.1,"
      " u_max: 0.1}}\n",
      kEmt);
  app::Model m;
  std::vector<std::string> errors;
  ASSERT_EQ(app::build_checked_model(spec, "emt_probe.yaml", m, errors), 0)
      << (errors.empty() ? "" : errors.front());
  const int p = m.system->layout().find("line.L7_8.p");
  ASSERT_GE(p, 0);
  EXPECT_NEAR(m.y0[p] * 100, m.pf.branches[m.net.branch("L7_8")].p_from_mw, 1e-6);
  // The same at other instants of the periodic solution: the meter's equation holds on the
  // phasor cosines at t, with the machine and network states of the steady state.
  std::vector<double> y(m.system->size()), yp(m.system->size());
  for (double t0 : {0.001, 0.004, 0.0123}) {
    m.system->initialise(y, yp, t0);
    EXPECT_NEAR(y[p] * 100, m.pf.branches[m.net.branch("L7_8")].p_from_mw, 1e-6) << t0;
    const auto rep = m.system->residual_report(t0, y.data(), yp.data(), 3);
    EXPECT_LT(rep.max_abs, 1e-8) << rep.str();
  }
}

// What the EMT network does not have names the case entry and the field.
TEST(EmtDisturbances, WhatIsNotAvailableIsRefusedWithItsLocation) {
  auto refused = [](const std::string& extra, const std::string& field) {
    try {
      app::build_model(kundur(extra, kEmt));
      ADD_FAILURE() << "accepted: " << extra;
    } catch (const io::InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("emt_probe.yaml:"), std::string::npos) << what;
      EXPECT_NE(what.find(field), std::string::npos) << what;
    }
  };
  refused("disturbances:\n  - {id: T, type: branch_trip, branch: T1_5, t_s: 0.1}\n",
          "disturbances[T].branch: 'T1_5' is not a line");
  refused(
      "disturbances:\n  - {id: F, type: bus_fault, bus: '8', t_s: 0.1, duration_s: 0.1, x_pu: "
      "0.01}\n",
      "disturbances[F].x_pu: fault reactance");
  refused(
      "disturbances:\n  - {id: S, type: load_step, load: LD7, t_s: 0.1, dp_mw: 10, dq_mvar: -5}\n",
      "disturbances[S].dp_mw");
  refused(
      "controllers:\n  - {id: c, type: lead_lag, input: xfmr.T1_5.p, actuator: gen.G1.vs,\n"
      "     lead_lag: {K: 0.01, Tw_s: 1, T1_s: 0.1, T2_s: 0.1, T3_s: 0.1, T4_s: 0.1, u_min: -1, "
      "u_max: 1}}\n",
      "controllers[c].input");
}

// simulation.emt.zip_loads: refuse makes a load that is not constant impedance an error.
TEST(EmtDisturbances, ZipLoadsCanBeRefused) {
  try {
    app::build_model(
        io::load_case_text("extends: " + kKundur + "\nsimulation: {emt: {zip_loads: refuse}}\n",
                           "emt_probe.yaml", kEmt));
    ADD_FAILURE();
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("loads[LD7].p_model"), std::string::npos) << e.what();
  }
}

// The simulation.emt block is checked by the loader like every other block.
TEST(EmtDisturbances, EmtBlockIsCheckedByTheLoader) {
  try {
    kundur("simulation: {emt: {sections: -1}}\n");
    ADD_FAILURE();
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("simulation.emt.sections"), std::string::npos) << e.what();
  }
  try {
    kundur("simulation: {emt: {delta_clock: '5'}}\n");
    ADD_FAILURE();
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("simulation.emt.delta_clock"), std::string::npos)
        << e.what();
  }
}
