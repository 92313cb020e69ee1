// In-memory result table: first column t in seconds, then one column per signal named
// <kind>.<id>.<quantity>_<unit>. Written to CSV atomically (temporary name, then rename).
#pragma once

#include <string>
#include <vector>

namespace tcsim::io {

struct TimeSeries {
  std::vector<std::string> names;  // signal names, without "t"
  std::vector<double> t;
  std::vector<std::vector<double>> rows;  // rows[k][j] = signal j at t[k]

  void add_row(double time, std::vector<double> values) {
    t.push_back(time);
    rows.push_back(std::move(values));
  }
  int column(const std::string& name) const;  // -1 if absent
};

// Writes `path` via `path.tmp` + rename; %.10g keeps round-trip-stable, deterministic text.
void write_csv(const TimeSeries& ts, const std::string& path);
TimeSeries read_csv(const std::string& path);

// Atomic whole-file write used by every result writer (CSV, JSON, YAML).
void write_file_atomic(const std::string& path, const std::string& content);

}  // namespace tcsim::io
