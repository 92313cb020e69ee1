// The three-phase EMT network devices against closed forms: an R-L branch energised by a
// source (AC and decaying DC), the coupled pi-section line's positive-sequence series impedance
// and charging from a steady-state run (equal to the phasor line for one section, converging to
// the distributed line as 1/n² with more), the transformer's winding phase shift and tap,
// single-phase-to-ground and phase-to-phase fault currents against the sequence networks, fault
// clearing that opens each phase at its own current zero, and the energy balance through an
// unbalanced fault.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "emt_run.hpp"
#include "engine/jacobian_check.hpp"
#include "grid/emt_bus.hpp"
#include "grid/emt_fault.hpp"
#include "grid/emt_line.hpp"
#include "grid/emt_source.hpp"
#include "grid/emt_transformer.hpp"

using namespace tcsim;
using namespace tcsim::grid;
using cplx = std::complex<double>;

namespace {

constexpr double kF = 60.0, kW = 2 * M_PI * kF, kS = 100.0, kKv = 230.0;
constexpr double kDeg = M_PI / 180;

// Source "S" behind zs at bus 1, a line without charging (z1, z0) to bus 2, a fault at bus 2:
// the sequence networks are Z1 = Z2 = zs + z1, Z0 = zs + z0 (the source's phases are uncoupled).
// Without charging (b = 0) both nodes are inductive-only and have the stray conductance g
// (emt_bus.hpp), 1e-6 pu where a closed form that leaves it out is checked to 1e-5 (its effect
// is ~g |Z| = 4e-7). With charging b (pu, one nominal pi; b0 = 0.6 b) the nodes are capacitive.
struct Radial {
  double g;
  engine::System sys;
  EmtFault* fault = nullptr;
  cplx e, zs{0.01, 0.12}, z1{0.02, 0.30}, z0{0.06, 0.90};
  // v2: the open end's voltage before the fault. The start is the exact steady state: the line
  // carries the stray or charging current of the open end, the source that of both nodes.
  Radial(cplx v2, const EmtFaultData& f, double t_on, double t_off, double b = 0.0)
      : g(b > 0 ? 0.0 : 1e-6) {
    const cplx y_node = b > 0 ? cplx{0.0, b / 2} : cplx{g, 0.0};
    const cplx v1 = v2 * (1.0 + z1 * y_node);
    e = v1 + zs * y_node * (v1 + v2);
    sys.emplace<EmtBus>("1", v1, kW, b > 0, g);
    sys.emplace<EmtBus>("2", v2, kW, b > 0, g);
    sys.emplace<EmtSource>("S", "1", e, zs, kW, kS).set_initial_voltage(v1);
    EmtLineData d;
    d.z1 = z1, d.z0 = z0, d.b1 = b, d.b0 = 0.6 * b;
    sys.emplace<EmtLine>("L", "1", "2", d, kW, kS, kKv).set_initial_voltages(v1, v2);
    fault = &sys.emplace<EmtFault>("F", "2", f, t_on, t_off, kS, kKv);
    sys.finalise();
  }
};

}  // namespace

