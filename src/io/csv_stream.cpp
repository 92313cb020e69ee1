#include "io/csv_stream.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <deque>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <system_error>
#include <thread>

namespace tcsim::io {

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

// What the caller and the writer thread share, under `m`.
struct CsvStream::Writer {
  std::mutex m;
  std::condition_variable to_write;  // a chunk queued, or the end
  std::condition_variable room;      // the queue has room again
  std::deque<std::vector<double>> queue;
  std::vector<std::vector<double>> spare;  // written chunks, for the caller to fill again
  bool closing = false;                    // no more chunks come
  bool drop = false;                       // abandoned: what is queued is not written
  std::thread thread;
};

CsvStream::CsvStream(std::string path, const std::vector<std::string>& names)
    : path_(std::move(path)), tmp_(path_ + ".tmp"), width_(names.size() + 1) {
  file_ = std::fopen(tmp_.c_str(), "wb");
  if (!file_) throw std::runtime_error(fmt::format("{}: cannot open for writing", tmp_));
  std::string header;
  append_header(header, names);
  if (std::fwrite(header.data(), 1, header.size(), file_) != header.size()) failed_ = true;
  chunk_.reserve(std::max(kChunkValues, width_));
  writer_ = std::make_unique<Writer>();
  try {
    writer_->thread = std::thread([this] { write_chunks(); });
  } catch (const std::system_error& e) {
    std::fclose(file_);
    file_ = nullptr;
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
    throw std::runtime_error(fmt::format("{}: cannot start the writer thread: {}", tmp_, e.what()));
  }
}

CsvStream::~CsvStream() {
  stop_writer(true);
  if (!file_) return;
  std::fclose(file_);
  std::error_code ec;
  std::filesystem::remove(tmp_, ec);  // abandoned: no half-written result left behind
}

void CsvStream::row(double t, const double* values, std::size_t n) {
  if (!file_) throw std::invalid_argument(fmt::format("{}: a row after commit", path_));
  if (n + 1 != width_)
    throw std::invalid_argument(fmt::format("{}: a row of {} values for {} columns", path_, n, width_ - 1));
  chunk_.push_back(t);
  chunk_.insert(chunk_.end(), values, values + n);
  ++rows_;
  if (chunk_.size() + width_ > chunk_.capacity()) hand_over();  // no room for another row
}

void CsvStream::hand_over() {
  std::vector<double> next;
  {
    std::unique_lock lock(writer_->m);
    writer_->room.wait(lock, [&] { return writer_->queue.size() < kMaxQueued; });
    writer_->queue.push_back(std::move(chunk_));
    if (!writer_->spare.empty()) {
      next = std::move(writer_->spare.back());
      writer_->spare.pop_back();
    }
  }
  writer_->to_write.notify_one();
  chunk_ = std::move(next);
  chunk_.clear();
  chunk_.reserve(std::max(kChunkValues, width_));  // allocates only until chunks come back
}

void CsvStream::write_chunks() {
  std::string text;
  std::vector<double> chunk;
  for (;;) {
    {
      std::unique_lock lock(writer_->m);
      if (chunk.capacity() > 0) {
        chunk.clear();
        writer_->spare.push_back(std::move(chunk));
      }
      writer_->to_write.wait(lock, [&] { return !writer_->queue.empty() || writer_->closing; });
      if (writer_->queue.empty() || writer_->drop) return;
      chunk = std::move(writer_->queue.front());
      writer_->queue.pop_front();
    }
    writer_->room.notify_one();
    if (failed_) continue;  // the file is lost already; keep taking chunks so row() never waits
    try {
      text.clear();
      for (std::size_t at = 0; at < chunk.size(); at += width_)
        append_row(text, chunk[at], chunk.data() + at + 1, width_ - 1);
      if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) failed_ = true;
    } catch (...) {  // no memory for the text: reported by commit() as a failed write
      failed_ = true;
    }
  }
}

void CsvStream::stop_writer(bool drop) {
  if (!writer_ || !writer_->thread.joinable()) return;
  {
    std::lock_guard lock(writer_->m);
    writer_->closing = true;
    writer_->drop = drop;
  }
  writer_->to_write.notify_one();
  writer_->thread.join();
}

void CsvStream::commit() {
  if (!file_) throw std::runtime_error(fmt::format("{}: already committed", path_));
  if (!chunk_.empty()) hand_over();
  stop_writer(false);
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
