// Pole-shift controller: exact vs Nelder–Mead α, limits, determinism, no heap per sample, and
// the paper's third-order plant (§II-C) tracking its square-wave reference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "control/pole_shift.hpp"
#include "control/third_order_plant.hpp"
#include "test_alloc_counter.hpp"

using namespace tcsim::control;

namespace {

ThirdOrderPlantCase plant_case(const std::string& search = "exact", long seed = 1) {
  auto c = third_order_plant_default_case();
  c.controllers[0].pole_shift.alpha_search = search;
  c.simulation.seed = seed;
  return c;
}

double col(const tcsim::io::TimeSeries& ts, const std::string& name, size_t k) {
  const int j = ts.column(name);
  EXPECT_GE(j, 0) << name;
  return ts.rows[k][j];
}

// Drives a controller on the third-order plant, handing each sample's eq. 18 problem to `visit`.
template <class F>
void drive(const ThirdOrderPlantCase& c, int n, F&& visit) {
  ThirdOrderPlant plant(c.plant, 2);
  PoleShiftController ctrl(c.controllers[0].pole_shift);
  for (int k = 0; k < n; ++k) {
    const double t = k * c.plant.Ts_s;
    plant.step(ctrl.step(plant.y(), plant.reference(t + c.plant.Ts_s)));
    visit(ctrl);
  }
}

}  // namespace

// The exact minimiser is the global minimum over the feasible set: never beaten by a dense grid.
TEST(PoleShift, ExactAlphaIsTheFeasibleMinimum) {
  int checked = 0;
  drive(plant_case(), 1200, [&](const PoleShiftController& c) {
    if (!c.state().designed || !c.state().feasible) return;
    const auto& p = c.problem();
    const auto r = alpha_exact(p);
    double best = 1e300;
    for (int i = 0; i <= 4000; ++i) {
      const double a = p.lo + (p.hi - p.lo) * i / 4000.0, u = p.u(a);
      if (u >= p.u_min && u <= p.u_max) best = std::min(best, p.J(a));
    }
    EXPECT_LE(r.J, best + 1e-12 * (1 + best));
    EXPECT_GE(p.u(r.alpha), p.u_min - 1e-9);
    EXPECT_LE(p.u(r.alpha), p.u_max + 1e-9);
    ++checked;
  });
  EXPECT_GT(checked, 1000);
}

// Where Nelder–Mead converges on a unimodal J (one feasible interval, one stationary point in
// it), it finds the same α as the exact search; it is never better than the exact search.
TEST(PoleShift, ExactAndNelderMeadAgreeWhereNelderMeadConverges) {
  int compared = 0, agreed = 0, nm_conv = 0, total = 0, max_it = 0;
  double prev_alpha = 0.6;
  drive(plant_case(), 1200, [&](const PoleShiftController& c) {
    if (!c.state().designed) return;
    const auto& p = c.problem();
    const auto ex = alpha_exact(p);
    const auto nm = alpha_nelder_mead(p, prev_alpha, 0.05, 50, 1e-7);
    prev_alpha = ex.alpha;
    ++total;
    if (!nm.converged) return;
    ++nm_conv;
    // NM handles the u-limits by penalty, so it may stop just outside them; compare only where
    // it converged to a feasible point (the exact search is the feasible minimum, see above).
    if (!nm.feasible) return;
    max_it = std::max(max_it, nm.iterations);
    if (ex.feasible && nm.feasible) {
      EXPECT_LE(ex.J, nm.J + 1e-12 * (1 + nm.J));
    }
    double iv[kMaxPolyDeg + 2][2];
    if (alpha_feasible_intervals(p, iv) != 1) return;
    double crit[kMaxPolyDeg];
    if (real_roots_in(p.J.derivative(), iv[0][0], iv[0][1], crit) > 1) return;
    ++compared;
    if (std::abs(ex.alpha - nm.alpha) < 1e-4) ++agreed;
    else ADD_FAILURE() << "exact " << ex.alpha << " (J " << ex.J << ") vs NM " << nm.alpha << " (J " << nm.J << ")";
  });
  std::printf("NM converged %d/%d samples (max %d iterations); unimodal cases compared %d, agreed %d\n",
              nm_conv, total, max_it, compared, agreed);
  EXPECT_GT(compared, 500);
  EXPECT_EQ(agreed, compared);
}

