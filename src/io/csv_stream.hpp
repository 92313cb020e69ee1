// CSV rows streamed to disk as they are computed, for runs too long to hold in memory (EMT
// records every 1e-4 s). Rows go to `path.tmp`; commit() renames it to `path`, so a reader never
// sees a half-written file under the final name; a stream destroyed without commit() (the run was
// abandoned, e.g. bad input found late) removes its temporary. The text is that of write_csv
// (timeseries.hpp): one formatting for both.
//
// The numbers are formatted off the caller's thread: row() copies the raw values into a chunk,
// and a full chunk goes to a writer thread that formats and writes it while the integration goes
// on (the text is most of the recording's cost). At most kMaxQueued full chunks wait for it, so
// memory stays bounded however long the run: a caller that outruns the writer waits for it.
#pragma once

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace tcsim::io {

class CsvStream {
 public:
  // Opens path.tmp, writes the header "t,<names>" and starts the writer; throws
  // std::runtime_error if it cannot.
  CsvStream(std::string path, const std::vector<std::string>& names);
  ~CsvStream();
  CsvStream(const CsvStream&) = delete;
  CsvStream& operator=(const CsvStream&) = delete;

  // One row: `n` values, as many as the header names (else std::invalid_argument).
  void row(double t, const double* values, std::size_t n);
  // Waits for the writer to write every row, closes and renames to the final path; throws
  // std::runtime_error on a write error (the temporary removed).
  void commit();
  long rows() const { return rows_; }
  const std::string& path() const { return path_; }

  // The text of one row, "t,v1,...,vn\n" (%.10g: round-trip-stable, deterministic), appended.
  static void append_row(std::string& out, double t, const double* values, std::size_t n);
  // One value as %.10g.
  static void append_number(std::string& out, double v);
  static void append_header(std::string& out, const std::vector<std::string>& names);

  static constexpr std::size_t kChunkValues = 1u << 14;  // raw values a chunk holds (128 KiB)
  static constexpr std::size_t kMaxQueued = 2;           // full chunks waiting for the writer

 private:
  struct Writer;
  void hand_over();            // the filled chunk to the writer; a spare one to fill
  void stop_writer(bool drop);  // no more chunks; `drop`: what is queued need not be written
  void write_chunks();          // the writer thread's loop
  std::string path_, tmp_;
  std::FILE* file_ = nullptr;
  std::size_t width_;          // values a row holds, t included
  std::vector<double> chunk_;  // rows being filled: t, v1..vn, t, ...
  std::unique_ptr<Writer> writer_;
  bool failed_ = false;  // a write failed (set by the writer, read after joining it)
  long rows_ = 0;
};

}  // namespace tcsim::io
