// The controllers' measurement transducer (controllers[].transducer, control/transducer.hpp)
// built from case files, in both formulations:
//   - EMT, Kundur two-area with a lead-lag on the instantaneous 7-8 tie power: with the default
//     (auto = the lag in EMT) it runs at the step count of the same case without a controller
//     and holds flat; reading the raw instantaneous power it takes over ten times the steps;
//   - EMT, the 12-bus case A with its lead-lag on the TCSC: the valves' 360 Hz ripple on the
//     measured power reaches the transducer's output and the controller's output attenuated by
//     |1/(1 + jωT)|, cycle by cycle, against the same run without the transducer;
//   - phasor: auto builds no transducer (the shipped phasor results are unchanged), type lag
//     starts at the power flow's value and holds flat;
//   - YAML -> engine -> CSV through the CLI: ctrl.<id>.y_meas is recorded and is the lag of the
//     recorded line power; bad transducer data name file, line and field.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/case_run.hpp"
#include "app/model_builder.hpp"
#include "app/recorder.hpp"
#include "case_trial.hpp"
#include "cli_helpers.hpp"
#include "engine/simulator.hpp"
#include "flat_run.hpp"
#include "io/case_loader.hpp"
#include "io/input_error.hpp"
#include "io/timeseries.hpp"

using namespace tcsim;

namespace {

const std::string kSrc = TCSIM_SOURCE_DIR;

using Trial = test::CaseTrial;
Trial run(const io::CaseSpec& spec) { return test::run_trial(spec); }

// Kundur two-area with ST1A, constant-impedance loads (the EMT load model) and a lead-lag on the
// 7-8 tie flow driving G1's exciter (the controller of test_emt_formulation.cpp's line meter test).
io::CaseSpec kundur_tie_lead_lag(const std::vector<std::string>& overrides) {
  const std::string text =
      "extends: " + kSrc +
      "/cases/kundur_two_area/st1a.yaml\n"
      "loads:\n"
      "  - {id: LD7, p_model: {z: 1, i: 0, p: 0}, q_model: {z: 1, p: 0}}\n"
      "  - {id: LD9, p_model: {z: 1, i: 0, p: 0}, q_model: {z: 1, p: 0}}\n"
      "controllers:\n"
      "  - {id: pod, type: lead_lag, input: line.L7_8.p, input_scale: 100, actuator: gen.G1.vs,\n"
      "     lead_lag: {K: 0.01, Tw_s: 1.0, T1_s: 0.1, T2_s: 0.1, T3_s: 0.1, T4_s: 0.1, "
      "u_min: -0.1, u_max: 0.1}}\n";
  return io::load_case_text(text, "transducer_probe.yaml", overrides);
}

// Amplitude of harmonic h of 60 Hz in signal `name` over cycle c (t in [c/60, (c+1)/60)): least
// squares on a cubic and the harmonics 1..8, so that the slow motion of the controller loop
// and the other harmonics do not leak into the one asked for.
double harmonic(const io::TimeSeries& ts, const std::string& name, int c, int h, double f = 60) {
  const int j = ts.column(name);
  EXPECT_GE(j, 0) << name;
  constexpr int kN = 4 + 16;
  Eigen::Matrix<double, kN, kN> N = Eigen::Matrix<double, kN, kN>::Zero();
  Eigen::Matrix<double, kN, 1> b = Eigen::Matrix<double, kN, 1>::Zero();
  const double t0 = c / f, t1 = (c + 1) / f, tm = 0.5 * (t0 + t1);
  for (std::size_t k = 0; k < ts.t.size(); ++k) {
    const double t = ts.t[k];
    if (t < t0 - 1e-9 || t >= t1 - 1e-9) continue;
    Eigen::Matrix<double, kN, 1> phi;
    const double s = (t - tm) * f;
    phi.head<4>() << 1, s, s * s, s * s * s;
    for (int m = 1; m <= 8; ++m)
      phi[2 + 2 * m] = std::sin(2 * M_PI * m * f * t),
                  phi[3 + 2 * m] = std::cos(2 * M_PI * m * f * t);
    N += phi * phi.transpose();
    b += phi * ts.rows[k][j];
  }
  const Eigen::Matrix<double, kN, 1> x = N.ldlt().solve(b);
  return std::hypot(x[2 + 2 * h], x[3 + 2 * h]);
}

}  // namespace

