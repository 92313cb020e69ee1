// Options of the three-phase EMT network (grid/emt_network.hpp): the case's `simulation.emt`
// block (io::SimulationSpec), declared with ranges so that the loader checks them. Header-only
// and free of engine types, like the other *_params.hpp (io reads it; it includes only the field
// vocabulary).
#pragma once

#include <string>

#include "model/fields.hpp"

namespace tcsim::grid {

struct EmtNetworkParams {
  // Pi sections per line: 0 = as many as keep each section's electrical length sqrt(X1 B1)/n at
  // the fundamental below section_angle_deg (emt_line.hpp explains the default).
  long sections = 0;
  double section_angle_deg = 6.0;
  // Stray conductance per phase at nodes with no capacitance (emt_bus.hpp), pu, system base.
  // It is in the power flow of emt_equivalent_network, so the start is exact; 1e-4 pu draws
  // 10 kW at 1 pu on a 100 MVA base. Smaller is not better: the node voltage is then fixed by a
  // nearly singular balance (v = sum i / g), and after a jump (a fault phase opening) it settles
  // with the time constant g L of its inductive branches (g = 1e-6: ~1e-9 s, which IDA's error
  // test cannot step over; measured in tests/grid/test_emt_devices.cpp).
  double stray_g_pu = 1e-4;
  // Damping resistors (0: none): R_p = damping_r_over_x X in parallel with the series branch of
  // every line pi section (X its positive-sequence reactance) and every transformer leakage, per
  // phase. Why: the constant-parameter network's LC modes (hundreds of Hz to 5 kHz, between the
  // leakages and the line charging) are damped only by R/2L, 0.06 % at 4.7 kHz in the Kundur
  // network (docs/design.md, "EMT step size"), while real lines and transformers lose far more at
  // kHz (skin effect, eddy currents); every valve event and every step's own error excites them,
  // and IDA's error test then resolves their ringing. A resistor across an inductance is the
  // classical remedy (the parallel damping resistor of Alvarado, Lasseter & Sanchez, IEEE Trans.
  // PAS-102(12), 1983; EMTP Theory Book, Dommel 1986, §2): at the fundamental it adds
  // R_eff = X / damping_r_over_x to the branch (a loss of 1/damping_r_over_x of the branch's
  // reactive power), at f it damps a mode through that branch with Q = damping_r_over_x f0 / f.
  // The power flow of emt_equivalent_network includes it.
  double damping_r_over_x = 0;
  // RC snubbers across the line sections (0: none): R_s = snubber_r_over_x X in series with a
  // capacitor C_s across each pi section's series branch, per phase, the corner 1 / (R_s C_s) at
  // snubber_corner_pu times the fundamental. Why: the modes that set EMT's step are the line
  // chains' (lines at R_p = 30 X took a quarter fewer steps on three-area A than at 300 X, the
  // transformers' R_p made no difference), but a resistor that damps them that much loses 1/30
  // of the lines' reactive power at the fundamental. Above the corner the snubber is the
  // resistor R_s; below it the capacitor blocks it, so at the fundamental it loses
  // x^2 / (1 + x^2) of what R_s alone would (x = 1 / snubber_corner_pu: 1 % at the default
  // corner 10) and adds x / (1 + x^2) / snubber_r_over_x to the branch's susceptance in parallel
  // (it lengthens the line's reactance by that fraction, 0.33 % at 30 and corner 10). The
  // RC damping network across an inductance is the EMT programs' classical remedy for
  // the spurious ringing of lumped line models (Dommel, EMTP Theory Book, 1986, §2; Macias,
  // Gomez Exposito & Bachiller Soler, IEEE Trans. Power Delivery 20(2), 2005). The power flow of
  // emt_equivalent_network includes it (EmtLine::abcd).
  double snubber_r_over_x = 0, snubber_corner_pu = 10;
  // IDA's tolerances for an EMT run (0: simulation.rtol / atol). A case written for both
  // formulations keeps its phasor tolerances and gives EMT its own: the waveforms ring after
  // every valve event and a tolerance that suits the 0-5 Hz swings costs EMT steps it needs not
  // (three-area A, 3 s with the fault, against rtol 1e-7: rtol 1e-4 is within 0.011 deg and
  // 0.33 MW on the tie, docs/design.md "EMT step size").
  double rtol = 0, atol = 0;
  // IEC clock number of every wye-delta transformer (emt_transformer.hpp): 1 = the low-voltage
  // side lags by 30° (ANSI/IEEE C57.12.00), 11 = it leads (the common IEC step-up YNd11).
  std::string delta_clock = "1";
  // Generators: `sources` puts an ideal source behind the machine's negative-sequence impedance
  // (R_a + j X2, system base) at each, initialised to the generator's power-flow output;
  // `external` leaves the generator buses to the caller (a machine's abc terminal).
  // A load whose p_model/q_model is not constant impedance: `impedance` runs it as constant
  // impedance at its power-flow point (EMT loads have no ZIP model yet; emt_load.hpp), `refuse`
  // makes it an error naming the load.
  std::string zip_loads = "impedance";
  // Set by the caller, not by a case (the model builder attaches the machines: external).
  std::string generators = "sources";

