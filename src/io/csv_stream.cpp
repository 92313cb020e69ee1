#include "io/csv_stream.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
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

__extension__ typedef unsigned __int128 u128;  // GCC's and Clang's; -Wpedantic knows no 128 bits

// %.10g of a value in [1e-10, 1e10) with integer arithmetic: the value is m 2^e exactly (m < 2^53),
// so its ten significant digits are q = m 10^p / 2^-e (p = 9 - decimal exponent, at most 19:
// m 10^p < 2^117) rounded half to even on the exact remainder, as printf rounds. Returns the end
// of the text, or nullptr outside that range (zero, denormals, non-finite, |v| >= 1e10).
// std::to_chars' precision path cost ~700 instructions a number, 11 % of the NPCC fault run.
char* percent_10g(double v, char* out) {
  const double a = std::fabs(v);
  if (!(a >= 1e-10 && a < 1e10)) return nullptr;
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  const std::uint64_t m = (bits & ((std::uint64_t(1) << 52) - 1)) | (std::uint64_t(1) << 52);
  const int shift = 1075 - biased;  // v = m 2^-shift, 19 <= shift <= 87 in this range
  static constexpr std::uint64_t kPow10[20] = {1ull,
                                               10ull,
                                               100ull,
                                               1000ull,
                                               10000ull,
                                               100000ull,
                                               1000000ull,
                                               10000000ull,
                                               100000000ull,
                                               1000000000ull,
                                               10000000000ull,
                                               100000000000ull,
                                               1000000000000ull,
                                               10000000000000ull,
                                               100000000000000ull,
                                               1000000000000000ull,
                                               10000000000000000ull,
                                               100000000000000000ull,
                                               1000000000000000000ull,
                                               10000000000000000000ull};
  constexpr std::uint64_t kLow = 1000000000ull, kHigh = 10000000000ull;
  // Decimal exponent from the binary one (floor(e2 log10 2)), corrected by at most one.
  // 10^j for j = -10..10 as doubles (exact for j >= 0): the estimate is then rarely off.
  static constexpr double kPow10d[21] = {1e-10, 1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4,
                                         1e-3,  1e-2, 1e-1, 1e0,  1e1,  1e2,  1e3,
                                         1e4,   1e5,  1e6,  1e7,  1e8,  1e9,  1e10};
  int k = ((biased - 1023) * 78913) >> 18;
  if (k < 10 && a >= kPow10d[k + 11]) ++k;
  std::uint64_t q = 0;
  for (int tries = 0;; ++tries) {
    const int p = 9 - k;
    if (p < 0 || p > 19 || tries > 3) return nullptr;
    const u128 n = static_cast<u128>(m) * kPow10[p];
    const u128 whole = n >> shift;
    if (whole >= kHigh) {
      ++k;
      continue;
    }
    if (whole < kLow) {
      --k;
      continue;
    }
    q = static_cast<std::uint64_t>(whole);
    const u128 rem = n - (whole << shift), half = static_cast<u128>(1) << (shift - 1);
    if (rem > half || (rem == half && (q & 1))) ++q;
    if (q == kHigh) {  // rounded up to the next power of ten
      if (k == 9) return nullptr;  // 1e+10: exponent form
      q = kLow, ++k;
    }
    break;
  }
  static constexpr char kPairs[] =
      "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
      "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
      "8081828384858687888990919293949596979899";
  char digits[10];
  auto five = [&](std::uint32_t x, char* d) {  // x < 100000, in 32-bit arithmetic
    const std::uint32_t hi = x / 1000, rest = x % 1000, mid = rest / 10;
    d[0] = kPairs[2 * hi], d[1] = kPairs[2 * hi + 1];
    d[2] = kPairs[2 * mid], d[3] = kPairs[2 * mid + 1];
    d[4] = static_cast<char>('0' + rest % 10);
  };
  five(static_cast<std::uint32_t>(q / 100000), digits);
  five(static_cast<std::uint32_t>(q % 100000), digits + 5);
  int last = 9;  // %g drops the fraction's trailing zeros
  while (last > 0 && digits[last] == '0') --last;
  char* o = out;
  if (v < 0) *o++ = '-';
  if (k >= 0) {  // fixed, k + 1 digits before the point (k <= 9)
    for (int i = 0; i <= k; ++i) *o++ = digits[i];
    if (last > k) {
      *o++ = '.';
      for (int i = k + 1; i <= last; ++i) *o++ = digits[i];
    }
  } else if (k >= -4) {  // fixed, 0.000ddd
    *o++ = '0';
    *o++ = '.';
    for (int i = -1; i > k; --i) *o++ = '0';
    for (int i = 0; i <= last; ++i) *o++ = digits[i];
  } else {  // d.ddde-XX, -10 <= k <= -5
    *o++ = digits[0];
    if (last > 0) {
      *o++ = '.';
      for (int i = 1; i <= last; ++i) *o++ = digits[i];
    }
    *o++ = 'e';
    *o++ = '-';
    *o++ = static_cast<char>('0' + (-k) / 10);
    *o++ = static_cast<char>('0' + (-k) % 10);
  }
  return o;
}

// printf's %.10g: the integer path above where it applies, std::to_chars (general format,
// precision 10: printf's %.10g by the standard, the text fmt's "{:.10g}" gave) elsewhere. At
// most 17 characters ("-1.234567891e-308"); `o` has room for 32.
char* put_number(char* o, double v) {
  if (char* end = percent_10g(v, o)) return end;
  return std::to_chars(o, o + 32, v, std::chars_format::general, 10).ptr;
}

}  // namespace

void CsvStream::append_number(std::string& out, double v) {
  char buf[32];
  out.append(buf, static_cast<std::size_t>(put_number(buf, v) - buf));
}

// Written in place: one resize for the row instead of an append per number.
void CsvStream::append_row(std::string& out, double t, const double* values, std::size_t n) {
  const std::size_t at = out.size();
  out.resize(at + 18 * (n + 1) + 32);  // a number and its separator take at most 18
  char* const begin = out.data() + at;
  char* o = put_number(begin, t);
  for (std::size_t j = 0; j < n; ++j) {
    *o++ = ',';
    o = put_number(o, values[j]);
  }
  *o++ = '\n';
  out.resize(at + static_cast<std::size_t>(o - begin));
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
