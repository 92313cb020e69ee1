// The three-phase EMT network of a whole case (grid::add_emt_network): started from the power
// flow of its positive-sequence equivalent it holds its periodic steady state (node voltages
// stay the cosines of the phasor solution, branch powers the power flow's), on a network with
// every device kind and on the Kundur two-area system; a bolted three-phase fault's steady
// current equals the phasor fault current of the same network; exact Jacobians; and the devices
// it does not have yet are reported in one error with file, line and field.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>

#include "emt_run.hpp"
#include "engine/jacobian_check.hpp"
#include "grid/emt_line.hpp"
#include "grid/emt_linear.hpp"
#include "grid/emt_network.hpp"
#include "grid/power_flow.hpp"
#include "io/case_loader.hpp"
#include "io/input_error.hpp"
#include "spec_builders.hpp"

using namespace tcsim;
using namespace tcsim::grid;
using cplx = std::complex<double>;

namespace {

constexpr double kDeg = M_PI / 180;

// Two generators behind wye-delta step-ups (slack on the LV side of one, the other on the LV
// side of the second), a meshed 230 kV triangle with a 3-section line and a series-compensated
// line, an inductive and a leading load, a grounded capacitor, an ungrounded (delta) capacitor
// and an ungrounded reactor.
io::CaseSpec mixed_case() {
  using namespace grid::test;
  io::CaseSpec s;
  s.buses = {bus("1", 20), bus("2"), bus("3"), bus("4"), bus("5", 20)};
  auto t1 = transformer("T1", "1", "2", 900, 0.002, 0.15);
  t1.from_winding = "d";
  auto t2 = transformer("T2", "3", "5", 600, 0.002, 0.15, 1.02);
  t2.to_winding = "d";
  s.transformers = {t1, t2};
  auto l24 = line("L24", "2", "4", 0.01, 0.10, 0.20);
  l24.series_capacitor_pct = 30;
  s.lines = {line("L23", "2", "3", 0.01, 0.12, 0.40), l24,
             line("L34", "3", "4", 0.008, 0.08, 0.15)};
  s.loads = {load("LD4", "4", 400, 100), load("LD2", "2", 100, -30)};
  auto c4 = shunt("C4", "4", 100);
  c4.grounded = true;
  s.shunts = {c4, shunt("C4d", "4", 50), shunt("R3", "3", -50)};
  s.generators = {generator("G1", "1", 0, 1.03, true), generator("G5", "5", 300, 1.01)};
  return s;
}

// Source impedance of each generator (its Ra + j X2 on the system base, as machine data gives).
void give_sources(Network& net, cplx z_own = {0.025, 0.25}) {
  for (auto& g : net.generators) g.z2 = z_own * (100.0 / 900.0);
}

struct Built {
  Network net, eq;
  PowerFlowResult pf;
  EmtNetworkInfo info;
  engine::System sys;
};

void build(Built& b, const io::CaseSpec& spec, bool sources = true,
           const EmtNetworkParams& p = {}) {
  b.net = build_network(spec);
  if (sources) give_sources(b.net);
  b.eq = emt_equivalent_network(spec, b.net, p);
  b.pf = solve_power_flow(b.eq);
  b.info = add_emt_network(spec, b.net, b.pf, b.sys, p);
  b.sys.finalise();
}

// Largest deviation of every node voltage from the cosines of its phasor over a run.
double worst_voltage_deviation(const Built& b, const test::EmtRun& run,
                               const std::vector<int>& buses) {
  const double w = 2 * M_PI * b.net.f_hz;
  double worst = 0;
  for (std::size_t k = 0; k < buses.size(); ++k) {
    const cplx v = b.pf.v(buses[k]) * std::polar(1.0, b.info.bus_rotation_rad[buses[k]]);
    for (int p = 0; p < 3; ++p)
      for (std::size_t s = 0; s < run.t.size(); ++s)
        worst = std::max(worst, std::abs(run.x[3 * k + p][s] - instantaneous(v, w, run.t[s], p)));
  }
  return worst;
}

std::vector<std::string> voltage_signals(const Network& net, std::vector<int>& buses) {
  std::vector<std::string> names;
  for (int b = 0; b < static_cast<int>(net.buses.size()); ++b) {
    buses.push_back(b);
    for (const char* ph : {"a", "b", "c"})
      names.push_back("bus." + net.buses[b].id + ".v" + ph + "_pu");
  }
  return names;
}

}  // namespace