TEST(EmtRL, EnergisedBranchFollowsTheClosedFormWithItsDecayingOffset) {
  // A bolted three-phase-to-ground fault closes the R-L loop at t_f: from zero current,
  // i_p(t) = Re(I e^{j(wt + phi_p)}) - Re(I e^{j(w t_f + phi_p)}) e^{-(t - t_f)/tau},
  // I = E / (zs + z1 + r_f), tau = L1 / R1 (the offsets of the three phases sum to zero, so they
  // decay with the positive-sequence time constant).
  const cplx e = std::polar(1.0, 20 * kDeg);
  const double t_f = 0.1 + 0.3e-3;
  EmtFaultData f;
  f.r_phase_pu = 1e-6;
  Radial net(e, f, t_f, 10.0);
  const auto run = test::run_emt(net.sys, 0.3, 1.0 / (kF * 64),
                                 {"infbus.S.ia_pu", "infbus.S.ib_pu", "infbus.S.ic_pu"});
  ASSERT_TRUE(run.result.ok) << run.result.message;
  const cplx z = net.zs + net.z1 + f.r_phase_pu;
  const cplx i_ac = net.e / z;
  const double tau = z.imag() / kW / z.real();
  double worst = 0, worst_pre = 0, largest_offset = 0;
  for (std::size_t s = 0; s < run.t.size(); ++s) {
    const double t = run.t[s];
    for (int p = 0; p < 3; ++p) {
      if (t < t_f - 1e-9) {
        worst_pre = std::max(worst_pre, std::abs(run.x[p][s]));
        continue;
      }
      if (t < t_f + 1e-9) continue;  // the instant itself (recorded before and after)
      const double offset = -instantaneous(i_ac, kW, t_f, p) * std::exp(-(t - t_f) / tau);
      largest_offset = std::max(largest_offset, std::abs(offset));
      worst = std::max(worst, std::abs(run.x[p][s] - (instantaneous(i_ac, kW, t, p) + offset)));
    }
  }
  const double peak = std::abs(i_ac);
  EXPECT_GT(largest_offset, 0.5 * peak);  // a real DC offset was tested
  EXPECT_LT(worst / peak, 1e-5) << "worst deviation " << worst << " of a " << peak << " pu peak";
  EXPECT_LT(worst_pre, 1e-5);  // only the stray conductance before the fault
  std::printf(
      "R-L energisation: largest deviation from the closed form %.2e of the peak (offset %.3f "
      "pu)\n",
      worst / peak, largest_offset);
}

TEST(EmtFault, SingleLineToGroundCurrentIsThreeEOverTheSequenceImpedances) {
  // I_a = 3E / (Z1 + Z2 + Z0 + 3 Zf), Zf = r_phase + r_ground; b and c carry nothing.
  const cplx e = std::polar(1.02, 0.0);
  EmtFaultData f;
  f.phases = {true, false, false};
  f.r_phase_pu = 0.03;
  f.r_ground_pu = 0.02;
  Radial net(e, f, 0.05, 10.0);
  const auto run = test::run_emt(net.sys, 0.5, 1.0 / (kF * 64),
                                 {"fault.F.ia_pu", "fault.F.ib_pu", "fault.F.ic_pu"});
  ASSERT_TRUE(run.result.ok) << run.result.message;
  const cplx z1 = net.zs + net.z1, z0 = net.zs + net.z0, zf = f.r_phase_pu + f.r_ground_pu;
  const cplx expect = 3.0 * net.e / (z1 + z1 + z0 + 3.0 * zf);
  // After the offset has decayed (tau ~ 40 ms, 11 time constants).
  const cplx ia = test::fundamental(run, 0, 0.45, kF);
  std::printf("SLG: EMT %.6f pu, sequence networks %.6f pu\n", std::abs(ia), std::abs(expect));
  EXPECT_NEAR(std::abs(ia) / std::abs(expect) - 1, 0.0, 1e-5) << ia << " vs " << expect;
  EXPECT_NEAR(std::remainder(std::arg(ia) - std::arg(expect), 2 * M_PI), 0.0, 1e-5);
  EXPECT_LT(std::abs(test::fundamental(run, 1, 0.45, kF)), 1e-12);
  EXPECT_LT(std::abs(test::fundamental(run, 2, 0.45, kF)), 1e-12);
}

