// CSV rows streamed to disk as they are computed, for runs too long to hold in memory (EMT
// records every 1e-4 s). Rows go to `path.tmp` through a large buffer; commit() renames it to
// `path`, so a reader never sees a half-written file under the final name; a stream destroyed
// without commit() (the run was abandoned, e.g. bad input found late) removes its temporary.
// The text is that of write_csv (timeseries.hpp): one formatting for both.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace tcsim::io {

class CsvStream {
 public:
  // Opens path.tmp and writes the header "t,<names>"; throws std::runtime_error if it cannot.
  CsvStream(std::string path, const std::vector<std::string>& names);
  ~CsvStream();
  CsvStream(const CsvStream&) = delete;
  CsvStream& operator=(const CsvStream&) = delete;

  void row(double t, const double* values, std::size_t n);
  // Flushes, closes and renames to the final path; throws std::runtime_error on a write error.
  void commit();
  long rows() const { return rows_; }
  const std::string& path() const { return path_; }

  // The text of one row, "t,v1,...,vn\n" (%.10g: round-trip-stable, deterministic), appended.
  static void append_row(std::string& out, double t, const double* values, std::size_t n);
  // One value as %.10g.
  static void append_number(std::string& out, double v);
  static void append_header(std::string& out, const std::vector<std::string>& names);

 private:
  void flush();
  std::string path_, tmp_;
  std::FILE* file_ = nullptr;
  std::string buf_;
  long rows_ = 0;
  bool failed_ = false;
};

}  // namespace tcsim::io
