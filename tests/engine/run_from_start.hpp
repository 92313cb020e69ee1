// Test helper: a finalised system run from its own initial point, its records handed to a
// callback.
#pragma once

#include <functional>
#include <vector>

#include "engine/simulator.hpp"

namespace tcsim::engine {

inline RunResult run_from_start(System& sys, const SolverOptions& o, double t_end,
                                const std::function<void(double t, const double* y)>& record) {
  std::vector<double> y, yp;
  sys.initialise(y, yp);
  Simulator sim(sys, o);
  Observer obs;
  obs.record = [&](double t, const double* yy, const double*) { record(t, yy); };
  return sim.run(0.0, t_end, y, yp, obs);
}

}  // namespace tcsim::engine
