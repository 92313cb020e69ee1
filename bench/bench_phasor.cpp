// Phasor-formulation speed on the Kundur two-area cases: the whole 20 s fault run (report its
// real-time factor = simulated seconds per wall second) and the linearisation + eigen-solution.
#include <benchmark/benchmark.h>

#include <string>

#include "analysis/modal.hpp"
#include "app/model_builder.hpp"
#include "engine/simulator.hpp"
#include "io/case_loader.hpp"

using namespace tcsim;

namespace {

io::CaseSpec kundur(const char* name) {
  return io::load_case(std::string(TCSIM_SOURCE_DIR) + "/cases/kundur_two_area/" + name);
}

// One whole run per iteration (build + power flow + initialisation + integration, no recording),
// reporting steps and the real-time factor (simulated seconds per wall second).
void time_runs(benchmark::State& state, const io::CaseSpec& spec) {
  long steps = 0;
  for (auto _ : state) {
    auto m = app::build_model(spec);
    engine::SolverOptions opt;
    opt.rtol = spec.simulation.rtol;
    opt.atol = spec.simulation.atol;
    opt.record_dt = spec.record.dt;
    engine::Simulator sim(*m.system, opt);
    auto r = sim.run(0.0, spec.simulation.t_end, m.y0, m.yp0, {});
    if (!r.ok) state.SkipWithError(r.message.c_str());
    steps = r.stats.steps;
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["real_time_factor"] =
      benchmark::Counter(spec.simulation.t_end * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_KundurFault20s(benchmark::State& state) { time_runs(state, kundur("fault.yaml")); }
BENCHMARK(BM_KundurFault20s)->Unit(benchmark::kMillisecond);

// The paper's first system (reconstructed), case A with both TCSC modules and the pole-shift
// controller: issue 7's target is 500x real time.
void BM_ThreeAreaA20s(benchmark::State& state) {
  const auto spec = io::load_case(std::string(TCSIM_SOURCE_DIR) + "/cases/three_area/A.yaml",
                                  {state.range(0) == 0 ? "controllers.pod.type=none" : "controllers.pod.type=pole_shift"});
  state.SetLabel(state.range(0) == 0 ? "no controller" : "pole_shift");
  time_runs(state, spec);
}
BENCHMARK(BM_ThreeAreaA20s)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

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
