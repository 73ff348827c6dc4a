// Seeded random numbers that give the same sequence on every platform: std::mt19937_64 is fully
// specified by the standard, but its distributions are not, so uniform and Gaussian draws are
// derived here (Box-Muller).
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace choros::sample {

class SampleRandom {
 public:
  explicit SampleRandom(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Uniform integer in [0, n), n > 0.
  int Below(int n) { return static_cast<int>(Uniform() * n); }
  // Standard normal.
  double Gaussian() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - Uniform();  // (0, 1]: log is finite
    const double u2 = Uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double a = 2.0 * std::numbers::pi * u2;
    spare_ = r * std::sin(a);
    has_spare_ = true;
    return r * std::cos(a);
  }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace choros::sample
