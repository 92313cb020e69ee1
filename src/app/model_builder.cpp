#include "app/model_builder.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>

#include "app/generator_builder.hpp"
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
    const io::LoadSpec* ls = nullptr;
    for (const auto& l : spec.loads)
      if (l.id == d.load) ls = &l;
    const double S = spec.base.s_mva;
    if (d.type == "load_step")
      ld->add_step(d.t_s, d.dp_mw / S, d.dq_mvar / S);
    else
      ld->add_step(d.t_s, -d.fraction * ls->p_mw / S, -d.fraction * ls->q_mvar / S);
  } else if (d.type == "vref_step" || d.type == "pref_step") {
    need(d.generator, "generator");
    if (!gens.add_step(d.generator, d.type == "vref_step", d.t_s, d.delta_pu))
      bad(d.where, "generator", fmt::format("generator '{}' has no {} to step", d.generator,
                                            d.type == "vref_step" ? "exciter or field-voltage set-point"
                                                                  : "governor or mechanical-power set-point"));
  }
}

}  // namespace

Model build_model(const io::CaseSpec& spec) {
  Model m;
  m.formulation = spec.simulation.formulation;
  if (m.formulation != "phasor")
    bad({spec.source_file, 0, 0, "simulation"}, "formulation",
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
                                                       ld.p_model, ld.q_model, ld.v_threshold_pu, S);
  GeneratorControls gens = add_generators(spec, m.net, m.pf, sys);
  for (const auto& d : spec.disturbances) add_disturbance(d, spec, sys, reg, gens);

  sys.finalise();
  sys.initialise(m.y0, m.yp0);
  return m;
}

}  // namespace tcsim::app
