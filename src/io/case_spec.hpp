// CaseSpec: the validated content of a case file, values in the units their keys name.
// Model-specific parameter blocks (machines, exciters, governors, TCSC, controllers) live beside
// their models and are declared here as members so the loader can reach them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "control/controller_spec.hpp"
#include "control/third_order_plant_spec.hpp"
#include "grid/emt_network_params.hpp"
#include "io/fields.hpp"
#include "machines/classical_machine_params.hpp"
#include "machines/exciter_dc_params.hpp"
#include "machines/exciter_sexs_params.hpp"
#include "machines/exciter_st1a_params.hpp"
#include "machines/gencls_params.hpp"
#include "machines/genrou_params.hpp"
#include "machines/gensal_params.hpp"
#include "machines/exciter_exst1_params.hpp"
#include "machines/exciter_esst3a_params.hpp"
#include "machines/governor_hydro_params.hpp"
#include "machines/governor_steam_params.hpp"
#include "machines/governor_tgov1_params.hpp"
#include "machines/governor_ieeeg1_params.hpp"
#include "machines/pss_ieeest_params.hpp"
#include "machines/pss_st2cut_params.hpp"
#include "machines/sync_machine_params.hpp"
#include "tcsc/tcsc_params.hpp"

namespace tcsim::io {

struct SystemBaseSpec {
  double s_mva = 100;
  double f_hz = 60;
  template <class V> void fields(V& v) {
    v.num("s_mva", s_mva, {.def = 100.0, .min = 0, .min_open = true, .doc = "system MVA base"});
    v.num("f_hz", f_hz, {.def = 60.0, .min = 0, .min_open = true, .doc = "nominal frequency"});
  }
};

struct BusSpec {
  std::string id;
  double v_kv = 230;        // nominal line-line voltage
  double v_pu = 1.0;        // power-flow start value (PQ) / ignored at PV buses
  double angle_deg = 0.0;   // power-flow start value
  SourceLoc where;
  template <class V> void fields(V& v) {
    v.loc(where);
    v.text("id", id, {.doc = "bus name (unique)"});
    v.num("v_kv", v_kv, {.def = 230.0, .min = 0, .min_open = true, .doc = "nominal voltage, kV line-line"});
    v.num("v_pu", v_pu, {.def = 1.0, .min = 0.5, .max = 1.5, .doc = "initial voltage magnitude"});
    v.num("angle_deg", angle_deg, {.def = 0.0, .min = -360, .max = 360, .doc = "initial angle"});
  }
};

// A pi-section line. Either totals (r_pu, x_pu, b_pu on the system base) or per-km values times
// length_km; `circuits` identical parallel circuits. A fixed series capacitor of
// series_capacitor_pct % of the line's series reactance may be lumped in series with each
// circuit: the branch reactance is x_total (1 - pct/100) (the capacitor's position along the
// line is not modelled; charging stays that of the uncompensated line).
// length_km; `circuits` identical parallel circuits.
// Zero-sequence data (for unbalanced faults) in the same two forms; when absent, R0 = 3 R1,
// X0 = 3 X1, B0 = 0.6 B1: X0 ≈ 3 X1 is the usual planning figure for an overhead line with earth
// return (how the zero-sequence impedance follows from conductor geometry and earth resistivity:
// Anderson, Analysis of Faulted Power Systems, ch. 4; Grainger & Stevenson, Power System
// Analysis, ch. 11). Rough values only: give r0/x0/b0 when known. Mutual coupling between
// parallel circuits is neglected. The negative sequence equals the positive.
struct LineSpec {
  std::string id, from, to;
  std::optional<double> length_km;
  double r_pu = 0, x_pu = 0, b_pu = 0;                       // totals, per circuit
  double r_pu_per_km = 0, x_pu_per_km = 0, b_pu_per_km = 0;  // used when length_km is set
  double series_capacitor_pct = 0;                           // fixed series compensation
  std::optional<double> r0_pu, x0_pu, b0_pu;                 // zero sequence, totals per circuit
  std::optional<double> r0_pu_per_km, x0_pu_per_km, b0_pu_per_km;
  long circuits = 1;
  bool in_service = true;
  SourceLoc where;
  template <class V> void fields(V& v) {
    v.loc(where);
    v.text("id", id, {.doc = "line name (unique among branches)"});
    v.ref("from", from, {.kind = RefKind::Bus, .doc = "from bus"});
    v.ref("to", to, {.kind = RefKind::Bus, .doc = "to bus"});
    v.optional("length_km", length_km, Num{.min = 0, .min_open = true, .doc = "length; with it the *_per_km keys apply"});
    v.num("r_pu", r_pu, {.def = 0.0, .min = 0, .doc = "series resistance per circuit, system base"});
    v.num("x_pu", x_pu, {.def = 0.0, .doc = "series reactance per circuit, system base"});
    v.num("b_pu", b_pu, {.def = 0.0, .min = 0, .doc = "total shunt susceptance per circuit"});
    v.num("r_pu_per_km", r_pu_per_km, {.def = 0.0, .min = 0, .doc = "resistance per km"});
    v.num("x_pu_per_km", x_pu_per_km, {.def = 0.0, .doc = "reactance per km"});
    v.num("b_pu_per_km", b_pu_per_km, {.def = 0.0, .min = 0, .doc = "susceptance per km"});
    v.num("series_capacitor_pct", series_capacitor_pct,
          {.def = 0.0, .min = 0, .max = 100, .max_open = true,
           .doc = "fixed series capacitor lumped in each circuit, % of its series reactance: x = x_total (1 - pct/100)"});
    v.optional("r0_pu", r0_pu, Num{.min = 0, .doc = "zero-sequence resistance per circuit (default 3 r_pu)"});
    v.optional("x0_pu", x0_pu, Num{.doc = "zero-sequence reactance per circuit (default 3 x_pu)"});
    v.optional("b0_pu", b0_pu, Num{.min = 0, .doc = "zero-sequence total susceptance per circuit (default 0.6 b_pu)"});
    v.optional("r0_pu_per_km", r0_pu_per_km, Num{.min = 0, .doc = "zero-sequence resistance per km (default 3 r_pu_per_km)"});
    v.optional("x0_pu_per_km", x0_pu_per_km, Num{.doc = "zero-sequence reactance per km (default 3 x_pu_per_km)"});
    v.optional("b0_pu_per_km", b0_pu_per_km, Num{.min = 0, .doc = "zero-sequence susceptance per km (default 0.6 b_pu_per_km)"});
    v.integer("circuits", circuits, {.def = 1, .min = 1, .max = 16, .doc = "identical parallel circuits"});
    v.flag("in_service", in_service, {.def = true, .doc = "closed at t = 0"});
  }
  double r_total() const { return length_km ? r_pu_per_km * *length_km : r_pu; }
  double x_total() const { return length_km ? x_pu_per_km * *length_km : x_pu; }
  // Series reactance of one circuit with its fixed series capacitor.
  double x_compensated() const { return x_total() * (1.0 - series_capacitor_pct / 100.0); }
  double b_total() const { return length_km ? b_pu_per_km * *length_km : b_pu; }
  double r0_total() const { return seq0(r0_pu, r0_pu_per_km, 3.0 * r_total()); }
  double x0_total() const { return seq0(x0_pu, x0_pu_per_km, 3.0 * x_total()); }
  double b0_total() const { return seq0(b0_pu, b0_pu_per_km, 0.6 * b_total()); }

