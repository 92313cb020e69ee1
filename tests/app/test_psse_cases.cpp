// The fault cases of cases/psse/ (the four ANDES systems, RAW + DYR imported in memory) end to
// end: each runs its bolted three-phase fault (1.0-1.1 s, no line trip) to 10 s and returns to
// its pre-fault operating point. The network after clearing is the network before it, loads and
// set-points are unchanged, so the post-fault equilibrium is the pre-fault one: branch flows
// return to their t = 0 values and the machines' relative angles stop moving. Also: the
// linearisation at t = 0 has no mode in the right half-plane but NPCC's one physical exciter mode.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/modal.hpp"
#include "app/model_builder.hpp"
#include "app/recorder.hpp"
#include "engine/simulator.hpp"
#include "io/case_loader.hpp"

using namespace tcsim;

namespace {

struct CaseRun {
  io::CaseSpec spec;
  io::TimeSeries ts;
  engine::RunResult result;
  std::size_t variables = 0;
};

CaseRun run_case(const std::string& file, const std::vector<std::string>& overrides = {}) {
  CaseRun r;
  r.spec = io::load_case(std::string(TCSIM_SOURCE_DIR) + "/cases/psse/" + file, overrides);
  auto m = app::build_model(r.spec);
  r.variables = m.system->size();
  app::Recorder rec(*m.system, {"gen.*.delta_deg", "line.*.p_mw"});  // every line's flow
  engine::SolverOptions opt;
  opt.rtol = r.spec.simulation.rtol;
  opt.atol = r.spec.simulation.atol;
  opt.record_dt = r.spec.record.dt;
  opt.max_num_steps = r.spec.simulation.max_num_steps;
  engine::Simulator sim(*m.system, opt);
  r.result = sim.run(0.0, r.spec.simulation.t_end, m.y0, m.yp0, rec.observer());
  r.ts = rec.series();
  return r;
}

// Largest peak-to-peak, over the columns whose name contains `what`, of the signal minus the
// same instant's value of the first such column (relative rotor angles), within [t0, t1].
double relative_swing(const io::TimeSeries& ts, const std::string& what, double t0, double t1) {
  std::vector<int> cols;
  for (std::size_t j = 0; j < ts.names.size(); ++j)
    if (ts.names[j].find(what) != std::string::npos) cols.push_back(static_cast<int>(j));
  double worst = 0;
  for (int j : cols) {
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = 0; i < ts.t.size(); ++i) {
      if (ts.t[i] < t0 || ts.t[i] > t1) continue;
      const double x = ts.rows[i][j] - ts.rows[i][cols.front()];
      lo = std::min(lo, x), hi = std::max(hi, x);
    }
    worst = std::max(worst, hi - lo);
  }
  return worst;
}

// The largest distance, over the lines, of the pre-fault flow P(0) from the band [min, max] the
// flow covers in [t0, t1]: 0 when the remaining oscillation is centred on the pre-fault point.
// Also the largest pre-fault flow, MW.
std::pair<double, double> flow_return(const io::TimeSeries& ts, double t0, double t1) {
  double worst = 0, largest = 0;
  for (std::size_t j = 0; j < ts.names.size(); ++j) {
    if (ts.names[j].find(".p_mw") == std::string::npos) continue;
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = 0; i < ts.t.size(); ++i)
      if (ts.t[i] >= t0 && ts.t[i] <= t1)
        lo = std::min(lo, ts.rows[i][j]), hi = std::max(hi, ts.rows[i][j]);
    const double p0 = ts.rows.front()[j];
    worst = std::max(worst, std::max(lo - p0, p0 - hi));
    largest = std::max(largest, std::abs(p0));
  }
  return {worst, largest};
}

class PsseFaultCase : public ::testing::TestWithParam<const char*> {};

