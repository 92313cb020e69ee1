// Issue 9's speed target: three-area case A in the EMT formulation, 20 s, with both
// thyristor-level TCSC modules (tcsc::add_emt_tcsc) and each damping controller (arg 0 none,
// 1 lead_lag, 2 pole_shift), at the case's EMT settings (cases/three_area/network.yaml), through
// the CLI's own path (app::simulate_case, solver_options). Goal: real time on one core, 5x stretch.
// Counters: real-time factor (simulated / wall seconds), IDA steps and steps per 60 Hz cycle,
// root events (valve firings and current zeros, DFT banks, limiters), restarts, Jacobians, and
// the wall time per restart. Recording at 0.01 s, so that the output does not count.
// Measured Dec 2026 on the 2-core machine: arg 2 (pole_shift), 20 s in 83.0 s wall, idle
// machine (load 0.2): 0.24x real time, 3.81 M steps (3,178 per cycle), 32 root events per cycle,
// 27,043 restarts, 363 k Jacobians. After the damping resistors and EMT tolerance of the case
// file (simulation.emt: damping_r_over_x 300, rtol 1e-5), speculative cheap restarts in EMT and
// the declared valve events (load ~1, the host's speed varying by a third between runs):
//   none 32.7 s 0.61x, lead_lag 30.5 s 0.66x, pole_shift 35.9 s 0.56x (29.0 s, 0.69x, in an
//   earlier run); 980 k steps (817-820 per cycle), 31-32 root events per cycle, 26 k restarts,
//   260 k Jacobians, 1.2-1.4 ms wall per restart. With EMT's step growth limit 10
//   (simulation.max_step_growth): pole_shift 30.4 s, 0.66x (load 1.9), 877 k steps (730 per
//   cycle), 185 k Jacobians, 1.17 ms per restart. Then (Dec 16, later): the boost control's DFT
//   bank declared consistent, line snubbers R_s = 300 X (the case file), the PLL integrator's
//   tolerance of its scale, KLU with AMD: pole_shift 692 k steps (577 per cycle), 25.7 k
//   restarts, 140 k Jacobians; wall 20.7 s, 0.97x (load 2.0-2.3, 0.80 ms per restart) in one
//   run, 25.5 s, 0.79x in a later one (load 1.2-1.7; none 0.80x, lead_lag 0.78x, the same
//   binary). Dec 17 (main with the recorder's writer thread and picked signals; EMT itself
//   unchanged, warm restarts are phasor-only), load 1.4-1.8: none 18.2 s 1.10x, lead_lag 19.7 s
//   1.01x, pole_shift 18.6 s 1.08x (692 k steps, 25.7 k restarts, 140 k Jacobians, 0.72 ms per
//   restart). Real time is met in this run, not with a margin that survives the host's
//   run-to-run variation; the 5x stretch is far off.
// Dec 25, a 2-core machine of the same kind but faster (the test suite 22 s against 35-40 s),
// idle (load ~1 from this run), main at fd40b41 and then with warm restarts in EMT (the
// history rebuilt for the new modes, gathered roots; docs/design.md §2 Events), run one after
// the other: none 15.9 -> 12.6 s (1.26x -> 1.59x), lead_lag 16.5 -> 13.3 s (1.22x -> 1.51x),
// pole_shift 16.0 -> 12.7 s (1.25x -> 1.57x); 699 k -> 551 k steps (583 -> 459 per cycle),
// 137 k -> 66 k Jacobians, 31.4 -> 20.0 root events per cycle (the two TCSCs' crossings
// gathered into one event), 25.8 k reinits -> 23 reinits and 16.8 k warm restarts (748 us of
// wall per restart, its steps included, against 613).
#include <benchmark/benchmark.h>

#include <string>

#include "app/case_run.hpp"
#include "io/case_loader.hpp"

using namespace tcsim;

namespace {

void BM_ThreeAreaAEmt(benchmark::State& state) {
  static const char* kControllers[] = {"none", "lead_lag", "pole_shift"};
  const char* ctrl = kControllers[state.range(0)];
  const std::string path = std::string(TCSIM_SOURCE_DIR) + "/cases/three_area/A.yaml";
  const io::CaseSpec spec = io::load_case(
      path, {"simulation.formulation=emt", std::string("controllers.pod.type=") + ctrl,
             "record.dt=0.01", "record.signals=[gen.*.delta_deg, tcsc.*.kb]"});
  state.SetLabel(ctrl);
  app::CaseRun run;
  for (auto _ : state) {
    run = app::simulate_case(spec, path);
    if (run.code != 0) {
      state.SkipWithError(
          (run.errors.empty() ? std::string("failed") : run.errors.front()).c_str());
      return;
    }
  }
  const auto& s = run.result.stats;
  const double simulated = run.result.t_reached, cycles = simulated * spec.base.f_hz;
  state.counters["real_time_factor"] = run.wall_s > 0 ? simulated / run.wall_s : 0;
  state.counters["steps"] = static_cast<double>(s.steps);
  state.counters["steps_per_cycle"] = s.steps / cycles;
  state.counters["root_events_per_cycle"] = s.root_events / cycles;
  // Restarts: IDAReInit's and the warm ones (simulator.cpp), which keep IDA's order.
  const long restarts = s.reinits + s.warm_restarts;
  state.counters["restarts"] = static_cast<double>(restarts);
  state.counters["warm_restarts"] = static_cast<double>(s.warm_restarts);
  state.counters["jacobians"] = static_cast<double>(s.jacobian_evals);
  state.counters["wall_us_per_restart"] = restarts > 0 ? 1e6 * run.wall_s / restarts : 0;
}
BENCHMARK(BM_ThreeAreaAEmt)->DenseRange(0, 2)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
