#include "rl/mlp_bf16.h"

#include "core/error.h"

namespace mtac::rl {

void MlpBf16Workspace::PackWeights(const Mlp& mlp, const float* params) {
  const MlpShape& shape = mlp.shape();
  forward_weights_.resize(shape.num_layers());
  backward_weights_.resize(shape.num_layers());
  for (int l = 0; l < shape.num_layers(); ++l) {
    const int in = shape.layer_input_size(l);
    const int out = shape.layer_output_size(l);
    const float* weight = params + mlp.weight_offset(l);
    bf16::PackPairs(weight, in, out, out, forward_weights_[l]);
    bf16::PackPairsOfTranspose(weight, in, out, out, backward_weights_[l]);
  }
}

void Mlp::ForwardBf16(const float* params, ConstMatrixMap input, MlpWorkspace& workspace,
                      MlpBf16Workspace& bf16) const {
  const int rows = static_cast<int>(input.rows());
  if (!(rows <= workspace.max_rows_ && input.cols() == shape_.input_size))
    throw Error("MLP forward: input does not fit the workspace");
  if (bf16.forward_weights_.size() != static_cast<size_t>(shape_.num_layers()))
    throw Error("MLP forward (bf16): weights not packed");
  workspace.rows_ = rows;
  const int last = shape_.num_layers() - 1;
  for (int l = 0; l <= last; ++l) {
    const int in = shape_.layer_input_size(l);
    const int out = shape_.layer_output_size(l);
    const float* x = l == 0 ? input.data() : workspace.outputs_[l - 1].data();
    bf16::PackRows(x, rows, in, in, bf16.left_);
    MatrixMap z = workspace.layer_output(l);
    bf16::Gemm(bf16::RowMajorLeft(bf16.left_), bf16.forward_weights_[l], z.data(), out, false);
    AddBiasAndActivate(z, params + bias_offsets_[l],
                       l == last ? Activation::kIdentity : shape_.activation);
  }
}

void Mlp::BackwardBf16(const float* params, ConstMatrixMap input, ConstMatrixMap d_output,
                       MlpWorkspace& workspace, MlpBf16Workspace& bf16, float* grads) const {
  const int rows = workspace.rows_;
  if (!(input.rows() == rows && d_output.rows() == rows && d_output.cols() == shape_.output_size))
    throw Error("MLP backward: shapes do not match the last forward pass");
  (void)params;  // the weights are read from their packed copies
  const int last = shape_.num_layers() - 1;
  const float* d_z = d_output.data();
  for (int l = last; l >= 0; --l) {
    const int in = shape_.layer_input_size(l);
    const int out = shape_.layer_output_size(l);
    const float* x = l == 0 ? input.data() : workspace.outputs_[l - 1].data();
    // dW_l += X_l^T dZ_l: X^T as a pair-major left operand (k = rows), dZ as the right one.
    bf16::PackPairs(x, rows, in, in, bf16.left_);
    bf16::PackPairs(d_z, rows, out, out, bf16.right_);
    bf16::Gemm(bf16::PairMajorLeft(bf16.left_), bf16.right_, grads + weight_offsets_[l], out, true);
    // db_l += column sums of dZ_l, in float32 as in Backward.
    const ConstMatrixMap delta(d_z, rows, out);
    RowVectorMap d_bias(grads + bias_offsets_[l], out);
    for (int r = 0; r < rows; ++r) d_bias += delta.row(r);
    if (l == 0) break;
    // dA_{l-1} = dZ_l W_l^T, then dZ_{l-1} = dA_{l-1} * act'(A_{l-1}).
    float* next = (l % 2 == 0) ? workspace.delta_even_.data() : workspace.delta_odd_.data();
    bf16::PackRows(d_z, rows, out, out, bf16.left_);
    bf16::Gemm(bf16::RowMajorLeft(bf16.left_), bf16.backward_weights_[l], next, in, false);
    MatrixMap d_prev(next, rows, in);
    MultiplyByActivationSlope(d_prev, ConstMatrixMap(x, rows, in), shape_.activation);
    d_z = next;
  }
}

}  // namespace mtac::rl
