#include "io/csv_stream.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cfloat>
#include <cmath>
#include <cstdlib>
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

namespace {

// printf's %.10g from the shortest round-trip digits (std::to_chars, Ryu), rounded to ten.
// Rounding those digits gives the digits of the exact binary value unless the eleventh digit is
// a final 5: the exact value x and the shortest decimal s lie within half an ulp of each other,
// so a rounding midpoint m (eleven digits, ending in 5) strictly between them would itself read
// back as x, and then s, the closest shortest decimal to x, would have at most eleven digits and
// be m or closer to x than m. That one case (and zero, subnormal and non-finite values) takes the
// precision path. Returns false to ask for it.
bool percent_10g_from_shortest(double v, std::string& out) {
  // Normal numbers only: below DBL_MIN the spacing of doubles is no longer far finer than ten
  // digits (the shortest form of 4.94e-324 is 5e-324).
  if (!std::isfinite(v) || std::fabs(v) < DBL_MIN) return false;
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf - 1, v, std::chars_format::scientific);
  *r.ptr = '\0';  // for atoi below
  const char* p = buf;
  const bool negative = *p == '-';
  if (negative) ++p;
  char dig[24];
  int n = 0;
  for (; p < r.ptr && *p != 'e'; ++p)
    if (*p != '.') dig[n++] = *p;
  int exp10 = std::atoi(p + 1);
  if (n == 11 && dig[10] == '5') return false;
  if (n > 10) {
    const bool up = dig[10] > '5' || (dig[10] == '5' && n > 11);  // no trailing zeros in s
    n = 10;
    if (up) {
      int k = n - 1;
      while (k >= 0 && dig[k] == '9') dig[k--] = '0';
      if (k >= 0) {
        ++dig[k];
      } else {  // 9.999999999x -> 10: one more digit position
        dig[0] = '1';
        ++exp10;
      }
    }
  }
  while (n > 1 && dig[n - 1] == '0') --n;  // %g drops trailing zeros
  if (negative) out += '-';
  if (exp10 >= -4 && exp10 < 10) {
    if (exp10 >= 0) {
      for (int k = 0; k <= exp10; ++k) out += k < n ? dig[k] : '0';
      if (n > exp10 + 1) {
        out += '.';
        out.append(dig + exp10 + 1, dig + n);
      }
    } else {
      out += "0.";
      out.append(static_cast<std::size_t>(-exp10 - 1), '0');
      out.append(dig, dig + n);
    }
  } else {
    out += dig[0];
    if (n > 1) {
      out += '.';
      out.append(dig + 1, dig + n);
    }
    out += exp10 < 0 ? "e-" : "e+";
    const int a = std::abs(exp10);
    if (a < 10) out += '0';
    out += std::to_string(a);
  }
  return true;
}

}  // namespace

// %.10g (printf's, which fmt's "{:.10g}" also gave, so the files are unchanged). std::to_chars
// with precision 10 is exact but costs about 700 instructions a number; the shortest digits cost
// a fraction of that, and are exact for all but about one number in 10^6 (see above). Number
// formatting was 15 % of the NPCC fault run's instructions (303 signals x 1 083 rows) with fmt.
void CsvStream::append_number(std::string& out, double v) {
  if (percent_10g_from_shortest(v, out)) return;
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