  template <class V>
  void fields(V& v) {
    using model::Num;
    v.integer("sections", sections,
              {.def = 0,
               .min = 0,
               .max = 100,
               .doc = "pi sections per line (0: from section_angle_deg)"});
    v.num("section_angle_deg", section_angle_deg,
          Num{.def = 6.0,
              .min = 0.1,
              .max = 60,
              .doc = "largest electrical length of one pi section at the fundamental"});
    v.num("stray_g_pu", stray_g_pu,
          Num{.def = 1e-4,
              .min = 0,
              .max = 1e-2,
              .min_open = true,
              .doc = "stray conductance per phase at nodes without capacitance"});
    v.num("damping_r_over_x", damping_r_over_x,
          Num{.def = 0.0,
              .min = 0,
              .max = 1e6,
              .doc = "damping resistor R_p = damping_r_over_x X in parallel with every line "
                     "section and transformer leakage (0: none); a loss of 1/damping_r_over_x of "
                     "the branch's reactive power at the fundamental"});
    v.num("snubber_r_over_x", snubber_r_over_x,
          Num{.def = 0.0,
              .min = 0,
              .max = 1e6,
              .doc = "RC snubber across every line section: R_s = snubber_r_over_x X in series with "
                     "C_s (0: none); damps the line chains' kHz ringing like a resistor R_s, at the "
                     "fundamental it loses x^2/(1+x^2) of R_s's loss, x = 1/snubber_corner_pu"});
    v.num("snubber_corner_pu", snubber_corner_pu,
          Num{.def = 10.0,
              .min = 1,
              .max = 1e3,
              .doc = "corner frequency 1/(R_s C_s) of the line snubbers, in multiples of the "
                     "fundamental"});
    v.num("rtol", rtol,
          Num{.def = 0.0, .min = 0, .max = 1e-1, .doc = "IDA relative tolerance in EMT (0: simulation.rtol)"});
    v.num("atol", atol,
          Num{.def = 0.0, .min = 0, .max = 1e-1, .doc = "IDA absolute tolerance in EMT (0: simulation.atol)"});
    v.text("delta_clock", delta_clock,
           {.def = std::string("1"),
            .choices = {"1", "11"},
            .doc = "IEC clock number of wye-delta transformers: 1 LV lags 30 deg (ANSI C57.12.00), "
                   "11 LV leads"});
    v.text("zip_loads", zip_loads,
           {.def = std::string("impedance"),
            .choices = {"impedance", "refuse"},
            .doc = "loads that are not constant impedance: run them as constant impedance at the "
                   "power-flow point, or refuse the case"});
  }
};

}  // namespace tcsim::grid
