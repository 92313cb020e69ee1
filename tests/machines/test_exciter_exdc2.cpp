// PSS/E EXDC2 (1981 IEEE Type DC2; exciter_dc.hpp): ESDC2A's equations, so the tests are the
// Kundur record (kundur_full.dyr, ANDES cases) flat and against the closed-form response of the
// linear closed loop with its rate feedback, the mapping onto ESDC2A, the two readings of its
// saturation data E1 = 0, SE(E1) = 0, E2 = 1, SE(E2) = 1, Jacobians and bad data.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "machines/exciter_dc.hpp"
#include "test_exciter_psse_util.hpp"

using namespace tcsim::machines;
using namespace tcsim::machines::testing;

namespace {

// kundur_full.dyr, generator 1:
//   1 'EXDC2 ' 1  0.02 20 0.02 1 1 5.2 -4.16 1 0.83 0.0754 1.246 0 0 0 1 1 /
EXDC2Params kundur() {
  EXDC2Params p;
  p.TR = 0.02;
  p.KA = 20;
  p.TA = 0.02;
  p.TB = 1;
  p.TC = 1;
  p.VRMAX = 5.2;
  p.VRMIN = -4.16;
  p.KE = 1;
  p.TE = 0.83;
  p.KF = 0.0754;
  p.TF1 = 1.246;
  p.E1 = 0;
  p.SE1 = 0;
  p.E2 = 1;
  p.SE2 = 1;
  return p;
}

struct Exdc2Rig : ExciterRig<ExciterDC> {
  int vreg;
  Exdc2Rig(const EXDC2Params& p, double efd0 = kEfd0, double vt = 1.0)
      : ExciterRig(p, {}, efd0, vt), vreg(var("vr")) {}
};

// The linear closed loop (no limit, no saturation, TB = TC) as x' = A x + B u with
// x = (Vc, VR, Efd, XF), u = (Vref, Vt):
//   TR Vc' = Vt - Vc,  TA VR' = KA (Vref - Vc - KF/TF1 (Efd - XF)) - VR,
//   TE Efd' = VR - KE Efd,  TF1 XF' = Efd - XF.
// A step du at t1 gives dx(t) = A^-1 (e^{A (t - t1)} - I) B du, exactly.
struct LinearLoop {
  Eigen::Matrix4d A;
  Eigen::Matrix<double, 4, 2> B;
  explicit LinearLoop(const DcExciterParams& p) {
    const double kf = p.KF / p.TF1;
    A << -1 / p.TR, 0, 0, 0,                                           //
        -p.KA / p.TA, -1 / p.TA, -p.KA * kf / p.TA, p.KA * kf / p.TA,  //
        0, 1 / p.TE, -p.KE / p.TE, 0,                                  //
        0, 0, 1 / p.TF1, -1 / p.TF1;
    B << 0, 1 / p.TR,  //
        p.KA / p.TA, 0, 0, 0, 0, 0;
  }
  double efd_change(double dt, const Eigen::Vector2d& du) const {
    if (dt <= 0) return 0.0;
    const Eigen::Matrix4d e = (A * dt).exp();
    const Eigen::Vector4d dx = A.lu().solve((e - Eigen::Matrix4d::Identity()) * (B * du));
    return dx(2);
  }
};

}  // namespace

TEST(ExciterEXDC2, KundurRecordInitialisesAndHoldsFlat) {
  const EXDC2Params p = kundur();
  Exdc2Rig r(p);
  EXPECT_EQ(r.exc->type(), ExciterDC::Type::EXDC2);
  EXPECT_FALSE(r.exc->saturation().active());  // SE(E1) = 0: no saturation (default reading)
  EXPECT_LT(init_residual(r.sys), 1e-12);
  auto run = simulate(r.sys, 10.0, tight(0.1));
  ASSERT_TRUE(run.result.ok) << run.result.message;
  EXPECT_NEAR(run.y[r.efd], kEfd0, 1e-9);
  EXPECT_NEAR(run.y[r.vreg], p.KE * kEfd0, 1e-9);  // VR0 = KE Efd0
  EXPECT_NEAR(r.exc->vref(), p.KE * kEfd0 / p.KA + 1.0, 1e-12);
}

TEST(ExciterEXDC2, VrefAndVtStepsFollowTheClosedLoopClosedForm) {
  // The Kundur record with its rate feedback: a small Vref step, then a Vt dip, both inside the
  // limits (VR moves by at most KA 0.01 = 0.2 from 1.8, the ceiling is 5.2 Vt).
  const EXDC2Params p = kundur();
  const LinearLoop loop(p);
  Exdc2Rig r(p);
  const double t1 = 0.1, dref = 0.01, t2 = 3.0, dv = -0.02;
  r.exc->add_vref_step(t1, dref);
  r.vt_step(t2, dv);
  auto run = simulate(r.sys, 8.0, tight(1e-2));
  ASSERT_TRUE(run.result.ok) << run.result.message;
  EXPECT_EQ(r.exc->vr_mode(), Lim::Free);
  const double err = max_err(run, r.efd, [&](double t) {
    return kEfd0 + loop.efd_change(t - t1, {dref, 0}) + loop.efd_change(t - t2, {0, dv});
  });
  EXPECT_LT(err, 1e-7);
  // Not a trivial response: before the dip Efd has moved most of the way to its steady state
  // KA/KE dref = 0.2 above Efd0 (VF washes out).
  EXPECT_GT(run.trace.at(t2 - 0.01, r.efd) - kEfd0, 0.1);
}

