#include "app/model_builder.hpp"

#include <fmt/format.h>

#include <fnmatch.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <set>

#include "app/generator_builder.hpp"
#include "control/registry.hpp"
#include "control/signal_sum.hpp"
#include "control/transducer.hpp"
#include "grid/branch_meter.hpp"
#include "grid/bus_fault.hpp"
#include "grid/emt_branch_meter.hpp"
#include "grid/emt_line.hpp"
#include "grid/emt_network.hpp"
#include "grid/fault_equivalent.hpp"
#include "grid/faulted_line.hpp"
#include "grid/phasor_branch.hpp"
#include "grid/phasor_bus.hpp"
#include "grid/phasor_load.hpp"
#include "grid/phasor_shunt.hpp"
#include "grid/terminal_voltage_meter.hpp"
#include "grid/sequence_network.hpp"
#include "io/input_error.hpp"
#include "machines/classical_machine_emt.hpp"
#include "machines/sync_machine.hpp"
#include "tcsc/tcsc_emt_branch.hpp"
#include "tcsc/tcsc_phasor.hpp"

namespace tcsim::app {

namespace {

[[noreturn]] void bad(const io::SourceLoc& where, const std::string& field, const std::string& what) {
  io::SourceLoc at = where;
  if (!field.empty()) at.path += "." + field;
  throw io::InputError({at.str() + ": " + what});
}

// Builder-side lookup of the components disturbances act on.
struct Registry {
  std::map<std::string, grid::PhasorBranch*> branches;
  std::map<std::string, std::function<void(double, bool)>> breakers;  // every branch, faulted lines too
  std::map<std::string, grid::PhasorLoad*> loads;
  std::set<std::string> tcscs;
};

// A line_fault's fault point, fixed before the network components are made (its line becomes a
// grid::FaultedLine and the point an extra bus `<line id>@<km>`).
struct FaultPoint {
  grid::LineSplit split;
  std::string node;
};

void need_key(const io::DisturbanceSpec& d, const std::string& value, const char* key) {
  if (value.empty()) bad(d.where, key, fmt::format("required for a {} disturbance", d.type));
}

FaultPoint fault_point(const io::DisturbanceSpec& d, const grid::Network& net) {
  need_key(d, d.branch, "branch");
  const int b = net.branch(d.branch);
  const grid::Branch& line = net.branches[b];
  if (line.kind != grid::Branch::Kind::Line)
    bad(d.where, "branch", fmt::format("'{}' is a transformer; a line_fault needs a line", d.branch));
  if (!line.in_service) bad(d.where, "branch", fmt::format("line '{}' is out of service at t = 0", d.branch));
  if (d.distance_km.has_value() == d.distance_pct.has_value())
    bad(d.where, "distance_km", "give exactly one of distance_km and distance_pct");
  double frac = 0;
  std::string node;
  if (d.distance_km) {
    if (!(line.length_km > 0))
      bad(d.where, "distance_km", fmt::format("line '{}' has no length_km; use distance_pct", d.branch));
    if (!(*d.distance_km > 0 && *d.distance_km < line.length_km))
      bad(d.where, "distance_km", fmt::format("must lie inside line '{}': 0 < distance_km < {} km, got {}",
                                              d.branch, line.length_km, *d.distance_km));
    frac = *d.distance_km / line.length_km;
    node = fmt::format("{}@{}", d.branch, *d.distance_km);
  } else {
    frac = *d.distance_pct / 100.0;
    node = fmt::format("{}@{}%", d.branch, *d.distance_pct);
  }
  if (net.bus_index.count(node)) bad(d.where, "branch", fmt::format("bus id '{}' already exists", node));
  return {grid::split_line(net, b, frac), node};
}

// Positive-sequence equivalent of the fault (r_pu/x_pu, rg_pu/xg_pu, phases) at bus `k` of `net`.
// Three-phase faults need no sequence networks.
grid::FaultEquivalent fault_at(const io::DisturbanceSpec& d, const grid::Network& net,
                               const Eigen::VectorXcd& v, int k) {
  const grid::FaultPhases ph = grid::parse_fault_phases(d.phases);
  const std::complex<double> zf(d.r_pu, d.x_pu), zg(d.rg_pu, d.xg_pu);
  if (ph.kind == grid::FaultKind::ThreePhase) return grid::fault_equivalent(ph, zf, zg, {}, {});
  for (const auto& g : net.generators)
    if (!g.z2) bad(d.where, "phases", fmt::format("an unbalanced fault needs machine data for generator '{}'", g.id));
  const auto z2 = grid::thevenin_impedance(grid::negative_sequence_network(net, v), k);
  const auto z0 = grid::thevenin_impedance(grid::zero_sequence_network(net), k);
  return grid::fault_equivalent(ph, zf, zg, z2, z0);
}

void add_disturbance(const io::DisturbanceSpec& d, const io::CaseSpec& spec, const grid::Network& net,
                     const Eigen::VectorXcd& v, const std::map<std::string, FaultPoint>& points,
                     engine::System& sys, Registry& reg, GeneratorControls& gens) {
  auto need = [&](const std::string& value, const char* key) { need_key(d, value, key); };
  if (d.type != "line_fault" && (d.distance_km || d.distance_pct))
    bad(d.where, d.distance_km ? "distance_km" : "distance_pct", "only applies to line_fault");
  if (d.type == "bus_fault" || d.type == "line_fault") {
    if (d.type == "bus_fault") need(d.bus, "bus");
    if (d.duration_s.has_value() == d.duration_cycles.has_value())
      bad(d.where, "duration_s", "give exactly one of duration_s and duration_cycles");
    const double dur = d.duration_s ? *d.duration_s : *d.duration_cycles / spec.base.f_hz;
    if (!(dur > 0)) bad(d.where, d.duration_s ? "duration_s" : "duration_cycles", "must be > 0");
    grid::FaultEquivalent eq;
    std::string bus = d.bus;
    if (d.type == "bus_fault") {
      eq = fault_at(d, net, v, net.bus(d.bus));
    } else {
      const FaultPoint& fp = points.at(d.id);
      const grid::Network split = grid::with_split(net, fp.split, fp.node);
      Eigen::VectorXcd vs(split.buses.size());
      vs << v, std::complex<double>{};  // no load at the fault node
      eq = fault_at(d, split, vs, static_cast<int>(split.buses.size()) - 1);
      bus = fp.node;
    }
    sys.emplace<grid::BusFault>(d.id, bus, eq, d.t_s, d.t_s + dur);
  } else if (d.type == "branch_trip" || d.type == "branch_close") {
    need(d.branch, "branch");
    if (reg.tcscs.count(d.branch))
      bad(d.where, "branch", fmt::format("'{}' is a TCSC: switching a TCSC (bypass breaker) is not modelled", d.branch));
    const auto& br = reg.breakers.at(d.branch);
    const bool trip = d.type == "branch_trip";
    br(d.t_s, !trip);
    if (d.reclose_after_s) {
      if (!trip) bad(d.where, "reclose_after_s", "only applies to branch_trip");
      if (!(*d.reclose_after_s > 0)) bad(d.where, "reclose_after_s", "must be > 0");
      br(d.t_s + *d.reclose_after_s, true);
    }
  } else if (d.type == "load_step" || d.type == "load_rejection") {
    need(d.load, "load");
    auto* ld = reg.loads.at(d.load);
    const double S = spec.base.s_mva;
    if (d.type == "load_step")
      ld->add_step(d.t_s, d.dp_mw / S, d.dq_mvar / S);
    else
      ld->add_rejection(d.t_s, d.fraction);
  } else if (d.type == "vref_step" || d.type == "pref_step") {
    need(d.generator, "generator");
    if (!gens.add_step(d.generator, d.type == "vref_step", d.t_s, d.delta_pu))
      bad(d.where, "generator", fmt::format("generator '{}' has no {} to step", d.generator,
                                            d.type == "vref_step" ? "exciter or field-voltage set-point"
                                                                  : "governor or mechanical-power set-point"));
  }
}

// Where each controller's output goes: the supplementary input of a generator's exciter
// (gen.<id>.vs, a PSS) or the boost modulation dkB of TCSC modules (tcsc.<id>.dkb; the id may be
// a glob pattern, tcsc.*.dkb drives every module).
struct Actuators {
  std::map<std::string, std::string> vs;   // generator id -> controller output variable
  std::map<std::string, std::string> dkb;  // TCSC id -> controller output variable
};

Actuators controller_actuators(const io::CaseSpec& spec) {
  Actuators act;
  auto ends_with = [](const std::string& a, const std::string& suffix) {
    return a.size() > suffix.size() && a.compare(a.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  for (const auto& c : spec.controllers) {
    if (c.type == "none") continue;
    const std::string& a = c.actuator;
    const std::string out = control::controller_output(c);
    if (a.rfind("tcsc.", 0) == 0 && ends_with(a, ".dkb")) {
      const std::string pattern = a.substr(5, a.size() - 9);
      int n = 0;
      for (const auto& t : spec.tcscs) {
        if (fnmatch(pattern.c_str(), t.id.c_str(), 0) != 0) continue;
        ++n;
        if (!act.dkb.emplace(t.id, out).second)
          bad(c.where, "actuator", fmt::format("another controller already drives tcsc.{}.dkb", t.id));
      }
      if (n == 0) bad(c.where, "actuator", fmt::format("no TCSC matches '{}'", a));
      continue;
    }
    const io::GeneratorSpec* gen = nullptr;
    if (a.rfind("gen.", 0) == 0 && ends_with(a, ".vs"))
      for (const auto& g : spec.generators)
        if (g.id == a.substr(4, a.size() - 7)) gen = &g;
    if (!gen)
      bad(c.where, "actuator", fmt::format("'{}' is not an actuator; use gen.<generator id>.vs or tcsc.<TCSC id>.dkb", a));
    if (exciter_blocks(*gen).empty())
      bad(c.where, "actuator", fmt::format("generator '{}' has no exciter whose supplementary input could take it", gen->id));
    if (!act.vs.emplace(gen->id, out).second)
      bad(c.where, "actuator", fmt::format("another controller already drives '{}'", a));
  }
  return act;
}

// The terms of a controller's input ("line.L7_9a.p + line.L7_9b.p"), with its location on error.
std::vector<std::string> input_terms(const control::ControllerSpec& c) {
  try {
    return control::input_terms(c.input);
  } catch (const std::invalid_argument& e) {
    bad(c.where, "input", e.what());
  }
}

// The branch flows the controllers measure: each input term "<kind>.<branch id>.p" (kind line or
// xfmr) of a controller that is not `none`, with the controller that reads it.
struct BranchFlowInput {
  const control::ControllerSpec* controller;
  std::string term, kind, id;
};
std::vector<BranchFlowInput> branch_flow_inputs(const io::CaseSpec& spec) {
  std::vector<BranchFlowInput> flows;
  for (const auto& c : spec.controllers) {
    if (c.type == "none" || c.input.empty()) continue;
    for (const std::string& in : input_terms(c)) {
      const auto dot1 = in.find('.'), dot2 = in.rfind('.');
      if (dot1 == std::string::npos || dot2 == dot1 || in.substr(dot2) != ".p") continue;
      flows.push_back({&c, in, in.substr(0, dot1), in.substr(dot1 + 1, dot2 - dot1 - 1)});
    }
  }
  return flows;
}

// A controller measuring a branch flow (an input term "line.<id>.p" or "xfmr.<id>.p") gets a meter.
void add_meters(const io::CaseSpec& spec, engine::System& sys, const Registry& reg) {
  std::set<std::string> metered;
  for (const auto& f : branch_flow_inputs(spec)) {
    const auto it = reg.branches.find(f.id);
    if (it == reg.branches.end() || it->second->kind() != f.kind) continue;
    if (metered.insert(it->first).second) sys.emplace<grid::BranchPowerMeter>(*it->second);
  }
}

// EMT: a controller measuring a line flow gets an EmtBranchPowerMeter (line.<id>.p, the
// instantaneous three-phase power at the from end); transformer flows have no EMT meter yet.
void add_emt_meters(const io::CaseSpec& spec, const grid::Network& net, engine::System& sys) {
  std::set<std::string> metered;
  for (const auto& f : branch_flow_inputs(spec)) {
    const std::string& id = f.id;
    if (!net.branch_index.count(id)) continue;  // finalise names the unresolved input
    const grid::Branch& br = net.branches[net.branch(id)];
    if (f.kind == "xfmr" && br.kind == grid::Branch::Kind::Transformer)
      bad(f.controller->where, "input", fmt::format("'{}': a transformer flow has no EMT meter yet (line flows have)", f.term));
    if (f.kind != "line" || br.kind != grid::Branch::Kind::Line || !metered.insert(id).second) continue;
    // The parts of the line that leave its from bus: the line itself, or with a line_fault the
    // near section of the faulted circuit and the healthy circuits (grid/emt_network.hpp).
    std::vector<std::array<std::string, 3>> parts;
    for (const std::string& part : {id, id + "@near"}) {
      if (!sys.find_component("line." + part)) continue;
      std::array<std::string, 3> i;
      for (int p = 0; p < 3; ++p) i[p] = fmt::format("line.{}.i{}", part, grid::kPhaseNames[p]);
      parts.push_back(i);
    }
    if (parts.empty()) continue;
    sys.emplace<grid::EmtBranchPowerMeter>(id, net.buses[br.from].id, parts);
  }
}

// EMT: the fundamental-frequency value (pu) of a controller's input when every term is a line
// flow "line.<id>.p": the power flow's from-end P, which the EMT network starts at and the
// meter's instantaneous power averages to in the periodic steady state.
std::optional<double> emt_line_flow_mean(const control::ControllerSpec& c, const Model& m) {
  double p = 0;
  for (const std::string& t : input_terms(c)) {
    const auto dot1 = t.find('.'), dot2 = t.rfind('.');
    if (t.rfind("line.", 0) != 0 || dot2 == dot1 || t.substr(dot2) != ".p") return std::nullopt;
    const std::string id = t.substr(dot1 + 1, dot2 - dot1 - 1);
    const auto it = std::find_if(m.pf.branches.begin(), m.pf.branches.end(), [&](const auto& b) { return b.id == id; });
    if (it == m.pf.branches.end()) return std::nullopt;
    p += it->p_from_mw / m.net.s_base_mva;
  }
  return p;
}

void add_controllers(const io::CaseSpec& spec, const Model& m, model::Formulation form, engine::System& sys) {
  for (const auto& c : spec.controllers) {
    if (c.input.empty() && c.type != "none") bad(c.where, "input", "required: the measured variable, e.g. gen.G1.omega");
    if (c.type == "none") continue;
    control::ControllerSpec cs = c;
    if (const auto terms = input_terms(c); terms.size() > 1) {
      sys.emplace<control::SignalSum>(c.id, terms);
      cs.input = control::SignalSum::output(c.id);
    }
    // The same transducer in both formulations (control/transducer_params.hpp: auto is a lag
    // in EMT only); the controller reads its output.
    if (c.transducer.type == "lag" || (c.transducer.type == "auto" && form == model::Formulation::Emt)) {
      try {
        auto& tr = sys.emplace<control::Transducer>(c.id, c.transducer.T_s, cs.input);
        // In EMT it starts at the flow's mean, not at the instantaneous power's ripple at t0.
        if (form == model::Formulation::Emt)
          if (const auto p = emt_line_flow_mean(c, m)) tr.start_at(*p);
      } catch (const std::invalid_argument& e) {
        bad(c.where, "transducer", e.what());
      }
      cs.input = control::Transducer::output(c.id);
    }
    std::unique_ptr<engine::Component> comp;
    try {
      comp = control::make_controller(cs, static_cast<std::uint64_t>(spec.simulation.seed));
    } catch (const std::invalid_argument& e) {
      bad(c.where, c.type, e.what());
    }
    if (comp) sys.add(std::move(comp));
  }
}

// Port names come from the case only for controllers: an unresolved one is an input error there.
void finalise_with_locations(const io::CaseSpec& spec, engine::System& sys) {
  try {
    sys.finalise();
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    for (const auto& c : spec.controllers)
      if (what.rfind("ctrl." + c.id + ":", 0) == 0)
        bad(c.where, "input",
            fmt::format("no variable '{}' in this model (e.g. gen.<id>.omega, line.<id>.p)", c.input));
    throw;
  }
}


// The phasor network: one component per bus, branch (faulted lines split at their fault
// point), TCSC, shunt and load.
void add_phasor_network(const io::CaseSpec& spec, Model& m, const Actuators& act,
                        std::map<std::string, FaultPoint>& points, Registry& reg) {
  engine::System& sys = *m.system;
  const double S = m.net.s_base_mva;
  for (size_t b = 0; b < m.net.buses.size(); ++b) sys.emplace<grid::PhasorBus>(m.net.buses[b].id, m.pf.v[b]);
  // Faults along lines: their lines are split at the fault point (grid/faulted_line.hpp).
  std::map<std::string, const FaultPoint*> faulted;  // by line id
  for (const auto& d : spec.disturbances) {
    if (d.type != "line_fault") continue;
    const auto& fp = points.emplace(d.id, fault_point(d, m.net)).first->second;
    if (!faulted.emplace(d.branch, &fp).second)
      bad(d.where, "branch", fmt::format("line '{}' already has a line_fault; one fault point per line", d.branch));
  }
  for (const auto& br : m.net.branches) {
    if (br.kind == grid::Branch::Kind::Tcsc) continue;  // below, from the case's TCSC data
    const std::string &from = m.net.buses[br.from].id, &to = m.net.buses[br.to].id;
    if (auto it = faulted.find(br.id); it != faulted.end()) {
      // The fault node starts at its power-flow voltage: the split circuit has no charging there,
      // so the voltage divides along the series impedance, V = (1 - d) V_from + d V_to.
      const double f = it->second->split.fraction;
      sys.emplace<grid::PhasorBus>(it->second->node, (1.0 - f) * m.pf.v[br.from] + f * m.pf.v[br.to]);
      auto* fl = &sys.emplace<grid::FaultedLine>(m.net, it->second->split, it->second->node);
      reg.breakers[br.id] = [fl](double t, bool closed) { fl->add_switching(t, closed); };
      continue;
    }
    auto* pb = &sys.emplace<grid::PhasorBranch>(br, from, to, S);
    reg.branches[br.id] = pb;
    reg.breakers[br.id] = [pb](double t, bool closed) { pb->add_switching(t, closed); };
  }
  for (const auto& tc : spec.tcscs) {
    const auto& from = m.net.buses[m.net.bus(tc.from)];
    const auto it = act.dkb.find(tc.id);
    try {
      sys.emplace<tcsc::TcscPhasor>(tc, tc.from, tc.to, m.net.f_hz, from.v_base_kv * from.v_base_kv / S, S,
                                    it == act.dkb.end() ? std::string() : it->second);
    } catch (const std::invalid_argument& e) {
      bad(tc.where, "", e.what());
    }
    reg.tcscs.insert(tc.id);
  }
  for (const auto& sh : m.net.shunts) sys.emplace<grid::PhasorShunt>(sh.id, m.net.buses[sh.bus].id, sh.y);
  for (const auto& ld : m.net.loads)
    reg.loads[ld.id] = &sys.emplace<grid::PhasorLoad>(ld.id, m.net.buses[ld.bus].id, ld.s, std::abs(m.pf.v[ld.bus]),
                                                       ld.p_model, ld.q_model, ld.v_threshold_pu, S,
                                                       ld.v_hysteresis_pu);
}

}  // namespace

Model build_model(const io::CaseSpec& spec) {
  Model m;
  if (spec.plant) bad({spec.source_file, 0, 0, "plant"}, "", "a plant case has no network model to build");
  m.formulation = spec.simulation.formulation;
  const model::Formulation form = formulation_of(spec);
  m.net = grid::build_network(spec);
  m.pf = grid::solve_power_flow(m.net);
  m.system = std::make_unique<engine::System>();
  engine::System& sys = *m.system;

  // Devices by (device, formulation): the network and the devices on it in the run's
  // formulation; a device with no implementation in it is refused naming its case entry.
  std::map<std::string, FaultPoint> points;  // line faults, by disturbance id
  Registry reg;
  const Actuators act = controller_actuators(spec);
  if (form == model::Formulation::Emt) {
    // The EMT network starts in its periodic steady state at the power flow of its own
    // positive-sequence equivalent (the chains' long-line correction, the strays): the machines
    // are initialised from that power flow too, so the whole system starts consistent.
    grid::EmtNetworkParams params = spec.simulation.emt;
    params.generators = "external";
    m.pf = grid::solve_power_flow(grid::emt_equivalent_network(spec, m.net, params));
    // The machines and their controls first: a phasor-only block is named before the network.
    GeneratorControls gens = add_generators(spec, m.net, m.pf, sys, act.vs);
    const grid::EmtNetworkInfo info = grid::add_emt_network(spec, m.net, m.pf, sys, params);
    // A machine on a bus the network rotates (winding shifts left out of the case data) turns its
    // Park angle by the same amount; its δ stays the power-flow frame's, as in phasor mode.
    for (const auto& g : spec.generators)
    {
      engine::Component* c = sys.find_component("gen." + g.id);
      const double r = info.bus_rotation_rad[m.net.bus(g.bus)];
      if (auto* sm = dynamic_cast<machines::SyncMachineEmt*>(c)) sm->set_terminal_rotation(r);
      if (auto* cm = dynamic_cast<machines::ClassicalMachineEmt*>(c)) cm->set_terminal_rotation(r);
    }
    // A terminal voltage meter on a stray node measures a voltage of that node's tolerance
    // (emt_bus.cpp: 0.1 / g_stray times the absolute tolerance).
    for (int b = 0; b < static_cast<int>(m.net.buses.size()); ++b)
      if (auto* vm = dynamic_cast<grid::TerminalVoltageMeter<model::EmtTerminal>*>(
              sys.find_component("meas." + m.net.buses[b].id));
          vm && !info.bus_capacitive[b])
        vm->set_abstol_scale(0.1 / params.stray_g_pu);
    // The thyristor-level TCSCs (tcsc/tcsc_emt_branch.hpp), three phases per module between the
    // nodes of its buses, driven by the same tcsc.<id>.dkb actuator as the phasor twin.
    for (const auto& tc : spec.tcscs) {
      const auto it = act.dkb.find(tc.id);
      try {
        tcsc::add_emt_tcsc(sys, tc, m.net.buses[m.net.bus(tc.from)].v_base_kv, m.net.s_base_mva, m.net.f_hz,
                           it == act.dkb.end() ? std::string() : it->second);
      } catch (const std::invalid_argument& e) {
        bad(tc.where, "", e.what());
      }
      reg.tcscs.insert(tc.id);
    }
    add_emt_meters(spec, m.net, sys);
    add_controllers(spec, m, form, sys);
    // The network's disturbances (faults, breakers, load switching) are devices of the EMT
    // network (grid::add_emt_network); the set-point steps are the machines' controls'.
    for (const auto& d : spec.disturbances)
      if (d.type == "vref_step" || d.type == "pref_step") add_disturbance(d, spec, m.net, m.pf.v, points, sys, reg, gens);
    finalise_with_locations(spec, sys);
    sys.initialise(m.y0, m.yp0, /*t0=*/0.0);
    // A module's periodic start carries harmonics the sinusoidal network start lacks: solve the
    // algebraic variables and derivatives once more (tcsc::make_emt_start_consistent).
    if (!spec.tcscs.empty())
      if (const std::string err = tcsc::make_emt_start_consistent(sys, 0.0, m.y0, m.yp0); !err.empty())
        throw engine::InitialisationError("the EMT start with the TCSC modules: " + err);
    return m;
  }
  add_phasor_network(spec, m, act, points, reg);
  GeneratorControls gens = add_generators(spec, m.net, m.pf, sys, act.vs);
  add_meters(spec, sys, reg);
  add_controllers(spec, m, form, sys);
  for (const auto& d : spec.disturbances) add_disturbance(d, spec, m.net, m.pf.v, points, sys, reg, gens);

  finalise_with_locations(spec, sys);
  sys.initialise(m.y0, m.yp0, /*t0=*/0.0);
  return m;
}

}  // namespace tcsim::app
