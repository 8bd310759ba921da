#pragma once

#include <cstddef>

namespace gaitdds::core::nn {

// y = W x for a column-major W with `rows` rows, where rows is a multiple of
// 16: up to 128 rows at a time (the paper's hidden layers are 128) the result
// stays in registers (vectors of the CPU's register width: AVX-512, AVX or
// SSE, chosen at compile time) while W streams through once. Per-sample
// inference is bound by how fast the weights come from cache, and this beats
// Eigen's general matrix-vector product there (bench_inference). Every output
// is summed over the columns in order, so the result is the same bit for bit
// on every CPU width. Returns false, doing nothing, for any other shape so the
// caller can use Eigen.
bool small_gemv(const float* weights_col_major, std::size_t rows, std::size_t cols, const float* x, float* y);

}  // namespace gaitdds::core::nn
