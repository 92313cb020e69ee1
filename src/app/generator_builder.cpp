#include "app/generator_builder.hpp"

#include <fmt/format.h>

#include <functional>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "engine/held_value.hpp"
#include "grid/terminal_voltage_meter.hpp"
#include "io/input_error.hpp"
#include "machines/classical_machine.hpp"
#include "machines/classical_machine_emt.hpp"
#include "machines/exciter_esst3a.hpp"
#include "machines/exciter_exst1.hpp"
#include "machines/exciter_dc.hpp"
#include "machines/exciter_sexs.hpp"
#include "machines/exciter_st1a.hpp"
#include "machines/gencls.hpp"
#include "machines/genrou.hpp"
#include "machines/gensal.hpp"
#include "machines/governor_hydro.hpp"
#include "machines/governor_ieeeg1.hpp"
#include "machines/governor_steam.hpp"
#include "machines/governor_tgov1.hpp"
#include "machines/pss_ieeest.hpp"
#include "machines/pss_st2cut.hpp"
#include "machines/sync_machine.hpp"

namespace tcsim::app {

namespace {

[[noreturn]] void bad(const io::GeneratorSpec& g, const std::string& block, const std::string& what) {
  io::SourceLoc at = g.where;
  if (!block.empty()) at.path += "." + block;
  throw io::InputError({at.str() + ": " + what});
}

// Model constructors reject inconsistent data with std::invalid_argument; the user needs the
// location of the block that holds it.
template <class F>
auto checked(const io::GeneratorSpec& g, const char* block, F&& make) {
  try {
    return make();
  } catch (const std::invalid_argument& e) {
    bad(g, block, e.what());
  }
}

// Whether the generator's machine owns gen.<id>.xadifd and gen.<id>.ir/ii (rms contract: GENROU
// and GENSAL do; the 7th-order and classical machines do not). A template so that it compiles
// before and after the machine_genrou / machine_gensal blocks exist in GeneratorSpec.
template <class Spec>
bool machine_owns_field_current(const Spec& g) {
  bool owns = false;
  if constexpr (requires { g.machine_genrou; }) owns = owns || g.machine_genrou.has_value();
  if constexpr (requires { g.machine_gensal; }) owns = owns || g.machine_gensal.has_value();
  return owns;
}

// The machine blocks a generator gives, by YAML name (at most one may be present).
std::vector<const char*> machine_blocks(const io::GeneratorSpec& g) {
  std::vector<const char*> v;
  if (g.machine) v.push_back("machine");
  if (g.machine_classical) v.push_back("machine_classical");
  if (g.machine_genrou) v.push_back("machine_genrou");
  if (g.machine_gensal) v.push_back("machine_gensal");
  if (g.machine_gencls) v.push_back("machine_gencls");
  return v;
}

double machine_v_kv(const io::GeneratorSpec& g) {
  if (g.machine) return g.machine->V_kv;
  if (g.machine_classical) return g.machine_classical->V_kv;
  if (g.machine_genrou) return g.machine_genrou->V_kv;
  if (g.machine_gensal) return g.machine_gensal->V_kv;
  return g.machine_gencls->V_kv;
}

// A block of the case that has no implementation in the run's formulation is refused, naming the
// block and the case field that chose the formulation (the PSS/E RMS models are phasor-only by
// definition: they read bus.<b>.vr/vi).
void need_formulation(const io::CaseSpec& spec, const io::GeneratorSpec& g, const char* block,
                      bool has_emt) {
  if (has_emt || formulation_of(spec) != model::Formulation::Emt) return;
  bad(g, block,
      fmt::format("this model has no EMT implementation (phasor only), but simulation.formulation is "
                  "'emt' (simulation at {}:{}); run the case in phasor or use a model that has one",
                  spec.simulation.where.file, spec.simulation.where.line));
}

// The machine in the run's formulation: the same model bound to the phasor or the abc terminal.
std::unique_ptr<engine::Component> make_sync_machine(const io::GeneratorSpec& g, machines::SyncMachineSetup setup,
                                                     model::Formulation form) {
  if (form == model::Formulation::Emt) {
    setup.formulation = machines::Formulation::Emt;  // the abc terminal needs the stator transients
    return std::make_unique<machines::SyncMachineEmt>(g.id, *g.machine, setup);
  }
  setup.formulation = machines::Formulation::Phasor;
  return std::make_unique<machines::SyncMachine>(g.id, *g.machine, setup);
}

}  // namespace

std::vector<const char*> exciter_blocks(const io::GeneratorSpec& g) {
  std::vector<const char*> v;
  if (g.exciter_st1a) v.push_back("exciter_st1a");
  if (g.exciter_exst1) v.push_back("exciter_exst1");
  if (g.exciter_esst3a) v.push_back("exciter_esst3a");
  if (g.exciter_ieeex1) v.push_back("exciter_ieeex1");
  if (g.exciter_esdc2a) v.push_back("exciter_esdc2a");
  if (g.exciter_exdc2) v.push_back("exciter_exdc2");
  if (g.exciter_sexs) v.push_back("exciter_sexs");
  return v;
}

model::Formulation formulation_of(const io::CaseSpec& spec) {
  return spec.simulation.formulation == "emt" ? model::Formulation::Emt : model::Formulation::Phasor;
}

void add_terminal_voltage_meter(engine::System& sys, const std::string& bus, model::Formulation form) {
  if (sys.find_component("meas." + bus)) return;  // one per bus, shared by the devices on it
  if (form == model::Formulation::Emt)
    sys.emplace<grid::TerminalVoltageMeter<model::EmtTerminal>>(bus);
  else
    sys.emplace<grid::TerminalVoltageMeter<model::PhasorTerminal>>(bus);
}

GeneratorControls add_generators(const io::CaseSpec& spec, const grid::Network& net,
                                 const grid::PowerFlowResult& pf, engine::System& sys,
                                 const std::map<std::string, std::string>& controller_vs) {
  GeneratorControls controls;
  // Exciter supplementary inputs: the damping controllers' outputs, plus each stabiliser's.
  std::map<std::string, std::string> vs_inputs = controller_vs;
  const model::Formulation form = formulation_of(spec);
  for (size_t k = 0; k < spec.generators.size(); ++k) {
    const io::GeneratorSpec& g = spec.generators[k];
    const auto blocks = machine_blocks(g);
    if (blocks.empty())
      bad(g, "machine",
          "a dynamic run needs a machine model (machine, machine_classical, machine_genrou, machine_gensal or "
          "machine_gencls) for every generator");
    if (blocks.size() > 1)
      bad(g, blocks[1], fmt::format("give one machine model, not both {} and {}", blocks[0], blocks[1]));
    const char* machine_block = blocks[0];
    const bool classical = g.machine_classical || g.machine_gencls;
    if (const auto ex = exciter_blocks(g); classical && !ex.empty())
      bad(g, ex[0], fmt::format("{} has a constant EMF behind X'd: it takes no exciter", machine_block));
    else if (ex.size() > 1)
      bad(g, ex[1], fmt::format("give one exciter per generator: {} and {} clash", ex[0], ex[1]));
    if (g.governor_steam && g.governor_hydro)
      bad(g, "governor_hydro", "give one governor: governor_steam or governor_hydro, not both");
    {
      const std::pair<const char*, bool> governors[] = {{"governor_steam", g.governor_steam.has_value()},
                                                        {"governor_hydro", g.governor_hydro.has_value()},
                                                        {"governor_tgov1", g.governor_tgov1.has_value()},
                                                        {"governor_ieeeg1", g.governor_ieeeg1.has_value()}};
      const char* first = nullptr;
      for (const auto& [block, present] : governors) {
        if (!present) continue;
        if (first) bad(g, block, fmt::format("give one governor: {} and {} clash", first, block));
        first = block;
      }
    }
    if (g.stabiliser_ieeest && g.stabiliser_st2cut)
      bad(g, "stabiliser_st2cut", "give one stabiliser: stabiliser_ieeest and stabiliser_st2cut clash");
    const int b = net.bus(g.bus);
    const auto& pg = pf.generators[k];  // same order as the case's generator list
    machines::SyncMachineSetup setup;
    setup.bus = g.bus;
    setup.s_system_mva = net.s_base_mva;
    setup.f_hz = net.f_hz;
    setup.bus_v_kv = net.buses[b].v_base_kv;
    // A machine connects at its own voltage level: a factor of 2 between its rated kV and its
    // bus's nominal kV is a missing step-up transformer or a bus left at the wrong level, and
    // would silently run the machine at that many per unit of its own base.
    const double machine_kv = machine_v_kv(g);
    const double kv_ratio = machine_kv / setup.bus_v_kv;
    if (setup.bus_v_kv > 0 && !(kv_ratio >= 0.5 && kv_ratio <= 2.0))
      bad(g, std::string(machine_block) + ".V_kv",
          fmt::format("the machine is rated {} kV but its bus '{}' is at {} kV (ratio {:.3g}, allowed 0.5 to "
                      "2): give the bus its real level or connect the machine through a transformer",
                      machine_kv, g.bus, setup.bus_v_kv, kv_ratio));
    setup.v_terminal = pf.v[b];
    setup.s_terminal = {pg.p_mw / net.s_base_mva, pg.q_mvar / net.s_base_mva};
    const machines::PsseMachineSetup ps{.bus = setup.bus, .s_system_mva = setup.s_system_mva, .f_hz = setup.f_hz,
                                        .bus_v_kv = setup.bus_v_kv, .v_terminal = setup.v_terminal,
                                        .s_terminal = setup.s_terminal};
    // Each block: its implementation by formulation (need_formulation refuses a phasor-only one in
    // EMT), then its component. Formulation-free blocks (governors, mechanical side) need neither.
    for (const char* phasor_only : machine_blocks(g))
      if (std::string_view(phasor_only) != "machine" && std::string_view(phasor_only) != "machine_classical")
        need_formulation(spec, g, phasor_only, /*has_emt=*/false);
    for (const char* phasor_only : exciter_blocks(g))
      if (std::string_view(phasor_only) != "exciter_st1a") need_formulation(spec, g, phasor_only, /*has_emt=*/false);
    if (g.stabiliser_ieeest) need_formulation(spec, g, "stabiliser_ieeest", /*has_emt=*/false);
    if (g.stabiliser_st2cut) need_formulation(spec, g, "stabiliser_st2cut", /*has_emt=*/false);
    if (g.machine_genrou) {
      sys.add(checked(g, "machine_genrou",
                      [&] { return std::make_unique<machines::Genrou>(g.id, *g.machine_genrou, ps); }));
    } else if (g.machine_gensal) {
      sys.add(checked(g, "machine_gensal",
                      [&] { return std::make_unique<machines::Gensal>(g.id, *g.machine_gensal, ps); }));
    } else if (g.machine_gencls) {
      sys.add(checked(g, "machine_gencls",
                      [&] { return std::make_unique<machines::Gencls>(g.id, *g.machine_gencls, ps); }));
    } else if (g.machine_classical) {
      const machines::ClassicalMachineSetup cs{.bus = setup.bus, .s_system_mva = setup.s_system_mva,
                                               .f_hz = setup.f_hz, .bus_v_kv = setup.bus_v_kv,
                                               .v_terminal = setup.v_terminal, .s_terminal = setup.s_terminal};
      sys.add(checked(g, "machine_classical", [&]() -> std::unique_ptr<engine::Component> {
        if (form == model::Formulation::Emt)
          return std::make_unique<machines::ClassicalMachineEmt>(g.id, *g.machine_classical, cs);
        return std::make_unique<machines::ClassicalMachine>(g.id, *g.machine_classical, cs);
      }));
    } else {
      sys.add(checked(g, "machine", [&] { return make_sync_machine(g, setup, form); }));
    }

    // A PSS/E stabiliser drives the exciter's supplementary input. It is added before the exciter
    // so that it initialises first (both init_rank 2) and the exciter sees its zero output.
    const char* pss_block = g.stabiliser_ieeest ? "stabiliser_ieeest" : g.stabiliser_st2cut ? "stabiliser_st2cut" : nullptr;
    if (pss_block) {
      if (auto it = vs_inputs.find(g.id); it != vs_inputs.end())
        bad(g, pss_block, fmt::format("the damping controller output '{}' already drives this generator's exciter input: "
                                      "a stabiliser and a controller on one exciter are not summed, give one", it->second));
      std::vector<std::pair<const char*, long>> codes, buses;  // (field, value)
      if (g.stabiliser_ieeest) {
        codes = {{"ICS", g.stabiliser_ieeest->ICS}};
        buses = {{"IB", g.stabiliser_ieeest->ICS == 5 ? g.stabiliser_ieeest->IB : 0}};
      } else {
        codes = {{"ICS1", g.stabiliser_st2cut->ICS1}, {"ICS2", g.stabiliser_st2cut->ICS2}};
        buses = {{"IB1", g.stabiliser_st2cut->ICS1 == 5 ? g.stabiliser_st2cut->IB1 : 0},
                 {"IB2", g.stabiliser_st2cut->ICS2 == 5 ? g.stabiliser_st2cut->IB2 : 0}};
      }
      for (const auto& [field, code] : codes)
        if ((code == 3 || code == 4) && (g.machine || g.machine_classical))
          bad(g, fmt::format("{}.{}", pss_block, field),
              fmt::format("input code {} reads the machine's electrical power gen.{}.pe, which the {} machine does "
                          "not provide (GENROU, GENSAL and GENCLS do)", code, g.id, g.machine ? "7th-order" : "classical"));
      for (const auto& [field, ib] : buses) {
        if (ib == 0) continue;
        try {
          net.bus(std::to_string(ib));
        } catch (const std::exception&) {
          bad(g, fmt::format("{}.{}", pss_block, field), fmt::format("remote bus {} is not a bus of the case", ib));
        }
      }
      if (g.stabiliser_ieeest)
        sys.add(checked(g, pss_block, [&] { return std::make_unique<machines::PssIeeest>(g.id, g.bus, *g.stabiliser_ieeest); }));
      else
        sys.add(checked(g, pss_block, [&] { return std::make_unique<machines::PssSt2cut>(g.id, g.bus, *g.stabiliser_st2cut); }));
      vs_inputs[g.id] = machines::PssIeeest::output(g.id);
    }

    const std::string efd = "gen." + g.id + ".efd", pm = "gen." + g.id + ".pm";
    if (classical) {
      // Constant E': no field-voltage port, and no excitation control to step.
      if (pss_block) bad(g, pss_block, "the classical machine has no exciter for a stabiliser to drive");
    } else if (g.exciter_st1a) {
      machines::ST1APorts ports;
      if (auto it = vs_inputs.find(g.id); it != vs_inputs.end()) ports.vs = it->second;
      if (setup.bus_v_kv > 0) ports.vt_scale = setup.bus_v_kv / machine_kv;
      // The PSS/E machines own the field current XadIfd (ST1A's KC and field current limiter).
      if (g.machine_genrou || g.machine_gensal) ports.ifd = "gen." + g.id + ".xadifd";
      add_terminal_voltage_meter(sys, g.bus, form);  // meas.<bus>.vt, which the exciter regulates
      auto* ex = static_cast<machines::ExciterST1A*>(&sys.add(checked(g, "exciter_st1a", [&] {
        return std::make_unique<machines::ExciterST1A>(g.id, g.bus, *g.exciter_st1a, ports);
      })));
      controls.set(g.id, true, [ex](double t, double d) { ex->add_vref_step(t, d); });
    } else if (g.exciter_exst1) {
      // KC acts on XadIfd, which only a machine that owns gen.<id>.xadifd provides.
      machines::ST1APorts ports;
      if (auto it = vs_inputs.find(g.id); it != vs_inputs.end()) ports.vs = it->second;
      if (setup.bus_v_kv > 0) ports.vt_scale = setup.bus_v_kv / machine_kv;
      if (g.exciter_exst1->KC != 0) {
        if (!machine_owns_field_current(g))
          bad(g, "exciter_exst1.KC",
              fmt::format("EXST1 with KC = {} needs the field current XadIfd, which this machine model does not "
                          "provide (GENROU or GENSAL do); set KC to 0 or use one of them",
                          g.exciter_exst1->KC));
        ports.ifd = "gen." + g.id + ".xadifd";
      }
      add_terminal_voltage_meter(sys, g.bus, form);  // EXST1 is ST1A's component: it regulates meas.<bus>.vt
      auto* ex = static_cast<machines::ExciterST1A*>(&sys.add(checked(g, "exciter_exst1", [&] {
        return machines::make_exciter_exst1(g.id, g.bus, *g.exciter_exst1, ports);
      })));
      controls.set(g.id, true, [ex](double t, double d) { ex->add_vref_step(t, d); });
    } else if (g.exciter_esst3a) {
      // KC acts on XadIfd, KI and XL on the terminal current: a machine that owns them.
      const machines::ESST3AParams& e = *g.exciter_esst3a;
      machines::ESST3APorts ports;
      if (auto it = vs_inputs.find(g.id); it != vs_inputs.end()) ports.vs = it->second;
      if (setup.bus_v_kv > 0) ports.vt_scale = setup.bus_v_kv / machine_kv;
      if (e.KC != 0 || e.KI != 0 || e.XL != 0) {
        if (!machine_owns_field_current(g))
          bad(g, "exciter_esst3a",
              fmt::format("ESST3A with KC = {}, KI = {}, XL = {} needs the field current XadIfd and the terminal "
                          "current, which this machine model does not provide (GENROU or GENSAL do); set them "
                          "to 0 or use one of them",
                          e.KC, e.KI, e.XL));
        if (e.KC != 0) ports.ifd = "gen." + g.id + ".xadifd";
        if (e.KI != 0 || e.XL != 0) {
          ports.ir = "gen." + g.id + ".ir";
          ports.ii = "gen." + g.id + ".ii";
        }
      }
      auto* ex = static_cast<machines::ExciterESST3A*>(&sys.add(checked(g, "exciter_esst3a", [&] {
        return std::make_unique<machines::ExciterESST3A>(g.id, g.bus, e, ports);
      })));
      controls.set(g.id, true, [ex](double t, double d) { ex->add_vref_step(t, d); });
    } else if (g.exciter_ieeex1 || g.exciter_esdc2a || g.exciter_exdc2 || g.exciter_sexs) {
      machines::DcExciterPorts ports;  // PSS/E exciters: IEEEX1, ESDC2A, EXDC2, SEXS
      if (auto it = vs_inputs.find(g.id); it != vs_inputs.end()) ports.vs = it->second;
      if (setup.bus_v_kv > 0) ports.vt_scale = setup.bus_v_kv / machine_kv;
      const char* block = g.exciter_ieeex1   ? "exciter_ieeex1"
                          : g.exciter_esdc2a ? "exciter_esdc2a"
                          : g.exciter_exdc2  ? "exciter_exdc2"
                                             : "exciter_sexs";
      std::function<void(double, double)> step;
      if (g.exciter_sexs) {
        auto* ex = static_cast<machines::ExciterSEXS*>(&sys.add(checked(g, block, [&] {
          return std::make_unique<machines::ExciterSEXS>(g.id, g.bus, *g.exciter_sexs, ports);
        })));
        step = [ex](double t, double d) { ex->add_vref_step(t, d); };
      } else {
        auto* ex = static_cast<machines::ExciterDC*>(&sys.add(checked(g, block, [&] {
          if (g.exciter_ieeex1) return std::make_unique<machines::ExciterDC>(g.id, g.bus, *g.exciter_ieeex1, ports);
          if (g.exciter_esdc2a) return std::make_unique<machines::ExciterDC>(g.id, g.bus, *g.exciter_esdc2a, ports);
          return std::make_unique<machines::ExciterDC>(g.id, g.bus, *g.exciter_exdc2, ports);
        })));
        step = [ex](double t, double d) { ex->add_vref_step(t, d); };
      }
      controls.set(g.id, true, std::move(step));
    } else {
      if (pss_block) bad(g, pss_block, "a stabiliser drives an exciter's supplementary input: give the generator an exciter");
      auto& held = sys.emplace<engine::HeldValue>("exciter", g.id, efd);
      controls.set(g.id, true, [&held](double t, double d) { held.add_step(t, d); });
    }
    if (g.governor_steam) {
      auto* gov = static_cast<machines::GovernorSteam*>(&sys.add(checked(g, "governor_steam", [&] {
        return std::make_unique<machines::GovernorSteam>(g.id, *g.governor_steam);
      })));
      controls.set(g.id, false, [gov](double t, double d) { gov->add_pref_step(t, d); });
    } else if (g.governor_hydro) {
      auto* gov = static_cast<machines::GovernorHydro*>(&sys.add(checked(g, "governor_hydro", [&] {
        return std::make_unique<machines::GovernorHydro>(g.id, *g.governor_hydro);
      })));
      controls.set(g.id, false, [gov](double t, double d) { gov->add_pref_step(t, d); });
    } else if (g.governor_tgov1) {
      auto* gov = static_cast<machines::GovernorTgov1*>(&sys.add(checked(g, "governor_tgov1", [&] {
        return std::make_unique<machines::GovernorTgov1>(g.id, *g.governor_tgov1);
      })));
      controls.set(g.id, false, [gov](double t, double d) { gov->add_pref_step(t, d); });
    } else if (g.governor_ieeeg1) {
      // IEEEG1 is the steam governor's equations with the PSS/E data mapped (governor_ieeeg1.hpp).
      auto* gov = static_cast<machines::GovernorSteam*>(&sys.add(checked(g, "governor_ieeeg1", [&] {
        return std::make_unique<machines::GovernorSteam>(g.id, machines::ieeeg1_as_steam(*g.governor_ieeeg1));
      })));
      controls.set(g.id, false, [gov](double t, double d) { gov->add_pref_step(t, d); });
    } else {
      auto& held = sys.emplace<engine::HeldValue>("governor", g.id, pm);
      controls.set(g.id, false, [&held](double t, double d) { held.add_step(t, d); });
    }
  }
  return controls;
}

}  // namespace tcsim::app
