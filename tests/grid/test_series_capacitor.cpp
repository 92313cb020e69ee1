// Fixed series capacitors on lines (LineSpec::series_capacitor_pct) and series-capacitor
// stand-ins written as lines with negative reactance.
#include <gtest/gtest.h>

#include <cmath>

#include "grid/network.hpp"
#include "grid/power_flow.hpp"
#include "spec_builders.hpp"

namespace tcsim::grid {
namespace {

using namespace test;

// Slack at bus 1 feeding bus 2 (load and a PV generator) through one line, so the line carries
// a real transfer (150 MW) at a real angle.
io::CaseSpec corridor(io::LineSpec l) {
  io::CaseSpec c;
  c.buses = {bus("1"), bus("2")};
  c.lines = {std::move(l)};
  c.loads = {load("LD2", "2", 250, 50)};  // 150 MW over the line
  c.shunts = {shunt("C2", "2", 100)};
  c.generators = {generator("G1", "1", 0, 1.03, true), generator("G2", "2", 100, 1.01)};
  return c;
}

void expect_same_flow(const io::CaseSpec& a, const io::CaseSpec& b) {
  const auto ra = solve_power_flow(build_network(a));
  const auto rb = solve_power_flow(build_network(b));
  ASSERT_LT(ra.max_mismatch_pu, 1e-10);
  ASSERT_LT(rb.max_mismatch_pu, 1e-10);
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(ra.buses[k].v_pu, rb.buses[k].v_pu, 1e-12);
    EXPECT_NEAR(ra.buses[k].angle_deg, rb.buses[k].angle_deg, 1e-10);
  }
  EXPECT_NEAR(ra.branches[0].p_from_mw, rb.branches[0].p_from_mw, 1e-8);
  EXPECT_NEAR(ra.branches[0].q_from_mvar, rb.branches[0].q_from_mvar, 1e-8);
  EXPECT_NEAR(ra.branches[0].p_to_mw, rb.branches[0].p_to_mw, 1e-8);
  EXPECT_NEAR(ra.branches[0].q_to_mvar, rb.branches[0].q_to_mvar, 1e-8);
}

TEST(SeriesCapacitor, CompensatedLineFlowsAsTheReducedReactance) {
  // 400 km at 0.001 pu/km, 25 % compensated, two circuits: 0.4 -> 0.3 pu per circuit.
  auto comp = line_km("L", "1", "2", 400, 1e-4, 1e-3, 1.75e-3, 2);
  comp.series_capacitor_pct = 25;
  auto plain = line("L", "1", "2", 0.04, 0.3, 0.7, 2);
  expect_same_flow(corridor(comp), corridor(plain));
  // Totals form too.
  auto comp_totals = line("L", "1", "2", 0.04, 0.4, 0.7, 2);
  comp_totals.series_capacitor_pct = 25;
  expect_same_flow(corridor(comp_totals), corridor(plain));
  // And the series admittance itself.
  const Network net = build_network(corridor(comp));
  EXPECT_NEAR(std::abs(net.branches[0].y_series - 2.0 / cplx{0.04, 0.3}), 0.0, 1e-12);
  EXPECT_NEAR(net.branches[0].b_shunt, 2 * 0.7, 1e-12);  // charging unchanged
}

TEST(SeriesCapacitor, CompensationChangesTheFlowAngle) {
  // Same transfer, less reactance: smaller angle across the line.
  auto comp = line_km("L", "1", "2", 400, 1e-4, 1e-3, 0, 1);
  auto plain = comp;
  comp.series_capacitor_pct = 50;
  const auto rc = solve_power_flow(build_network(corridor(comp)));
  const auto rp = solve_power_flow(build_network(corridor(plain)));
  EXPECT_LT(std::abs(rc.buses[1].angle_deg), 0.6 * std::abs(rp.buses[1].angle_deg));
}

TEST(SeriesCapacitor, NegativeReactanceLineIsASeriesCapacitor) {
  // A line 1-m with x = -0.1 (capacitor) in series with m-2 at x = 0.4 flows as one line at 0.3.
  io::CaseSpec a = corridor(line("Lm2", "m", "2", 0.04, 0.4));
  a.buses.push_back(bus("m"));
  a.lines.push_back(line("Cap", "1", "m", 0.0, -0.1));
  const auto ra = solve_power_flow(build_network(a));
  const auto rb = solve_power_flow(build_network(corridor(line("L", "1", "2", 0.04, 0.3))));
  ASSERT_LT(ra.max_mismatch_pu, 1e-10);
  EXPECT_NEAR(ra.buses[1].v_pu, rb.buses[1].v_pu, 1e-10);
  EXPECT_NEAR(ra.buses[1].angle_deg, rb.buses[1].angle_deg, 1e-8);
  EXPECT_NEAR(ra.branches[0].p_to_mw, rb.branches[0].p_to_mw, 1e-8);
}

TEST(SeriesCapacitor, RejectsFullCompensation) {
  auto l = line("L", "1", "2", 0.01, 0.1);
  l.series_capacitor_pct = 100;
  EXPECT_THROW(build_network(corridor(l)), NetworkError);
  l.series_capacitor_pct = -5;
  EXPECT_THROW(build_network(corridor(l)), NetworkError);
}

}  // namespace
}  // namespace tcsim::grid
