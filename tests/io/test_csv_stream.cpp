// CsvStream: the streamed file is byte for byte the in-memory writer's, appears under its name
// only when committed, and an abandoned stream leaves nothing behind.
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

// Enough rows to cross the stream's 1 MiB flush several times, with values that need all ten
// significant digits and some that do not.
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
  EXPECT_GT(a.size(), 2u << 20);  // crossed the 1 MiB flush twice
  EXPECT_TRUE(a == b);
  const TimeSeries back = read_csv(d + "/stream.csv");
  ASSERT_EQ(back.t.size(), ts.t.size());
  EXPECT_NEAR(back.rows[12345][1], ts.rows[12345][1], 1e-9);  // %.10g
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
