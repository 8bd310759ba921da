#include "gaitdds/core/nn/small_gemv.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <utility>

// GCC warns that passing a wide vector by value changes the ABI on CPUs
// without it; these helpers are internal and inlined, so no ABI is crossed.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace gaitdds::core::nn {

namespace {

// One vector register of floats. A wider GCC vector would be split into
// several registers, and the 128-row kernel's accumulators would no longer
// fit in the register file: 16-float vectors on an AVX2 CPU made the kernel
// 20 times slower than with 8.
#if defined(__AVX512F__)
constexpr std::size_t kLanes = 16;
#elif defined(__AVX__)
constexpr std::size_t kLanes = 8;
#else
constexpr std::size_t kLanes = 4;
#endif
typedef float Lanes __attribute__((vector_size(kLanes * sizeof(float))));

constexpr std::size_t kRowMultiple = 16;  // the shapes handled are the same on every CPU
constexpr std::size_t kMaxRows = 128;

// Weights need not be aligned: memcpy is the well-defined unaligned load,
// and compiles to one (folded into the multiply).
inline Lanes load_lanes(const float* p) {
  Lanes v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// Rows [0, Blocks · kLanes) of W x, W's columns `column_stride` floats apart.
template <std::size_t Blocks>
void gemv_blocks(const float* w, std::size_t column_stride, std::size_t cols, const float* x, float* y) {
  Lanes acc[Blocks] = {};  // a plain array: std::array would drop the vector attributes
  for (std::size_t j = 0; j < cols; ++j) {
    const float* column = w + j * column_stride;
    const float xj = x[j];
    for (std::size_t b = 0; b < Blocks; ++b) {
      acc[b] += load_lanes(column + b * kLanes) * xj;
    }
  }
  std::memcpy(y, acc, sizeof(acc));
}

using Kernel = void (*)(const float*, std::size_t, std::size_t, const float*, float*);

template <std::size_t... Index>
constexpr std::array<Kernel, sizeof...(Index)> kernels_for(std::index_sequence<Index...> /*blocks - 1*/) {
  return {gemv_blocks<Index + 1>...};
}
constexpr auto kKernels = kernels_for(std::make_index_sequence<kMaxRows / kLanes>{});

}  // namespace

bool small_gemv(const float* weights_col_major, std::size_t rows, std::size_t cols, const float* x, float* y) {
  if (rows == 0 || rows % kRowMultiple != 0) {
    return false;
  }
  // At most kMaxRows at a time keep their sums in registers; a taller W is
  // done in bands of rows, each streaming its part of every column.
  for (std::size_t first = 0; first < rows; first += kMaxRows) {
    const std::size_t band = std::min(kMaxRows, rows - first);
    kKernels[band / kLanes - 1](weights_col_major + first, rows, cols, x, y + first);
  }
  return true;
}

}  // namespace gaitdds::core::nn
