// Phasor-formulation speed: the whole 20 s runs of the Kundur fault case and three-area case A
// (real-time factor = simulated seconds per wall second) and the linearisation + eigen-solution.
// Each run also reports the solver's work (steps, Jacobians, factorisations, restarts) and its
// accuracy against a tight-tolerance run of the same case (rtol 1e-9, atol 1e-11), so that a
// speed-up bought with accuracy shows in the same table. Kundur fault case at the case's default
// tolerances (rtol 1e-6, atol 1e-8): the largest rotor-angle difference to that run is 0.0180 deg
// and of electrical power 0.0206 MW, with 2235 steps and 410 Jacobians (Dec 2026, after the
// terminal-voltage meter added meas.<bus>.vt; before it 0.0168 deg, 0.0183 MW, 2042 steps; IDA's
// one-step mode left every step and result as it was). Median real-time factor 1098-1108x wall
// (load average 1.3-1.4, 2 cores) and 815-904x while the load decayed from 2.2.
// Restarts without IDACalcIC (vs_solving_*: the same run with every restart solving), Dec 2026:
// Kundur fault 0 / 0 (same 2235 steps); three-area A 6e-5 deg / 1.5e-3 MW, with the pole-shift
// controller 0.024 deg / 0.098 MW (its own difference to the tight run is 22 deg / 80 MW, as
// before the change: that case is that sensitive to the tolerance); NPCC 8.3e-4 deg / 0.045 MW
// against 1.3e-3 deg / 0.061 MW to the tight run.
// With the governors, ESST3A, PSS output clamps, phasor TCSC and the loads going low declared
// consistent too (branch npcc, load average 5): Kundur fault unchanged (0 / 0, 2235 steps, 0.0180
// deg / 0.0206 MW to the tight run); three-area A 1.1e-3 deg / 8.3e-3 MW from the all-solving
// run, 3.50e-3 deg / 0.0144 MW from the tight run (before 3.41e-3 / 0.0141), 1772 steps, 280
// Jacobians (before 1808, 356); with the pole-shift controller 0.093 deg / 0.37 MW from the
// all-solving run, 39 deg / 111 MW from the tight run (before 27 / 82); NPCC 1.32e-3 deg / 0.061
// MW from the tight run, as before.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <string>

#include "analysis/modal.hpp"
#include "app/case_run.hpp"
#include "app/model_builder.hpp"
#include "app/recorder.hpp"
#include "engine/simulator.hpp"
#include "io/case_loader.hpp"

using namespace tcsim;