TEST(EmtFault, PhaseToPhaseCurrentIsSqrt3EOverZ1PlusZ2PlusZf) {
  // Phases b and c through r: I_b = -j sqrt(3) E_a / (Z1 + Z2 + Zf), I_c = -I_b.
  const cplx e = std::polar(1.0, 10 * kDeg);
  EmtFaultData f;
  f.phases = {false, true, true};
  f.grounded = false;
  f.r_phase_pu = 0.04 / 2;  // 0.04 pu between the phases
  Radial net(e, f, 0.05, 10.0);
  const auto run = test::run_emt(net.sys, 0.5, 1.0 / (kF * 64), {"fault.F.ib_pu", "fault.F.ic_pu"});
  ASSERT_TRUE(run.result.ok) << run.result.message;
  const cplx z1 = net.zs + net.z1;
  const cplx ib = cplx{0, -std::sqrt(3.0)} * net.e / (z1 + z1 + 0.04);
  // The recorded phase-b current's phasor is referred to phase b's own angle: I_b e^{+j120°}.
  const cplx mb = test::fundamental(run, 0, 0.45, kF), mc = test::fundamental(run, 1, 0.45, kF);
  EXPECT_NEAR(std::abs(mb - ib) / std::abs(ib), 0.0, 1e-5) << mb << " vs " << ib;
  EXPECT_NEAR(std::abs(mb + mc) / std::abs(ib), 0.0, 1e-9);
}

TEST(EmtFault, ClearingOpensEachPhaseAtItsOwnCurrentZero) {
  const cplx e = std::polar(1.0, 0.0);
  const double t_on = 0.05, t_off = 0.15;
  for (bool grounded : {true, false}) {
    EmtFaultData f;
    f.grounded = grounded;
    f.r_phase_pu = 0.01;
    // The fault bus has the line's charging: the voltage that returns when the last phase
    // opens rises at the line's natural frequency instead of jumping (emt_fault.hpp).
    Radial net(e, f, t_on, t_off, 0.1);
    const auto run = test::run_emt(net.sys, 0.25, 1.0 / (kF * 64),
                                   {"fault.F.ia_pu", "fault.F.ib_pu", "fault.F.ic_pu"});
    ASSERT_TRUE(run.result.ok) << run.result.message;
    const auto at = net.fault->opened_at();
    const double peak = std::abs(net.e / (net.zs + net.z1));
    for (int p = 0; p < 3; ++p) {
      ASSERT_TRUE(std::isfinite(at[p])) << "phase " << p << " never opened";
      EXPECT_GT(at[p], t_off);
      // A current zero comes within half a cycle of the command (plus the DC offset's shift,
      // small here after 6 cycles).
      EXPECT_LT(at[p], t_off + 0.5 / kF + 1e-3);
      // At the instant it opened, that phase's current (the sample recorded just before the
      // event) was zero; the previous sample, a record step earlier, was not.
      for (std::size_t s = 0; s < run.t.size(); ++s)
        if (std::abs(run.t[s] - at[p]) < 1e-12) {
          EXPECT_LT(std::abs(run.x[p][s]), 1e-6 * peak) << "phase " << p;
          break;
        }
    }
    if (grounded) {
      // Three independent arcs: three different instants, a third of a half cycle apart.
      EXPECT_GT(std::abs(at[0] - at[1]), 1e-3);
      EXPECT_GT(std::abs(at[1] - at[2]), 1e-3);
      EXPECT_GT(std::abs(at[0] - at[2]), 1e-3);
    } else {
      // The first phase to clear leaves a phase-to-phase fault whose two currents are one and
      // the same: those two open together, a quarter cycle later.
      std::array<double, 3> s = at;
      std::sort(s.begin(), s.end());
      EXPECT_GT(s[1] - s[0], 1e-3);
      EXPECT_NEAR(s[2], s[1], 1e-12);
      EXPECT_NEAR(s[1] - s[0], 0.25 / kF, 0.3e-3);
    }
    // After the last opening nothing flows.
    const double last = *std::max_element(at.begin(), at.end());
    for (std::size_t s = 0; s < run.t.size(); ++s)
      if (run.t[s] > last + 1e-9) {
        for (int p = 0; p < 3; ++p) EXPECT_EQ(run.x[p][s], 0.0);
      }
  }
}

