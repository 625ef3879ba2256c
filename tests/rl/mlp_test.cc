// The MLP against an independent double-precision reference: forward values, and the backward
// pass against central finite differences of the reference.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "core/rng.h"
#include "rl/mlp.h"

namespace mtac::rl {
namespace {

double Act(double z, Activation a) {
  switch (a) {
    case Activation::kElu:
      return z > 0 ? z : std::exp(z) - 1;
    case Activation::kRelu:
      return z > 0 ? z : 0;
    case Activation::kTanh:
      return std::tanh(z);
    case Activation::kIdentity:
      return z;
  }
  return z;
}

// Reference forward in double, straight from the documented layout, one sample at a time.
std::vector<double> ReferenceForward(const Mlp& mlp, const std::vector<double>& params,
                                     const std::vector<float>& input, int rows) {
  const MlpShape& s = mlp.shape();
  std::vector<double> x(input.begin(), input.end());
  for (int l = 0; l < s.num_layers(); ++l) {
    const int in = s.layer_input_size(l), out = s.layer_output_size(l);
    std::vector<double> y(static_cast<size_t>(rows) * out);
    for (int r = 0; r < rows; ++r)
      for (int o = 0; o < out; ++o) {
        double z = params[mlp.bias_offset(l) + o];
        for (int i = 0; i < in; ++i)
          z += x[r * in + i] * params[mlp.weight_offset(l) + i * out + o];
        y[r * out + o] = l + 1 == s.num_layers() ? z : Act(z, s.activation);
      }
    x = std::move(y);
  }
  return x;
}

double WeightedSum(const std::vector<double>& y, const std::vector<float>& weights) {
  double sum = 0;
  for (size_t i = 0; i < y.size(); ++i) sum += y[i] * weights[i];
  return sum;
}

void CheckMlp(Activation activation) {
  const MlpShape shape{5, {7, 6}, 3, activation};
  const Mlp mlp(shape, 16);  // a non-zero offset, as for the critic in the flat buffer
  const int rows = 9;
  Rng rng = MakeRng(7, "mlp_test");
  AlignedFloats params(mlp.end_offset(), 0.0f);
  mlp.InitializePyTorchDefault(params.data(), rng);
  std::vector<float> input(rows * shape.input_size), d_output(rows * shape.output_size);
  for (float& v : input) v = static_cast<float>(rng.Uniform(-2, 2));
  for (float& v : d_output) v = static_cast<float>(rng.Uniform(-1, 1));

  MlpWorkspace workspace(shape, 16);
  mlp.Forward(params.data(), ConstMatrixMap(input.data(), rows, shape.input_size), workspace);
  std::vector<double> params_d(params.begin(), params.end());
  const std::vector<double> reference = ReferenceForward(mlp, params_d, input, rows);
  for (int r = 0; r < rows; ++r)
    for (int o = 0; o < shape.output_size; ++o)
      REQUIRE(workspace.output()(r, o) ==
              Approx(reference[r * shape.output_size + o]).margin(1e-5).epsilon(1e-5));

  AlignedFloats grads(mlp.end_offset(), 0.5f);  // Backward accumulates onto what is there
  mlp.Backward(params.data(), ConstMatrixMap(input.data(), rows, shape.input_size),
               ConstMatrixMap(d_output.data(), rows, shape.output_size), workspace, grads.data());
  const double h = 1e-6;
  int checked = 0;
  for (int l = 0; l < shape.num_layers(); ++l) {
    const size_t in = shape.layer_input_size(l), out = shape.layer_output_size(l);
    std::vector<size_t> indices;
    for (size_t k = 0; k < in * out; ++k) indices.push_back(mlp.weight_offset(l) + k);
    for (size_t k = 0; k < out; ++k) indices.push_back(mlp.bias_offset(l) + k);
    for (size_t index : indices) {
      std::vector<double> plus = params_d, minus = params_d;
      plus[index] += h;
      minus[index] -= h;
      const double numeric = (WeightedSum(ReferenceForward(mlp, plus, input, rows), d_output) -
                              WeightedSum(ReferenceForward(mlp, minus, input, rows), d_output)) /
                             (2 * h);
      INFO("layer " << l << " index " << index);
      REQUIRE(grads[index] - 0.5 == Approx(numeric).margin(1e-4).epsilon(1e-4));
      ++checked;
    }
  }
  CHECK(checked == static_cast<int>(mlp.num_parameters()));
  for (size_t i = 0; i < 16; ++i) CHECK(grads[i] == 0.5f);  // before the offset: untouched
}

TEST_CASE("MLP forward matches a double reference and backward matches finite differences",
          "[mlp]") {
  SECTION("elu") { CheckMlp(Activation::kElu); }
  SECTION("tanh") { CheckMlp(Activation::kTanh); }
  SECTION("relu") { CheckMlp(Activation::kRelu); }
}

TEST_CASE("MLP init follows PyTorch's default Linear bounds", "[mlp]") {
  const MlpShape shape{48, {512}, 12, Activation::kElu};
  const Mlp mlp(shape, 0);
  Rng rng = MakeRng(1, "mlp_init_test");
  AlignedFloats params(mlp.end_offset(), 0.0f);
  mlp.InitializePyTorchDefault(params.data(), rng);
  for (int l = 0; l < 2; ++l) {
    const int in = shape.layer_input_size(l), out = shape.layer_output_size(l);
    const double bound = 1.0 / std::sqrt(in);
    double max_abs = 0, sum_sq = 0;
    for (int k = 0; k < in * out; ++k) {
      const double w = params[mlp.weight_offset(l) + k];
      max_abs = std::max(max_abs, std::abs(w));
      sum_sq += w * w;
    }
    CHECK(max_abs <= bound);
    CHECK(max_abs > 0.99 * bound);
    // Variance of U(-b, b) is b^2 / 3.
    CHECK(sum_sq / (in * out) == Approx(bound * bound / 3).epsilon(0.05));
    for (int o = 0; o < out; ++o) CHECK(std::abs(params[mlp.bias_offset(l) + o]) <= bound);
  }
  CHECK(mlp.num_parameters() == 48u * 512 + 512 + 512u * 12 + 12);
}

}  // namespace
}  // namespace mtac::rl
