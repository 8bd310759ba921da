#pragma once

#include <cstdint>
#include <random>

namespace gaitdds::core::nn {

// The project's one random source for training: mt19937_64 is specified bit
// for bit by the standard, and these helpers avoid the implementation-defined
// std:: distributions, so a seed gives the same model on every platform.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11U) * 0x1.0p-53; }
  // Uniform integer in [0, n), n ≥ 1 (modulo bias < n / 2^64, negligible).
  std::uint64_t below(std::uint64_t n) { return engine_() % n; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace gaitdds::core::nn
