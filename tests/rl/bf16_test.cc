// The bf16 products (rl/bf16_gemm.h) against a double-precision reference on the same
// bf16-rounded operands, the bf16 MLP passes against the float32 ones and finite differences,
// and the bf16 PPO update's independence of the thread count. Skipped on CPUs without
// AVX512_BF16, where the learner refuses precision bf16 with a one-line error (tested here too).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "rl/bf16_gemm.h"
#include "rl/mlp.h"
#include "rl/mlp_bf16.h"
#include "rl/ppo.h"

namespace mtac::rl {
namespace {

std::vector<float> RandomMatrix(int rows, int cols, Rng& rng) {
  std::vector<float> m(static_cast<size_t>(rows) * cols);
  for (float& x : m) x = static_cast<float>(rng.Uniform(-2.0, 2.0));
  return m;
}

double Rounded(float x) { return bf16::ToFloat(bf16::FromFloat(x)); }

TEST_CASE("bf16 rounding is to nearest, ties to even", "[bf16]") {
  CHECK(bf16::FromFloat(1.0f) == 0x3F80);
  CHECK(bf16::FromFloat(-2.0f) == 0xC000);
  // 1 + 2^-8 lies halfway between 1 (mantissa even) and 1 + 2^-7: down to 1.
  CHECK(bf16::FromFloat(1.00390625f) == 0x3F80);
  // 1 + 3 * 2^-8 lies halfway between 1 + 2^-7 (odd) and 1 + 2^-6 (even): up.
  CHECK(bf16::FromFloat(1.01171875f) == 0x3F82);
  // Just above a half: up.
  CHECK(bf16::FromFloat(std::nextafter(1.00390625f, 2.0f)) == 0x3F81);
  CHECK(bf16::ToFloat(0x3F82) == 1.015625f);
}

// C = A B for A (m x k), B (k x n), in double from the bf16-rounded operands.
std::vector<double> Reference(const std::vector<float>& a, const std::vector<float>& b, int m,
                              int k, int n) {
  std::vector<double> c(static_cast<size_t>(m) * n, 0.0);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j)
      for (int p = 0; p < k; ++p) c[i * n + j] += Rounded(a[i * k + p]) * Rounded(b[p * n + j]);
  return c;
}

std::vector<float> Transpose(const std::vector<float>& x, int rows, int cols) {
  std::vector<float> t(x.size());
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) t[c * rows + r] = x[r * cols + c];
  return t;
}

void CheckClose(const std::vector<float>& c, const std::vector<double>& reference, int k) {
  // Products of bf16 values are exact in float32; what remains is float32 summation over k
  // terms of magnitude <= 4.
  const double tolerance = 4.0 * k * 6e-8 * 4.0;
  double worst = 0.0;
  for (size_t i = 0; i < c.size(); ++i) worst = std::max(worst, std::abs(c[i] - reference[i]));
  CHECK(worst <= tolerance);
}

TEST_CASE("bf16 products equal the exact products of the rounded operands", "[bf16]") {
  if (!bf16::CpuSupported()) {
    WARN("no AVX512_BF16 on this CPU");
    return;
  }
  Rng rng = MakeRng(5, "bf16_test");
  // Odd sizes: a k tail, row tails of the 8-row blocks and column tails of both block widths.
  for (const auto& [m, k, n] :
       {std::array<int, 3>{13, 37, 45}, {1, 1, 1}, {9, 64, 16}, {20, 5, 33}, {3, 130, 12}}) {
    const std::vector<float> a = RandomMatrix(m, k, rng), b = RandomMatrix(k, n, rng);
    const std::vector<double> reference = Reference(a, b, m, k, n);
    bf16::PairMatrix left, right;
    std::vector<float> c(static_cast<size_t>(m) * n, 0.0f);
    // Row-major A, B packed by rows.
    bf16::PackRows(a.data(), m, k, k, left);
    bf16::PackPairs(b.data(), k, n, n, right);
    bf16::Gemm(bf16::RowMajorLeft(left), right, c.data(), n, false);
    CheckClose(c, reference, k);
    // A given as its transpose (pair-major), B as the transpose of B^T.
    const std::vector<float> a_t = Transpose(a, m, k), b_t = Transpose(b, k, n);
    bf16::PackPairs(a_t.data(), k, m, m, left);
    bf16::PackPairsOfTranspose(b_t.data(), n, k, k, right);
    std::vector<float> c2(c.size(), 1.0f);
    bf16::Gemm(bf16::PairMajorLeft(left), right, c2.data(), n, true);  // += onto ones
    for (float& x : c2) x -= 1.0f;
    CheckClose(c2, reference, k);
  }
}

TEST_CASE("bf16 products refuse operands of different inner sizes", "[bf16]") {
  if (!bf16::CpuSupported()) {
    WARN("no AVX512_BF16 on this CPU");
    return;
  }
  std::vector<float> a(4 * 6, 1.0f), b(8 * 3, 1.0f), c(12);
  bf16::PairMatrix left, right;
  bf16::PackRows(a.data(), 4, 6, 6, left);
  bf16::PackPairs(b.data(), 8, 3, 3, right);
  CHECK_THROWS_WITH(bf16::Gemm(bf16::RowMajorLeft(left), right, c.data(), 3, false),
                    Catch::Contains("inner dimensions differ"));
}

