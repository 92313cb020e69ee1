// One integration of a built case through the CLI's solver options (app::solver_options), keeping
// the model (its components' switching instants), the recorded signals and the wall time: the
// common step of the EMT and transducer end-to-end tests.
#pragma once

#include <chrono>

#include "app/case_run.hpp"
#include "app/model_builder.hpp"
#include "app/recorder.hpp"
#include "engine/simulator.hpp"
#include "io/case_spec.hpp"
#include "io/timeseries.hpp"

namespace tcsim::test {

struct CaseTrial {
  io::TimeSeries ts;
  engine::RunResult result;
  double wall_s = 0;
  app::Model model;
};

// Builds the case and integrates it to simulation.t_end, recording spec.record.signals.
inline CaseTrial run_trial(const io::CaseSpec& spec) {
  CaseTrial r;
  r.model = app::build_model(spec);
  app::Recorder rec(*r.model.system, spec.record.signals);
  engine::Simulator sim(*r.model.system, app::solver_options(spec));
  const auto t0 = std::chrono::steady_clock::now();
  r.result = sim.run(0.0, spec.simulation.t_end, r.model.y0, r.model.yp0, rec.observer());
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.ts = rec.series();
  return r;
}

}  // namespace tcsim::test