TEST_P(PsseFaultCase, RunsTo10sAndReturnsToThePreFaultPoint) {
  const CaseRun r = run_case(GetParam());
  ASSERT_TRUE(r.result.ok) << r.result.message;
  EXPECT_NEAR(r.ts.t.back(), 10.0, 1e-9);
  // The swing dies out: the relative rotor angles' peak-to-peak shrinks from one 2 s window to
  // the next after the first swings.
  double windows[4];
  for (int k = 0; k < 4; ++k)
    windows[k] = relative_swing(r.ts, "delta_deg", 2.0 + 2 * k, 4.0 + 2 * k);
  const auto [off, largest] = flow_return(r.ts, 8.0, 10.0);
  std::printf(
      "%s: %zu variables, %ld steps; relative angle swing %.3g, %.3g, %.3g, %.3g deg in "
      "2-4, 4-6, 6-8, 8-10 s; pre-fault flows off the 8-10 s band by at most %.3g MW "
      "(flows up to %.0f MW)\n",
      GetParam(), r.variables, r.result.stats.steps, windows[0], windows[1], windows[2], windows[3],
      off, largest);
  for (int k = 1; k < 4; ++k)
    EXPECT_LT(windows[k], windows[k - 1]) << GetParam() << " window " << k;
  // The network after clearing is the network before it: what still oscillates oscillates about
  // the pre-fault flows (to 0.5 % of the largest flow).
  EXPECT_LT(off, 0.005 * largest) << GetParam();
  // Limiter and load low-voltage events declared consistent restart without IDACalcIC, and the
  // residual check behind each claim holds (on Kundur 4 of its 9 root events fall back, as they
  // did before these claims: not resolved yet). On NPCC every root event is such an event
  // (IEEEX1 limits and loads going low).
  const auto& s = r.result.stats;
  const std::string name = GetParam();
  if (name != "kundur_fault.yaml") {
    EXPECT_EQ(s.consistency_fallbacks, 0) << name;
  }
  if (name == "npcc_fault.yaml") {
    EXPECT_EQ(s.cheap_restarts, s.root_events);
  }
}

// The Kundur case's bolted fault moved to bus 5 (G1's high-voltage bus) and bus 9 (a load bus):
// at the fault the constant-power loads have no solution, the staged recovery solves with them
// at constant impedance, and there a load sits above Vth + hysteresis (0.725 and 0.815 pu),
// where its own characteristic again has none; the second stage keeps the loads relaxed until
// the clearing (simulator.cpp, restart). The runs return to the pre-fault point like bus 8's.
TEST(PsseKundur, BoltedFaultsNextToTheLoadBusesRunAndReturn) {
  for (const char* bus : {"5", "9"}) {
    const CaseRun r = run_case("kundur_fault.yaml", {std::string("disturbances.fault_8.bus=") + bus});
    ASSERT_TRUE(r.result.ok) << "bus " << bus << ": " << r.result.message;
    EXPECT_NEAR(r.ts.t.back(), 10.0, 1e-9);
    double windows[4];
    for (int k = 0; k < 4; ++k)
      windows[k] = relative_swing(r.ts, "delta_deg", 2.0 + 2 * k, 4.0 + 2 * k);
    const auto [off, largest] = flow_return(r.ts, 8.0, 10.0);
    std::printf("kundur, fault at bus %s: %ld steps; relative angle swing %.3g, %.3g, %.3g, %.3g "
                "deg; flows off the pre-fault ones by at most %.3g MW\n",
                bus, r.result.stats.steps, windows[0], windows[1], windows[2], windows[3], off);
    for (int k = 1; k < 4; ++k) EXPECT_LT(windows[k], windows[k - 1]) << bus << " window " << k;
    EXPECT_LT(off, 0.005 * largest) << bus;
  }
}

