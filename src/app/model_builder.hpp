// From a validated CaseSpec to a runnable engine::System: the network in per unit, its power
// flow, and one component per device of the chosen formulation, each initialised from the power
// flow. The only place where case data meets model classes.
#pragma once

#include <memory>
#include <string>

#include "engine/system.hpp"
#include "grid/network.hpp"
#include "grid/power_flow.hpp"
#include "io/case_spec.hpp"

namespace tcsim::app {

struct Model {
  grid::Network net;
  grid::PowerFlowResult pf;
  std::unique_ptr<engine::System> system;
  std::vector<double> y0, yp0;  // initial point
  std::string formulation;
};

// Throws io::InputError (with the offending entry's file:line:col) for case data the models
// reject, grid::PowerFlowError when the operating point cannot be found.
Model build_model(const io::CaseSpec& spec);

}  // namespace tcsim::app
