#include "io/csv_stream.hpp"

#include <fmt/format.h>

#include <charconv>
#include <filesystem>
#include <stdexcept>

namespace tcsim::io {

namespace {
constexpr std::size_t kFlushBytes = 1u << 20;
}

void CsvStream::append_header(std::string& out, const std::vector<std::string>& names) {
  out += "t";
  for (const auto& n : names) {
    out += ',';
    out += n;
  }
  out += '\n';
}

// %.10g through std::to_chars (general format, precision 10: printf's %.10g by the standard, the
// same text fmt's "{:.10g}" gave): a fifth of the instructions of fmt's precision path, which was
// 15 % of the NPCC fault run's instructions (303 signals x 1 083 rows).
void CsvStream::append_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 10);
  out.append(buf, r.ptr);
}

void CsvStream::append_row(std::string& out, double t, const double* values, std::size_t n) {
  append_number(out, t);
  for (std::size_t j = 0; j < n; ++j) {
    out += ',';
    append_number(out, values[j]);
  }
  out += '\n';
}

CsvStream::CsvStream(std::string path, const std::vector<std::string>& names)
    : path_(std::move(path)), tmp_(path_ + ".tmp") {
  file_ = std::fopen(tmp_.c_str(), "wb");
  if (!file_) throw std::runtime_error(fmt::format("{}: cannot open for writing", tmp_));
  buf_.reserve(kFlushBytes + 4096);
  append_header(buf_, names);
}

CsvStream::~CsvStream() {
  if (!file_) return;
  std::fclose(file_);
  std::error_code ec;
  std::filesystem::remove(tmp_, ec);  // abandoned: no half-written result left behind
}

void CsvStream::flush() {
  if (buf_.empty()) return;
  if (std::fwrite(buf_.data(), 1, buf_.size(), file_) != buf_.size()) failed_ = true;
  buf_.clear();
}

void CsvStream::row(double t, const double* values, std::size_t n) {
  append_row(buf_, t, values, n);
  ++rows_;
  if (buf_.size() >= kFlushBytes) flush();
}

void CsvStream::commit() {
  if (!file_) throw std::runtime_error(fmt::format("{}: already committed", path_));
  flush();
  const bool ok = !failed_ && std::fflush(file_) == 0;
  std::fclose(file_);
  file_ = nullptr;
  std::error_code ec;
  if (!ok) {
    std::filesystem::remove(tmp_, ec);
    throw std::runtime_error(fmt::format("{}: write failed", tmp_));
  }
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) throw std::runtime_error(fmt::format("{}: rename failed: {}", path_, ec.message()));
}

}  // namespace tcsim::io
