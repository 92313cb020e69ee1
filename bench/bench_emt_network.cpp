// Step count of the EMT network (issue 9, "Performance"): the Kundur two-area network in the
// EMT formulation (grid::add_emt_network) with its generators as ideal sources, held 0.5 s in
// its periodic steady state from the power flow, as tests/grid/test_emt_network.cpp runs it.
// Nothing happens in this run, so its steps are what the integrator needs for 60 Hz
// sinusoids on a network with line charging: steps per cycle, error-test failures and the
// steps taken at each BDF order, for each maximum order (argument 0) and relative tolerance
// (argument 1: rtol = 10^-arg, atol = rtol / 100 as the cases' 1e-6 / 1e-8).
//
//   build/bench/tcsim_bench --benchmark_filter=EmtKundurHold
//
// BM_EmtKundurNetworkModes gives the network's fastest and least damped modes (tcsim eig's
// linearisation; the network is linear, so any instant will do); TCSIM_LIST_MODES=1 prints all.
//
// Measured (Dec 2026, load average 5-7 on the 2 cores; steps do not depend on the load): steps
// per cycle 8448, 1607, 3744, 1937, 1128 for maximum orders 1-5 at rtol 1e-6; 7532 (order 2)
// and 1114 (order 5) at rtol 1e-8. Modes: 4.87 kHz the fastest, 4.67 kHz 0.064 % damped the
// least. Why, and why the maximum order stays 5: docs/design.md, "EMT step size".
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include "analysis/modal.hpp"
#include "engine/simulator.hpp"
#include "grid/emt_network.hpp"
#include "grid/power_flow.hpp"
#include "io/case_loader.hpp"

using namespace tcsim;

namespace {

struct KundurEmt {
  io::CaseSpec spec;
  grid::Network net, eq;
  grid::PowerFlowResult pf;
  engine::System sys;
};

void build_kundur_emt(KundurEmt& k) {
  k.spec = io::load_case(std::string(TCSIM_SOURCE_DIR) + "/cases/kundur_two_area/st1a.yaml");
  k.net = grid::build_network(k.spec);
  k.eq = grid::emt_equivalent_network(k.spec, k.net);
  k.pf = grid::solve_power_flow(k.eq);
  grid::add_emt_network(k.spec, k.net, k.pf, k.sys);
  k.sys.finalise();
}

void BM_EmtKundurHold(benchmark::State& state) {
  const int max_order = static_cast<int>(state.range(0));
  const double rtol = std::pow(10.0, -static_cast<double>(state.range(1)));
  engine::RunStats stats;
  double wall = 0;
  for (auto _ : state) {
    KundurEmt k;
    build_kundur_emt(k);
    std::vector<double> y, yp;
    k.sys.initialise(y, yp);
    engine::SolverOptions o;
    o.rtol = rtol;
    o.atol = rtol / 100;
    o.record_dt = 1.0 / (60 * 20);
    o.max_order = max_order;
    engine::Simulator sim(k.sys, o);
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = sim.run(0.0, 0.5, y, yp, {});
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!r.ok) state.SkipWithError(r.message.c_str());
    stats = r.stats;
  }
  const double iters = static_cast<double>(state.iterations());
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["steps_per_cycle"] = static_cast<double>(stats.steps) / 30.0;
  state.counters["err_test_fails"] = static_cast<double>(stats.error_test_fails);
  state.counters["jacobians"] = static_cast<double>(stats.jacobian_evals);
  state.counters["real_time_factor"] = 0.5 * iters / wall;
  for (int q = 1; q <= 5; ++q)
    state.counters["at_order_" + std::to_string(q)] = static_cast<double>(stats.steps_at_order[q]);
}
BENCHMARK(BM_EmtKundurHold)
    ->ArgsProduct({{1, 2, 3, 4, 5}, {6}})
    ->Args({2, 8})
    ->Args({5, 8})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

void BM_EmtKundurNetworkModes(benchmark::State& state) {
  KundurEmt k;
  build_kundur_emt(k);
  std::vector<double> y, yp;
  k.sys.initialise(y, yp);
  analysis::LinearisationOptions lo;
  lo.equilibrium_tol = std::numeric_limits<double>::infinity();  // sinusoidal, not an equilibrium
  analysis::ModalResult modes;
  for (auto _ : state) modes = analysis::modal_analysis(analysis::linearise(k.sys, 0.0, y, lo));
  double f_max = 0, zeta_min = 100, f_at_zeta_min = 0, sigma_max = -1e300;
  for (const auto& m : modes.modes) {
    if (m.near_zero) continue;
    f_max = std::max(f_max, m.freq_hz);
    sigma_max = std::max(sigma_max, m.real);
    if (m.freq_hz > 1 && m.damping_pct < zeta_min) {
      zeta_min = m.damping_pct;
      f_at_zeta_min = m.freq_hz;
    }
  }
  if (std::getenv("TCSIM_LIST_MODES"))
    for (const auto& m : modes.modes)
      if (m.imag >= 0)
        std::fprintf(stderr, "%12.3f Hz  %10.3f 1/s  %8.4f %%  %s\n", m.freq_hz, m.real,
                     m.damping_pct,
                     m.dominant.empty() ? "" : modes.states[m.dominant[0].state].c_str());
  state.counters["states"] = static_cast<double>(modes.states.size());
  state.counters["f_max_hz"] = f_max;
  state.counters["min_damping_pct"] = zeta_min;
  state.counters["f_at_min_damping_hz"] = f_at_zeta_min;
  state.counters["largest_real_part"] = sigma_max;
}
BENCHMARK(BM_EmtKundurNetworkModes)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
