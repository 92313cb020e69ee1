// Recorder: picks the recorded signals from the system's signal list by name or glob pattern
// and collects them into an io::TimeSeries as the simulator reports record instants, or, once
// stream_to() is called, writes each row to a CSV stream instead of holding the run in memory.
#pragma once

#include <string>
#include <vector>

#include "engine/simulator.hpp"
#include "io/csv_stream.hpp"
#include "io/timeseries.hpp"

namespace tcsim::app {

// Signals recorded when the case names none.
const std::vector<std::string>& default_signal_patterns();

// Indices into `names` of the signals the glob patterns (fnmatch) pick, in pattern order, each
// once. A pattern that matches nothing throws std::invalid_argument "<what>: '<pattern>' matches
// no signal (available: <near matches>)" unless `allow_unmatched`.
std::vector<int> select_signals(const std::vector<std::string>& names, const std::vector<std::string>& patterns,
                                const std::string& what, bool allow_unmatched = false);

class Recorder {
 public:
  // Every pattern must match at least one signal; the error names the pattern and lists
  // near matches.
  Recorder(const engine::System& system, const std::vector<std::string>& patterns);
  engine::Observer observer();
  // Rows from now on go to `stream` (not owned) and are not kept; series() keeps the names.
  void stream_to(io::CsvStream* stream) { stream_ = stream; }
  const io::TimeSeries& series() const { return ts_; }
  long rows() const { return rows_; }

 private:
  const engine::System& sys_;
  std::vector<int> pick_;
  std::vector<int> owners_;  // components owning a picked signal
  std::vector<char> picked_;  // per system signal: recorded or not
  std::vector<double> all_, row_;
  io::TimeSeries ts_;
  io::CsvStream* stream_ = nullptr;
  long rows_ = 0;
};

}  // namespace tcsim::app
