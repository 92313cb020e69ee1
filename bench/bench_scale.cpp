// Cost against size (issue 11): the four PSS/E systems of cases/psse/ (Kundur 10 buses, IEEE 14,
// NPCC 140 buses / 48 machines, WECC 179 buses / 29 machines), each with its fault case
// (bolted three-phase fault 1.0-1.1 s, 10 s) and `tcsim eig` at the initial equilibrium.
// Per system: variables, wall time, steps, residual and Jacobian evaluations, factorisations and
// the real-time factor of the fault case; wall time of the linearisation + eigen-solution. The
// per-step and per-variable columns (wall_per_step_us, wall_per_step_var_ns) show how the cost
// grows with the number of variables. One iteration each: the machine is shared, and the runs
// are seconds long. State the load (`uptime`) with any number quoted from here.
//
// Restarts without IDACalcIC (BM_ScaleFault against BM_ScaleFaultSolvingRestarts), NPCC, Dec
// 2026, load average 5-7: 62 -> 14 consistency solves (34 restarts without), 2 715 -> 2 233
// steps, 645 -> 308 Jacobians, 0.34 -> 0.30-0.35 s CPU (about 30x real time on CPU time either
// way at this load). The rest is per step (KLU solves
// and refactorisations, residuals, Jacobians): the 100x goal needs fewer or cheaper steps.
//
// NPCC fault case, where its time went (callgrind, `tcsim run cases/psse/npcc_fault.yaml`, whole
// process, instructions; repeatable on the shared machine) and what changed (branch npcc; "~":
// the IDASolve share of a function IDACalcIC also called, estimated from call counts):
//
//   |                                   | before  | after   |
//   |-----------------------------------|---------|---------|
//   | whole process                     | 4.34 G  | 2.07 G  |
//   | IDACalcIC                         | 1.94 G  | 0.07 G  |
//   | IDA steps (IDASolve)              | 1.33 G  | 1.28 G  |
//   |   KLU solves / refactor+Jacobian  | ~0.35 / 0.39 G | 0.35 / 0.37 G |
//   |   residuals / IDA vector kernels  | ~0.23 / 0.33 G | 0.23 / 0.26 G |
//   | recorder (signals + CSV numbers)  | 0.65 G  | 0.32 G  |
//   | case loading and import (YAML)    | 0.32 G  | 0.32 G  |
//   | model build, power flow, init     | 0.02 G  | 0.02 G  |
//   | steps / Jacobians = factorisations| 2 233 / 308 | 2 233 / 277 |
//   | IDACalcIC calls (root events 40)  | 14      | 8       |
//   | BM_ScaleFault/2 CPU, load 5.3     | 0.277 s (36x) | 0.114 s (87x) |
//   | BM_ScaleFault/2 wall, load 5.3    | 0.486 s (21x) | 0.179 s (56x) |
//
// Almost all of IDACalcIC was one failing solve at the fault (a bolted fault at a constant-power
// load: no solution until the staged recovery relaxes the loads), now a one-pseudo-step first try
// (simulator.cpp, calc_ic); the loads going low and the other limiter events restart without the
// solve (40 of 40 root events); CSV numbers through std::to_chars; IDA's linear combinations in
// one pass. The results are bitwise those before, but for the loads' cheap restarts (1e-6 deg,
// 5e-5 MW); against the tight run (bench_phasor, BM_NpccFault10s) 1.32e-3 deg / 0.061 MW, as
// before. summary.json's real-time factor counts Simulator::run with the recording and CSV
// streaming, not loading (15 % of the process now) nor build and power flow (1 %). The step
// count is set by accuracy: after 3 s the error test is led by the algebraic currents of the
// GENCLS machines 71_1 and 68_1 (x'd = 0.02 pu; a current nearly on the imaginary axis), and
// taking those out of the test saves only 7-12 % of the steps for twice the angle error.
//
// Outside the integration (branch npcc2, from main b0e86be; callgrind of `tcsim run
// cases/psse/npcc_fault.yaml`, whole process, instructions): the in-memory import's case text
// was parsed back by yaml-cpp and the resolved case written through YAML::Emitter; now the
// import builds its tree with its text (io::imported_case) and io::TextWriter writes the same
// resolved text directly. CSV numbers: %.10g by integer arithmetic, rows written in place.
// System::roots visits only the components with roots.
// Files and results are byte for byte those before (CSV and case.resolved.yaml of npcc_fault,
// kundur_fault and three-area A; the four systems' `tcsim import` output).
//
//   |                                           | main b0e86be | npcc2   |
//   |-------------------------------------------|--------------|---------|
//   | whole process                             | 2 058 M      | 1 596 M |
//   | case loading (RAW + DYR import, YAML)     | 316 M        | 45 M    |
//   |   yaml-cpp parse of the imported text     | 137 M        | 0       |
//   |   resolved case text                      | 142 M        | 3.5 M   |
//   |   RAW + DYR import / its tree built       | 20 M / -     | 20 / 9 M |
//   | build, power flow, initialisation         | 16 M         | 16 M    |
//   | integration (Simulator::run, summary's wall_s) | 1 714 M | 1 523 M |
//   |   IDA steps (IDASolve)                    | 1 263 M      | 1 243 M |
//   |     KLU solves / refactorisations         | 352 / 165 M  | same    |
//   |     residuals / Jacobians / roots         | 242 / 172 / 54 M | 242 / 172 / 34 M |
//   |     IDA vector kernels (ours)             | 287 M        | same    |
//   |   restarts: IDACalcIC / empty-row check   | 74 / 27 M    | same    |
//   |   recording: signals / CSV numbers        | 61 / 260 M   | 61 / 88 M |
//   | dynamic loader                            | 7 M          | 7 M     |
//   | steps / Jacobians / IDACalcIC calls       | 2 220 / 269 / 8 | same |
//   | task-clock, median of 15 interleaved runs | 225 ms       | 189 ms  |
//   | the same, `tcsim validate` (load, build)  | 72 ms        | 44 ms   |
//   | the same, bare `tcsim` (process start)    | 15 ms        | 15 ms   |
//   (`perf stat`, 23:42, load average 2.3-3.4; at load 2.5 earlier 196 -> 175 ms and 52 -> 34 ms)
//
// At load 2.5-3.0 (23:30): BM_ScaleRun/2 (the whole run in process) 0.147 s wall = 68x real
// time, of it 0.011 s setup and 0.134 s integration with recording; BM_ScaleFault/2 (the
// integration without recording) 0.134 s wall, 0.108 s CPU (74x, CPU 93x); BM_ScaleEig/2
// 0.25 s CPU (0.054 linearise + 0.195 eigen-solution). The process itself adds its start:
// 13-17 ms task-clock for a bare `tcsim` (25 shared libraries; empty programs linked with Open
// MPI's two libraries take 8.5 ms more than without), so `tcsim run` is ~55-60x real time and
// the integration alone ~75x: the 100x goal needs the integration a third faster (KLU, IDA and
// the models' residuals and Jacobians are 80 % of the process now). The instruction counts
// include valgrind's count of `rep stosb` per byte (memset of the residual and Jacobian arrays,
// 75 M), which costs far less time than it counts.
//
// Recording and process start (branch npcc3, from main 9794b7b; callgrind of `tcsim run
// cases/psse/npcc_fault.yaml` with --separate-threads=yes, instructions): only the recorded
// signals are computed (engine::Component::picked_signals: the lines' |I| and to-end current and
// power, the machines' P, Q, |V| go when only their p_mw or angles are recorded), the CSV numbers are
// formatted on a writer thread (io::CsvStream), and tcsim links no MPI library (`tcsim batch`
// loads the module tcsim_mpi.so under mpirun only). Files byte for byte those before (CSV and
// case.resolved.yaml of npcc_fault, kundur_fault, three-area A phasor and EMT 0.3 s; every
// signal recorded of A, A EMT and NPCC).
//
//   |                                                  | main 9794b7b | npcc3        |
//   |--------------------------------------------------|--------------|--------------|
//   | whole process, all threads                       | 1 528 M      | 1 497 M      |
//   | the integration thread (what the wall time waits for) | 1 528 M | 1 410 M      |
//   |   recording: signals / CSV numbers               | 61 / 88 M    | 34 / 0.4 M   |
//   | the writer thread (CSV numbers, writes)          | -            | 87 M         |
//   | bare `tcsim --help` / shared libraries loaded    | 8.3 M / 26   | 4.9 M / 17   |
//   | page faults of `tcsim run`                       | 1 623        | 1 226        |
//   | `tcsim run`, wall (CPU, all threads), median of 15 interleaved | 226 (223) ms | 192 (207) ms |
//   | bare `tcsim --help`, the same                    | 17.1 (16.5) ms | 11.4 (10.8) ms |
//   | BM_ScaleRun/2 wall (its thread's CPU), median of 5 interleaved | 199 (199) ms | 165 (164) ms |
//   | BM_ScaleFault/2 wall, the same                   | 147 ms       | 147 ms       |
//   (02:08, load average 1.4-1.6, falling from a compile; the machine then ran BM_ScaleFault/2 at
//   0.147 s, 0.100 s at 01:10 when idle. `perf stat -r 10` of `tcsim run` right after: 242 ->
//   225 ms elapsed, task-clock 224 -> 230 ms with the writer thread's.)
//
// The wall time gains more than the instruction counts say (-34 ms in process for -118 M): the
// number formatting's divisions and 128-bit products cost more cycles per instruction than the
// integration does. With another engineer compiling on one of the two cores (01:54, load 1.5-1.9)
// the writer shares a core with the integration: BM_ScaleRun/2 199 -> 192 ms wall, its thread's
// CPU 199 -> 171 ms. What remains of the process beside the integration proper (IDASolve 1 183 M,
// the restarts 99 M, IDAGetDky's record-instant interpolation 17 M): loading 45 M, build and
// power flow 16 M, the recorded signals 34 M (206 lines' p_mw at 1 083 instants, ~120
// instructions each: the from end's current and the complex product), and the process start, 9-11
// ms, 5 of which any dynamically linked C++ program takes here (libstdc++'s relocations). The
// process takes ~45 ms beside BM_ScaleFault/2's integration (192 against 147 ms at 02:08):
// at idle speed (0.100 s integration) ~30 ms, so ~0.13 s, ~75x; 100x for the whole process
// needs the integration itself (IDASolve, the restarts) about a third faster.
//
// Warm restarts (simulator.cpp; BM_ScaleFault against BM_ScaleFaultColdRestarts, main after the
// merge of npcc3, 02:19, load 1.8, medians of 5): after the 18 of NPCC's 40 root events that only
// hold variables IDA keeps its history instead of restarting at order 1: 2 219 -> 2 102 steps,
// 268 -> 251 Jacobians, 3 197 -> 3 035 residuals, integration 0.138 -> 0.132 s (72 -> 76x at
// that load); BM_ScaleRun/2 (the whole run in process) 0.156 s, 64x. Callgrind, whole process:
// 1 528 M (main 9794b7b) -> 1 435 M with both (all threads, the writer's 87 M included). From
// the rtol 1e-9 run: 1.53e-3 deg / 0.057 MW (cold 1.32e-3 deg / 0.042 MW).
// Dec 25 (a faster 2-core host, idle; main fd40b41 against the history rebuilt for the new
// modes, which makes all 40 events warm, and its matrix in one Jacobian pass, refactorised):
// BM_ScaleFault/2 84.5 -> 75.3 ms (122x -> 138x), 2 102 -> 1 571 steps; BM_ScaleRun/2 96.0 ->
// 83.0 ms (104x -> 121x); WECC (/3) 161 -> 108 ms, 2 160 -> 1 413 steps; cold restarts
// unchanged (2 219 steps). `tcsim run`, whole process, medians of 20 interleaved: 0.112 ->
// 0.098 s (89x -> 102x). The step count at rtol 1e-6 is a lucky point: rtol within +-1 % of it
// gives 1 585-1 956 steps, 0.074-0.089 s of integration and 0.099-0.113 s for the process
// (89-101x), so 100x for the whole process is met at the case's settings without a margin;
// the integration alone stays above 110x throughout. Callgrind, whole process: 1 367 M (the
// first rebuild, two Jacobians and a fresh factorisation per restart: 3.1 M instructions each)
// -> 1 172 M (2.1 M per restart). From the rtol 1e-9 run: 1.79e-3 deg / 0.060 MW.
//
//   build/bench/tcsim_bench --benchmark_filter=Scale
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <string>

