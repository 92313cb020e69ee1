// The PSS/E governors and stabilisers inside a system (Kundur two-area, ST1A exciters): the
// shipped case psse_controls.yaml holds flat undisturbed; Kundur's PSS written as ST2CUT and as
// IEEEST has the eigenvalues of the same PSS built from the lead_lag controller; the builder's
// errors for stabilisers and governors name the block.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "analysis/modal.hpp"
#include "app/model_builder.hpp"
#include "flat_run.hpp"
#include "io/case_loader.hpp"
#include "io/input_error.hpp"

using namespace tcsim;

namespace {

std::string kundur(const std::string& file) {
  return std::string(TCSIM_SOURCE_DIR) + "/cases/kundur_two_area/" + file;
}

std::vector<std::complex<double>> eigenvalues(const io::CaseSpec& spec) {
  auto m = app::build_model(spec);
  const auto r = analysis::modal_analysis(analysis::linearise(*m.system, 0.0, m.y0));
  std::vector<std::complex<double>> ev;
  for (const auto& mode : r.modes)
    if (!mode.near_zero) ev.emplace_back(mode.real, mode.imag);
  return ev;
}

// The message of the InputError that building `text` (a case extending a Kundur case) raises.
std::string build_error(const std::string& text) {
  try {
    app::build_model(io::load_case_text(text, "probe.yaml"));
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(PsseControls, KundurCaseHoldsFlatUndisturbed) {
  auto spec = io::load_case(kundur("psse_controls.yaml"));
  spec.disturbances.clear();
  test::expect_holds_flat(
      spec, {"gen.*.delta_deg", "gen.*.omega_pu", "governor.*.pm_pu", "pss.*.vs_pu"}, 20.0);
}

TEST(PsseControls, StabilisersMatchTheLeadLagPss) {
  // Kundur Example 12.6 PSS (st1a_pss.yaml: K 20, Tw 10, 0.05/0.02, 3/5.4, +-0.05) in the two
  // PSS/E forms; the linear chains are the same transfer function, so every eigenvalue agrees.
  const auto ref = eigenvalues(io::load_case(kundur("st1a_pss.yaml")));
  const std::string head = "extends: " + kundur("st1a.yaml") + "\ngenerators:\n";
  const std::string st2cut =
      "{ICS1: 1, K1: 20, T3_s: 10, T4_s: 10, T5_s: 0.05, T6_s: 0.02, T7_s: 3, T8_s: 5.4, "
      "LSMAX_pu: 0.05, LSMIN_pu: -0.05}";
  const std::string ieeest =
      "{ICS: 1, T1_s: 0.05, T2_s: 0.02, T3_s: 3, T4_s: 5.4, KS: 20, T5_s: 10, T6_s: 10, "
      "LSMAX_pu: 0.05, LSMIN_pu: -0.05}";
  for (const auto& [block, data] :
       {std::pair{"stabiliser_st2cut", st2cut}, std::pair{"stabiliser_ieeest", ieeest}}) {
    std::string text = head;
    for (const char* g : {"G1", "G2", "G3", "G4"})
      text += std::string("  - {id: ") + g + ", " + block + ": " + data + "}\n";
    const auto ev = eigenvalues(io::load_case_text(text, "probe.yaml"));
    ASSERT_EQ(ev.size(), ref.size()) << block;
    for (const auto& z : ref) {
      double best = INFINITY;
      for (const auto& w : ev) best = std::min(best, std::abs(z - w));
      EXPECT_LT(best, 1e-7 * std::max(1.0, std::abs(z))) << block << ": " << z;
    }
  }
}

TEST(PsseControls, BuilderErrorsNameTheBlock) {
  const std::string manual = "extends: " + kundur("manual_excitation.yaml") + "\ngenerators:\n";
  const std::string controls = "extends: " + kundur("psse_controls.yaml") + "\ngenerators:\n";
  auto has = [](const std::string& msg, const std::string& part) {
    EXPECT_NE(msg.find(part), std::string::npos) << msg;
  };
  has(build_error(
          manual +
          "  - {id: G1, stabiliser_ieeest: {ICS: 1, T5_s: 1, T6_s: 1, KS: 1, LSMAX_pu: 0.1, "
          "LSMIN_pu: -0.1}}\n"),
      "generators[G1].stabiliser_ieeest: a stabiliser drives an exciter's supplementary input: "
      "give the "
      "generator an exciter");
  has(build_error(controls + "  - {id: G1, stabiliser_st2cut: {ICS1: 3}}\n"),
      "generators[G1].stabiliser_st2cut.ICS1: input code 3 reads the machine's electrical power "
      "gen.G1.pe, which "
      "the 7th-order machine does not provide");
  has(build_error(
          controls +
          "  - {id: G1, governor_ieeeg1: {K: 20, T1_s: 0.1, T3_s: 0.2, Uo_pu_s: 1, Uc_pu_s: -1, "
          "PMAX_pu: 1, PMIN_pu: 0, T4_s: 0.1, K1: 1}}\n"),
      "generators[G1].governor_ieeeg1: give one governor: governor_tgov1 and governor_ieeeg1 "
      "clash");
  has(build_error(controls + "  - {id: G3, stabiliser_st2cut: {ICS2: 5, IB2: 99, K2: 1}}\n"),
      "generators[G3].stabiliser_st2cut.IB2: remote bus 99 is not a bus of the case");
  has(build_error(controls + "  - {id: G3, governor_ieeeg1: {K2: 0.2}}\n"),
      "generators[G3].governor_ieeeg1: IEEEG1: K2 = 0.2: the LP fractions drive the second "
      "machine");
  has(build_error("extends: " + kundur("st1a_pss.yaml") +
                  "\ngenerators:\n  - {id: G2, stabiliser_st2cut: {ICS1: 1, "
                  "K1: 20, T3_s: 10, T4_s: 10, LSMAX_pu: 0.05, LSMIN_pu: -0.05}}\n"),
      "generators[G2].stabiliser_st2cut: the damping controller output 'ctrl.pss2.u' already "
      "drives this "
      "generator's exciter input");
}

// Every exciter has the supplementary input a damping controller drives: on the Kundur PSS/E
// variant (EXDC2 exciters) a lead-lag PSS on gen.1_1.vs builds and moves the eigenvalues.
TEST(PsseControls, ADampingControllerDrivesAnyExciter) {
  const std::string dir = std::string(TCSIM_SOURCE_DIR) + "/cases/psse/";
  const std::string base = "extends: [" + dir + "kundur.raw, " + dir + "kundur_full.dyr]\n";
  const auto without = eigenvalues(io::load_case_text(base, "probe.yaml"));
  const auto with = eigenvalues(io::load_case_text(
      base + "controllers:\n  - {id: pss1, type: lead_lag, input: gen.1_1.omega, actuator: gen.1_1.vs,\n"
             "     lead_lag: {K: 20, Tw_s: 10, T1_s: 0.05, T2_s: 0.02, T3_s: 3, T4_s: 5.4, u_min: -0.05, u_max: 0.05}}\n",
      "probe.yaml"));
  EXPECT_GT(with.size(), without.size());  // the controller's states joined the model
  auto rightmost_oscillatory = [](const std::vector<std::complex<double>>& ev) {
    double r = -1e9;
    for (const auto& l : ev)
      if (std::abs(l.imag()) > 2 * M_PI * 0.3) r = std::max(r, l.real());
    return r;
  };
  EXPECT_NE(rightmost_oscillatory(with), rightmost_oscillatory(without));
}