namespace {

io::CaseSpec kundur(const char* name) {
  return io::load_case(std::string(TCSIM_SOURCE_DIR) + "/cases/kundur_two_area/" + name);
}

// Signals compared between the default and the tight run: rotor angles and electrical powers.
const std::vector<std::string> kCompared = {"gen.*.delta_deg", "gen.*.p_mw"};

// One run as `tcsim run` does it (build + power flow + initialisation + integration + recording
// of the case's signals), returning the series of `patterns` (the case's own when empty).
struct Run {
  engine::RunResult result;
  io::TimeSeries series;
};
Run run_case(const io::CaseSpec& spec, const engine::SolverOptions& opt,
             const std::vector<std::string>& patterns) {
  auto m = app::build_model(spec);
  app::Recorder rec(*m.system, patterns.empty() ? spec.record.signals : patterns);
  engine::Simulator sim(*m.system, opt);
  Run r;
  r.result = sim.run(0.0, spec.simulation.t_end, m.y0, m.yp0, rec.observer());
  r.series = rec.series();
  return r;
}

// Rows on the record grid t = k dt, by k (at an event instant the last row, after the jump);
// rows at root events fall between grid points and are left out, since their instants differ
// between tolerances.
std::map<long, const std::vector<double>*> grid_rows(const io::TimeSeries& ts, double dt) {
  std::map<long, const std::vector<double>*> rows;
  for (size_t i = 0; i < ts.t.size(); ++i) {
    const long k = std::lround(ts.t[i] / dt);
    if (std::fabs(ts.t[i] - k * dt) < 1e-9) rows[k] = &ts.rows[i];
  }
  return rows;
}

// Largest difference on the common record grid between a and b over the columns whose name
// ends with `unit`.
double max_difference(const io::TimeSeries& a, const io::TimeSeries& b, double dt,
                      const std::string& unit) {
  const auto ra = grid_rows(a, dt), rb = grid_rows(b, dt);
  double worst = 0;
  for (size_t j = 0; j < a.names.size(); ++j) {
    const auto& n = a.names[j];
    if (n.size() < unit.size() || n.compare(n.size() - unit.size(), unit.size(), unit) != 0)
      continue;
    for (const auto& [k, row] : ra)
      if (auto it = rb.find(k); it != rb.end())
        worst = std::max(worst, std::fabs((*row)[j] - (*it->second)[j]));
  }
  return worst;
}

void time_runs(benchmark::State& state, const io::CaseSpec& spec) {
  const auto opt = app::solver_options(spec);  // as `tcsim run`
  engine::RunStats stats;
  double wall = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    auto r = run_case(spec, opt, {});
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!r.result.ok) state.SkipWithError(r.result.message.c_str());
    stats = r.result.stats;
  }
  // Simulated seconds per second of this thread's CPU time (a shared machine's load inflates
  // wall time, not this one), and per wall-clock second.
  state.counters["real_time_factor"] = benchmark::Counter(
      spec.simulation.t_end * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["real_time_factor_wall"] =
      spec.simulation.t_end * static_cast<double>(state.iterations()) / wall;
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["res_evals"] = static_cast<double>(stats.residual_evals);
  state.counters["jac_evals"] = static_cast<double>(stats.jacobian_evals);
  state.counters["lin_setups"] = static_cast<double>(stats.linear_setups);
  state.counters["err_fails"] = static_cast<double>(stats.error_test_fails);
  state.counters["root_events"] = static_cast<double>(stats.root_events);
  state.counters["restarts"] = static_cast<double>(stats.reinits);
  state.counters["calc_ic"] = static_cast<double>(stats.consistency_solves);
  state.counters["cheap_restarts"] = static_cast<double>(stats.cheap_restarts);
  state.counters["fallbacks"] = static_cast<double>(stats.consistency_fallbacks);
  state.counters["klu_entries"] = static_cast<double>(stats.factorised_entries);
  state.counters["pattern_entries"] = static_cast<double>(stats.pattern_entries);

  // Accuracy, outside the timing: the same case at tight tolerances.
  auto tight = opt;
  tight.rtol = 1e-9;
  tight.atol = 1e-11;
  const auto ref = run_case(spec, tight, kCompared);
  const auto def = run_case(spec, opt, kCompared);
  if (!ref.result.ok || !def.result.ok) {
    state.SkipWithError("accuracy runs failed");
    return;
  }
  state.counters["max_ddelta_deg"] =
      max_difference(def.series, ref.series, opt.record_dt, "delta_deg");
  state.counters["max_dp_mw"] = max_difference(def.series, ref.series, opt.record_dt, "p_mw");
  // What the restarts without IDACalcIC changed: the same run with every restart solving.
  auto solving = opt;
  solving.cheap_restarts = false;
  const auto full = run_case(spec, solving, kCompared);
  if (!full.result.ok) {
    state.SkipWithError("run with solving restarts failed");
    return;
  }
  state.counters["vs_solving_ddelta_deg"] =
      max_difference(def.series, full.series, opt.record_dt, "delta_deg");
  state.counters["vs_solving_dp_mw"] = max_difference(def.series, full.series, opt.record_dt, "p_mw");
  state.counters["solving_steps"] = static_cast<double>(full.result.stats.steps);
}

void BM_KundurFault20s(benchmark::State& state) {
  time_runs(state, kundur("fault.yaml"));
}
BENCHMARK(BM_KundurFault20s)->Unit(benchmark::kMillisecond);

// The paper's first system (reconstructed), case A: issue 7's target is 500x real time (arg 0,
// no damping controller, the case as the paper's base line), arg 1 with the pole-shift controller.
void BM_ThreeAreaA20s(benchmark::State& state) {
  const auto spec = io::load_case(
      std::string(TCSIM_SOURCE_DIR) + "/cases/three_area/A.yaml",
      {state.range(0) == 0 ? "controllers.pod.type=none" : "controllers.pod.type=pole_shift"});
  state.SetLabel(state.range(0) == 0 ? "no controller" : "pole_shift");
  time_runs(state, spec);
}
BENCHMARK(BM_ThreeAreaA20s)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// NPCC 140-bus fault case (bench_scale.cpp times it against size): here for its accuracy and
// for what the restarts without IDACalcIC change in its results (vs_solving_*).
void BM_NpccFault10s(benchmark::State& state) {
  time_runs(state, io::load_case(std::string(TCSIM_SOURCE_DIR) + "/cases/psse/npcc_fault.yaml"));
}
BENCHMARK(BM_NpccFault10s)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_KundurEig(benchmark::State& state) {
  const auto spec = kundur("st1a.yaml");
  auto m = app::build_model(spec);
  for (auto _ : state) {
    auto modes = analysis::modal_analysis(analysis::linearise(*m.system, 0.0, m.y0));
    benchmark::DoNotOptimize(modes.modes.data());
  }
}
BENCHMARK(BM_KundurEig)->Unit(benchmark::kMillisecond);

}  // namespace
