#pragma once
// Matrix products with bfloat16 inputs and float32 accumulation (AVX512_BF16's vdpbf16ps), for
// the learner's `ppo.numerics.precision: bf16` (docs/rl.md, "Precision").
//
// vdpbf16ps multiplies pairs of bf16 values along the reduction dimension k and adds both
// products to a float32 lane, so the operands are stored as "pairs": one uint32 holds two bf16
// values that are neighbours along k (the lower half the even k). A PairMatrix is a
// (outer x inner) array of such pairs, rows padded to a multiple of 32 inner elements:
// - the right operand B (k x n) is stored pair-major: element (p, j) = (B[2p][j], B[2p+1][j]);
// - the left operand A (m x k) either row-major (element (i, p) = (A[i][2p], A[i][2p+1])) or
//   pair-major (element (p, i)), whichever its source makes cheaper to build; Gemm takes both.
// An odd k is padded with a zero. Rounding float32 -> bf16 is to nearest, ties to even.
//
// Every function is deterministic and single-threaded; the result of a product depends only on
// its operands (the learner's shards keep their bit-identity for any thread count).

#include <cstdint>
#include <vector>

#include "rl/matrix.h"  // Eigen, with its intrinsics headers included warning-free

namespace mtac::rl::bf16 {

// Whether this CPU runs the kernels (AVX512F, AVX512BW and AVX512_BF16).
bool CpuSupported();

// float32 -> bf16 bits, round to nearest even (finite inputs).
uint16_t FromFloat(float x);
float ToFloat(uint16_t bits);

struct PairMatrix {
  std::vector<uint32_t, Eigen::aligned_allocator<uint32_t>> pairs;
  int outer = 0;
  int inner = 0;         // used elements per outer row
  int inner_stride = 0;  // inner rounded up to a multiple of 32
  const uint32_t* row(int o) const { return pairs.data() + static_cast<size_t>(o) * inner_stride; }
};

// out(p, j) = (src[2p][j], src[2p+1][j]) for a (rows x cols) float matrix src with leading
// dimension ld: the pair-major form of src as a right operand (k = rows, n = cols), or of src^T as
// a left operand (m = cols, k = rows). Grows out's buffer only when it is too small.
void PackPairs(const float* src, int rows, int cols, int ld, PairMatrix& out);
// out(i, p) = (src[i][2p], src[i][2p+1]): src (rows x cols) as a row-major left operand
// (m = rows, k = cols).
void PackRows(const float* src, int rows, int cols, int ld, PairMatrix& out);
// out(p, i) = (src[i][2p], src[i][2p+1]): src^T as a right operand (k = cols, n = rows).
void PackPairsOfTranspose(const float* src, int rows, int cols, int ld, PairMatrix& out);

// The left operand A (m x k): A(i, p) at pairs[i * stride_i + p * stride_p].
struct LeftOperand {
  const uint32_t* pairs = nullptr;
  int m = 0;
  int k_pairs = 0;
  long stride_i = 0;
  long stride_p = 0;
};
LeftOperand RowMajorLeft(const PairMatrix& a);   // from PackRows
LeftOperand PairMajorLeft(const PairMatrix& a);  // from PackPairs (A = src^T)

// C (m x n, leading dimension ldc, float32) = A B, or += A B with `accumulate`; b from PackPairs
// or PackPairsOfTranspose, with b.outer == a.k_pairs and n = b.inner.
void Gemm(const LeftOperand& a, const PairMatrix& b, float* c, long ldc, bool accumulate);

}  // namespace mtac::rl::bf16