// With the default transducer (auto: the 0.02 s lag in EMT) the lead-lag on the instantaneous tie
// power costs no steps: 2 cycles take what the case takes without a controller (measured 3 261
// against 3 189), the transducer starts at the power flow's 400.32 MW and everything holds flat.
// Reading the raw instantaneous power (type none) IDA's error test fails at nearly every step:
// measured 42 134 steps for 2 ms (394 641 for 20 ms), about 200 times the rate.
TEST(TransducerEmt, KundurLeadLagOnTheTieFlowRunsAtTheStepCountOfNoController) {
  const std::vector<std::string> emt = {
      "simulation.formulation=emt", "simulation.t_end=0.0334", "record.dt=0.0005",
      "record.signals=[ctrl.pod.y_meas, ctrl.pod.u, line.L7_8.p_mw, gen.*.omega_pu]"};
  const Trial with = run(kundur_tie_lead_lag(emt));
  ASSERT_TRUE(with.result.ok) << with.result.message;
  std::vector<std::string> none_ctl = emt;
  none_ctl.back() = "record.signals=[line.L7_8.p_mw, gen.*.omega_pu]";
  none_ctl.push_back("controllers.pod.type=none");
  const Trial without = run(kundur_tie_lead_lag(none_ctl));
  ASSERT_TRUE(without.result.ok) << without.result.message;
  const long steps = with.result.stats.steps, steps0 = without.result.stats.steps;
  EXPECT_LT(steps, 1.2 * steps0) << steps << " vs " << steps0;
  double p_pf = NAN;
  for (const auto& b : with.model.pf.branches)
    if (b.id == "L7_8") p_pf = b.p_from_mw;
  EXPECT_NEAR(test::value_at(with.ts, 0.0, "ctrl.pod.y_meas") * 100, p_pf, 1e-6);
  for (std::size_t j = 0; j < with.ts.names.size(); ++j) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& row : with.ts.rows) lo = std::min(lo, row[j]), hi = std::max(hi, row[j]);
    const std::string& n = with.ts.names[j];
    // Measured: y_meas within 1.4e-6 pu (1.4e-4 MW), u within 1.4e-6, speeds within 1e-9; the
    // instantaneous p within 3.2e-3 MW (its integration error; the band of test/flat_run.hpp).
    EXPECT_LT(hi - lo, n.find("p_mw") != std::string::npos ? 0.01 : 1e-5) << n;
  }
  // The raw instantaneous power, over 1 ms only.
  std::vector<std::string> raw = emt;
  raw[1] = "simulation.t_end=0.001";
  raw.back() = "record.signals=[ctrl.pod.u]";
  raw.push_back("controllers.pod.transducer.type=none");
  const Trial direct = run(kundur_tie_lead_lag(raw));
  ASSERT_TRUE(direct.result.ok) << direct.result.message;
  const double rate = direct.result.stats.steps / 0.001, rate_lag = steps / 0.0334;
  EXPECT_GT(rate, 10 * rate_lag);
  std::printf(
      "  Kundur EMT, lead-lag on line.L7_8.p: %ld steps for 2 cycles with the lag, %ld without a "
      "controller; raw input: %ld steps for 1 ms (%.0f times the rate)\n",
      steps, steps0, direct.result.stats.steps, rate / rate_lag);
}

