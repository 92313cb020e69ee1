// CsvStream: the streamed file (its numbers formatted on the writer thread, chunk by chunk) is
// byte for byte the in-memory writer's, appears under its name only when committed, reports a
// failed write, and an abandoned stream leaves nothing behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "io/csv_stream.hpp"
#include "io/timeseries.hpp"

using namespace tcsim::io;
namespace fs = std::filesystem;

namespace {

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("tcsim_csv_stream_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

// Enough rows to cross many of the stream's chunks (and megabytes of text), with values that need
// all ten significant digits and some that do not.
TimeSeries sample_series() {
  TimeSeries ts;
  ts.names = {"gen.G1.delta_deg", "bus.7.va_pu", "tcsc.T1.vca_kv"};
  for (int k = 0; k < 60000; ++k) {
    const double t = k * 1e-4;
    ts.add_row(t, {1.0 / (k + 3), std::cos(377 * t), k % 7 == 0 ? 0.0 : -123.456 * k});
  }
  return ts;
}

}  // namespace

TEST(CsvStream, StreamedFileEqualsTheInMemoryWriter) {
  const std::string d = scratch("equal");
  const TimeSeries ts = sample_series();
  write_csv(ts, d + "/memory.csv");
  CsvStream s(d + "/stream.csv", ts.names);
  for (size_t k = 0; k < ts.t.size(); ++k) s.row(ts.t[k], ts.rows[k].data(), ts.rows[k].size());
  EXPECT_FALSE(fs::exists(d + "/stream.csv"));  // only the temporary until committed
  s.commit();
  EXPECT_EQ(s.rows(), 60000);
  EXPECT_FALSE(fs::exists(d + "/stream.csv.tmp"));
  const std::string a = slurp(d + "/memory.csv"), b = slurp(d + "/stream.csv");
  EXPECT_GT(a.size(), 2u << 20);
  EXPECT_GT(ts.t.size() * 4, 10 * CsvStream::kChunkValues);  // ten chunks and more
  EXPECT_TRUE(a == b);
  const TimeSeries back = read_csv(d + "/stream.csv");
  ASSERT_EQ(back.t.size(), ts.t.size());
  EXPECT_NEAR(back.rows[12345][1], ts.rows[12345][1], 1e-9);  // %.10g
}

// Rows as wide as the NPCC recording (303 signals) and wider than a whole chunk, many chunks
// handed to the writer thread and a last one partly filled; and a stream of no rows.
TEST(CsvStream, ChunkedRowsOfAnyWidthAreTheInMemoryText) {
  const std::string d = scratch("widths");
  for (const std::size_t width : {std::size_t{1}, std::size_t{303}, CsvStream::kChunkValues - 1,
                                  CsvStream::kChunkValues, CsvStream::kChunkValues + 5}) {
    for (const int rows : {0, 1, 7, 2500}) {
      if (width > 1000 && rows > 7) continue;
      TimeSeries ts;
      for (std::size_t j = 0; j < width; ++j) ts.names.push_back("s" + std::to_string(j));
      for (int k = 0; k < rows; ++k) {
        std::vector<double> v(width);
        for (std::size_t j = 0; j < width; ++j) v[j] = std::sin(0.001 * k * (j + 1)) * std::pow(10.0, j % 9 - 4);
        ts.add_row(0.01 * k, v);
      }
      write_csv(ts, d + "/memory.csv");
      CsvStream s(d + "/stream.csv", ts.names);
      for (int k = 0; k < rows; ++k) s.row(ts.t[k], ts.rows[k].data(), width);
      s.commit();
      EXPECT_TRUE(slurp(d + "/memory.csv") == slurp(d + "/stream.csv")) << width << " x " << rows;
    }
  }
}

// A write that fails on the writer thread (the device is full) is commit()'s error, and neither
// the temporary nor the final file is left.
TEST(CsvStream, AFailedWriteIsReportedByCommit) {
  const std::string d = scratch("full");
  fs::create_symlink("/dev/full", d + "/timeseries.csv.tmp");
  CsvStream s(d + "/timeseries.csv", {"a", "b"});
  const double v[2] = {1.5, -2.25};
  for (int k = 0; k < 100000; ++k) s.row(k * 1e-3, v, 2);  // several chunks, each write fails
  try {
    s.commit();
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(d + "/timeseries.csv.tmp: write failed"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_empty(d));
}

TEST(CsvStream, ARowOfTheWrongWidthIsRefused) {
  const std::string d = scratch("width");
  CsvStream s(d + "/timeseries.csv", {"a", "b"});
  const double v[3] = {1, 2, 3};
  EXPECT_THROW(s.row(0, v, 3), std::invalid_argument);
  s.row(0, v, 2);
  s.commit();
  EXPECT_EQ(slurp(d + "/timeseries.csv"), "t,a,b\n0,1,2\n");
  EXPECT_THROW(s.row(0, v, 2), std::invalid_argument);  // after commit
}

// Abandoned with chunks still queued for the writer: nothing is left, and it does not hang.
TEST(CsvStream, AnAbandonedLongStreamLeavesNoFile) {
  const std::string d = scratch("abandoned_long");
  {
    CsvStream s(d + "/timeseries.csv", {"x", "y", "z"});
    const double v[3] = {0.123456789, -98765.4321, 1e-7};
    for (int k = 0; k < 200000; ++k) s.row(k * 1e-4, v, 3);
  }
  EXPECT_TRUE(fs::is_empty(d));
}

TEST(CsvStream, AnAbandonedStreamLeavesNoFile) {
  const std::string d = scratch("abandoned");
  {
    CsvStream s(d + "/timeseries.csv", {"x"});
    const double v = 1;
    s.row(0, &v, 1);
  }
  EXPECT_TRUE(fs::is_empty(d));
}

TEST(CsvStream, AnUnwritablePathIsAClearError) {
  try {
    CsvStream s("/nonexistent_dir_tcsim/timeseries.csv", {"x"});
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir_tcsim/timeseries.csv.tmp: cannot open for writing"),
              std::string::npos);
  }
}

// The row text is printf's %.10g (it was fmt's "{:.10g}" before std::to_chars wrote it, and the
// files must not change): compared on values that need all ten digits, round in the tenth,
// switch between fixed and exponent form, and on zeros, denormals and non-finite values.
TEST(CsvStream, NumbersAreWrittenAsPrintfPercentTenG) {
  std::vector<double> v = {0.0,     -0.0,    1.0,    -1.0,   0.1,     1e-5,   1e-4,    123456789.0,
                           1234567890.0, 12345678901.0, 9.9999999995, 9.99999999949, 0.5e-300,
                           4.9e-324, 1.7976931348623157e308, -2.5e-7, 100.0, 1e10, 1e16,
                           INFINITY, -INFINITY, NAN,
                           // exact ties in the eleventh digit (printf rounds them half to even)
                           1234567890.5, 1234567891.5, -9999999999.5, 123456789.25, 123456789.75,
                           0.1234567890625, 9.5367431640625e-7, 1e-10, 9.99999999999e-11,
                           9999999999.4, 9999999999.6};
  for (int k = 0; k < 2000; ++k)
    v.push_back(std::ldexp(static_cast<double>(2 * k + 1), -(k % 40)) + 1e9 * (k % 3));
  for (int k = 1; k < 20000; ++k) {
    v.push_back(std::sin(0.37 * k) * std::pow(10.0, k % 41 - 20));
    v.push_back(1.0 / k);
  }
  // Random bit patterns (every exponent), and values rounding at the tenth digit.
  std::uint64_t state = 88172645463325252ull;
  for (int k = 0; k < 100000; ++k) {
    state ^= state << 13, state ^= state >> 7, state ^= state << 17;
    double x;
    std::memcpy(&x, &state, sizeof x);
    v.push_back(x);
    v.push_back(static_cast<double>(state % 100000000000ull) * 1e-11);
    v.push_back(std::ldexp(static_cast<double>(state >> 11), -(k % 120)));
  }
  for (double x : v) {
    std::string got;
    CsvStream::append_number(got, x);
    char want[64];
    std::snprintf(want, sizeof want, "%.10g", x);
    EXPECT_EQ(got, std::string(want)) << "value " << x;
  }
  // A row, written in place, is the same numbers joined.
  std::string row, want = "";
  CsvStream::append_row(row, v[0], v.data() + 1, v.size() - 1);
  for (double x : v) {
    char one[64];
    std::snprintf(one, sizeof one, "%.10g", x);
    want += (want.empty() ? "" : ",") + std::string(one);
  }
  EXPECT_TRUE(row == want + "\n");
}