TEST(PoleShift, LimitsAlwaysRespected) {
  for (const char* search : {"exact", "nelder_mead"}) {
    auto c = plant_case(search);
    auto& pc = c.controllers[0].pole_shift;
    pc.u_min = -0.4;
    pc.u_max = 0.5;
    pc.du_max_per_s = 1.0;
    pc.dither = 0.05;
    double u_prev = 0;
    drive(c, 1500, [&](const PoleShiftController& k) {
      const auto& s = k.state();
      EXPECT_GE(s.u, -0.4);
      EXPECT_LE(s.u, 0.5);
      EXPECT_LE(std::abs(s.u - u_prev), 1.0 * 0.1 + 1e-12);
      u_prev = s.u;
      if (s.designed) {
        EXPECT_GE(s.alpha, s.alpha_lo);
        EXPECT_LE(s.alpha, s.alpha_hi);
        EXPECT_LE(std::abs(s.alpha) * s.lambda_max, 1 - pc.stability_margin + 1e-12);
        EXPECT_GE(s.alpha, pc.alpha_min);
        EXPECT_LE(s.alpha, pc.alpha_max);
      }
    });
  }
}

TEST(PoleShift, SameSeedBitIdenticalRun) {
  for (const char* search : {"exact", "nelder_mead"}) {
    const auto r1 = run_third_order_plant(plant_case(search, 42));
    const auto r2 = run_third_order_plant(plant_case(search, 42));
    const auto r3 = run_third_order_plant(plant_case(search, 43));
    ASSERT_EQ(r1.rows.size(), r2.rows.size());
    bool same = true, differs = false;
    for (size_t k = 0; k < r1.rows.size(); ++k) {
      same &= std::memcmp(r1.rows[k].data(), r2.rows[k].data(), r1.rows[k].size() * sizeof(double)) == 0;
      differs |= r1.rows[k][0] != r3.rows[k][0];
    }
    EXPECT_TRUE(same) << search;
    EXPECT_TRUE(differs) << search;
  }
}

TEST(PoleShift, NoHeapAllocationPerSample) {
  for (const char* search : {"exact", "nelder_mead"}) {
    auto c = plant_case(search);
    ThirdOrderPlant plant(c.plant, 3);
    PoleShiftController ctrl(c.controllers[0].pole_shift);
    for (int k = 0; k < 10; ++k) plant.step(ctrl.step(plant.y(), 1.0));  // warm up
    const auto before = tcsim::test::g_new_calls.load();
    double sink = 0;
    for (int k = 0; k < 20000; ++k) {
      const double t = k * 0.1;
      sink += plant.step(ctrl.step(plant.y(), plant.reference(t + 0.1)));
    }
    const auto after = tcsim::test::g_new_calls.load();
    EXPECT_EQ(after - before, 0u) << search << " (sink " << sink << ")";
  }
  // The counter works: a vector allocates.
  const auto before = tcsim::test::g_new_calls.load();
  std::vector<double> v(10);
  EXPECT_GT(tcsim::test::g_new_calls.load(), before);
}

// Paper §II-C / Fig. 3: the unstable plant follows the ±1 square wave through saturation and slew
// limit, and α stays inside its bounds.
TEST(ThirdOrderPlant, TracksSquareWave) {
  for (const char* search : {"exact", "nelder_mead"}) {
    const auto c = plant_case(search);
    const auto ts = run_third_order_plant(c);
    ASSERT_EQ(ts.t.size(), 1201u);
    const double period = c.plant.ref_period_s, half = period / 2;
    double se = 0, se_settled = 0, amax = -9, amin = 9, umax = 0;
    int n = 0, ns = 0;
    for (size_t k = 0; k < ts.t.size(); ++k) {
      const double t = ts.t[k];
      const double e = col(ts, "plant.y", k) - col(ts, "plant.yr", k);
      umax = std::max(umax, std::abs(col(ts, "plant.u", k)));
      if (t < period) continue;  // first period: identification start-up
      se += e * e;
      ++n;
      if (std::fmod(t, half) >= half / 2) se_settled += e * e, ++ns;  // second half of each half-period
      const double a = col(ts, "ctrl.ps.alpha", k);
      amax = std::max(amax, a);
      amin = std::min(amin, a);
      EXPECT_LE(std::abs(a) * col(ts, "ctrl.ps.lambda_max", k), 1.0);
    }
    const double rms = std::sqrt(se / n), rms_settled = std::sqrt(se_settled / ns);
    std::printf("%s: tracking RMS after first period %.4f, settled %.4f; alpha in [%.3f, %.3f]; |u_act| <= %.3f\n",
                search, rms, rms_settled, amin, amax, umax);
    RecordProperty(std::string(search) + "_rms", ::testing::PrintToString(rms));
    EXPECT_LT(rms, 0.35) << search;
    EXPECT_LT(rms_settled, 0.05) << search;
    EXPECT_LE(umax, 0.55);
    EXPECT_GE(amin, -1.0);
    EXPECT_LE(amax, 1.0);
  }
}
