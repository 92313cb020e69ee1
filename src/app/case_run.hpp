// One simulation of a loaded case, in memory: what `tcsim run` does between reading the case and
// writing its files, as a function that neither prints nor touches the disk, so that `batch` and
// `tune` can run many cases on worker threads and judge their results directly.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "app/model_builder.hpp"
#include "engine/simulator.hpp"
#include "io/case_spec.hpp"
#include "io/timeseries.hpp"

namespace tcsim::app {

struct CaseRun {
  int code = 0;  // an ExitCode (run_case.hpp): 0 ok, 1 bad input, 2 failed, 3 internal
  std::vector<std::string> errors;  // why, one line each (printed by the CLI as "error: <line>")
  engine::RunResult result;         // solver statistics and t_reached (also for a failed run)
  io::TimeSeries series;            // the recorded signals, up to where the run got (names only
                                    // when streamed)
  long rows = 0;                    // rows recorded
  bool streamed = false;            // the rows went to the stream file, not into `series`
  double wall_s = 0;                // integration wall time (Simulator::run: the steps, the
                                    // recording and the CSV streaming)
  double setup_wall_s = 0;          // before it: model build, power flow, initialisation, and
                                    // the case's loading where the caller timed it (run_job)
  bool plant = false;               // a discrete plant bench (paper II-C), not a network
  bool integrated = false;  // the integration ran (its results are worth keeping even if it failed)
};

// Builds, initialises and integrates the case to simulation.t_end, recording spec.record.signals.
// `case_path` only labels messages. `progress` (optional) is called with the simulated time.
// `stream_csv` (optional): a network case's rows are streamed to that file as they are computed
// (io::CsvStream; its directory is created once the model is built, so bad input writes
// nothing) and the file is complete, up to where the run got, when this returns; the one
// exception to "touches no disk".
CaseRun simulate_case(const io::CaseSpec& spec, const std::string& case_path,
                      const std::function<void(double)>& progress = {},
                      const std::string& stream_csv = {});

// The solver options of a case (simulation block, record.dt), as simulate_case uses them.
engine::SolverOptions solver_options(const io::CaseSpec& spec);

// Builds and initialises the model and checks that the initial point is consistent; on failure
// adds why to `errors` and returns the exit code.
int build_checked_model(const io::CaseSpec& spec, const std::string& case_path, Model& model,
                        std::vector<std::string>& errors);

// True for a valid discrete plant bench (paper II-C); adds why not to `errors` for a bad one.
bool is_plant_case(const io::CaseSpec& spec, std::vector<std::string>& errors);

// summary.json of a run: status, wall time, real-time factor, solver statistics.
std::string summary_json(const io::CaseSpec& spec, const CaseRun& run);

// Writes DIR/timeseries.csv (unless the run streamed it), DIR/case.resolved.yaml and
// DIR/summary.json (each atomically).
// Throws std::runtime_error (or a filesystem error) when a file cannot be written.
void write_case_run(const io::CaseSpec& spec, const CaseRun& run, const std::string& dir);

// out/<case name>, or out/<file stem> for a case without a name.
std::string default_out_dir(const io::CaseSpec& spec, const std::string& case_path);

}  // namespace tcsim::app
