// Cost of thyristor-level TCSCs in an EMT network (tcsc::add_emt_tcsc): a 230 kV source - line -
// corridor(s) - source network (generators as ideal sources behind R + jX2), each corridor a
// TCSC (the paper's module, kB_ref = 1.75) in series with a line, one second = 60 cycles at the
// cases' default tolerances (rtol 1e-6, atol 1e-8). Counters per cycle: IDA steps, root events
// (per module: 3 phases x 2 half cycles x (gate pulse + current zero), and 2 DFT banks), restarts
// (IDAReInit) and consistent-initialisation solves; wall time per simulated second. The
// baseline run at kB_ref = 1 (beta = 0: the valves never conduct, only the DFT banks restart)
// gives the cost of one valve event: (wall - wall_baseline) / (restarts - restarts_baseline).
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <string>

#include "engine/simulator.hpp"
#include "grid/emt_network.hpp"
#include "grid/power_flow.hpp"
#include "tcsc/tcsc_emt_branch.hpp"

using namespace tcsim;

namespace {

io::BusSpec bus(const std::string& id) {
  io::BusSpec b;
  b.id = id;
  b.v_kv = 230;
  return b;
}

io::LineSpec line(const std::string& id, const std::string& from, const std::string& to, double r,
                  double x, double b) {
  io::LineSpec l;
  l.id = id, l.from = from, l.to = to, l.r_pu = r, l.x_pu = x, l.b_pu = b;
  return l;
}

// G1 (slack) at 1 - L12 - 2, then per corridor k: 2 = TCSC Tk = 3k - L3k_4 - 4 at G2 (-400 MW).
io::CaseSpec corridor_case(int modules, double kb_ref) {
  io::CaseSpec s;
  s.base.f_hz = 60;
  s.buses = {bus("1"), bus("2"), bus("4")};
  s.lines = {line("L12", "1", "2", 0.005, 0.05, 0.10)};
  for (int k = 1; k <= modules; ++k) {
    const std::string mid = "3" + std::to_string(k);
    s.buses.push_back(bus(mid));
    s.lines.push_back(line("L" + mid + "_4", mid, "4", 0.01 * modules, 0.15 * modules, 0.30));
    tcsc::TcscSpec t;
    t.id = "T" + std::to_string(k), t.from = "2", t.to = mid;
    t.c_uf = 87.76, t.l_mh = 12.8, t.kb_ref = kb_ref;
    t.control.alpha_max_deg = 180;
    s.tcscs.push_back(t);
  }
  io::GeneratorSpec g1, g2;
  g1.id = "G1", g1.bus = "1", g1.v_pu = 1.0, g1.slack = true;
  g2.id = "G2", g2.bus = "4", g2.v_pu = 1.0, g2.p_mw = -400;
  s.generators = {g1, g2};
  return s;
}

struct Cost {
  engine::RunStats stats;
  double wall_s = 0, cpu_s = 0;  // CPU time: what the run costs on a loaded machine
};

double cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

Cost run_corridors(int modules, double kb_ref, double t_end) {
  const io::CaseSpec spec = corridor_case(modules, kb_ref);
  grid::Network net = grid::build_network(spec);
  for (auto& g : net.generators) g.z2 = std::complex<double>{0.025, 0.25} * (100.0 / 900.0);
  const auto pf = grid::solve_power_flow(grid::emt_equivalent_network(spec, net));
  engine::System sys;
  grid::add_emt_network(spec, net, pf, sys);
  for (const auto& t : spec.tcscs) tcsc::add_emt_tcsc(sys, t, 230.0, 100.0, 60.0);
  sys.finalise();
  std::vector<double> y(sys.size()), yp(sys.size());
  sys.initialise(y, yp);
  engine::SolverOptions o;  // the cases' defaults: rtol 1e-6, atol 1e-8
  o.record_dt = 1.0 / (60 * 32);
  engine::Simulator sim(sys, o);
  Cost c;
  const auto start = std::chrono::steady_clock::now();
  const double cpu0 = cpu_now();
  if (!tcsc::make_emt_start_consistent(sys, 0.0, y, yp).empty()) return c;
  const auto r = sim.run(0.0, t_end, y, yp, {});
  c.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  c.cpu_s = cpu_now() - cpu0;
  c.stats = r.stats;
  return c;
}

void report(benchmark::State& state, const Cost& c, double t_end) {
  const double cycles = 60 * t_end;
  state.counters["steps_per_cycle"] = c.stats.steps / cycles;
  state.counters["root_events_per_cycle"] = c.stats.root_events / cycles;
  state.counters["reinits_per_cycle"] = c.stats.reinits / cycles;
  state.counters["calc_ic_per_cycle"] = c.stats.consistency_solves / cycles;
  state.counters["jacobians_per_cycle"] = c.stats.jacobian_evals / cycles;
  state.counters["wall_s_per_sim_s"] = c.wall_s / t_end;
  state.counters["cpu_s_per_sim_s"] = c.cpu_s / t_end;
  state.counters["real_time_factor"] = t_end / c.wall_s;
  state.counters["real_time_factor_cpu"] = t_end / c.cpu_s;
}

void BM_EmtNetworkOneTcsc1s(benchmark::State& state) {
  Cost c, base;
  for (auto _ : state) {
    c = run_corridors(1, 1.75, 1.0);
    base = run_corridors(1, 1.0, 1.0);
  }
  report(state, c, 1.0);
  const double extra = static_cast<double>(c.stats.reinits - base.stats.reinits);
  state.counters["us_per_valve_event"] = extra > 0 ? 1e6 * (c.wall_s - base.wall_s) / extra : 0;
  state.counters["cpu_us_per_valve_event"] = extra > 0 ? 1e6 * (c.cpu_s - base.cpu_s) / extra : 0;
  state.counters["steps_per_valve_event"] =
      extra > 0 ? static_cast<double>(c.stats.steps - base.stats.steps) / extra : 0;
  state.counters["baseline_steps_per_cycle"] = base.stats.steps / 60.0;
}
BENCHMARK(BM_EmtNetworkOneTcsc1s)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_EmtNetworkTwoTcscs1s(benchmark::State& state) {
  Cost c;
  for (auto _ : state) c = run_corridors(2, 1.75, 1.0);
  report(state, c, 1.0);
}
BENCHMARK(BM_EmtNetworkTwoTcscs1s)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