// Root in (lo, hi) of a polynomial-valued f with a sign change there, by bisection.
template <class F>
double bisect(F f, double lo, double hi) {
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (f(lo) * f(mid) <= 0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST_P(PsseFaultCase, NoUnstableModeAtTheOperatingPoint) {
  // NPCC has one, and it is physical for the data (cases/psse/README.md): generators 23_1 and
  // 23_2 share bus 23 and have the same self-excited IEEEX1 (KE = -0.05 < 0) without reactive
  // compensation. Whatever the machines, a combination of the two exciters leaves Vt unchanged,
  // so the system has, exactly, the root of one exciter's own loop with Vt held:
  //   (TE s + KE + d(SE Efd)/dEfd)(1 + s TF1)(1 + s TA) + KA KF s = 0
  // (Efd0 = 1.88, 1.94 lie below the saturation threshold A = 1.975: no slope). KE < 0 puts it in
  // the right half-plane at -KE/(TE + KA KF - KE TF1) = +0.011 1/s to first order.
  const bool npcc = std::string(GetParam()) == "npcc_fault.yaml";
  const auto spec = io::load_case(std::string(TCSIM_SOURCE_DIR) + "/cases/psse/" + GetParam());
  auto m = app::build_model(spec);
  const auto modes = analysis::modal_analysis(analysis::linearise(*m.system, 0.0, m.y0));
  // The angle reference is a mode at (numerically) zero in every system without an infinite bus
  // (ModalOptions::zero_tol); every other mode must be in the left half-plane.
  double rightmost = -INFINITY, unseen_exciter = NAN;
  std::size_t zero_modes = 0;
  if (npcc) {
    const auto& g1 = *std::find_if(spec.generators.begin(), spec.generators.end(),
                                   [](const auto& g) { return g.id == "23_1"; });
    const auto& g2 = *std::find_if(spec.generators.begin(), spec.generators.end(),
                                   [](const auto& g) { return g.id == "23_2"; });
    ASSERT_TRUE(g1.exciter_ieeex1 && g2.exciter_ieeex1);
    const auto& e = *g1.exciter_ieeex1;
    ASSERT_EQ(e.KE, g2.exciter_ieeex1->KE);
    ASSERT_EQ(e.KA, g2.exciter_ieeex1->KA);
    ASSERT_LT(e.KE, 0.0);
    unseen_exciter = bisect(
        [&](double s) { return (e.TE * s + e.KE) * (1 + s * e.TF1) * (1 + s * e.TA) + e.KA * e.KF * s; },
        0.0, 1.0);
  }
  for (const auto& md : modes.modes) {
    if (md.near_zero) {
      ++zero_modes;
      continue;
    }
    if (npcc && std::abs(md.real - unseen_exciter) < 1e-8 * unseen_exciter && std::abs(md.imag) < 1e-12) {
      std::printf("npcc: the exciter mode Vt does not see: %.12g 1/s (closed form %.12g)\n", md.real,
                  unseen_exciter);
      continue;
    }
    rightmost = std::max(rightmost, md.real);
  }
  // NPCC: the unseen exciter mode, and no other.
  EXPECT_EQ(modes.num_unstable(), npcc ? 1 : 0) << GetParam();
  std::printf(
      "%s: %zu states, %zu near-zero modes, rightmost other eigenvalue real part %.4g 1/s\n",
      GetParam(), modes.states.size(), zero_modes, rightmost);
  EXPECT_LT(rightmost, 0.0) << GetParam();
}

TEST(PsseKundur, ConstantFieldVoltageWithConstantPowerLoadsHasTheRealUnstableMode) {
  // Before EXDC2 was a model the Kundur case ran with constant field voltage and had a real mode
  // at +0.38 1/s on the machines' E'q. It is a voltage instability of constant-power loads without
  // voltage control, not a machine bug: with the same held field voltages and the loads made
  // constant impedance it is gone, and with the EXDC2 exciters (the case as shipped) too.
  auto rightmost_real = [](const io::CaseSpec& spec) {
    auto m = app::build_model(spec);
    const auto modes = analysis::modal_analysis(analysis::linearise(*m.system, 0.0, m.y0));
    double r = -INFINITY;
    for (const auto& md : modes.modes)
      if (!md.near_zero && std::abs(md.imag) < 1e-12) r = std::max(r, md.real);
    return r;
  };
  auto spec = io::load_case(std::string(TCSIM_SOURCE_DIR) + "/cases/psse/kundur_fault.yaml");
  EXPECT_LT(rightmost_real(spec), 0.0);
  for (auto& g : spec.generators) g.exciter_exdc2.reset();  // held Efd
  const double held = rightmost_real(spec);
  EXPECT_GT(held, 0.0);  // 0.38 1/s
  for (auto& l : spec.loads) l.p_model = l.q_model = {.z = 1, .i = 0, .p = 0};
  const double held_z = rightmost_real(spec);
  EXPECT_LT(held_z, 0.0);
  std::printf("kundur, rightmost real mode: %.4g 1/s with held Efd, %.4g with constant-Z loads\n",
              held, held_z);
}

INSTANTIATE_TEST_SUITE_P(Systems, PsseFaultCase,
                         ::testing::Values("kundur_fault.yaml", "ieee14_fault.yaml",
                                           "npcc_fault.yaml", "wecc_fault.yaml"),
                         [](const auto& info) {
                           std::string n = info.param;
                           return n.substr(0, n.find('_'));
                         });

}  // namespace
