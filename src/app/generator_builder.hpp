// Generators: machine, exciter and governor components for each generator of the case, each
// initialised from the power flow; missing controls become held set-points.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "engine/system.hpp"
#include "grid/network.hpp"
#include "grid/power_flow.hpp"
#include "io/case_spec.hpp"
#include "model/terminal.hpp"

namespace tcsim::app {

// Where Vref/Pref steps of each generator go.
class GeneratorControls {
 public:
  using StepFn = std::function<void(double t, double delta_pu)>;
  void set(const std::string& gen, bool vref, StepFn fn) { (vref ? vref_ : pref_)[gen] = std::move(fn); }
  // False if the generator has nothing to step.
  bool add_step(const std::string& gen, bool vref, double t, double delta_pu) {
    auto& m = vref ? vref_ : pref_;
    auto it = m.find(gen);
    if (it == m.end()) return false;
    it->second(t, delta_pu);
    return true;
  }

 private:
  std::map<std::string, StepFn> vref_, pref_;
};

// The case's simulation.formulation.
model::Formulation formulation_of(const io::CaseSpec& spec);

// The exciter blocks a generator gives, by YAML name (the classical machines take none). Every
// exciter has the supplementary input gen.<id>.vs a damping controller drives.
std::vector<const char*> exciter_blocks(const io::GeneratorSpec& g);

// The terminal voltage magnitude meas.<bus>.vt in `form`, added once per bus (devices that
// regulate a voltage read it instead of the bus variables).
void add_terminal_voltage_meter(engine::System& sys, const std::string& bus, model::Formulation form);

// Adding a generator block (an exciter, governor, stabiliser or machine model): a few lines in
// add_generators, in this order: the mutual-exclusion check with the blocks of the same role;
// need_formulation(spec, g, "<case key>", <has an EMT implementation>) (false for a PSS/E RMS
// model, which reads bus.<b>.vr/vi); then `else if (g.<key>) { ... sys.add(checked(g, "<key>",
// ...)); controls.set(...); }` in the chain of its role. A voltage regulator reads meas.<bus>.vt
// (add_terminal_voltage_meter), not the bus variables, if it is to run in both formulations.
// Machines are made in the run's formulation (SyncMachine / SyncMachineEmt).
//
// `vs_inputs` maps a generator id to the variable its exciter adds as supplementary input (a
// damping controller's output).
GeneratorControls add_generators(const io::CaseSpec& spec, const grid::Network& net,
                                 const grid::PowerFlowResult& pf, engine::System& sys,
                                 const std::map<std::string, std::string>& vs_inputs);

}  // namespace tcsim::app