// The 12-bus case A with its lead-lag on the TCSC, 3 cycles in EMT, with the default transducer
// and without. In each cycle after the first, the 360 Hz component (the valves' 6th harmonic of
// the power, ~1 MW) of the transducer's output is |H| = |1/(1 + jωT)| = 1/45.3 of the measured
// power's, and the controller's (unlimited) output ripple per MW of measured ripple drops by
// the same |H| against the run without the transducer, where it is the lead-lag's own
// high-frequency gain |G(jω)| ≈ K (T1/T2)(T3/T4) input_scale = 5 per MW. (The limited output
// dkB swings between its limits in both runs: with this tuning the loop has an unstable real
// mode in phasor mode too, 4.7 1/s, tcsim eig; the case's controller is a relay.)
TEST(TransducerEmt, TwelveBusLeadLagRippleDropsByTheLagsGain) {
  const double T = 0.02, w = 2 * M_PI * 360;
  const double H = 1 / std::hypot(1.0, w * T);
  Trial r[2];
  for (int lag = 0; lag < 2; ++lag) {
    io::CaseSpec spec =
        io::load_case(kSrc + "/cases/ieee12/A.yaml",
                      {"simulation.formulation=emt", "controllers.pod.type=lead_lag",
                       std::string("controllers.pod.transducer.type=") + (lag ? "auto" : "none")});
    EXPECT_EQ(spec.controllers.at(0).transducer.T_s, T);
    spec.simulation.t_end = 3.0 / 60;
    spec.record.dt = 1e-4;
    spec.record.signals = {"line.L7_8.p_mw", "ctrl.pod.u_unlimited"};
    if (lag) spec.record.signals.push_back("ctrl.pod.y_meas");
    r[lag] = run(spec);
    ASSERT_TRUE(r[lag].result.ok) << r[lag].result.message;
  }
  // The lead-lag's gain per MW (p_mw is in MW, the input pu times input_scale 100).
  const auto& ll = *io::load_case(kSrc + "/cases/ieee12/A.yaml").controllers.at(0).lead_lag;
  const std::complex<double> s(0, w);
  const double G = std::abs(ll.K * s * ll.Tw_s / (1.0 + s * ll.Tw_s) * (1.0 + s * ll.T1_s) /
                            (1.0 + s * ll.T2_s) * (1.0 + s * ll.T3_s) / (1.0 + s * ll.T4_s));
  for (int c = 1; c < 3; ++c) {
    const double p0 = harmonic(r[0].ts, "line.L7_8.p_mw", c, 6),
                 p1 = harmonic(r[1].ts, "line.L7_8.p_mw", c, 6);
    const double u0 = harmonic(r[0].ts, "ctrl.pod.u_unlimited", c, 6),
                 u1 = harmonic(r[1].ts, "ctrl.pod.u_unlimited", c, 6);
    const double y1 = 100 * harmonic(r[1].ts, "ctrl.pod.y_meas", c, 6);
    std::printf(
        "  cycle %d at 360 Hz: p %.3f MW -> u %.3f without; p %.3f MW -> y_meas %.4f MW -> u %.4f "
        "with "
        "the lag (|H| %.4f: y/p %.4f, (u/p) ratio %.4f)\n",
        c, p0, u0, p1, y1, u1, H, y1 / p1, (u1 / p1) / (u0 / p0));
    EXPECT_GT(p0, 0.5);  // the valves' ripple is there in both runs
    EXPECT_GT(p1, 0.5);
    EXPECT_NEAR(u0 / p0, G, 0.05 * G);
    EXPECT_NEAR(y1 / p1, H, 0.05 * H);
    EXPECT_NEAR((u1 / p1) / (u0 / p0), H, 0.05 * H);
  }
  std::printf("  steps for 3 cycles: %ld without the transducer, %ld with\n",
              r[0].result.stats.steps, r[1].result.stats.steps);
}

