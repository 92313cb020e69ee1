// Simulator: SUNDIALS IDA with the KLU sparse direct solver and the system's exact Jacobian.
// Timed events are hit exactly (IDASetStopTime), state events by IDA's root finder with a
// crossing direction; after any change of equations: IDAReInit + IDACalcIC, then the modes are
// re-checked against the new consistent point (bounded loop), as Dynawo and GridKit do. A root
// event whose components declare it consistent (Component::root_keeps_consistency) restarts
// without IDACalcIC once the residual confirms it (simulator.cpp, "Cheap restarts").
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/system.hpp"

namespace tcsim::engine {

struct SolverOptions {
  double rtol = 1e-6;
  double atol = 1e-8;
  double max_step = 0.0;       // 0 = IDA's choice
  double record_dt = 0.01;     // observer is called on k * record_dt and at event instants
  int max_mode_iterations = 20;  // re-initialisation passes after one event before giving up
  // IDA's limit on internal steps between two outputs (record instants, events); IDA's own
  // default of 500 is far too low for a small max_step or a fine EMT step.
  long max_num_steps = 100000;
  // Highest BDF order IDA may use (1..5). IDA's 5 is kept everywhere: on the EMT network, whose
  // line-charging modes (kHz, 0.06 % damped) do sit in the instability lobes of BDF3 and BDF4,
  // a lower maximum takes more steps, not fewer (docs/design.md, "EMT step size").
  int max_order = 5;
  // Largest factor by which IDA may grow its step from one step to the next (IDASetEtaMax;
  // IDA's default 2, CVODE's 10). Larger lets the step recover faster after each restart.
  double max_step_growth = 2.0;
  // Root events their components declare consistent restart without IDACalcIC (simulator.cpp,
  // "Cheap restarts"); false: every restart solves, to compare against.
  bool cheap_restarts = true;
  // A cheap restart after an event that only holds variables keeps IDA's history instead of
  // restarting at order 1 (simulator.cpp, "Warm restarts"). Off unless asked for: `tcsim run`
  // asks in the phasor formulation only (case_run.cpp says why).
  bool warm_restarts = false;
};

struct RunStats {
  long steps = 0;
  long residual_evals = 0;
  long jacobian_evals = 0;
  long linear_setups = 0;  // KLU factorisations (each after a Jacobian evaluation)
  long nonlinear_iters = 0;
  long error_test_fails = 0;
  long nonlinear_conv_fails = 0;
  long time_events = 0;
  long root_events = 0;
  long reinits = 0;
  long consistency_solves = 0;  // IDACalcIC calls
  long cheap_restarts = 0;       // restarts after a root event without IDACalcIC (claim held)
  long consistency_fallbacks = 0;  // root events claimed consistent whose residual moved
  long warm_restarts = 0;          // cheap restarts that kept IDA's history (no IDAReInit)
  long steps_at_order[6] = {};   // steps taken with BDF order k (IDAGetLastOrder after each)
  long factorised_entries = 0;   // Jacobian entries KLU factorises (those ever nonzero), at the end
  long pattern_entries = 0;      // entries of the system's declared pattern
};

struct RunResult {
  bool ok = true;
  double t_reached = 0;
  std::string message;  // on failure: time, IDA flag and the worst residual equations by name
  RunStats stats;
};

struct Observer {
  // Called at record instants (and twice at event instants: before and after the jump).
  std::function<void(double t, const double* y, const double* yp)> record;
  // Called now and then with the current time, for progress display.
  std::function<void(double t)> progress;
};

class Simulator {
 public:
  Simulator(System& system, SolverOptions options);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  // Integrates from t0 to t_end starting at a consistent (y, yp); y, yp hold the final state.
  // Never throws for solver trouble: the result says what happened and when, and everything
  // recorded until then has already gone to the observer.
  RunResult run(double t0, double t_end, std::vector<double>& y, std::vector<double>& yp,
                const Observer& observer);

  // Makes (y, yp) consistent at t (algebraic variables and derivatives), as after an event.
  // Returns an empty string on success or the reason it failed.
  std::string make_consistent(double t, std::vector<double>& y, std::vector<double>& yp);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tcsim::engine
