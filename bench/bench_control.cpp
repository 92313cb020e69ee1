// Per-sample cost of the adaptive pole-shift controller (issue 4 target: < 2 µs per sample).
#include <benchmark/benchmark.h>

#include "control/pole_shift.hpp"
#include "control/third_order_plant.hpp"

using namespace tcsim::control;

namespace {

// A controller that has run 300 samples on the §II-C plant, so θ̂ and the α problem are typical.
struct Warm {
  ThirdOrderPlantCase c = third_order_plant_default_case();
  ThirdOrderPlant plant{c.plant, 2};
  PoleShiftController ctrl;
  explicit Warm(const char* search = "exact") : ctrl(config(search)) {
    for (int k = 0; k < 300; ++k) plant.step(ctrl.step(plant.y(), plant.reference((k + 1) * 0.1)));
  }
  PoleShiftConfig config(const char* search) {
    auto p = c.controllers[0].pole_shift;
    p.alpha_search = search;
    return p;
  }
};

void step_bench(benchmark::State& st, const char* search) {
  Warm w(search);
  long k = 300;
  for (auto _ : st) {
    const double u = w.ctrl.step(w.plant.y(), w.plant.reference(++k * 0.1));
    benchmark::DoNotOptimize(u);
    w.plant.step(u);
  }
}

}  // namespace

static void BM_PoleShiftStep(benchmark::State& st) { step_bench(st, "exact"); }
BENCHMARK(BM_PoleShiftStep);
static void BM_PoleShiftStepNelderMead(benchmark::State& st) { step_bench(st, "nelder_mead"); }
BENCHMARK(BM_PoleShiftStepNelderMead);

static void BM_RlsUpdate(benchmark::State& st) {
  Warm w;
  ExtendedRls rls = w.ctrl.rls();
  double y = 0.1;
  for (auto _ : st) {
    benchmark::DoNotOptimize(rls.update(y));
    rls.push_input(0.1);
    y = -y;
  }
}
BENCHMARK(BM_RlsUpdate);

static void BM_PoleShiftDesign(benchmark::State& st) {
  // Factor M, λmax from the roots of A, and the u(α) polynomial: everything before the α search.
  Warm w;
  const auto& th = w.ctrl.rls().theta();
  PoleShiftSolver s;
  PoleShiftSolver::WVec X(5);
  X << -0.3, -0.2, -1.0, -0.9, -1.1;
  for (auto _ : st) {
    s.set_model(th.data(), 3, th.data() + 3, 3);
    benchmark::DoNotOptimize(max_root_abs(a_pole_poly(th.data(), 3)));
    benchmark::DoNotOptimize(s.control_poly(X));
  }
}
BENCHMARK(BM_PoleShiftDesign);

static void BM_AlphaExact(benchmark::State& st) {
  Warm w;
  const AlphaProblem p = w.ctrl.problem();
  for (auto _ : st) benchmark::DoNotOptimize(alpha_exact(p));
}
BENCHMARK(BM_AlphaExact);

static void BM_AlphaNelderMead(benchmark::State& st) {
  Warm w;
  const AlphaProblem p = w.ctrl.problem();
  const double a0 = w.ctrl.state().alpha;
  for (auto _ : st) benchmark::DoNotOptimize(alpha_nelder_mead(p, a0, 0.05, 20, 1e-4));
}
BENCHMARK(BM_AlphaNelderMead);