// Three-area case A in EMT with its lead-lag on the two 7-9 circuits: the transducer starts at
// the power flow's sum of the two flows (455.6 MW), not at the instantaneous power at t0 (450.2
// MW, the periodic start's ripple: each circuit swings 223-233 MW within a cycle around 228), so
// the controller's input deviation stays within the ripple through the lag, measured 0.31 MW
// over 0.1 s; started at the instantaneous value it rose to 5.5 MW by 0.1 s (measured) and the
// controller took the ripple's phase at t0 as its reference.
TEST(TransducerEmt, ThreeAreaLeadLagStartsAtTheFlowsMean) {
  io::CaseSpec spec =
      io::load_case(kSrc + "/cases/three_area/A.yaml",
                    {"simulation.formulation=emt", "controllers.pod.type=lead_lag"});
  spec.simulation.t_end = 0.1;
  spec.record.dt = 2e-4;
  spec.record.signals = {"ctrl.pod.y_meas", "ctrl.pod.input"};
  // The undamped network: with the case's damping resistors (simulation.emt.damping_r_over_x)
  // the network's own start-up transient moves the two circuits' flow by up to 0.59 MW in the
  // first 0.1 s (0.31 MW without), which is not the transducer's start.
  spec.simulation.emt.damping_r_over_x = 0;
  const Trial r = run(spec);
  ASSERT_TRUE(r.result.ok) << r.result.message;
  double p_pf = 0;
  for (const auto& b : r.model.pf.branches)
    if (b.id == "L7_9a" || b.id == "L7_9b") p_pf += b.p_from_mw;
  EXPECT_NEAR(test::value_at(r.ts, 0.0, "ctrl.pod.y_meas") * 100, p_pf, 1e-9);
  const int in = r.ts.column("ctrl.pod.input");
  double worst = 0;
  for (const auto& row : r.ts.rows) worst = std::max(worst, std::fabs(row[in]));
  EXPECT_LT(worst, 0.5);
  std::printf(
      "  three-area A, EMT: y_meas(0) = %.2f MW (power flow), |input deviation| <= %.3f MW over "
      "0.1 s\n",
      p_pf, worst);
}

// Phasor mode: auto builds no transducer, so a shipped case's phasor run is what it was; type lag
// adds ctrl.<id>.y_meas at the power flow's value, and the undisturbed case holds flat.
TEST(TransducerPhasor, AutoBuildsNoneAndALagStartsAtThePowerFlow) {
  const std::string a = kSrc + "/cases/three_area/A.yaml";
  const auto m = app::build_model(io::load_case(a, {"controllers.pod.type=lead_lag"}));
  EXPECT_LT(m.system->layout().find("ctrl.pod.y_meas"), 0);
  io::CaseSpec lag =
      io::load_case(a, {"controllers.pod.type=lead_lag", "controllers.pod.transducer.type=lag"});
  const auto ml = app::build_model(lag);
  const int iy = ml.system->layout().find("ctrl.pod.y_meas"),
            im = ml.system->layout().find("ctrl.pod.meas");
  ASSERT_GE(iy, 0);
  ASSERT_GE(im, 0);  // the two circuits' sum, which the lag reads
  EXPECT_EQ(ml.y0[iy], ml.y0[im]);
  EXPECT_LT(ml.system->residual_report(0, ml.y0.data(), ml.yp0.data(), 3).max_abs, 1e-9);
  lag.disturbances.clear();
  test::expect_holds_flat(lag, {"ctrl.pod.y_meas", "ctrl.pod.u", "line.L7_9a.p_mw"}, 2.0);
}

