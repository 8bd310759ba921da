#include "gaitdds/core/nn/small_gemv.hpp"

#include <array>
#include <cstring>

// GCC warns that passing a 64-byte vector by value changes the ABI on CPUs
// without AVX-512; these helpers are internal and inlined, so no ABI is crossed.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace gaitdds::core::nn {

namespace {

// 16 floats: one AVX-512 register, or two AVX / four SSE registers on older
// CPUs (the compiler splits it).
typedef float Lanes16 __attribute__((vector_size(64)));
constexpr std::size_t kLanes = 16;

// Weights need not be 64-byte aligned: memcpy is the well-defined unaligned
// load, and compiles to one (folded into the FMA).
inline Lanes16 load_lanes(const float* p) {
  Lanes16 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

template <std::size_t Blocks>
void gemv_blocks(const float* w, std::size_t cols, const float* x, float* y) {
  Lanes16 acc[Blocks] = {};  // a plain array: std::array would drop the vector attributes
  for (std::size_t j = 0; j < cols; ++j) {
    const float* column = w + j * Blocks * kLanes;
    const float xj = x[j];
    for (std::size_t b = 0; b < Blocks; ++b) {
      acc[b] += load_lanes(column + b * kLanes) * xj;
    }
  }
  std::memcpy(y, acc, sizeof(acc));
}

using Kernel = void (*)(const float*, std::size_t, const float*, float*);
constexpr std::array<Kernel, 8> kKernels = {gemv_blocks<1>, gemv_blocks<2>, gemv_blocks<3>, gemv_blocks<4>,
                                            gemv_blocks<5>, gemv_blocks<6>, gemv_blocks<7>, gemv_blocks<8>};

}  // namespace

bool small_gemv(const float* weights_col_major, std::size_t rows, std::size_t cols, const float* x, float* y) {
  if (rows == 0 || rows % kLanes != 0 || rows / kLanes > kKernels.size()) {
    return false;
  }
  kKernels[rows / kLanes - 1](weights_col_major, cols, x, y);
  return true;
}

}  // namespace gaitdds::core::nn