TEST_CASE("bf16 MLP passes agree with float32 and with finite differences", "[bf16]") {
  if (!bf16::CpuSupported()) {
    WARN("no AVX512_BF16 on this CPU");
    return;
  }
  const MlpShape shape{7, {33, 18}, 5, Activation::kElu};
  const Mlp mlp(shape, 16);
  const int rows = 11;
  Rng rng = MakeRng(9, "bf16_mlp_test");
  AlignedFloats params(mlp.end_offset(), 0.0f);
  mlp.InitializePyTorchDefault(params.data(), rng);
  const std::vector<float> input = RandomMatrix(rows, shape.input_size, rng);
  const std::vector<float> d_out = RandomMatrix(rows, shape.output_size, rng);
  const ConstMatrixMap x(input.data(), rows, shape.input_size);
  const ConstMatrixMap dy(d_out.data(), rows, shape.output_size);

  MlpWorkspace ws32(shape, rows), ws16(shape, rows);
  MlpBf16Workspace bf16;
  bf16.PackWeights(mlp, params.data());
  mlp.Forward(params.data(), x, ws32);
  mlp.ForwardBf16(params.data(), x, ws16, bf16);
  // Outputs of order 1: bf16's 8-bit mantissa gives relative errors of about 2^-9 per rounding.
  double worst = 0.0;
  for (int i = 0; i < rows * shape.output_size; ++i)
    worst = std::max(
        worst, static_cast<double>(std::abs(ws16.output().data()[i] - ws32.output().data()[i])));
  CHECK(worst < 0.03);
  CHECK(worst > 0.0);  // the bf16 path really rounds

  AlignedFloats g32(params.size(), 0.0f), g16(params.size(), 0.0f);
  mlp.Backward(params.data(), x, dy, ws32, g32.data());
  mlp.BackwardBf16(params.data(), x, dy, ws16, bf16, g16.data());
  // The bf16 gradient against central differences of sum(dy . y) in float32 (a smooth loss).
  const auto loss = [&](const AlignedFloats& p) {
    MlpWorkspace ws(shape, rows);
    mlp.Forward(p.data(), x, ws);
    double sum = 0.0;
    for (int i = 0; i < rows * shape.output_size; ++i) sum += ws.output().data()[i] * d_out[i];
    return sum;
  };
  double max_grad = 0.0, max_error = 0.0, max_error32 = 0.0;
  AlignedFloats p = params;
  for (int l = 0; l < shape.num_layers(); ++l) {
    for (size_t j = mlp.weight_offset(l); j < mlp.weight_offset(l) + 6; ++j) {
      const float h = 1e-2f;
      p[j] = params[j] + h;
      const double up = loss(p);
      p[j] = params[j] - h;
      const double down = loss(p);
      p[j] = params[j];
      const double numeric = (up - down) / (2.0 * h);
      max_grad = std::max(max_grad, std::abs(numeric));
      max_error = std::max(max_error, std::abs(g16[j] - numeric));
      max_error32 = std::max(max_error32, std::abs(g32[j] - numeric));
    }
  }
  CHECK(max_error32 < 1e-3 * std::max(1.0, max_grad));  // the reference itself is sound
  CHECK(max_error < 0.03 * std::max(1.0, max_grad));    // within bf16's tolerance
  // Every entry, against the float32 gradient.
  double worst_gradient = 0.0, largest = 0.0;
  for (size_t j = 0; j < params.size(); ++j) {
    worst_gradient = std::max(worst_gradient, static_cast<double>(std::abs(g16[j] - g32[j])));
    largest = std::max(largest, static_cast<double>(std::abs(g32[j])));
  }
  CHECK(worst_gradient < 0.03 * largest);
}

std::vector<float> UpdatedParameters(const std::string& precision, int threads) {
  PpoConfig config;
  config.numerics.precision = precision;
  config.num_steps_per_env = 8;
  config.actor_hidden_dims = {40, 24};
  config.critic_hidden_dims = {40, 24};
  config.num_work_shards = 3;
  config.gradient_chunk_rows = 7;
  Ppo ppo(config, 30, 9, 4, 21, threads);
  Rng rng = MakeRng(4, "bf16_update_test");
  RolloutStorage& storage = ppo.storage();
  for (float& v : storage.observations) v = static_cast<float>(rng.Normal());
  for (float& v : storage.last_observations) v = static_cast<float>(rng.Normal());
  for (int t = 0; t < config.num_steps_per_env; ++t) ppo.Act(t);
  for (int64_t k = 0; k < storage.num_transitions(); ++k) {
    storage.rewards[k] = static_cast<float>(rng.Normal());
    storage.dones[k] = rng.Uniform01() < 0.1 ? 1 : 0;
  }
  ppo.ComputeReturns();
  ppo.Update();
  return {ppo.model().params(), ppo.model().params() + ppo.model().flat_size()};
}

TEST_CASE("The bf16 PPO update is bit-identical for any thread count", "[bf16]") {
  if (!bf16::CpuSupported()) {
    WARN("no AVX512_BF16 on this CPU");
    return;
  }
  const std::vector<float> one = UpdatedParameters("bf16", 1);
  const std::vector<float> three = UpdatedParameters("bf16", 3);
  REQUIRE(one.size() == three.size());
  CHECK(std::memcmp(one.data(), three.data(), one.size() * sizeof(float)) == 0);
  // ...and it is a different computation from float32's, but a close one.
  const std::vector<float> fp32 = UpdatedParameters("fp32", 1);
  double worst = 0.0;
  for (size_t i = 0; i < one.size(); ++i)
    worst = std::max(worst, static_cast<double>(std::abs(one[i] - fp32[i])));
  CHECK(worst > 0.0);
  CHECK(worst < 0.02);  // 20 Adam steps of at most lr = 1e-3 each, apart by far less
}

TEST_CASE("precision bf16 is refused where the CPU cannot run it", "[bf16]") {
  if (bf16::CpuSupported()) {
    WARN("this CPU has AVX512_BF16");
    return;
  }
  CHECK_THROWS_WITH(UpdatedParameters("bf16", 1), Catch::Contains("AVX512_BF16"));
}

}  // namespace
}  // namespace mtac::rl
