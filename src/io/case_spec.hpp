// CaseSpec: the validated content of a case file, values in the units their keys name.
// Model-specific parameter blocks (machines, exciters, governors, TCSC, controllers) live beside
// their models and are declared here as members so the loader can reach them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "control/controller_spec.hpp"
#include "control/third_order_plant_spec.hpp"
#include "io/fields.hpp"
#include "machines/exciter_st1a_params.hpp"
#include "machines/governor_hydro_params.hpp"
#include "machines/governor_steam_params.hpp"
#include "machines/sync_machine_params.hpp"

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
// length_km; `circuits` identical parallel circuits.
struct LineSpec {
  std::string id, from, to;
  std::optional<double> length_km;
  double r_pu = 0, x_pu = 0, b_pu = 0;                       // totals, per circuit
  double r_pu_per_km = 0, x_pu_per_km = 0, b_pu_per_km = 0;  // used when length_km is set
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
    v.integer("circuits", circuits, {.def = 1, .min = 1, .max = 16, .doc = "identical parallel circuits"});
    v.flag("in_service", in_service, {.def = true, .doc = "closed at t = 0"});
  }
  double r_total() const { return length_km ? r_pu_per_km * *length_km : r_pu; }
  double x_total() const { return length_km ? x_pu_per_km * *length_km : x_pu; }
  double b_total() const { return length_km ? b_pu_per_km * *length_km : b_pu; }
};

// Two-winding transformer: series impedance on its own MVA base, off-nominal tap on the `from`
// side (ratio t:1 with V_from = t * V_to at no load), phase shift of the from side.
struct TransformerSpec {
  std::string id, from, to;
  double s_mva = 100;  // base of r_pu, x_pu
  double r_pu = 0, x_pu = 0.1;
  double tap_pu = 1.0;
  double phase_deg = 0.0;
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
    v.flag("in_service", in_service, {.def = true, .doc = "closed at t = 0"});
  }
};

// Fixed shunt: q_mvar > 0 is capacitive (reactive power injected at 1 pu voltage).
struct ShuntSpec {
  std::string id, bus;
  double p_mw = 0, q_mvar = 0;
  SourceLoc where;
  template <class V> void fields(V& v) {
    v.loc(where);
    v.text("id", id, {.doc = "shunt name"});
    v.ref("bus", bus, {.kind = RefKind::Bus, .doc = "bus"});
    v.num("p_mw", p_mw, {.def = 0.0, .doc = "conductance load at 1 pu voltage"});
    v.num("q_mvar", q_mvar, {.def = 0.0, .doc = "reactive injection at 1 pu, capacitive positive"});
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
  std::optional<machines::ST1AParams> exciter_st1a;
  std::optional<machines::SteamGovParams> governor_steam;
  std::optional<machines::HygovParams> governor_hydro;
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
    v.optional("machine", machine, "7th-order synchronous machine (needed for dynamic runs)");
    v.optional("exciter_st1a", exciter_st1a, "IEEE ST1A exciter; absent = constant field voltage");
    v.optional("governor_steam", governor_steam, "GE mechanical-hydraulic governor + IEEE type 2 reheat turbine");
    v.optional("governor_hydro", governor_hydro, "HYGOV hydro governor and turbine; absent = constant Pm");
  }
};

struct SimulationSpec {
  double t_end = 10.0;  // s
  std::string formulation = "phasor";
  double rtol = 1e-6, atol = 1e-8;
  double max_step = 0.0;  // s, 0 = solver's choice
  long max_num_steps = 100000;
  long seed = 1;
  SourceLoc where;
  template <class V> void fields(V& v) {
    v.loc(where);
    v.num("t_end", t_end, {.def = 10.0, .min = 0, .max = 1e6, .min_open = true, .doc = "end time, s"});
    v.text("formulation", formulation, {.def = std::string("phasor"), .choices = {"phasor", "emt"}, .doc = "network formulation"});
    v.num("rtol", rtol, {.def = 1e-6, .min = 1e-12, .max = 1e-1, .doc = "IDA relative tolerance"});
    v.num("atol", atol, {.def = 1e-8, .min = 1e-14, .max = 1e-1, .doc = "IDA absolute tolerance"});
    v.num("max_step", max_step, {.def = 0.0, .min = 0, .doc = "largest solver step, s (0 = unlimited)"});
    v.integer("max_num_steps", max_num_steps, {.def = 100000, .min = 1, .doc = "most IDA internal steps between two outputs (record instants, events) before the run stops with IDA_TOO_MUCH_WORK"});
    v.integer("seed", seed, {.def = 1, .min = 0, .doc = "seed of every random source in the case"});
  }
};

struct RecordSpec {
  double dt = 0.01;  // s
  std::vector<std::string> signals;  // names or glob patterns; empty = the default set
  template <class V> void fields(V& v) {
    v.num("dt", dt, {.def = 0.01, .min = 0, .min_open = true, .doc = "output sample interval, s"});
    v.textlist("signals", signals, "signal names or glob patterns (e.g. gen.*.delta_deg); empty = defaults");
  }
};

// One timed disturbance. `type` selects which of the other keys apply (checked when the model is
// built, with this entry's location): bus_fault (bus, r_pu/x_pu, duration_s or duration_cycles),
// branch_trip (branch, optional reclose_after_s), branch_close (branch), load_step (load, dp_mw,
// dq_mvar), load_rejection (load, fraction), vref_step / pref_step (generator, delta_pu).
struct DisturbanceSpec {
  std::string id;
  std::string type;
  double t_s = 1.0;
  std::string bus, branch, load, generator;
  double r_pu = 0.0, x_pu = 0.0;
  std::optional<double> duration_s, duration_cycles, reclose_after_s;
  double dp_mw = 0.0, dq_mvar = 0.0;
  double fraction = 1.0;
  double delta_pu = 0.0;
  SourceLoc where;
  template <class V> void fields(V& v) {
    v.loc(where);
    v.text("id", id, {.doc = "disturbance name"});
    v.text("type", type, {.choices = {"bus_fault", "branch_trip", "branch_close", "load_step",
                                      "load_rejection", "vref_step", "pref_step"},
                          .doc = "what happens"});
    v.num("t_s", t_s, {.def = 1.0, .min = 0, .min_open = true, .doc = "instant, s"});
    v.ref("bus", bus, {.kind = RefKind::Bus, .required = false, .doc = "faulted bus (bus_fault)"});
    v.ref("branch", branch, {.kind = RefKind::Branch, .required = false, .doc = "switched line or transformer"});
    v.ref("load", load, {.kind = RefKind::Load, .required = false, .doc = "stepped or rejected load"});
    v.ref("generator", generator, {.kind = RefKind::Generator, .required = false, .doc = "generator whose Vref/Pref steps"});
    v.num("r_pu", r_pu, {.def = 0.0, .min = 0, .doc = "fault resistance, system base"});
    v.num("x_pu", x_pu, {.def = 0.0, .min = 0, .doc = "fault reactance, system base (r = x = 0: 1e-6 pu)"});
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
  template <class V> void fields(V& v) {
    v.text("name", name, {.def = std::string(""), .doc = "case name"});
    v.text("description", description, {.def = std::string(""), .doc = "free text"});
    v.sub("base", base, {.doc = "system base"});
    v.list("buses", buses, "network buses");
    v.list("lines", lines, "pi-section lines");
    v.list("transformers", transformers, "two-winding transformers");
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
