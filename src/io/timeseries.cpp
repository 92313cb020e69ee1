#include "io/timeseries.hpp"

#include "io/csv_stream.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace tcsim::io {

int TimeSeries::column(const std::string& name) const {
  for (size_t j = 0; j < names.size(); ++j)
    if (names[j] == name) return static_cast<int>(j);
  return -1;
}

void write_file_atomic(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", tmp));
    out << content;
    out.flush();
    if (!out) throw std::runtime_error(fmt::format("{}: write failed", tmp));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(fmt::format("{}: rename failed: {}", path, ec.message()));
}

void write_csv(const TimeSeries& ts, const std::string& path) {
  std::string s;
  s.reserve(32 * (ts.names.size() + 1) * (ts.t.size() + 1));
  CsvStream::append_header(s, ts.names);
  for (size_t k = 0; k < ts.t.size(); ++k) CsvStream::append_row(s, ts.t[k], ts.rows[k].data(), ts.rows[k].size());
  write_file_atomic(path, s);
}

TimeSeries read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open", path));
  TimeSeries ts;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(fmt::format("{}: empty file", path));
  std::stringstream hs(line);
  std::string cell;
  bool first = true;
  while (std::getline(hs, cell, ',')) {
    if (!first) ts.names.push_back(cell);
    first = false;
  }
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream ls(line);
    std::vector<double> row;
    double time = 0;
    first = true;
    while (std::getline(ls, cell, ',')) {
      const double v = std::stod(cell);
      if (first) time = v; else row.push_back(v);
      first = false;
    }
    ts.add_row(time, std::move(row));
  }
  return ts;
}

}  // namespace tcsim::io