TEST(ExciterEXDC2, IsEsdc2aOnTheSameData) {
  // The mapping: EXDC2 and ESDC2A with the same CONs give the same trajectory, including the
  // ceiling VRMAX Vt moving with a Vt dip.
  EXDC2Params p = kundur();
  ESDC2AParams q;
  static_cast<DcExciterParams&>(q) = p;
  Exdc2Rig a(p);
  ExciterRig<ExciterDC> b(q);
  for (auto* exc : {a.exc, b.exc}) exc->add_vref_step(0.1, 0.3);  // KA 0.3 = 6 > 5.2: ceiling
  a.vt_step(0.5, -0.2);
  b.vt_step(0.5, -0.2);
  auto ra = simulate(a.sys, 2.0, tight(1e-2)), rb = simulate(b.sys, 2.0, tight(1e-2));
  ASSERT_TRUE(ra.result.ok && rb.result.ok);
  ASSERT_EQ(ra.trace.t.size(), rb.trace.t.size());
  double err = 0;
  for (size_t k = 0; k < ra.trace.t.size(); ++k)
    err = std::max(err, std::fabs(ra.trace.y[k][a.efd] - rb.trace.y[k][b.efd]));
  EXPECT_EQ(err, 0.0);
  EXPECT_NEAR(ra.trace.at(0.45, a.vreg), 5.2, 1e-9);  // held on VRMAX Vt, Vt = 1
  EXPECT_NEAR(ra.y[a.vreg], 5.2 * 0.8, 1e-4);         // relaxed onto the lowered ceiling
}

TEST(ExciterEXDC2, SaturationDataWithSe1ZeroReadTwoWays) {
  EXDC2Params p = kundur();
  EXPECT_FALSE(p.saturation().active());
  // SE(E1) = 0 at E1 > 0 is no saturation too in the default reading.
  EXDC2Params q = p;
  q.E1 = 2, q.E2 = 3;
  EXPECT_FALSE(q.saturation().active());
  // The quadratic through both points: threshold at E1, B (E2 - E1)^2 = E2 SE(E2).
  q.saturation_se1_zero = "quadratic";
  EXPECT_EQ(q.saturation().A, 2.0);
  EXPECT_EQ(q.saturation().B, 3.0);
  // Kundur's points in that reading: A = 0, B = 1, SE(Efd) = Efd, so VR0 = Efd0 (KE + Efd0).
  p.saturation_se1_zero = "quadratic";
  const auto sat = p.saturation();
  EXPECT_EQ(sat.A, 0.0);
  EXPECT_EQ(sat.B, 1.0);
  EXPECT_DOUBLE_EQ(sat(1.7), 1.7);
  {
    Exdc2Rig r(p);
    EXPECT_LT(init_residual(r.sys), 1e-12);
    std::vector<double> y, yp;
    r.sys.initialise(y, yp);
    EXPECT_NEAR(y[r.vreg], kEfd0 * (1 + kEfd0), 1e-12);  // 5.04, under the ceiling 5.2
  }
  // At Efd0 = 2 it would need VR0 = 6 > 5.2: an error naming the limits.
  Exdc2Rig hi(p, 2.0);
  std::vector<double> y, yp;
  try {
    hi.sys.initialise(y, yp);
    ADD_FAILURE() << "initialised above the ceiling";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("outside the regulator limits [-4.16, 5.2]"),
              std::string::npos)
        << e.what();
  }
}

TEST(ExciterEXDC2, JacobianFreeAndOnTheCeiling) {
  EXDC2Params p = kundur();
  {
    Exdc2Rig r(p);
    r.exc->add_vref_step(0.05, 0.01);
    expect_jacobian_ok(r.sys, simulate(r.sys, 0.4), "free");
  }
  {
    p.saturation_se1_zero = "quadratic";
    Exdc2Rig r(p);
    r.exc->add_vref_step(0.05, 0.3);
    auto run = simulate(r.sys, 0.4);
    EXPECT_EQ(r.exc->vr_mode(), Lim::High);
    expect_jacobian_ok(r.sys, run, "ceiling, saturated");
  }
}

TEST(ExciterEXDC2, RejectsBadData) {
  EXDC2Params p = kundur();
  p.saturation_se1_zero = "linear";
  try {
    Exdc2Rig r(p);
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("EXDC2: saturation_se1_zero must be none or quadratic"),
              std::string::npos)
        << e.what();
  }
  p = kundur();
  p.TE = 0;
  EXPECT_THROW(Exdc2Rig r(p), std::invalid_argument);
}
