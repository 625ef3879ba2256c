#include "rl/mlp.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace mtac::rl {

std::vector<int> MlpShape::layer_sizes() const {
  std::vector<int> sizes{input_size};
  sizes.insert(sizes.end(), hidden_sizes.begin(), hidden_sizes.end());
  sizes.push_back(output_size);
  return sizes;
}

MlpWorkspace::MlpWorkspace(const MlpShape& shape, int max_rows) : max_rows_(max_rows) {
  int max_width = 0;
  for (int l = 0; l < shape.num_layers(); ++l) {
    const int width = shape.layer_output_size(l);
    widths_.push_back(width);
    outputs_.emplace_back(static_cast<size_t>(max_rows) * width);
    max_width = std::max(max_width, width);
  }
  delta_even_.resize(static_cast<size_t>(max_rows) * max_width);
  delta_odd_.resize(static_cast<size_t>(max_rows) * max_width);
}

MatrixMap MlpWorkspace::layer_output(int layer) {
  return MatrixMap(outputs_[layer].data(), rows_, widths_[layer]);
}

ConstMatrixMap MlpWorkspace::layer_output(int layer) const {
  return ConstMatrixMap(outputs_[layer].data(), rows_, widths_[layer]);
}

Mlp::Mlp(MlpShape shape, size_t offset) : shape_(std::move(shape)), offset_(offset) {
  ThrowUnless(shape_.input_size > 0 && shape_.output_size > 0,
              "MLP input and output sizes must be positive");
  for (int h : shape_.hidden_sizes) ThrowUnless(h > 0, "MLP hidden sizes must be positive");
  size_t cursor = offset;
  for (int l = 0; l < shape_.num_layers(); ++l) {
    const size_t in = shape_.layer_input_size(l);
    const size_t out = shape_.layer_output_size(l);
    weight_offsets_.push_back(cursor);
    cursor += RoundUpToLine(in * out);
    bias_offsets_.push_back(cursor);
    cursor += RoundUpToLine(out);
  }
  end_offset_ = cursor;
}

size_t Mlp::num_parameters() const {
  size_t n = 0;
  for (int l = 0; l < shape_.num_layers(); ++l)
    n += static_cast<size_t>(shape_.layer_output_size(l)) * (shape_.layer_input_size(l) + 1);
  return n;
}

void Mlp::InitializePyTorchDefault(float* params, Rng& rng) const {
  for (int l = 0; l < shape_.num_layers(); ++l) {
    const int in = shape_.layer_input_size(l);
    const int out = shape_.layer_output_size(l);
    const double bound = 1.0 / std::sqrt(static_cast<double>(in));
    MatrixMap weight(params + weight_offsets_[l], in, out);
    for (int o = 0; o < out; ++o)
      for (int i = 0; i < in; ++i) weight(i, o) = static_cast<float>(rng.Uniform(-bound, bound));
    float* bias = params + bias_offsets_[l];
    for (int o = 0; o < out; ++o) bias[o] = static_cast<float>(rng.Uniform(-bound, bound));
  }
}

void Mlp::Forward(const float* params, ConstMatrixMap input, MlpWorkspace& workspace) const {
  const int rows = static_cast<int>(input.rows());
  // Checked without building a message string unless it fails (hot path).
  if (!(rows <= workspace.max_rows_ && input.cols() == shape_.input_size))
    throw Error("MLP forward: input does not fit the workspace");
  workspace.rows_ = rows;
  const int last = shape_.num_layers() - 1;
  for (int l = 0; l <= last; ++l) {
    const int in = shape_.layer_input_size(l);
    const int out = shape_.layer_output_size(l);
    const ConstMatrixMap weight(params + weight_offsets_[l], in, out);
    MatrixMap z = workspace.layer_output(l);
    if (l == 0) {
      z.noalias() = input * weight;
    } else {
      z.noalias() = workspace.layer_output(l - 1) * weight;
    }
    AddBiasAndActivate(z, params + bias_offsets_[l],
                       l == last ? Activation::kIdentity : shape_.activation);
  }
}

void Mlp::Backward(const float* params, ConstMatrixMap input, ConstMatrixMap d_output,
                   MlpWorkspace& workspace, float* grads) const {
  const int rows = workspace.rows_;
  // Checked without building a message string unless it fails (hot path).
  if (!(input.rows() == rows && d_output.rows() == rows && d_output.cols() == shape_.output_size))
    throw Error("MLP backward: shapes do not match the last forward pass");
  const int last = shape_.num_layers() - 1;
  // dZ of the current layer: the given output gradient for the (linear) output layer.
  const float* d_z = d_output.data();
  for (int l = last; l >= 0; --l) {
    const int in = shape_.layer_input_size(l);
    const int out = shape_.layer_output_size(l);
    const ConstMatrixMap delta(d_z, rows, out);
    const ConstMatrixMap layer_input =
        l == 0 ? input : ConstMatrixMap(workspace.outputs_[l - 1].data(), rows, in);
    // dW_l += X_l^T dZ_l, db_l += column sums of dZ_l.
    MatrixMap d_weight(grads + weight_offsets_[l], in, out);
    d_weight.noalias() += layer_input.transpose() * delta;
    RowVectorMap d_bias(grads + bias_offsets_[l], out);
    for (int r = 0; r < rows; ++r) d_bias += delta.row(r);
    if (l == 0) break;  // the input gradient is not needed
    // dA_{l-1} = dZ_l W_l^T, then dZ_{l-1} = dA_{l-1} * act'(A_{l-1}).
    float* next = (l % 2 == 0) ? workspace.delta_even_.data() : workspace.delta_odd_.data();
    MatrixMap d_prev(next, rows, in);
    const ConstMatrixMap weight(params + weight_offsets_[l], in, out);
    d_prev.noalias() = delta * weight.transpose();
    MultiplyByActivationSlope(d_prev, layer_input, shape_.activation);
    d_z = next;
  }
}

}  // namespace mtac::rl