TEST(EmtLine, PositiveSequenceImpedanceAndChargingFromASteadyStateRun) {
  // A long line (x = 0.5, b = 0.8 pu: 0.63 rad, ~530 km at 60 Hz) between two sources; its
  // two-port is measured from the one-cycle phasors of the end voltages and currents of a run:
  // Y/2 = (I1 + I2)/(V1 + V2), Z = (V1 - V2)/(I1 - V1 Y/2). One section is the phasor model's
  // nominal pi exactly; more sections converge to the distributed line's equivalent pi
  // Z' = Zc sinh(gl), Y'/2 = tanh(gl/2)/Zc (gl = sqrt(Z Y), Zc = sqrt(Z/Y)), the error as 1/n².
  const cplx z{0.04, 0.5};
  const double b = 0.8;
  const cplx y{0.0, b};
  const cplx gl = std::sqrt(z * y), zc = std::sqrt(z / y);
  const cplx z_exact = zc * std::sinh(gl), y_exact = 2.0 * std::tanh(gl / 2.0) / zc;
  const cplx v1 = std::polar(1.0, 0.0), v2 = std::polar(0.97, -25 * kDeg);
  const cplx zs{0.0, 0.05};
  double last_err = 0;
  for (int n : {1, 2, 4, 8}) {
    // The chain's own phasor two-port (nominal-pi sections cascaded) gives the end currents at
    // which the sources start, so that the run starts on its periodic steady state.
    const cplx zk = z / static_cast<double>(n), yk = y / static_cast<double>(n);
    Eigen::Matrix2cd abcd = Eigen::Matrix2cd::Identity(), sec;
    sec << 1.0 + zk * yk / 2.0, zk, yk * (1.0 + zk * yk / 4.0), 1.0 + zk * yk / 2.0;
    for (int k = 0; k < n; ++k) abcd = abcd * sec;
    const cplx i2 = (abcd(0, 0) * v2 - v1) / abcd(0, 1);  // into the line at the to end
    const cplx i1 = abcd(1, 0) * v2 - abcd(1, 1) * i2;
    engine::System sys;
    sys.emplace<EmtBus>("1", v1, kW, true, 0.0);
    sys.emplace<EmtBus>("2", v2, kW, true, 0.0);
    sys.emplace<EmtSource>("S1", "1", v1 + zs * i1, zs, kW, kS).set_initial_voltage(v1);
    sys.emplace<EmtSource>("S2", "2", v2 + zs * i2, zs, kW, kS).set_initial_voltage(v2);
    EmtLineData d;
    d.z1 = z, d.z0 = 3.0 * z, d.b1 = b, d.b0 = 0.6 * b, d.sections = n;
    sys.emplace<EmtLine>("L", "1", "2", d, kW, kS, kKv).set_initial_voltages(v1, v2);
    sys.finalise();
    const double ib = peak_current_ka(kS, kKv);
    const auto run =
        test::run_emt(sys, 0.1, 1.0 / (kF * 128),
                      {"bus.1.va_pu", "bus.2.va_pu", "line.L.ia_ka", "line.L.ia_to_ka"});
    ASSERT_TRUE(run.result.ok) << run.result.message;
    const cplx mv1 = test::fundamental(run, 0, 0.1 - 1 / kF, kF),
               mv2 = test::fundamental(run, 1, 0.1 - 1 / kF, kF);
    const cplx mi1 = test::fundamental(run, 2, 0.1 - 1 / kF, kF) / ib,
               mi2 = test::fundamental(run, 3, 0.1 - 1 / kF, kF) / ib;
    const cplx y_half = (mi1 + mi2) / (mv1 + mv2);
    const cplx z_meas = (mv1 - mv2) / (mi1 - mv1 * y_half);
    // The run held its initial steady state: measured = the chain's phasor solution.
    EXPECT_NEAR(std::abs(mi1 - i1), 0.0, 1e-6 * std::abs(i1)) << "n = " << n;
    if (n == 1) {
      EXPECT_NEAR(std::abs(z_meas - z) / std::abs(z), 0.0, 1e-6);
      EXPECT_NEAR(std::abs(2.0 * y_half - y) / b, 0.0, 1e-6);
    }
    const double err = std::max(std::abs(z_meas - z_exact) / std::abs(z_exact),
                                std::abs(2.0 * y_half - y_exact) / b);
    std::printf("sections %d: Z %.6f%+.6fj  Y %.6fj  |error vs distributed line| %.3e\n", n,
                z_meas.real(), z_meas.imag(), (2.0 * y_half).imag(), err);
    if (n > 1) {
      EXPECT_NEAR(last_err / err, 4.0, 0.4) << "n = " << n;  // 1/n²
    }
    last_err = err;
  }
}