TEST(EmtNetwork, StartsInItsPeriodicSteadyStateAndHoldsIt) {
  Built b;
  build(b, mixed_case());
  // Rotations: the slack's LV bus is the reference; YNd1 puts the 230 kV side 30° ahead and the
  // second generator's LV bus back at 0.
  EXPECT_NEAR(b.info.bus_rotation_rad[b.net.bus("2")] / kDeg, 30.0, 1e-12);
  EXPECT_NEAR(b.info.bus_rotation_rad[b.net.bus("4")] / kDeg, 30.0, 1e-12);
  EXPECT_NEAR(b.info.bus_rotation_rad[b.net.bus("5")] / kDeg, 0.0, 1e-12);
  EXPECT_EQ(b.info.line_sections[b.net.branch("L23")], 3);  // sqrt(0.12 * 0.4) = 0.22 rad
  EXPECT_EQ(b.info.line_sections[b.net.branch("L34")], 2);  // 0.11 rad
  EXPECT_FALSE(b.info.bus_capacitive[b.net.bus("1")]);
  EXPECT_TRUE(b.info.bus_capacitive[b.net.bus("3")]);
  // The initial point is consistent and the Jacobian exact.
  {
    std::vector<double> y(b.sys.size()), yp(b.sys.size());
    b.sys.initialise(y, yp);
    const auto rep = b.sys.residual_report(0.0, y.data(), yp.data(), 3);
    EXPECT_LT(rep.max_abs, 1e-9) << rep.str();
    const auto chk = engine::check_jacobian(b.sys, 0.0, y, yp);
    EXPECT_LT(chk.max_rel_error, 1e-7) << chk.str(b.sys);
    EXPECT_EQ(chk.missing_entries, 0);
  }
  std::vector<int> buses;
  auto names = voltage_signals(b.net, buses);
  names.push_back("line.L24.p_mw");
  names.push_back("xfmr.T2.p_mw");
  // atol 1e-11: the stray nodes' voltages carry 0.1 atol / g_stray (emt_bus.cpp), 1e-8 pu here.
  const auto run = test::run_emt(b.sys, 0.5, 1.0 / (60 * 20), names, 1e-7, 1e-11);
  ASSERT_TRUE(run.result.ok) << run.result.message;
  const double worst = worst_voltage_deviation(b, run, buses);
  std::printf(
      "mixed network, 0.5 s: largest node-voltage deviation from the phasor cosines %.3e pu (%ld "
      "steps)\n",
      worst, run.result.stats.steps);
  EXPECT_LT(worst, 1e-5);
  // Instantaneous three-phase power of a balanced steady state is constant: the power flow's.
  const auto& br = b.pf.branches;
  auto pf_p = [&](const std::string& id) {
    for (const auto& r : br)
      if (r.id == id) return r.p_from_mw;
    return std::nan("");
  };
  const std::size_t np = names.size();
  for (std::size_t s = 0; s < run.t.size(); ++s) {
    EXPECT_NEAR(run.x[np - 2][s], pf_p("L24"), 1e-3) << "t = " << run.t[s];
    EXPECT_NEAR(run.x[np - 1][s], pf_p("T2"), 1e-3) << "t = " << run.t[s];
  }
}

