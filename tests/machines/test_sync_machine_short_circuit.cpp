// Sudden three-phase short circuit at the terminals of an unloaded machine at rated voltage, with
// stator transients (the EMT formulation's machine): the phase currents against the classical
// analytic AC envelope and DC offset (Kundur 1994 §3.7.3; short_circuit_closed_form.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "engine/held_value.hpp"
#include "engine/simulator.hpp"
#include "grid/bus_fault.hpp"
#include "grid/phasor_bus.hpp"
#include "machines/sync_machine.hpp"
#include "short_circuit_closed_form.hpp"

using namespace tcsim;
using namespace tcsim::machines;

namespace {

struct ShortCircuitRun {
  std::vector<double> t;
  std::vector<std::array<double, 3>> i_abc;
  double t_fault = 0.1;
};

ShortCircuitRun run_short_circuit(const SyncMachineParams& p, double t_end) {
  engine::System sys;
  sys.emplace<grid::PhasorBus>("T", std::complex<double>(1.0, 0.0));
  sys.emplace<SyncMachine>("G1", p,
                           SyncMachineSetup{.bus = "T",
                                            .s_system_mva = 100,
                                            .f_hz = 60,
                                            .formulation = Formulation::Emt,
                                            .v_terminal = {1.0, 0.0},
                                            .s_terminal = {0.0, 0.0}});
  sys.emplace<engine::HeldValue>("exc", "G1", "gen.G1.efd");
  sys.emplace<engine::HeldValue>("gov", "G1", "gen.G1.pm");
  // A bolted fault: 1e-7 pu (system base) leaves a terminal voltage of a few 1e-6 pu.
  ShortCircuitRun run;
  sys.emplace<grid::BusFault>("F", "T", std::complex<double>(0.0, 1e-7), run.t_fault, 1e9);
  sys.finalise();
  std::vector<double> y(sys.size()), yp(sys.size());
  sys.initialise(y, yp);
  engine::SolverOptions opt;
  opt.rtol = 1e-8;
  opt.atol = 1e-10;
  opt.record_dt = 1.0 / (60 * 400);
  opt.max_step = 1.0 / (60 * 40);
  engine::Simulator sim(sys, opt);
  const auto& names = sys.signal_names();
  const int ia =
      static_cast<int>(std::find(names.begin(), names.end(), "gen.G1.ia_pu") - names.begin());
  std::vector<double> out(names.size());
  engine::Observer obs;
  obs.record = [&](double t, const double* yy, const double* yyp) {
    sys.signals(t, yy, yyp, out.data());
    run.t.push_back(t);
    run.i_abc.push_back({out[ia], out[ia + 1], out[ia + 2]});
  };
  const auto res = sim.run(0.0, t_end, y, yp, obs);
  EXPECT_TRUE(res.ok) << res.message;
  return run;
}

}  // namespace

TEST(SyncMachineShortCircuit, PhaseCurrentsFollowTheAnalyticEnvelopeAndOffset) {
  SyncMachineParams p;  // Kundur two-area machine data, unsaturated (the formula is linear)
  p.S_mva = 900;
  p.V_kv = 20;
  // The expression assumes constant speed; a heavy rotor keeps it (the unloaded machine would
  // otherwise slow down by the stator losses, about 0.1 % over the run).
  p.H_s = 1e4;
  const auto run = run_short_circuit(p, 0.1 + 0.5);
  const auto sp = to_standard(to_fundamental(p, 60));

  // Before the fault the unloaded machine carries no current.
  for (size_t k = 0; k < run.t.size() && run.t[k] < run.t_fault - 1e-9; ++k)
    for (double i : run.i_abc[k]) ASSERT_NEAR(i, 0.0, 1e-7);

  const auto fit = test::compare_with_closed_form(run.t, run.i_abc, run.t_fault, sp, p.Ra_pu, 60);
  const double worst_ac = fit.worst_ac, worst_dc = fit.worst_dc, Ta = fit.Ta;
  RecordProperty("worst_ac_rel", std::to_string(worst_ac));
  RecordProperty("worst_dc_rel", std::to_string(worst_dc));
  std::printf(
      "AC envelope worst %.4f, DC offset worst %.4f (relative), Td' %.4f s Td'' %.4f s Ta %.4f s\n",
      worst_ac, worst_dc, sp.Td_p_s, sp.Td_pp_s, Ta);
  // Measured: 0.3 % (AC) and 0.9 % (DC). The expression itself is approximate at the per-cent
  // level: it decouples the d-axis decrements, ignores R_a in the AC decay and the ω ψ coupling in
  // the DC decay (Kundur §3.7.3), so 2 % is the bound it can be held to, not a fit.
  EXPECT_LT(worst_ac, 0.02);
  EXPECT_LT(worst_dc, 0.02);
}