TEST(EmtTransformer, YdPhaseShiftAndTapMeasuredAtNoLoad) {
  // A source at the HV bus, a YNd transformer to an open LV bus. Clock 1: the LV voltage lags
  // by 30°, clock 11 it leads; |V_LV| = |V_HV| / t.
  for (int clock : {1, 11}) {
    const double tap = 1.05;
    EmtTransformerData d;
    d.z = {0.002, 0.15 / 9};
    d.tap = tap;
    d.from_winding = Winding::GroundedWye;
    d.to_winding = Winding::Delta;
    d.to_delta = delta_for_clock(clock, false);
    // The exact no-load state with the strays g of both nodes: the LV node draws g v_LV through
    // the winding (I = g V_LV / conj(w_t), W_tᵀ having the conjugate gain), the HV node g v_HV.
    const double g = 1e-5;
    const cplx zs{0.001, 0.01};
    const cplx v_lv = std::polar(1.0 / tap, clock == 1 ? -30 * kDeg : 30 * kDeg);
    const cplx wt = winding_gain(d.to_winding, d.to_delta);
    const cplx i = g * v_lv / std::conj(wt);
    const cplx v = tap * (wt * v_lv + d.z * i);
    const cplx e = v + zs * (g * v + i / tap);
    engine::System sys;
    sys.emplace<EmtBus>("H", v, kW, false, g);
    sys.emplace<EmtBus>("L", v_lv, kW, false, g);
    sys.emplace<EmtSource>("S", "H", e, zs, kW, kS).set_initial_voltage(v);
    auto& tr = sys.emplace<EmtTransformer>("T", "H", "L", d, kW, kS, 20.0);
    tr.set_initial_voltages(v, v_lv);
    sys.finalise();
    EXPECT_NEAR(tr.phase_shift_rad() / kDeg, clock == 1 ? 30.0 : -30.0, 1e-12);
    {
      std::vector<double> y(sys.size()), yp(sys.size());
      sys.initialise(y, yp);
      const auto chk = engine::check_jacobian(sys, 0.0, y, yp);
      EXPECT_LT(chk.max_rel_error, 1e-7) << chk.str(sys);
      EXPECT_EQ(chk.missing_entries, 0);
    }
    const auto run =
        test::run_emt(sys, 0.05, 1.0 / (kF * 128), {"bus.H.va_pu", "bus.L.va_pu", "bus.L.vb_pu"});
    ASSERT_TRUE(run.result.ok) << run.result.message;
    const cplx h = test::fundamental(run, 0, 0.05 - 1 / kF, kF),
               l = test::fundamental(run, 1, 0.05 - 1 / kF, kF);
    const double shift = std::arg(l / h) / kDeg;
    std::printf("clock %d: LV - HV = %.6f deg, |V_LV| |V_HV|^-1 = %.6f\n", clock, shift,
                std::abs(l / h));
    EXPECT_NEAR(shift, clock == 1 ? -30.0 : 30.0, 1e-4);
    EXPECT_NEAR(std::abs(l / h), 1.0 / tap, 1e-6);  // the leakage drop of the stray current: 1e-8
    // Phase b of the LV side is 120° behind its phase a: still a positive-sequence set.
    EXPECT_NEAR(std::arg(test::fundamental(run, 2, 0.05 - 1 / kF, kF) / l) / kDeg, -120.0, 1e-4);
  }
}

