#include "rl/bf16_gemm.h"

#include <immintrin.h>  // already included by rl/matrix.h, where GCC 12 false warnings are off

#include <cstring>

#include "core/error.h"

namespace mtac::rl::bf16 {

bool CpuSupported() {
  static const bool supported = __builtin_cpu_supports("avx512f") &&
                                __builtin_cpu_supports("avx512bw") &&
                                __builtin_cpu_supports("avx512bf16");
  return supported;
}

uint16_t FromFloat(float x) {
  uint32_t u;
  std::memcpy(&u, &x, sizeof(u));
  u += 0x7FFFu + ((u >> 16) & 1u);
  return static_cast<uint16_t>(u >> 16);
}

float ToFloat(uint16_t bits) {
  const uint32_t u = static_cast<uint32_t>(bits) << 16;
  float x;
  std::memcpy(&x, &u, sizeof(x));
  return x;
}

namespace {

int RoundUp32(int n) { return (n + 31) / 32 * 32; }

void Shape(PairMatrix& m, int outer, int inner) {
  m.outer = outer;
  m.inner = inner;
  m.inner_stride = RoundUp32(inner);
  const size_t size = static_cast<size_t>(outer) * m.inner_stride;
  if (m.pairs.size() < size) m.pairs.resize(size);
}

uint32_t Pair(float even, float odd) {
  return static_cast<uint32_t>(FromFloat(even)) | (static_cast<uint32_t>(FromFloat(odd)) << 16);
}

}  // namespace

void PackPairsOfTranspose(const float* src, int rows, int cols, int ld, PairMatrix& out) {
  Shape(out, (cols + 1) / 2, rows);
  for (int p = 0; p < out.outer; ++p) {
    uint32_t* dst = out.pairs.data() + static_cast<size_t>(p) * out.inner_stride;
    const bool odd_tail = 2 * p + 1 >= cols;
    for (int i = 0; i < rows; ++i) {
      const float* s = src + static_cast<size_t>(i) * ld + 2 * p;
      dst[i] = Pair(s[0], odd_tail ? 0.0f : s[1]);
    }
    for (int i = rows; i < out.inner_stride; ++i) dst[i] = 0;
  }
}

LeftOperand RowMajorLeft(const PairMatrix& a) {
  return {a.pairs.data(), a.outer, a.inner, a.inner_stride, 1};
}

LeftOperand PairMajorLeft(const PairMatrix& a) {
  return {a.pairs.data(), a.inner, a.outer, 1, a.inner_stride};
}

// The kernels proper, compiled for AVX-512 with BF16 whatever the build's -march; they are only
// called after CpuSupported() (checked when the learner is built with precision bf16).
#pragma GCC push_options
#pragma GCC target("avx512f,avx512bw,avx512vl,avx512bf16")

namespace {

__mmask16 Mask16(int n) {
  return n <= 0 ? 0 : n >= 16 ? 0xFFFF : static_cast<__mmask16>((1u << n) - 1u);
}

// 16 floats (fewer when n < 16, the rest zero) to 16 bf16 in the low halves of 32-bit lanes.
__m512i LowBf16(const float* src, int n) {
  const __m512 x = _mm512_maskz_loadu_ps(Mask16(n), src);
  return _mm512_cvtepu16_epi32(reinterpret_cast<__m256i>(_mm512_cvtneps_pbh(x)));
}

// C rows [0, MR) x columns [0, 16 * NV) of one block: acc = sum_p A(i, p) B(p, j).
template <int MR, int NV>
void MicroKernel(const uint32_t* const* a_rows, long a_stride_p, const uint32_t* b, long b_stride,
                 int k_pairs, float* c, long ldc, int n_left, bool accumulate) {
  __m512 acc[MR][NV];
  for (int r = 0; r < MR; ++r)
    for (int v = 0; v < NV; ++v) acc[r][v] = _mm512_setzero_ps();
  long a_offset = 0;
  for (int p = 0; p < k_pairs; ++p, a_offset += a_stride_p, b += b_stride) {
    __m512bh bv[NV];
    for (int v = 0; v < NV; ++v) bv[v] = reinterpret_cast<__m512bh>(_mm512_loadu_si512(b + 16 * v));
    for (int r = 0; r < MR; ++r) {
      const __m512bh av =
          reinterpret_cast<__m512bh>(_mm512_set1_epi32(static_cast<int>(a_rows[r][a_offset])));
      for (int v = 0; v < NV; ++v) acc[r][v] = _mm512_dpbf16_ps(acc[r][v], av, bv[v]);
    }
  }
  for (int r = 0; r < MR; ++r) {
    float* row = c + r * ldc;
    for (int v = 0; v < NV; ++v) {
      const __mmask16 mask = Mask16(n_left - 16 * v);
      __m512 x = acc[r][v];
      if (accumulate) x = _mm512_add_ps(x, _mm512_maskz_loadu_ps(mask, row + 16 * v));
      _mm512_mask_storeu_ps(row + 16 * v, mask, x);
    }
  }
}

template <int NV>
void RowBlock(int rows, const uint32_t* const* a_rows, long a_stride_p, const uint32_t* b,
              long b_stride, int k_pairs, float* c, long ldc, int n_left, bool accumulate) {
  switch (rows) {
#define MTAC_BF16_CASE(R)                                                                     \
  case R:                                                                                     \
    MicroKernel<R, NV>(a_rows, a_stride_p, b, b_stride, k_pairs, c, ldc, n_left, accumulate); \
    break;
    MTAC_BF16_CASE(1)
    MTAC_BF16_CASE(2)
    MTAC_BF16_CASE(3)
    MTAC_BF16_CASE(4)
    MTAC_BF16_CASE(5)
    MTAC_BF16_CASE(6)
    MTAC_BF16_CASE(7)
    MTAC_BF16_CASE(8)
#undef MTAC_BF16_CASE
    default:
      break;
  }
}

void PackPairsKernel(const float* src, int rows, int cols, int ld, PairMatrix& out) {
  for (int p = 0; p < out.outer; ++p) {
    const float* even = src + static_cast<size_t>(2 * p) * ld;
    const float* odd = 2 * p + 1 < rows ? even + ld : nullptr;
    uint32_t* dst = out.pairs.data() + static_cast<size_t>(p) * out.inner_stride;
    for (int j = 0; j < out.inner_stride; j += 16) {
      const int n = cols - j;
      __m512i pair = n > 0 ? LowBf16(even + j, n) : _mm512_setzero_si512();
      if (odd && n > 0) pair = _mm512_or_si512(pair, _mm512_slli_epi32(LowBf16(odd + j, n), 16));
      _mm512_storeu_si512(dst + j, pair);
    }
  }
}

void PackRowsKernel(const float* src, int rows, int cols, int ld, PairMatrix& out) {
  for (int i = 0; i < rows; ++i) {
    const float* s = src + static_cast<size_t>(i) * ld;
    uint32_t* dst = out.pairs.data() + static_cast<size_t>(i) * out.inner_stride;
    // 32 floats -> 16 pairs per step (the lower half of the result holds the first 16).
    for (int c = 0; 2 * c < 2 * out.inner_stride; c += 16) {
      const int n = cols - 2 * c;
      const __m512 lo = _mm512_maskz_loadu_ps(Mask16(n), s + 2 * c);
      const __m512 hi = _mm512_maskz_loadu_ps(Mask16(n - 16), s + 2 * c + 16);
      _mm512_storeu_si512(dst + c, reinterpret_cast<__m512i>(_mm512_cvtne2ps_pbh(hi, lo)));
    }
  }
}

void GemmKernel(const LeftOperand& a, const PairMatrix& b, float* c, long ldc, bool accumulate) {
  constexpr int kRows = 8;
  const int n = b.inner;
  const uint32_t* a_rows[kRows];
  for (int j = 0; j < n; j += 32) {
    const int n_left = n - j;
    for (int i = 0; i < a.m; i += kRows) {
      const int rows = a.m - i < kRows ? a.m - i : kRows;
      for (int r = 0; r < rows; ++r) a_rows[r] = a.pairs + (i + r) * a.stride_i;
      float* block = c + i * ldc + j;
      if (n_left > 16)
        RowBlock<2>(rows, a_rows, a.stride_p, b.pairs.data() + j, b.inner_stride, a.k_pairs, block,
                    ldc, n_left, accumulate);
      else
        RowBlock<1>(rows, a_rows, a.stride_p, b.pairs.data() + j, b.inner_stride, a.k_pairs, block,
                    ldc, n_left, accumulate);
    }
  }
}

}  // namespace

#pragma GCC pop_options

namespace {
void RequireCpu() {
  if (!CpuSupported()) throw Error("bf16 kernels: this CPU lacks AVX512_BF16 (or AVX512F/BW)");
}
}  // namespace

void PackPairs(const float* src, int rows, int cols, int ld, PairMatrix& out) {
  RequireCpu();
  Shape(out, (rows + 1) / 2, cols);
  PackPairsKernel(src, rows, cols, ld, out);
}

void PackRows(const float* src, int rows, int cols, int ld, PairMatrix& out) {
  RequireCpu();
  Shape(out, rows, (cols + 1) / 2);
  PackRowsKernel(src, rows, cols, ld, out);
}

void Gemm(const LeftOperand& a, const PairMatrix& b, float* c, long ldc, bool accumulate) {
  RequireCpu();
  if (a.k_pairs != b.outer) throw Error("bf16 GEMM: the operands' inner dimensions differ");
  GemmKernel(a, b, c, ldc, accumulate);
}

}  // namespace mtac::rl::bf16