// YAML -> engine -> CSV: a case file with a 0.05 s lag on the Kundur tie flow through
// `tcsim run`; timeseries.csv has ctrl.tie.y_meas, and it is the lag of the recorded line power
// (integrated here exactly for a piecewise-linear input between the 1 ms records).
TEST(TransducerCli, RecordsTheLagOfTheMeasuredPower) {
  namespace fs = std::filesystem;
  const std::string dir =
      (fs::temp_directory_path() / ("tcsim_transducer_" + std::to_string(::getpid()))).string();
  fs::remove_all(dir);
  fs::create_directories(dir);
  const double T = 0.05;
  std::ofstream(dir + "/tie_lag.yaml")
      << "extends: " << kSrc << "/cases/kundur_two_area/fault.yaml\n"
      << "controllers:\n"
      << "  - {id: tie, type: lead_lag, input: line.L7_8.p, input_scale: 100, actuator: "
         "gen.G1.vs,\n"
      << "     transducer: {type: lag, T_s: " << T << "}, lead_lag: {K: 1.0e-6}}\n"
      << "simulation: {t_end: 2.0}\n"
      << "record: {dt: 0.001, signals: [line.L7_8.p_mw, ctrl.tie.y_meas]}\n";
  const auto r = test::run_cli("run " + dir + "/tie_lag.yaml --quiet --out " + dir + "/out");
  ASSERT_EQ(r.code, 0) << r.err;
  const io::TimeSeries ts = io::read_csv(dir + "/out/timeseries.csv");
  const int ip = ts.column("line.L7_8.p_mw"), iy = ts.column("ctrl.tie.y_meas");
  ASSERT_GE(ip, 0);
  ASSERT_GE(iy, 0);
  double y = ts.rows[0][iy] * 100, err = 0, lo = INFINITY, hi = -INFINITY;
  EXPECT_NEAR(y, ts.rows[0][ip], 1e-6);
  for (std::size_t k = 1; k < ts.t.size(); ++k) {
    const double h = ts.t[k] - ts.t[k - 1], u0 = ts.rows[k - 1][ip], u1 = ts.rows[k][ip];
    if (h > 1e-12) {  // the two rows of an event instant are the jump of p, which y does not make
      const double sl = (u1 - u0) / h, e = std::exp(-h / T);
      y = e * (y - u0 + sl * T) + u0 + sl * (h - T);
    }
    err = std::max(err, std::fabs(ts.rows[k][iy] * 100 - y));
    lo = std::min(lo, ts.rows[k][ip]), hi = std::max(hi, ts.rows[k][ip]);
  }
  // The fault swings p by hundreds of MW; the piecewise-linear input is accurate to the record
  // interval's curvature: 0.1 % of the swing.
  EXPECT_LT(err, 1e-3 * (hi - lo)) << "swing " << hi - lo;
  std::printf("  y_meas vs the lag of the recorded p: max %.3g MW over a %.1f MW swing\n", err,
              hi - lo);
}

// Bad transducer data: the loader names file, line and field; the plant bench refuses a lag.
TEST(TransducerErrors, NameFileLineAndField) {
  auto refused = [](const std::string& block, const std::string& field) {
    const std::string text =
        "extends: " + kSrc +
        "/cases/kundur_two_area/st1a.yaml\n"
        "controllers:\n"
        "  - {id: pod, type: lead_lag, input: line.L7_8.p, actuator: gen.G1.vs,\n"
        "     lead_lag: {K: 0.01}, transducer: " +
        block + "}\n";
    try {
      io::load_case_text(text, "transducer_probe.yaml");
      ADD_FAILURE() << "accepted: " << block;
    } catch (const io::InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("transducer_probe.yaml:"), std::string::npos) << what;
      EXPECT_NE(what.find(field), std::string::npos) << what;
    }
  };
  refused("{type: lag, T_s: 0}", "controllers[pod].transducer.T_s");
  refused("{type: average}", "controllers[pod].transducer.type");
  refused("{type: lag, Ts: 0.02}", "controllers[pod].transducer.Ts");
  const auto r = test::run_cli(
      "run cases/examples/third_order_plant.yaml --quiet --set controllers.ps.transducer.type=lag "
      "--out " +
      (std::filesystem::temp_directory_path() / "tcsim_transducer_plant").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("controllers[ps].transducer.type"), std::string::npos) << r.err;
}
