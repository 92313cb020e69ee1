// Seeded, platform-independent random sources. std::normal_distribution's algorithm is left to
// the standard library, so Gaussian noise is drawn here from mt19937_64's (fully specified) raw
// output to keep runs bit-identical across toolchains.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace tcsim::control {

// Maximal-length 31-bit LFSR (x^31 + x^28 + 1): ±1, period 2^31 − 1, white-ish spectrum up to
// fs/2. The seed picks the start state (never the all-zero lock-up state).
class Prbs {
 public:
  explicit Prbs(std::uint64_t seed = 1) { reset(seed); }
  void reset(std::uint64_t seed) {
    state_ = static_cast<std::uint32_t>((seed * 0x9E3779B97F4A7C15ull) >> 33) & 0x7FFFFFFFu;
    if (state_ == 0) state_ = 1;
  }
  double next() {
    const std::uint32_t bit = ((state_ >> 30) ^ (state_ >> 27)) & 1u;
    state_ = ((state_ << 1) | bit) & 0x7FFFFFFFu;
    return bit ? 1.0 : -1.0;
  }

 private:
  std::uint32_t state_ = 1;
};

// Standard normal by Box–Muller on 53-bit uniforms.
class Gaussian {
 public:
  explicit Gaussian(std::uint64_t seed = 1) : eng_(seed) {}
  void reset(std::uint64_t seed) {
    eng_.seed(seed);
    have_ = false;
  }
  double next() {
    if (have_) {
      have_ = false;
      return spare_;
    }
    const double u1 = ((eng_() >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
    const double u2 = (eng_() >> 11) * 0x1.0p-53;          // [0, 1)
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double th = 6.283185307179586 * u2;
    spare_ = r * std::sin(th);
    have_ = true;
    return r * std::cos(th);
  }

 private:
  std::mt19937_64 eng_;
  bool have_ = false;
  double spare_ = 0;
};

}  // namespace tcsim::control
