#include "app/model_builder.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <set>

#include "app/generator_builder.hpp"
#include "control/registry.hpp"
#include "grid/branch_meter.hpp"
#include "grid/bus_fault.hpp"
#include "grid/phasor_branch.hpp"
#include "grid/phasor_bus.hpp"
#include "grid/phasor_load.hpp"
#include "grid/phasor_shunt.hpp"
#include "io/input_error.hpp"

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
  std::map<std::string, grid::PhasorLoad*> loads;
};

void add_disturbance(const io::DisturbanceSpec& d, const io::CaseSpec& spec, engine::System& sys,
                     Registry& reg, GeneratorControls& gens) {
  auto need = [&](const std::string& value, const char* key) {
    if (value.empty()) bad(d.where, key, fmt::format("required for a {} disturbance", d.type));
  };
  if (d.type == "bus_fault") {
    need(d.bus, "bus");
    if (d.duration_s.has_value() == d.duration_cycles.has_value())
      bad(d.where, "duration_s", "give exactly one of duration_s and duration_cycles");
    const double dur = d.duration_s ? *d.duration_s : *d.duration_cycles / spec.base.f_hz;
    if (!(dur > 0)) bad(d.where, d.duration_s ? "duration_s" : "duration_cycles", "must be > 0");
    // A bolted fault still needs a finite admittance for the algebraic network equations.
    std::complex<double> z(d.r_pu, d.x_pu);
    if (std::abs(z) < 1e-6) z = {1e-6, 0.0};
    sys.emplace<grid::BusFault>(d.id, d.bus, z, d.t_s, d.t_s + dur);
  } else if (d.type == "branch_trip" || d.type == "branch_close") {
    need(d.branch, "branch");
    auto* br = reg.branches.at(d.branch);
    const bool trip = d.type == "branch_trip";
    br->add_switching(d.t_s, !trip);
    if (d.reclose_after_s) {
      if (!trip) bad(d.where, "reclose_after_s", "only applies to branch_trip");
      if (!(*d.reclose_after_s > 0)) bad(d.where, "reclose_after_s", "must be > 0");
      br->add_switching(d.t_s + *d.reclose_after_s, true);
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

// Where each controller's output goes: today the supplementary input of a generator's exciter
// (a PSS); the TCSC boost reference joins when the TCSC lands.
std::map<std::string, std::string> controller_actuators(const io::CaseSpec& spec) {
  std::map<std::string, std::string> vs;
  for (const auto& c : spec.controllers) {
    if (c.type == "none") continue;
    const std::string& a = c.actuator;
    const io::GeneratorSpec* gen = nullptr;
    if (a.rfind("gen.", 0) == 0 && a.size() > 7 && a.substr(a.size() - 3) == ".vs")
      for (const auto& g : spec.generators)
        if (g.id == a.substr(4, a.size() - 7)) gen = &g;
    if (!gen) bad(c.where, "actuator", fmt::format("'{}' is not an actuator; use gen.<generator id>.vs", a));
    if (!gen->exciter_st1a)
      bad(c.where, "actuator", fmt::format("generator '{}' has no exciter whose supplementary input could take it", gen->id));
    if (!vs.emplace(gen->id, control::controller_output(c)).second)
      bad(c.where, "actuator", fmt::format("another controller already drives '{}'", a));
  }
  return vs;
}

// A controller measuring a branch flow (input "line.<id>.p" or "xfmr.<id>.p") gets a meter.
void add_meters(const io::CaseSpec& spec, engine::System& sys, const Registry& reg) {
  std::set<std::string> metered;
  for (const auto& c : spec.controllers) {
    const std::string& in = c.input;
    const auto dot1 = in.find('.'), dot2 = in.rfind('.');
    if (dot1 == std::string::npos || dot2 == dot1 || in.substr(dot2) != ".p") continue;
    const auto it = reg.branches.find(in.substr(dot1 + 1, dot2 - dot1 - 1));
    if (it == reg.branches.end() || it->second->kind() != in.substr(0, dot1)) continue;
    if (metered.insert(it->first).second) sys.emplace<grid::BranchPowerMeter>(*it->second);
  }
}

void add_controllers(const io::CaseSpec& spec, engine::System& sys) {
  for (const auto& c : spec.controllers) {
    if (c.input.empty() && c.type != "none") bad(c.where, "input", "required: the measured variable, e.g. gen.G1.omega");
    std::unique_ptr<engine::Component> comp;
    try {
      comp = control::make_controller(c, static_cast<std::uint64_t>(spec.simulation.seed));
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

}  // namespace

Model build_model(const io::CaseSpec& spec) {
  Model m;
  if (spec.plant) bad({spec.source_file, 0, 0, "plant"}, "", "a plant case has no network model to build");
  m.formulation = spec.simulation.formulation;
  if (m.formulation != "phasor")
    bad(spec.simulation.where, "formulation",
        "the EMT formulation is not available yet; use 'phasor'");
  m.net = grid::build_network(spec);
  m.pf = grid::solve_power_flow(m.net);
  m.system = std::make_unique<engine::System>();
  engine::System& sys = *m.system;
  const double S = m.net.s_base_mva;

  for (size_t b = 0; b < m.net.buses.size(); ++b) sys.emplace<grid::PhasorBus>(m.net.buses[b].id, m.pf.v[b]);
  Registry reg;
  for (const auto& br : m.net.branches)
    reg.branches[br.id] = &sys.emplace<grid::PhasorBranch>(br, m.net.buses[br.from].id, m.net.buses[br.to].id, S);
  for (const auto& sh : m.net.shunts) sys.emplace<grid::PhasorShunt>(sh.id, m.net.buses[sh.bus].id, sh.y);
  for (const auto& ld : m.net.loads)
    reg.loads[ld.id] = &sys.emplace<grid::PhasorLoad>(ld.id, m.net.buses[ld.bus].id, ld.s, std::abs(m.pf.v[ld.bus]),
                                                       ld.p_model, ld.q_model, ld.v_threshold_pu, S,
                                                       ld.v_hysteresis_pu);
  GeneratorControls gens = add_generators(spec, m.net, m.pf, sys, controller_actuators(spec));
  add_meters(spec, sys, reg);
  add_controllers(spec, sys);
  for (const auto& d : spec.disturbances) add_disturbance(d, spec, sys, reg, gens);

  finalise_with_locations(spec, sys);
  sys.initialise(m.y0, m.yp0);
  return m;
}

}  // namespace tcsim::app
