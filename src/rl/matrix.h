#pragma once
// Matrix types of the learning core: float32, row-major, one sample per row, so that a batch of
// samples is a contiguous block and the first n rows of a buffer are a valid (n x cols) matrix.

#include <cstddef>
#include <vector>

// GCC 12 reports false -Wmaybe-uninitialized warnings inside the AVX-512 intrinsics that Eigen's
// kernels inline; they are silenced for Eigen's own headers only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/Core>
#pragma GCC diagnostic pop

namespace mtac::rl {

using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using MatrixMap = Eigen::Map<RowMatrix>;
using ConstMatrixMap = Eigen::Map<const RowMatrix>;
using RowVectorMap = Eigen::Map<Eigen::RowVectorXf>;
using ConstRowVectorMap = Eigen::Map<const Eigen::RowVectorXf>;

// A float buffer aligned for the widest SIMD registers (64 bytes with AVX-512).
using AlignedFloats = std::vector<float, Eigen::aligned_allocator<float>>;

// Elements per 64-byte line; parameter tensors start on such a boundary in flat buffers.
inline constexpr size_t kFloatsPerLine = 16;
inline size_t RoundUpToLine(size_t n) {
  return (n + kFloatsPerLine - 1) / kFloatsPerLine * kFloatsPerLine;
}

}  // namespace mtac::rl
