// Three-area case A in the EMT formulation with its two thyristor-level TCSC modules
// (tcsc::add_emt_tcsc, bound by the model builder): 1.5 s through the case's 3-cycle bolted
// fault at bus 7, the modules' from node, with the paper's adaptive pole-shift controller (the
// other two controllers run alike: 1.5 s each in ~17 s wall on the shared machine). Before the fault
// each module holds its boost reference (kB_ref + dkB); after it the boost returns towards it
// with the PI's slow loop (docs/tcsc.md: the minimum-firing-angle guard keeps the modules out of
// the inductive latch-up a fault at their node otherwise causes); the firing order stays within
// its limits throughout.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "app/case_run.hpp"
#include "cli_helpers.hpp"
#include "io/case_loader.hpp"

using namespace tcsim;

TEST(ThreeAreaEmt, CaseARunsThroughTheFault) {
  const std::string path = std::string(TCSIM_SOURCE_DIR) + "/cases/three_area/A.yaml";
  for (const char* ctrl : {"pole_shift"}) {
    io::CaseSpec spec =
        io::load_case(path, {"simulation.formulation=emt", "simulation.t_end=1.5",
                             std::string("controllers.pod.type=") + ctrl, "record.dt=0.001"});
    spec.record.signals = {"tcsc.*.kb", "tcsc.*.dkb", "tcsc.*.alpha_deg"};
    const app::CaseRun run = app::simulate_case(spec, path);
    ASSERT_EQ(run.code, 0) << ctrl << ": " << (run.errors.empty() ? "" : run.errors.front());
    EXPECT_NEAR(run.result.t_reached, 1.5, 1e-9);
    const auto& st = run.result.stats;
    std::printf(
        "three-area A, EMT, %s: 1.5 s in %.2f s wall, %ld steps (%.0f per cycle), %ld "
        "root events, %ld restarts\n",
        ctrl, run.wall_s, st.steps, st.steps / 90.0, st.root_events, st.reinits);
    const auto& ts = run.series;
    for (const char* m : {"TCSC_a", "TCSC_b"}) {
      const std::string kb = std::string("tcsc.") + m + ".kb",
                        dkb = std::string("tcsc.") + m + ".dkb",
                        alpha = std::string("tcsc.") + m + ".alpha_deg";
      const auto& tc = *std::find_if(spec.tcscs.begin(), spec.tcscs.end(),
                                     [&](const auto& t) { return t.id == m; });
      const double pre = test::value_at(ts, 0.99, kb),
                   ref = tc.kb_ref + test::value_at(ts, 0.99, dkb);
      const double end = test::value_at(ts, 1.5, kb);
      std::printf("  %s: kB %.4f before the fault (reference %.4f), %.4f at 1.5 s\n", m, pre, ref,
                  end);
      EXPECT_NEAR(pre, ref, 0.01) << ctrl << " " << m;
      // Recovering, not latched (a latched module reads kB <= 1, inductive or capacitor only):
      // from 0.1 s after the clearing the boost stays within the range the controller can ask
      // for, kB_ref + [dkb_min, dkb_max] = [1.25, 2.25], give or take the PI's transient. Not a
      // tighter bound: the pole-shift controller's first post-fault decisions (dkB at +-0.5 or
      // near 0 every 0.1 s) change with any detail of the model (the line snubbers flipped its
      // choice at 1.4 s from +0.005 to -0.495, and kB at 1.5 s from 1.65 to 1.35).
      double lo = 1e9, hi = -1e9;
      const int k = ts.column(kb);
      for (std::size_t r = 0; r < ts.rows.size(); ++r)
        if (ts.t[r] >= 1.2 - 1e-9) lo = std::min(lo, ts.rows[r][k]), hi = std::max(hi, ts.rows[r][k]);
      std::printf("  %s: kB in [%.4f, %.4f] over 1.2-1.5 s\n", m, lo, hi);
      const double lowest = tc.kb_ref + tc.control.dkb_min, highest = tc.kb_ref + tc.control.dkb_max;
      EXPECT_GT(lo, lowest - 0.1) << ctrl << " " << m;
      EXPECT_LT(hi, highest + 0.1) << ctrl << " " << m;
      EXPECT_GT(end, lowest - 0.1) << ctrl << " " << m;
      const int a = ts.column(alpha);
      for (const auto& row : ts.rows) {
        EXPECT_GE(row[a], 148.0 - 1e-9) << ctrl << " " << m;
        EXPECT_LE(row[a], 180.0 + 1e-9) << ctrl << " " << m;
      }
    }
  }
}