 private:
  double seq0(const std::optional<double>& total, const std::optional<double>& per_km, double def) const {
    if (length_km) return per_km ? *per_km * *length_km : def;
    return total ? *total : def;
  }
};

// Two-winding transformer: series impedance on its own MVA base, off-nominal tap on the `from`
// side (ratio t:1 with V_from = t * V_to at no load), phase shift of the from side.
// Winding connections matter only for the zero sequence (unbalanced faults): yn = grounded wye,
// y = ungrounded wye, d = delta. Zero-sequence circuit (Grainger & Stevenson, Power System
// Analysis, ch. 11, zero-sequence equivalent circuits of three-phase transformers): yn-yn passes
// through the leakage impedance; yn-d is the leakage impedance to ground on the yn side and open
// on the d side; any other pair is open. Zero-sequence leakage = positive-sequence leakage.
// Default yn-yn (transparent, as if no connection were known); a generator step-up is usually
// d on the generator side and yn on the network side.
struct TransformerSpec {
  std::string id, from, to;
  double s_mva = 100;  // base of r_pu, x_pu
  double r_pu = 0, x_pu = 0.1;
  double tap_pu = 1.0;
  double phase_deg = 0.0;
  std::string from_winding = "yn", to_winding = "yn";
  bool in_service = true;
  SourceLoc where;
  template <class V> void fields(V& v) {
    v.loc(where);
    v.text("id", id, {.doc = "transformer name (unique among branches)"});
    v.ref("from", from, {.kind = RefKind::Bus, .doc = "tap-side bus"});
    v.ref("to", to, {.kind = RefKind::Bus, .doc = "other bus"});
    v.num("s_mva", s_mva, {.def = 100.0, .min = 0, .min_open = true, .doc = "base of r_pu and x_pu"});
    v.num("r_pu", r_pu, {.def = 0.0, .min = 0, .doc = "winding resistance, own base"});
    v.num("x_pu", x_pu, {.min = 0, .min_open = true, .doc = "leakage reactance, own base"});
    v.num("tap_pu", tap_pu, {.def = 1.0, .min = 0.5, .max = 1.5, .doc = "off-nominal ratio on the from side"});
    v.num("phase_deg", phase_deg, {.def = 0.0, .min = -90, .max = 90, .doc = "phase shift, from side leads"});
    v.text("from_winding", from_winding, {.def = std::string("yn"), .choices = {"yn", "y", "d"}, .doc = "from-side connection: yn grounded wye, y ungrounded wye, d delta (zero sequence)"});
    v.text("to_winding", to_winding, {.def = std::string("yn"), .choices = {"yn", "y", "d"}, .doc = "to-side connection (zero sequence)"});
    v.flag("in_service", in_service, {.def = true, .doc = "closed at t = 0"});
  }
};

// Fixed shunt: q_mvar > 0 is capacitive (reactive power injected at 1 pu voltage). The same
// admittance in the negative sequence; in the zero sequence only when `grounded` (a grounded-wye
// bank), otherwise (delta or ungrounded wye, the default) no zero-sequence path.
struct ShuntSpec {
  std::string id, bus;
  double p_mw = 0, q_mvar = 0;
  bool grounded = false;
  SourceLoc where;
  template <class V> void fields(V& v) {
    v.loc(where);
    v.text("id", id, {.doc = "shunt name"});
    v.ref("bus", bus, {.kind = RefKind::Bus, .doc = "bus"});
    v.num("p_mw", p_mw, {.def = 0.0, .doc = "conductance load at 1 pu voltage"});
    v.num("q_mvar", q_mvar, {.def = 0.0, .doc = "reactive injection at 1 pu, capacitive positive"});
    v.flag("grounded", grounded, {.def = false, .doc = "grounded-wye bank: same admittance in the zero sequence"});
  }
};

// ZIP load: fractions of P (and of Q) that are constant impedance / current / power in dynamics.
// The power flow treats every load as constant power at the scheduled voltage.
struct ZipSpec {
  double z = 0, i = 0, p = 1;
  template <class V> void fields(V& v) {
    v.num("z", z, {.def = 0.0, .min = 0, .max = 1, .doc = "constant-impedance fraction"});
    v.num("i", i, {.def = 0.0, .min = 0, .max = 1, .doc = "constant-current fraction"});
    v.num("p", p, {.def = 1.0, .min = 0, .max = 1, .doc = "constant-power fraction"});
  }
};

struct LoadSpec {
  std::string id, bus;
  double p_mw = 0, q_mvar = 0;
  ZipSpec p_model, q_model;
  double v_threshold_pu = 0.7;  // constant-power/current parts become constant-Z below this
  double v_hysteresis_pu = 0.02;  // ... and return above v_threshold_pu + this
  SourceLoc where;
  template <class V> void fields(V& v) {
    v.loc(where);
    v.text("id", id, {.doc = "load name"});
    v.ref("bus", bus, {.kind = RefKind::Bus, .doc = "bus"});
    v.num("p_mw", p_mw, {.doc = "active power at the power-flow voltage"});
    v.num("q_mvar", q_mvar, {.def = 0.0, .doc = "reactive power, inductive positive"});
    v.sub("p_model", p_model, {.doc = "ZIP fractions of P (default constant power)"});
    v.sub("q_model", q_model, {.doc = "ZIP fractions of Q (default constant power)"});
    v.num("v_threshold_pu", v_threshold_pu, {.def = 0.7, .min = 0, .max = 1, .min_open = true, .doc = "below this, non-Z parts become constant Z"});
    v.num("v_hysteresis_pu", v_hysteresis_pu, {.def = 0.02, .min = 0, .max = 0.3, .doc = "low-voltage mode ends when |V| rises above v_threshold_pu + this (no chattering at the threshold)"});
  }
};

struct GeneratorSpec {
  std::string id, bus;
  double p_mw = 0;           // scheduled output (ignored at the slack)
  double v_pu = 1.0;         // terminal voltage set-point
  bool slack = false;        // angle reference and balancing machine
  double angle_deg = 0.0;    // slack angle
  double q_min_mvar = -1e9, q_max_mvar = 1e9;
  // Dynamics. No exciter: constant field voltage (manual excitation); no governor: constant
  // mechanical power.
  std::optional<machines::SyncMachineParams> machine;
  std::optional<machines::ClassicalMachineParams> machine_classical;  // exclusive with machine
  std::optional<machines::ST1AParams> exciter_st1a;
  std::optional<machines::EXST1Params> exciter_exst1;
  std::optional<machines::ESST3AParams> exciter_esst3a;
  std::optional<machines::SteamGovParams> governor_steam;
  std::optional<machines::HygovParams> governor_hydro;
  std::optional<machines::GenrouParams> machine_genrou;  // PSS/E machines: exclusive with machine
  std::optional<machines::GensalParams> machine_gensal;
  std::optional<machines::GenclsParams> machine_gencls;
  std::optional<machines::IEEEX1Params> exciter_ieeex1;
  std::optional<machines::ESDC2AParams> exciter_esdc2a;
  std::optional<machines::EXDC2Params> exciter_exdc2;
  std::optional<machines::SEXSParams> exciter_sexs;
  std::optional<machines::Tgov1Params> governor_tgov1;
  std::optional<machines::Ieeeg1Params> governor_ieeeg1;
  std::optional<machines::IeeestParams> stabiliser_ieeest;
  std::optional<machines::St2cutParams> stabiliser_st2cut;
  SourceLoc where;
  template <class V> void fields(V& v) {
    v.loc(where);
    v.text("id", id, {.doc = "generator name"});
    v.ref("bus", bus, {.kind = RefKind::Bus, .doc = "terminal bus"});
    v.num("p_mw", p_mw, {.def = 0.0, .doc = "scheduled active power (not used at the slack)"});
    v.num("v_pu", v_pu, {.def = 1.0, .min = 0.5, .max = 1.5, .doc = "terminal voltage set-point"});
    v.flag("slack", slack, {.def = false, .doc = "angle reference / balancing machine (exactly one)"});
    v.num("angle_deg", angle_deg, {.def = 0.0, .min = -360, .max = 360, .doc = "slack voltage angle"});
    v.num("q_min_mvar", q_min_mvar, {.def = -1e9, .doc = "reactive lower limit (power flow)"});
    v.num("q_max_mvar", q_max_mvar, {.def = 1e9, .doc = "reactive upper limit (power flow)"});
    v.optional("machine", machine, "7th-order synchronous machine (needed for dynamic runs, or machine_classical)");
    v.optional("machine_classical", machine_classical, "classical machine: constant E' behind X'd with the swing equation (exclusive with machine; no exciter)");
    v.optional("exciter_st1a", exciter_st1a, "IEEE ST1A exciter; absent = constant field voltage");
    v.optional("governor_steam", governor_steam, "GE mechanical-hydraulic governor + IEEE type 2 reheat turbine");
    v.optional("governor_hydro", governor_hydro, "HYGOV hydro governor and turbine; absent = constant Pm");
    v.optional("machine_genrou", machine_genrou, "PSS/E GENROU round-rotor machine (RMS, phasor only; one machine block per generator)");
    v.optional("machine_gensal", machine_gensal, "PSS/E GENSAL salient-pole machine (RMS, phasor only; one machine block per generator)");
    v.optional("machine_gencls", machine_gencls, "PSS/E GENCLS classical machine (RMS, phasor only; no exciter)");
    v.optional("exciter_ieeex1", exciter_ieeex1, "PSS/E IEEEX1 exciter (IEEE Type 1 / DC1)");
    v.optional("exciter_esdc2a", exciter_esdc2a, "PSS/E ESDC2A exciter (IEEE 421.5 DC2A)");
    v.optional("exciter_exdc2", exciter_exdc2, "PSS/E EXDC2 exciter (1981 IEEE Type DC2)");
    v.optional("exciter_sexs", exciter_sexs, "PSS/E SEXS simplified excitation system");
    v.optional("exciter_exst1", exciter_exst1, "PSS/E EXST1 exciter (IEEE 1981 Type ST1)");
    v.optional("exciter_esst3a", exciter_esst3a, "PSS/E ESST3A exciter (IEEE 421.5-2005 Type ST3A)");
    v.optional("governor_tgov1", governor_tgov1, "PSS/E TGOV1 steam turbine-governor");
    v.optional("governor_ieeeg1", governor_ieeeg1, "PSS/E IEEEG1 steam turbine-governor (IEEE Type 1, single shaft)");
    v.optional("stabiliser_ieeest", stabiliser_ieeest, "PSS/E IEEEST stabiliser (output to the exciter's Vs input)");
    v.optional("stabiliser_st2cut", stabiliser_st2cut, "PSS/E ST2CUT dual-input stabiliser (output to the exciter's Vs input)");
  }
};

struct SimulationSpec {
  double t_end = 10.0;  // s
  std::string formulation = "phasor";
  double rtol = 1e-6, atol = 1e-8;
  double max_step = 0.0;  // s, 0 = solver's choice
  long max_num_steps = 100000;
  long max_order = 5;  // highest BDF order (engine::SolverOptions::max_order)
  // Step growth limit (engine::SolverOptions::max_step_growth); 0: by formulation, see below.
  double max_step_growth = 0.0;
  long seed = 1;
  grid::EmtNetworkParams emt;  // the three-phase network, formulation emt only
  SourceLoc where;
  template <class V> void fields(V& v) {
    v.loc(where);
    v.num("t_end", t_end, {.def = 10.0, .min = 0, .max = 1e6, .min_open = true, .doc = "end time, s"});
    v.text("formulation", formulation, {.def = std::string("phasor"), .choices = {"phasor", "emt"}, .doc = "network formulation"});
    v.num("rtol", rtol, {.def = 1e-6, .min = 1e-12, .max = 1e-1, .doc = "IDA relative tolerance"});
    v.num("atol", atol, {.def = 1e-8, .min = 1e-14, .max = 1e-1, .doc = "IDA absolute tolerance"});
    v.num("max_step", max_step, {.def = 0.0, .min = 0, .doc = "largest solver step, s (0 = unlimited)"});
    v.integer("max_num_steps", max_num_steps, {.def = 100000, .min = 1, .doc = "most IDA internal steps between two outputs (record instants, events) before the run stops with IDA_TOO_MUCH_WORK"});
    v.integer("max_order", max_order, {.def = 5, .min = 1, .max = 5, .doc = "highest BDF order IDA may use; 5 (IDA's) takes the fewest steps on the phasor and the EMT cases (measured, docs/design.md)"});
    v.num("max_step_growth", max_step_growth, {.def = 0.0, .min = 0, .max = 100, .doc = "largest factor IDA may grow its step by from one step to the next; 0: by formulation, 2 (IDA's default) in phasor, 10 in emt, where every valve event restarts IDA from a small order-1 step (docs/design.md, \"EMT step size\")"});
    v.integer("seed", seed, {.def = 1, .min = 0, .doc = "seed of every random source in the case"});
    v.sub("emt", emt, {.doc = "EMT options (formulation emt): pi sections per line, stray conductance, damping resistors, delta clock, EMT tolerances"});
  }
};

// Output sample interval when the case gives none: phasor runs resolve 0-5 Hz swings, EMT runs
// the waveforms (1e-4 s: 167 samples per 60 Hz cycle, 200 per 50 Hz cycle, enough to see the
// thyristor notches of a TCSC's capacitor voltage and to take its harmonics up to the 40th).
inline constexpr double kPhasorRecordDt = 0.01, kEmtRecordDt = 1e-4;  // s

struct RecordSpec {
  double dt = kPhasorRecordDt;  // s; the loader puts kEmtRecordDt here for an EMT case without one
  std::vector<std::string> signals;  // names or glob patterns; empty = the default set
  template <class V> void fields(V& v) {
    v.num("dt", dt, {.def = kPhasorRecordDt, .min = 0, .min_open = true,
                     .doc = "output sample interval, s (when absent: 0.01 in phasor, 1e-4 in emt)"});
    v.textlist("signals", signals, "signal names or glob patterns (e.g. gen.*.delta_deg); empty = defaults");
  }
};

// One timed disturbance. `type` selects which of the other keys apply (checked when the model is
// built, with this entry's location): bus_fault (bus, phases, r_pu/x_pu, rg_pu/xg_pu, duration_s
// or duration_cycles), line_fault (the same on `branch`, a line, at distance_km or distance_pct
// from its from end), branch_trip (branch, optional reclose_after_s), branch_close (branch), load_step (load, dp_mw,
// dq_mvar), load_rejection (load, fraction), vref_step / pref_step (generator, delta_pu).
struct DisturbanceSpec {
  std::string id;
  std::string type;
  double t_s = 1.0;
  std::string bus, branch, load, generator;
  std::string phases = "abc";
  double r_pu = 0.0, x_pu = 0.0, rg_pu = 0.0, xg_pu = 0.0;
  std::optional<double> distance_km, distance_pct;
  std::optional<double> duration_s, duration_cycles, reclose_after_s;
  double dp_mw = 0.0, dq_mvar = 0.0;
  double fraction = 1.0;
  double delta_pu = 0.0;
  SourceLoc where;
  template <class V> void fields(V& v) {
    v.loc(where);
    v.text("id", id, {.doc = "disturbance name"});
    v.text("type", type, {.choices = {"bus_fault", "line_fault", "branch_trip", "branch_close", "load_step",
                                      "load_rejection", "vref_step", "pref_step"},
                          .doc = "what happens"});
    v.num("t_s", t_s, {.def = 1.0, .min = 0, .min_open = true, .doc = "instant, s"});
    v.ref("bus", bus, {.kind = RefKind::Bus, .required = false, .doc = "faulted bus (bus_fault)"});
    v.ref("branch", branch, {.kind = RefKind::Branch, .required = false, .doc = "switched line or transformer; faulted line (line_fault)"});
    v.ref("load", load, {.kind = RefKind::Load, .required = false, .doc = "stepped or rejected load"});
    v.ref("generator", generator, {.kind = RefKind::Generator, .required = false, .doc = "generator whose Vref/Pref steps"});
    v.text("phases", phases, {.def = std::string("abc"),
                              .choices = {"abc", "abcg", "ag", "bg", "cg", "ab", "bc", "ca", "abg", "bcg", "cag"},
                              .doc = "faulted phases (g = to ground); abc and abcg are the same in phasor mode"});
    v.num("r_pu", r_pu, {.def = 0.0, .min = 0, .doc = "fault resistance, system base: per phase (abc, LLG), to ground (SLG), between the phases (LL)"});
    v.num("x_pu", x_pu, {.def = 0.0, .min = 0, .doc = "fault reactance, system base, as r_pu (abc with r = x = 0: 1e-6 pu)"});
    v.num("rg_pu", rg_pu, {.def = 0.0, .min = 0, .doc = "ground-path resistance of abg/bcg/cag faults (added to r_pu for SLG)"});
    v.num("xg_pu", xg_pu, {.def = 0.0, .min = 0, .doc = "ground-path reactance, as rg_pu"});
    v.optional("distance_km", distance_km, Num{.min = 0, .min_open = true, .doc = "line_fault: distance from the line's from end (line with length_km)"});
    v.optional("distance_pct", distance_pct, Num{.min = 0, .max = 100, .min_open = true, .max_open = true, .doc = "line_fault: distance from the from end, % of the length"});
    v.optional("duration_s", duration_s, "fault duration, s");
    v.optional("duration_cycles", duration_cycles, "fault duration in cycles of the nominal frequency");
    v.optional("reclose_after_s", reclose_after_s, "branch_trip: reclose after this long, s");
    v.num("dp_mw", dp_mw, {.def = 0.0, .doc = "load_step: change of P"});
    v.num("dq_mvar", dq_mvar, {.def = 0.0, .doc = "load_step: change of Q"});
    v.num("fraction", fraction, {.def = 1.0, .min = 0, .max = 1, .doc = "load_rejection: share of the load dropped"});
    v.num("delta_pu", delta_pu, {.def = 0.0, .min = -1, .max = 1, .doc = "vref_step / pref_step: step size"});
  }
};

struct CaseSpec {
  std::string name;
  std::string description;
  SystemBaseSpec base;
  std::vector<BusSpec> buses;
  std::vector<LineSpec> lines;
  std::vector<TransformerSpec> transformers;
  std::vector<tcsc::TcscSpec> tcscs;
  std::vector<ShuntSpec> shunts;
  std::vector<LoadSpec> loads;
  std::vector<GeneratorSpec> generators;
  std::vector<DisturbanceSpec> disturbances;
  std::vector<control::ControllerSpec> controllers;
  // The paper's discrete test plant (II-C) instead of a network: a case has one or the other.
  std::optional<control::ThirdOrderPlantSpec> plant;
  SimulationSpec simulation;
  RecordSpec record;

  std::string source_file;    // the top-level file
  std::string resolved_yaml;  // the merged, validated case with every default explicit
  std::vector<std::string> import_warnings;  // of PSS/E files `extends:` imported in memory
  template <class V> void fields(V& v) {
    v.text("name", name, {.def = std::string(""), .doc = "case name"});
    v.text("description", description, {.def = std::string(""), .doc = "free text"});
    v.sub("base", base, {.doc = "system base"});
    v.list("buses", buses, "network buses");
    v.list("lines", lines, "pi-section lines");
    v.list("transformers", transformers, "two-winding transformers");
    v.list("tcscs", tcscs, "thyristor-controlled series capacitor modules (series branches)");
    v.list("shunts", shunts, "fixed shunts");
    v.list("loads", loads, "loads");
    v.list("generators", generators, "generators (power-flow data; dynamics in their sub-blocks)");
    v.list("disturbances", disturbances, "timed disturbances");
    v.list("controllers", controllers, "supplementary damping controllers");
    v.optional("plant", plant, "the paper's nonlinear third-order test plant (instead of a network)");
    v.sub("simulation", simulation, {.doc = "solver and run settings"});
    v.sub("record", record, {.doc = "what to write to timeseries.csv"});
  }
};

}  // namespace tcsim::io