#include "analysis/modal.hpp"
#include "app/case_run.hpp"
#include "app/model_builder.hpp"
#include "engine/simulator.hpp"
#include "io/case_loader.hpp"

using namespace tcsim;

namespace {

const char* const kCases[] = {"kundur_fault.yaml", "ieee14_fault.yaml", "npcc_fault.yaml",
                              "wecc_fault.yaml"};

io::CaseSpec scale_case(int k) {
  return io::load_case(std::string(TCSIM_SOURCE_DIR) + "/cases/psse/" + kCases[k]);
}

void scale_fault(benchmark::State& state, bool cheap_restarts, bool warm_restarts = true) {
  const io::CaseSpec spec = scale_case(static_cast<int>(state.range(0)));
  state.SetLabel(spec.name);
  engine::SolverOptions opt;
  opt.rtol = spec.simulation.rtol;
  opt.atol = spec.simulation.atol;
  opt.max_step = spec.simulation.max_step;
  opt.max_num_steps = spec.simulation.max_num_steps;
  opt.max_order = static_cast<int>(spec.simulation.max_order);
  opt.record_dt = spec.record.dt;
  opt.cheap_restarts = cheap_restarts;
  opt.warm_restarts = warm_restarts;
  engine::RunStats stats;
  double wall = 0, cpu = 0;  // on a shared machine the process CPU time is the steadier figure
  std::size_t n = 0;
  for (auto _ : state) {
    auto m = app::build_model(spec);  // build + power flow + initialisation, as `tcsim run`
    n = m.system->size();
    engine::Simulator sim(*m.system, opt);
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const auto r = sim.run(0.0, spec.simulation.t_end, m.y0, m.yp0, {});
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    if (!r.ok) state.SkipWithError(r.message.c_str());
    stats = r.stats;
  }
  const double iters = static_cast<double>(state.iterations());
  state.counters["variables"] = static_cast<double>(n);
  state.counters["integration_s"] = wall / iters;
  state.counters["real_time_factor"] = spec.simulation.t_end * iters / wall;
  state.counters["integration_cpu_s"] = cpu / iters;
  state.counters["real_time_factor_cpu"] = spec.simulation.t_end * iters / cpu;
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["res_evals"] = static_cast<double>(stats.residual_evals);
  state.counters["jac_evals"] = static_cast<double>(stats.jacobian_evals);
  state.counters["factorisations"] = static_cast<double>(stats.linear_setups);
  state.counters["root_events"] = static_cast<double>(stats.root_events);
  state.counters["time_events"] = static_cast<double>(stats.time_events);
  state.counters["reinits"] = static_cast<double>(stats.reinits);
  state.counters["consistency_solves"] = static_cast<double>(stats.consistency_solves);
  state.counters["cheap_restarts"] = static_cast<double>(stats.cheap_restarts);
  state.counters["warm_restarts"] = static_cast<double>(stats.warm_restarts);
  state.counters["fallbacks"] = static_cast<double>(stats.consistency_fallbacks);
  state.counters["klu_entries"] = static_cast<double>(stats.factorised_entries);
  const double per_step = wall / iters / static_cast<double>(std::max(1L, stats.steps));
  state.counters["wall_per_step_us"] = 1e6 * per_step;
  state.counters["wall_per_step_var_ns"] =
      1e9 * per_step / static_cast<double>(std::max<std::size_t>(1, n));
}
void BM_ScaleFault(benchmark::State& state) { scale_fault(state, true); }
BENCHMARK(BM_ScaleFault)->DenseRange(0, 3)->Iterations(1)->Unit(benchmark::kMillisecond);
// The same with every restart solving for consistency (SolverOptions::cheap_restarts = false):
// what the restarts without IDACalcIC save.
void BM_ScaleFaultSolvingRestarts(benchmark::State& state) { scale_fault(state, false); }
BENCHMARK(BM_ScaleFaultSolvingRestarts)
    ->DenseRange(0, 3)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
// The same with every cheap restart at order 1 (SolverOptions::warm_restarts = false): what
// keeping IDA's history after events that only hold variables saves.
void BM_ScaleFaultColdRestarts(benchmark::State& state) { scale_fault(state, true, false); }
BENCHMARK(BM_ScaleFaultColdRestarts)->DenseRange(0, 3)->Iterations(1)->Unit(benchmark::kMillisecond);

// The whole of `tcsim run CASE` but the process start, in process: loading (the RAW and DYR
// import included), build, power flow, initialisation, the integration with its recording
// streamed to timeseries.csv, then summary.json and case.resolved.yaml written. BM_ScaleFault
// times the integration alone, without the recording.
void BM_ScaleRun(benchmark::State& state) {
  const std::string path =
      std::string(TCSIM_SOURCE_DIR) + "/cases/psse/" + kCases[static_cast<int>(state.range(0))];
  const std::string dir =
      (std::filesystem::temp_directory_path() / "tcsim_bench_scale_run").string();
  double wall = 0, cpu = 0, setup = 0, integration = 0, t_end = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const io::CaseSpec spec = io::load_case(path);
    const double load_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const app::CaseRun run = app::simulate_case(spec, path, {}, dir + "/timeseries.csv");
    app::write_case_run(spec, run, dir);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    if (run.code != 0) state.SkipWithError("the case did not run");
    state.SetLabel(spec.name);
    setup += load_s + run.setup_wall_s;
    integration += run.wall_s;
    t_end = spec.simulation.t_end;
  }
  const double iters = static_cast<double>(state.iterations());
  state.counters["run_s"] = wall / iters;
  state.counters["run_cpu_s"] = cpu / iters;
  state.counters["real_time_factor"] = t_end * iters / wall;
  state.counters["real_time_factor_cpu"] = t_end * iters / cpu;
  state.counters["setup_s"] = setup / iters;              // loading, build, power flow, init
  state.counters["integration_s"] = integration / iters;  // summary.json's wall_s
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_ScaleRun)->DenseRange(0, 3)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_ScaleEig(benchmark::State& state) {
  const io::CaseSpec spec = scale_case(static_cast<int>(state.range(0)));
  state.SetLabel(spec.name);
  auto m = app::build_model(spec);
  std::size_t states = 0;
  double lin_cpu = 0, eig_cpu = 0;
  for (auto _ : state) {
    const std::clock_t c0 = std::clock();
    const auto lin = analysis::linearise(*m.system, 0.0, m.y0);
    const std::clock_t c1 = std::clock();
    const auto modes = analysis::modal_analysis(lin);
    lin_cpu += static_cast<double>(c1 - c0) / CLOCKS_PER_SEC;
    eig_cpu += static_cast<double>(std::clock() - c1) / CLOCKS_PER_SEC;
    states = modes.states.size();
    benchmark::DoNotOptimize(modes);
  }
  state.counters["linearise_cpu_s"] = lin_cpu / static_cast<double>(state.iterations());
  state.counters["modal_cpu_s"] = eig_cpu / static_cast<double>(state.iterations());
  state.counters["variables"] = static_cast<double>(m.system->size());
  state.counters["states"] = static_cast<double>(states);
}
BENCHMARK(BM_ScaleEig)->DenseRange(0, 3)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