TEST(EmtNetwork, KundurTwoAreaHoldsItsSteadyState) {
  auto spec = io::load_case(std::string(TCSIM_SOURCE_DIR) + "/cases/kundur_two_area/st1a.yaml");
  Built b;
  b.net = build_network(spec);
  b.eq = emt_equivalent_network(spec, b.net);
  b.pf = solve_power_flow(b.eq);
  b.info = add_emt_network(spec, b.net, b.pf, b.sys);
  b.sys.finalise();
  // The equivalent's power flow is the phasor one but for the long-line correction of the
  // chains and the strays: the tie flow moves by a fraction of a percent.
  const auto pf0 = solve_power_flow(b.net);
  for (std::size_t k = 0; k < pf0.branches.size(); ++k)
    if (pf0.branches[k].id == "L7_8")
      std::printf("Kundur tie line L7_8: phasor %.3f MW, EMT equivalent %.3f MW\n",
                  pf0.branches[k].p_from_mw, b.pf.branches[k].p_from_mw);
  std::vector<int> buses;
  const auto names = voltage_signals(b.net, buses);
  // What remains is the integrator's phase error, not a start-up transient: it shrinks with
  // the tolerance (BDF's error per cycle accumulates over the 30 cycles).
  double last = 0;
  for (double rtol : {spec.simulation.rtol, spec.simulation.rtol / 100}) {
    const auto run = test::run_emt(b.sys, 0.5, 1.0 / (60 * 20), names, rtol,
                                   rtol * spec.simulation.atol / spec.simulation.rtol);
    ASSERT_TRUE(run.result.ok) << run.result.message;
    const double worst = worst_voltage_deviation(b, run, buses);
    std::printf(
        "Kundur, 0.5 s at rtol %g: largest node-voltage deviation %.3e pu (%ld steps, %ld "
        "error-test "
        "failures, %ld Jacobians)\n",
        rtol, worst, run.result.stats.steps, run.result.stats.error_test_fails,
        run.result.stats.jacobian_evals);
    EXPECT_LT(worst, 1e-3);
    if (last > 0) {
      EXPECT_LT(worst, last / 10);
    }
    last = worst;
  }
}

TEST(EmtNetwork, BoltedThreePhaseFaultCurrentEqualsThePhasorFaultCurrent) {
  auto spec = mixed_case();
  io::DisturbanceSpec d;
  d.id = "F4";
  d.type = "bus_fault";
  d.bus = "4";
  d.phases = "abcg";
  d.t_s = 0.1;
  d.duration_s = 10.0;
  spec.disturbances = {d};
  Built b;
  build(b, spec);
  // Phasor solution of the same network (the equivalent's Y-bus, loads as their impedance,
  // sources behind z2 with their EMFs, 1e-6 pu at the fault).
  const int n = static_cast<int>(b.net.buses.size()), f = b.net.bus("4");
  Eigen::MatrixXcd y = Eigen::MatrixXcd(b.eq.ybus());
  Eigen::VectorXcd inj = Eigen::VectorXcd::Zero(n);
  for (const auto& ld : b.net.loads)
    y(ld.bus, ld.bus) += std::conj(ld.s) / std::norm(b.pf.v(ld.bus));
  for (const auto& g : b.net.generators) {
    double p = 0, q = 0;
    for (const auto& r : b.pf.generators)
      if (r.id == g.id) p = r.p_mw, q = r.q_mvar;
    const cplx v = b.pf.v(g.bus), i = std::conj(cplx{p, q} / 100.0 / v);
    y(g.bus, g.bus) += 1.0 / *g.z2;
    inj(g.bus) += (v + *g.z2 * i) / *g.z2;
  }
  EXPECT_LT((y * b.pf.v - inj).cwiseAbs().maxCoeff(), 1e-8);  // the prefault point solves it
  y(f, f) += 1e6;
  const Eigen::VectorXcd v = y.partialPivLu().solve(inj);
  const double i_fault = std::abs(v(f)) * 1e6;
  const auto run =
      test::run_emt(b.sys, 0.6, 1.0 / (60 * 64),
                    {"fault.F4.ia_pu", "fault.F4.ib_pu", "fault.F4.ic_pu"}, 1e-7, 1e-9);
  ASSERT_TRUE(run.result.ok) << run.result.message;
  for (int p = 0; p < 3; ++p) {
    const cplx m = test::fundamental(run, p, 0.6 - 1.0 / 60, 60);
    std::printf("phase %c: EMT %.6f pu, phasor %.6f pu\n", 'a' + p, std::abs(m), i_fault);
    EXPECT_NEAR(std::abs(m) / i_fault - 1, 0.0, 1e-4);
  }
}

