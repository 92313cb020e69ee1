// Cost of thyristor switching in the engine: one EMT TCSC module (tcsc_emt_module.hpp) in open
// loop at the paper's operating point (kB = 1.75), one second = 60 cycles = 240 valve events.
// Reports steps and root events per second and the wall time per event, the figure that decides
// the EMT speed of a network with many valves (issue 9: every event restarts IDA).
//
// Restarts without IDACalcIC (TcscEmtModule::root_keeps_consistency), Dec 2026, load average
// 4-7: 240 events, 240 restarts, 0 consistency solves (240 before), 13 459 steps (14 775),
// 1 456 Jacobians (2 776), 14-17 ms CPU per simulated second before and after (the load moves
// it more): the solve was never the cost, the order-1 climb after each IDAReInit is
// (docs/design.md, "Measured cost").
#include <benchmark/benchmark.h>

#include "tcsc/tcsc_emt_bench.hpp"

using namespace tcsim;

namespace {

void BM_TcscEmtModule1s(benchmark::State& state) {
  const tcsc::TcscCircuit c{87.76e-6, 12.8e-3, 60.0};
  const double alpha = M_PI - c.beta_for_kb(1.75);
  tcsc::EmtBenchOptions o;
  o.cycles = 60;
  o.rtol = 1e-6;  // the cases' default tolerance, not the validation's 1e-9
  o.atol = 1e-6;
  o.samples_per_cycle = 20;
  tcsc::EmtBenchResult r;
  for (auto _ : state) r = tcsc::run_emt_bench(c, alpha, o);
  state.counters["steps"] = static_cast<double>(r.stats.steps);
  state.counters["events"] = static_cast<double>(r.stats.root_events);
  state.counters["us_per_event"] = 1e6 * r.wall_s / std::max(1L, r.stats.root_events);
  state.counters["real_time_factor"] = 1.0 / r.wall_s;
  state.counters["jacobians"] = static_cast<double>(r.stats.jacobian_evals);
  state.counters["err_test_fails"] = static_cast<double>(r.stats.error_test_fails);
  state.counters["residuals"] = static_cast<double>(r.stats.residual_evals);
  state.counters["reinits"] = static_cast<double>(r.stats.reinits);
  state.counters["consistency_solves"] = static_cast<double>(r.stats.consistency_solves);
  state.counters["cheap_restarts"] = static_cast<double>(r.stats.cheap_restarts);
  state.counters["fallbacks"] = static_cast<double>(r.stats.consistency_fallbacks);
  state.counters["kb_error"] = r.kb / c.kb(M_PI - alpha) - 1.0;
}
BENCHMARK(BM_TcscEmtModule1s)->Unit(benchmark::kMillisecond);

}  // namespace
