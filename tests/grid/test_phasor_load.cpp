// ZIP load modes (issue 8): staged recovery at the pre-event voltage, only where needed, and
// hysteresis on the low-voltage threshold.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>

#include "engine/system.hpp"
#include "grid/phasor_bus.hpp"
#include "grid/phasor_load.hpp"

using namespace tcsim;

namespace {

// One bus with one load: P0 = 1 pu (100 MW on 100 MVA), Q0 = 0.2 pu, power-flow voltage v0.
struct LoadRig {
  engine::System sys;
  grid::PhasorLoad* load;
  std::vector<double> y, yp;
  int vr, vi;
  LoadRig(io::ZipSpec pm, io::ZipSpec qm, double v0 = 1.0) {
    sys.emplace<grid::PhasorBus>("1", std::complex<double>(v0, 0.0));
    load = &sys.emplace<grid::PhasorLoad>("L", "1", std::complex<double>(1.0, 0.2), v0, pm, qm, 0.7, 100.0);
    sys.finalise();
    sys.initialise(y, yp);
    vr = sys.layout().find("bus.1.vr");
    vi = sys.layout().find("bus.1.vi");
  }
  void set_v(double v) {
    y[vr] = v;
    y[vi] = 0.0;
  }
  double p_mw() const {
    double out[2];
    load->signals(0, y.data(), yp.data(), out);
    return out[0];
  }
};

}  // namespace

TEST(PhasorLoad, StagedRecoveryIsConstantImpedanceAtThePreEventVoltage) {
  // A constant-power load at 1 pu: relaxed, it draws its pre-event power at the pre-event voltage
  // and P_pre (V/V_pre)^2 elsewhere — not P0 (V/Vth)^2, about twice P0 at 1 pu.
  LoadRig r({.z = 0, .i = 0, .p = 1}, {.z = 0, .i = 0, .p = 1});
  r.set_v(0.95);  // the pre-event point
  EXPECT_TRUE(r.load->relax_for_consistency(0.0, r.y.data(), r.yp.data()));
  EXPECT_NEAR(r.p_mw(), 100.0, 1e-9);
  r.set_v(0.8);
  EXPECT_NEAR(r.p_mw(), 100.0 * (0.8 / 0.95) * (0.8 / 0.95), 1e-9);
}

TEST(PhasorLoad, StagedRecoveryLeavesConstantImpedanceLoadsAlone) {
  // Already constant impedance: relaxing changes nothing, so it is not a change of equations.
  LoadRig r({.z = 1, .i = 0, .p = 0}, {.z = 1, .i = 0, .p = 0});
  r.set_v(0.95);
  EXPECT_FALSE(r.load->relax_for_consistency(0.0, r.y.data(), r.yp.data()));
  EXPECT_NEAR(r.p_mw(), 100.0 * 0.95 * 0.95, 1e-9);
}

TEST(PhasorLoad, RelaxedLoadReturnsToItsCharacteristicWhereItsVoltageAllows) {
  LoadRig r({.z = 0, .i = 1, .p = 0}, {.z = 1, .i = 0, .p = 0});
  r.set_v(0.95);
  ASSERT_TRUE(r.load->relax_for_consistency(0.0, r.y.data(), r.yp.data()));
  r.set_v(0.9);  // the consistent point after the event: well above the threshold
  EXPECT_TRUE(r.load->settle_modes(0.0, r.y.data(), r.yp.data()));
  EXPECT_NEAR(r.p_mw(), 100.0 * 0.9, 1e-9);  // constant current again
}

TEST(PhasorLoad, RelaxedLoadInsideTheHysteresisBandSettlesLow) {
  // The relaxed constant impedance draws less than the load's own characteristic below the
  // pre-event voltage, so its voltage overstates the load's: within Vth + hysteresis it is not
  // taken as a sign that constant power is solvable (the Kundur bolted fault at bus 8 put bus 7's
  // load at 0.7007 there, with no constant-power point). It ends like the low-voltage mode.
  const double h = grid::PhasorLoad::kDefaultHysteresisPu;
  for (double v : {0.7 + 0.5 * h, 0.7 + 2 * h}) {
    LoadRig r({.z = 0, .i = 0, .p = 1}, {.z = 0, .i = 0, .p = 1});
    r.set_v(0.95);
    ASSERT_TRUE(r.load->relax_for_consistency(0.0, r.y.data(), r.yp.data()));
    r.set_v(v);
    EXPECT_TRUE(r.load->settle_modes(0.0, r.y.data(), r.yp.data()));
    const bool low = v < 0.7 + h;
    EXPECT_EQ(r.load->mode(), low ? grid::PhasorLoad::Mode::Low : grid::PhasorLoad::Mode::Normal) << v;
    // Low: P0 (V/Vth)^2; normal: P0.
    EXPECT_NEAR(r.p_mw(), low ? 100.0 * (v / 0.7) * (v / 0.7) : 100.0, 1e-9) << v;
  }
}

