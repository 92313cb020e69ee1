// ZIP load modes (issue 8): staged recovery at the pre-event voltage, only where needed, and
// hysteresis on the low-voltage threshold.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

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