TEST(EmtNetwork, ListsWhatItDoesNotHaveYetWithFileAndLine) {
  // A transformer trip, a fault with reactance and a line out of service to be closed: all in
  // one error, each with its file, line and field. (TCSC modules and machines are the caller's;
  // line faults, recloses, load steps and rejections exist.)
  const std::string text = "extends: " + std::string(TCSIM_SOURCE_DIR) +
                           "/cases/kundur_two_area/fault.yaml\n"
                           "disturbances:\n"
                           "  - {id: T, type: branch_trip, branch: T1_5, t_s: 1.2}\n"
                           "  - {id: FX, type: bus_fault, bus: '7', t_s: 1.2, duration_s: 0.1, x_pu: 0.01}\n";
  auto spec = io::load_case_text(text, "missing.yaml");
  Built b;
  b.net = build_network(spec);
  b.pf = solve_power_flow(b.net);
  try {
    add_emt_network(spec, b.net, b.pf, b.sys);
    ADD_FAILURE() << "no error";
  } catch (const io::InputError& e) {
    const std::string all = e.what();
    EXPECT_NE(all.find("missing.yaml:"), std::string::npos) << all;
    EXPECT_NE(all.find("disturbances[T].branch: 'T1_5' is not a line"), std::string::npos) << all;
    EXPECT_NE(all.find("disturbances[FX].x_pu: fault reactance"), std::string::npos) << all;
  }
}

TEST(EmtNetwork, LeavesTheTcscsToTheCallerWithCapacitiveNodes) {
  // The three-area case's modules (7-7a, 7-7b): the network is built without them (the caller
  // adds tcsc::add_emt_tcsc) and both of each module's nodes have differential voltages; a
  // module between two nodes with no capacitance to ground is an error naming it.
  auto spec = io::load_case(std::string(TCSIM_SOURCE_DIR) + "/cases/three_area/network.yaml");
  Built b;
  b.net = build_network(spec);
  b.eq = emt_equivalent_network(spec, b.net);
  b.pf = solve_power_flow(b.eq);
  b.info = add_emt_network(spec, b.net, b.pf, b.sys);
  for (const char* id : {"7", "7a", "7b"}) EXPECT_TRUE(b.info.bus_capacitive[b.net.bus(id)]) << id;
  for (const auto& comp : b.sys.components()) EXPECT_NE(comp->kind(), "tcsc");

  using namespace grid::test;
  io::CaseSpec s;
  s.buses = {bus("1"), bus("2"), bus("3")};
  s.lines = {line("L12", "1", "2", 0.01, 0.1), line("L34", "3", "1", 0.01, 0.1)};
  s.generators = {generator("G1", "1", 0, 1.0, true)};
  tcsc::TcscSpec t;
  t.id = "T", t.from = "2", t.to = "3", t.c_uf = 87.76, t.l_mh = 12.8, t.kb_ref = 1.75;
  s.tcscs = {t};
  Built c;
  c.net = build_network(s);
  give_sources(c.net);
  c.pf = solve_power_flow(emt_equivalent_network(s, c.net));
  try {
    add_emt_network(s, c.net, c.pf, c.sys);
    ADD_FAILURE() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("TCSC 'T': neither bus '2' nor bus '3' has a capacitance"),
              std::string::npos)
        << e.what();
  }
}