TEST(PhasorLoad, LowVoltageModeHasHysteresis) {
  // Below 0.7 pu the load is in low-voltage mode; it leaves only above 0.7 + hysteresis, so a
  // voltage sitting at the threshold does not chatter.
  LoadRig r({.z = 0, .i = 0, .p = 1}, {.z = 0, .i = 0, .p = 1});
  r.set_v(0.69);
  EXPECT_TRUE(r.load->settle_modes(0.0, r.y.data(), r.yp.data()));
  const double h = grid::PhasorLoad::kDefaultHysteresisPu;
  ASSERT_GT(h, 0.0);
  r.set_v(0.7 + 0.5 * h);
  EXPECT_FALSE(r.load->settle_modes(0.0, r.y.data(), r.yp.data()));  // still low
  double g = 0;
  r.load->roots(0.0, r.y.data(), r.yp.data(), &g);
  EXPECT_NEAR(g, -0.5 * h, 1e-12);  // watching for the rise through 0.7 + h
  EXPECT_EQ(r.load->root_direction(0), 1);
  r.set_v(0.7 + 2 * h);
  EXPECT_TRUE(r.load->settle_modes(0.0, r.y.data(), r.yp.data()));  // back to normal
  r.load->roots(0.0, r.y.data(), r.yp.data(), &g);
  EXPECT_NEAR(g, 2 * h, 1e-12);  // watching for the fall through 0.7
  EXPECT_EQ(r.load->root_direction(0), -1);
}

// Going low where |V| falls through Vth restarts without the consistency solve
// (Component::root_keeps_consistency): the low mode's constant impedance is fitted at Vth, so the
// load draws the same current there in both modes and the residual does not move. Going back at
// Vth + hysteresis is a jump of the load current (1.218 to 1.167 pu here): not claimed.
TEST(PhasorLoad, GoingLowAtTheThresholdLeavesTheResidualUnmoved) {
  LoadRig r({.z = 0.2, .i = 0.3, .p = 0.5}, {.z = 0.1, .i = 0.1, .p = 0.8});
  r.y[r.vr] = 0.7 * std::cos(0.3);  // on the threshold, off the real axis
  r.y[r.vi] = 0.7 * std::sin(0.3);
  auto residual = [&] {
    std::vector<double> f(r.sys.size());
    r.sys.residual(0.0, r.y.data(), r.yp.data(), f.data());
    return f;
  };
  const auto before = residual();
  ASSERT_GT(std::hypot(before[r.vr], before[r.vi]), 0.5);  // the load's current, > 0.5 pu
  ASSERT_TRUE(r.load->on_root(0, -1, 0.0, r.y.data(), r.yp.data()));
  ASSERT_EQ(r.load->mode(), grid::PhasorLoad::Mode::Low);
  EXPECT_TRUE(r.sys.root_keeps_consistency(0));
  const auto low = residual();
  for (int k : {r.vr, r.vi}) EXPECT_NEAR(low[k], before[k], 1e-15 * std::fabs(before[k])) << k;  // rounding
  // Back to normal where the rising voltage crosses Vth + hysteresis: the current jumps.
  const double v_up = 0.7 + grid::PhasorLoad::kDefaultHysteresisPu;
  r.y[r.vr] = v_up * std::cos(0.3);
  r.y[r.vi] = v_up * std::sin(0.3);
  const auto low_up = residual();
  ASSERT_TRUE(r.load->on_root(0, +1, 0.0, r.y.data(), r.yp.data()));
  EXPECT_FALSE(r.sys.root_keeps_consistency(0));
  const auto normal_up = residual();
  std::printf("load current at Vth + hysteresis: low %.6f, normal %.6f pu\n", std::hypot(low_up[r.vr], low_up[r.vi]),
              std::hypot(normal_up[r.vr], normal_up[r.vi]));
  EXPECT_GT(std::fabs(normal_up[r.vr] - low_up[r.vr]), 1e-3);
}