TEST(EmtDevices, JacobiansAreExactInEveryFaultMode) {
  const cplx e = std::polar(1.0, 0.3);
  EmtFaultData f;
  f.phases = {true, true, false};
  f.r_phase_pu = 0.05;
  f.r_ground_pu = 0.1;
  Radial net(e, f, 0.1, 0.2);
  std::vector<double> y(net.sys.size()), yp(net.sys.size());
  net.sys.initialise(y, yp);
  for (double t : {0.1, 0.2}) {
    net.sys.on_time_event(t, y.data(), yp.data());
    const auto chk = engine::check_jacobian(net.sys, t, y, yp);
    EXPECT_LT(chk.max_rel_error, 1e-7) << chk.str(net.sys);
    EXPECT_EQ(chk.missing_entries, 0);
  }
}

TEST(EmtDevices, EnergyBalanceThroughAnUnbalancedFault) {
  // Work done by the source EMFs = resistive losses (source, coupled line, strays, fault) + the
  // change of magnetic energy (1/2 iᵀ L i of the source and the coupled line), over a run with an
  // unbalanced fault (phases a and b to ground through resistance), all per unit of (2/3) S.
  const cplx v2 = std::polar(1.0, 0.2);
  EmtFaultData f;
  f.phases = {true, true, false};
  f.r_phase_pu = 0.05;
  f.r_ground_pu = 0.02;
  Radial net(v2, f, 0.02, 10.0);
  std::vector<std::string> names;
  for (const char* q : {"infbus.S.i", "bus.1.v", "bus.2.v", "fault.F.i"})
    for (const char* p : {"a", "b", "c"}) names.push_back(std::string(q) + p + "_pu");
  for (const char* p : {"a", "b", "c"}) names.push_back(std::string("line.L.i") + p + "_ka");
  const double dt = 1.0 / (kF * 512);
  const auto run = test::run_emt(net.sys, 0.1, dt, names);
  ASSERT_TRUE(run.result.ok) << run.result.message;
  const double ib = peak_current_ka(kS, kKv);
  const Mat3 r_line = phase_matrix(net.z1.real(), net.z0.real()),
             l_line = phase_matrix(net.z1.imag(), net.z0.imag()) / kW;
  auto at = [&](int k, std::size_t s) { return run.x[k][s]; };
  auto power = [&](std::size_t s, double& p_in, double& p_loss, double& w) {
    Eigen::Vector3d is, il, v1, v2v, iff;
    for (int p = 0; p < 3; ++p) {
      is(p) = at(p, s), v1(p) = at(3 + p, s), v2v(p) = at(6 + p, s), iff(p) = at(9 + p, s),
      il(p) = at(12 + p, s) / ib;
    }
    p_in = 0;
    for (int p = 0; p < 3; ++p) p_in += instantaneous(net.e, kW, run.t[s], p) * is(p);
    p_loss = net.zs.real() * is.squaredNorm() + il.dot(r_line * il) +
             net.g * (v1.squaredNorm() + v2v.squaredNorm()) + v2v.dot(iff);
    w = 0.5 * net.zs.imag() / kW * is.squaredNorm() + 0.5 * il.dot(l_line * il);
  };
  double work = 0, loss = 0, w0 = 0, w1 = 0, scale = 0;
  double pin_prev = 0, ploss_prev = 0;
  std::size_t prev = 0;
  bool first = true;
  for (std::size_t s = 0; s < run.t.size(); ++s) {
    if (!first && run.t[s] - run.t[prev] < 1e-12) continue;  // an event's second sample
    double pin, pl, w;
    power(s, pin, pl, w);
    if (first) {
      w0 = w;
      first = false;
    } else {
      const double h = run.t[s] - run.t[prev];
      work += 0.5 * h * (pin + pin_prev);
      loss += 0.5 * h * (pl + ploss_prev);
    }
    scale = std::max(scale, std::abs(pin));
    pin_prev = pin, ploss_prev = pl, w1 = w, prev = s;
  }
  const double imbalance = work - loss - (w1 - w0);
  std::printf("energy over 0.1 s: work %.6e, losses %.6e, stored %+.6e, imbalance %.2e (pu s)\n",
              work, loss, w1 - w0, imbalance);
  EXPECT_LT(std::abs(imbalance), 1e-4 * std::abs(work));
}
