// Kundur two-area system (Example 12.6) against the published load flows, copied below:
// [C] CRESYM colib kundur_two_area_system page (commit d56206b6) Tables 9/10, Dynawo's load
// flow, and OpenIPSL's Two_Areas_PSSE initial values (PSS/E); see docs/data-sources.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "grid/network.hpp"
#include "grid/power_flow.hpp"
#include "io/case_loader.hpp"

namespace tcsim::grid {
namespace {

// The shipped case file: the book's dispatch with G3 as slack at 1.03∠-6.8°.
io::CaseSpec kundur_case() {
  return io::load_case(std::string(TCSIM_SOURCE_DIR) + "/cases/kundur_two_area/network.yaml");
}

struct Phasor {
  double v, angle_deg;
};
// [C] Table 9 (Dynawo): bus voltages.
const std::map<std::string, Phasor> kDynawoBus = {
    {"1", {1.030, 20.200}},   {"2", {1.010, 10.433}},  {"3", {1.030, -6.885}},
    {"4", {1.010, -17.074}},  {"5", {1.006, 13.737}},  {"6", {0.978, 3.651}},
    {"7", {0.961, -4.759}},   {"8", {0.949, -18.633}}, {"9", {0.971, -32.234}},
    {"10", {0.983, -23.819}}, {"11", {1.008, -13.511}}};
// [C] Table 10 (Dynawo): generator output, MW / Mvar.
const std::map<std::string, std::pair<double, double>> kDynawoGen = {{"G1", {700.105, 185.067}},
                                                                     {"G2", {700.000, 234.676}},
                                                                     {"G3", {719.000, 175.986}},
                                                                     {"G4", {700.000, 202.071}}};
// OpenIPSL Two_Areas_PSSE initial values: terminal angle (deg), P, Q.
struct PsseGen {
  double angle_deg, p_mw, q_mvar;
};
const std::map<std::string, PsseGen> kPsseGen = {{"G1", {20.27066, 700, 185.0296}},
                                                 {"G2", {10.50628, 700, 234.6113}},
                                                 {"G3", {-6.8, 719.0941, 176.0262}},
                                                 {"G4", {-16.9921, 700, 202.0827}}};

void print_comparison(const Network& net, const PowerFlowResult& res) {
  std::printf("bus   V ours   V Dynawo   angle ours  angle Dynawo\n");
  for (const auto& b : res.buses) {
    const Phasor ref = kDynawoBus.at(b.id);
    std::printf("%-4s %8.4f %9.3f %12.3f %12.3f\n", b.id.c_str(), b.v_pu, ref.v, b.angle_deg,
                ref.angle_deg);
  }
  for (const auto& g : res.generators) {
    const auto [p, q] = kDynawoGen.at(g.id);
    const PsseGen& ps = kPsseGen.at(g.id);
    std::printf("%s P %.3f (Dynawo %.3f, PSS/E %.4f)  Q %.3f (Dynawo %.3f, PSS/E %.4f)\n",
                g.id.c_str(), g.p_mw, p, ps.p_mw, g.q_mvar, q, ps.q_mvar);
  }
  const auto& l78 = res.branches[net.branch("L7_8")];
  std::printf("tie 7->8 %.3f MW (Dynawo 400.431); losses %.3f MW\n", l78.p_from_mw, res.losses_mw);
}

void expect_matches_published(const Network& net, const PowerFlowResult& res) {
  print_comparison(net, res);
  EXPECT_LT(res.max_mismatch_pu, 1e-10);
  for (const auto& b : res.buses) {
    const Phasor ref = kDynawoBus.at(b.id);
    // Published voltages carry 3 decimals (±0.0005) and angles 3 decimals.
    EXPECT_NEAR(b.v_pu, ref.v, 0.002) << "bus " << b.id;
    EXPECT_NEAR(b.angle_deg, ref.angle_deg, 0.1) << "bus " << b.id;
    // Dynawo fixes G1's angle at 20.2° and lets G1 balance (700.105 MW), we fix G3 at -6.8°
    // as the book does; angle differences to bus 3 do not depend on that reference choice.
    const double ours_rel = b.angle_deg - res.buses[net.bus("3")].angle_deg;
    const double ref_rel = ref.angle_deg - kDynawoBus.at("3").angle_deg;
    EXPECT_NEAR(ours_rel, ref_rel, 0.02) << "bus " << b.id << " angle relative to bus 3";
  }
  for (const auto& g : res.generators) {
    const auto [p, q] = kDynawoGen.at(g.id);
    EXPECT_NEAR(g.p_mw, p, 0.2) << g.id;  // 0.105 MW of slack assigned differently (see above)
    EXPECT_NEAR(g.q_mvar, q, 0.5) << g.id;
    // PSS/E via OpenIPSL uses our slack choice: agreement to its printed digits.
    const PsseGen& ps = kPsseGen.at(g.id);
    EXPECT_NEAR(g.p_mw, ps.p_mw, 0.01) << g.id;
    EXPECT_NEAR(g.q_mvar, ps.q_mvar, 0.1) << g.id;
    EXPECT_NEAR(res.buses[net.bus(g.bus)].angle_deg, ps.angle_deg, 0.01) << g.id;
  }
  // Tie flow area 1 -> area 2 over the two 7-8 circuits: ≈ 400 MW (book), 400.431 (Dynawo).
  EXPECT_NEAR(res.branches[net.branch("L7_8")].p_from_mw, 400.431, 0.5);
}

TEST(Kundur, CaseFileMatchesPublishedLoadFlow) {
  const Network net = build_network(kundur_case());
  const PowerFlowResult res = solve_power_flow(net, {.flat_start = true});
  expect_matches_published(net, res);
  EXPECT_LE(res.iterations, 8);
  // Balance: 2734 MW of load plus the line and transformer I²R losses.
  double p_gen = 0;
  for (const auto& g : res.generators) p_gen += g.p_mw;
  EXPECT_NEAR(p_gen, 967 + 1767 + res.losses_mw, 1e-6);
}

// The remaining differences are set-up, not physics; reproducing each reference's set-up in turn
// must reproduce its table to the digits it prints.
TEST(Kundur, DynawoSlackChoiceReproducesDynawoTable) {
  // [C] Table 9/10: G1 at 20.200° balances (700.105 MW), G3 held at 719.000 MW.
  io::CaseSpec spec = kundur_case();
  for (auto& g : spec.generators) {
    g.slack = g.id == "G1";
    if (g.id == "G1") g.angle_deg = 20.2;
  }
  const Network net = build_network(spec);
  const PowerFlowResult res = solve_power_flow(net);
  for (const auto& b : res.buses) {
    EXPECT_NEAR(b.v_pu, kDynawoBus.at(b.id).v, 0.0005 + 1e-9) << "bus " << b.id;
    EXPECT_NEAR(b.angle_deg, kDynawoBus.at(b.id).angle_deg, 0.0005 + 1e-4) << "bus " << b.id;
  }
  for (const auto& g : res.generators) {
    EXPECT_NEAR(g.p_mw, kDynawoGen.at(g.id).first, 0.0005 + 1e-4) << g.id;
    EXPECT_NEAR(g.q_mvar, kDynawoGen.at(g.id).second, 0.0005 + 1e-4) << g.id;
  }
  EXPECT_NEAR(res.branches[net.branch("L7_8")].p_from_mw, 400.431, 0.0005);
}

TEST(Kundur, OpenIpslTransformerRoundingReproducesPsseValues) {
  // OpenIPSL enters the step-up reactance as X = 0.01667 on 100 MVA (ours: 0.15 × 100/900 =
  // 0.016667): 0.01667 × 900/100 = 0.15003 on the transformer's own base.
  io::CaseSpec spec = kundur_case();
  for (auto& t : spec.transformers) t.x_pu = 0.01667 * 900 / 100;
  const Network net = build_network(spec);
  const PowerFlowResult res = solve_power_flow(net);
  for (const auto& g : res.generators) {
    const PsseGen& ps = kPsseGen.at(g.id);
    EXPECT_NEAR(g.p_mw, ps.p_mw, 0.0005) << g.id;
    EXPECT_NEAR(g.q_mvar, ps.q_mvar, 0.0005) << g.id;
    EXPECT_NEAR(res.buses[net.bus(g.bus)].angle_deg, ps.angle_deg, 0.0005) << g.id;
  }
}

}  // namespace
}  // namespace tcsim::grid