TEST(EmtNetwork, KundurBusFaultClearsPhaseByPhaseAndTheVoltageReturns) {
  // The case's bolted three-phase fault at bus 8 (t = 1 s, 5 cycles), generators as ideal
  // sources: each phase opens at its own current zero within half a cycle of the clearing
  // command, and the voltage comes back to its pre-fault value (the sources are fixed).
  auto spec = io::load_case(std::string(TCSIM_SOURCE_DIR) + "/cases/kundur_two_area/fault.yaml");
  Built b;
  b.net = build_network(spec);
  b.eq = emt_equivalent_network(spec, b.net);
  b.pf = solve_power_flow(b.eq);
  b.info = add_emt_network(spec, b.net, b.pf, b.sys);
  b.sys.finalise();
  const auto run =
      test::run_emt(b.sys, 1.5, 1.0 / (60 * 32),
                    {"bus.8.va_pu", "fault.F8.ia_pu", "fault.F8.ib_pu", "fault.F8.ic_pu"},
                    spec.simulation.rtol, spec.simulation.atol);
  ASSERT_TRUE(run.result.ok) << run.result.message;
  const double t_clear = 1.0 + 5.0 / 60;
  // The instant each fault phase current last differed from zero.
  for (int p = 1; p <= 3; ++p) {
    double last = 0;
    for (std::size_t s = 0; s < run.t.size(); ++s)
      if (run.x[p][s] != 0.0) last = run.t[s];
    EXPECT_GT(last, t_clear) << "phase " << p;
    EXPECT_LT(last, t_clear + 0.5 / 60 + 1e-3) << "phase " << p;
  }
  const double v0 = std::abs(b.pf.v(b.net.bus("8")));
  const double v_during = std::abs(test::fundamental(run, 0, 1.04, 60));
  const double v_after = std::abs(test::fundamental(run, 0, 1.5 - 1.0 / 60, 60));
  std::printf(
      "Kundur bus 8: |V| %.4f before, %.2e during the fault, %.4f at 1.5 s (%ld steps, %ld root "
      "events)\n",
      v0, v_during, v_after, run.result.stats.steps, run.result.stats.root_events);
  EXPECT_LT(v_during, 1e-3);
  EXPECT_NEAR(v_after / v0, 1.0, 0.02);
}

TEST(EmtNetwork, LineBreakerOpensEachPhaseAtItsCurrentZero) {
  // branch_trip of L34 (two sections) at 0.1 s: at each end the three phases open at three
  // different instants, each where its series current crossed zero, within half a cycle.
  auto spec = mixed_case();
  io::DisturbanceSpec d;
  d.id = "trip";
  d.type = "branch_trip";
  d.branch = "L34";
  d.t_s = 0.1;
  spec.disturbances = {d};
  Built b;
  build(b, spec);
  auto* line = dynamic_cast<EmtLine*>(b.sys.find_component("line.L34"));
  ASSERT_NE(line, nullptr);
  const auto run =
      test::run_emt(b.sys, 0.2, 1.0 / (60 * 32),
                    {"line.L34.ia_ka", "line.L34.ib_ka", "line.L34.ic_ka"}, 1e-7, 1e-9);
  ASSERT_TRUE(run.result.ok) << run.result.message;
  for (int e = 0; e < 2; ++e) {
    for (int p = 0; p < 3; ++p) {
      const double t = line->opened_at(e, p);
      ASSERT_TRUE(std::isfinite(t)) << "end " << e << " phase " << p;
      EXPECT_GT(t, 0.1);
      EXPECT_LT(t, 0.1 + 0.5 / 60 + 1e-4);
    }
    EXPECT_GT(std::abs(line->opened_at(e, 0) - line->opened_at(e, 1)), 1e-3);
    EXPECT_GT(std::abs(line->opened_at(e, 1) - line->opened_at(e, 2)), 1e-3);
    EXPECT_GT(std::abs(line->opened_at(e, 0) - line->opened_at(e, 2)), 1e-3);
  }
  // Once open, the from end carries only its half-section charging (on the bus side of the
  // breaker): a few percent of the load current, no longer the flow.
  double before = 0, after = 0;
  for (std::size_t s = 0; s < run.t.size(); ++s)
    for (int p = 0; p < 3; ++p) {
      if (run.t[s] < 0.1) before = std::max(before, std::abs(run.x[p][s]));
      if (run.t[s] > 0.15) after = std::max(after, std::abs(run.x[p][s]));
    }
  std::printf(
      "L34 from-end current peak: %.4f kA before the trip, %.4f kA after (its bus-side charging)\n",
      before, after);
  EXPECT_LT(after, 0.2 * before);
}
