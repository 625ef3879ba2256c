#pragma once
// A multi-layer perceptron y = L_n(act(... act(L_1(x)))) with linear output, batched over rows.
//
// Parameters live in a flat float buffer shared with other networks (see ActorCritic); the Mlp
// only knows its offsets. Layer l has weight W_l (in_l x out_l), row-major, and bias b_l (out_l),
// each starting on a 64-byte line, so a layer computes Y = X W_l + b_l for X (rows x in_l). W_l is
// the transpose of the corresponding PyTorch nn.Linear weight (out_l x in_l).
//
// Initialisation is PyTorch's default for nn.Linear (kaiming_uniform_(a = sqrt(5)) for the
// weight, which is U(-1/sqrt(in), 1/sqrt(in)), and U(-1/sqrt(in), 1/sqrt(in)) for the bias).
// Gradients accumulate (+=) into a buffer with the same layout as the parameters.

#include <cstddef>
#include <string>
#include <vector>

#include "core/rng.h"
#include "rl/activation.h"
#include "rl/matrix.h"

namespace mtac::rl {

class MlpBf16Workspace;  // rl/mlp_bf16.h

struct MlpShape {
  int input_size = 0;
  std::vector<int> hidden_sizes;  // one entry per hidden layer
  int output_size = 0;
  Activation activation = Activation::kElu;  // of every hidden layer; the output layer is linear

  int num_layers() const { return static_cast<int>(hidden_sizes.size()) + 1; }
  int layer_input_size(int layer) const {
    return layer == 0 ? input_size : hidden_sizes[layer - 1];
  }
  int layer_output_size(int layer) const {
    return layer + 1 == num_layers() ? output_size : hidden_sizes[layer];
  }
  // [input_size, hidden..., output_size].
  std::vector<int> layer_sizes() const;
};

// Buffers of one batched forward/backward pass, for up to max_rows rows, allocated once.
class MlpWorkspace {
 public:
  MlpWorkspace(const MlpShape& shape, int max_rows);
  int max_rows() const { return max_rows_; }
  int rows() const { return rows_; }
  // Post-activation values of layer `layer` from the last Forward, (rows x out_layer).
  MatrixMap layer_output(int layer);
  ConstMatrixMap layer_output(int layer) const;
  // The network output of the last Forward, (rows x output_size).
  ConstMatrixMap output() const { return layer_output(static_cast<int>(outputs_.size()) - 1); }

 private:
  friend class Mlp;
  int max_rows_ = 0;
  int rows_ = 0;
  std::vector<int> widths_;
  std::vector<AlignedFloats> outputs_;  // per layer, (max_rows x out_layer)
  AlignedFloats delta_even_;            // gradient ping-pong buffers, (max_rows x max width)
  AlignedFloats delta_odd_;
};

class Mlp {
 public:
  // Lays out the parameters from `offset` (a multiple of kFloatsPerLine) of the flat buffer.
  Mlp(MlpShape shape, size_t offset);

  const MlpShape& shape() const { return shape_; }
  size_t offset() const { return offset_; }
  // One past the last float used (a multiple of kFloatsPerLine).
  size_t end_offset() const { return end_offset_; }
  size_t weight_offset(int layer) const { return weight_offsets_[layer]; }
  size_t bias_offset(int layer) const { return bias_offsets_[layer]; }
  // Number of trainable values (without alignment padding).
  size_t num_parameters() const;

  // PyTorch's default nn.Linear initialisation; draws each weight in PyTorch order (output row
  // by output row), then the bias, layer by layer.
  void InitializePyTorchDefault(float* params, Rng& rng) const;

  // workspace.output() <- network(input); input is (rows x input_size), rows <= max_rows.
  void Forward(const float* params, ConstMatrixMap input, MlpWorkspace& workspace) const;

  // grads += d(sum of d_output . output)/d(params), for the rows of the last Forward with the same
  // input. d_output is (rows x output_size). The input gradient is never formed.
  void Backward(const float* params, ConstMatrixMap input, ConstMatrixMap d_output,
                MlpWorkspace& workspace, float* grads) const;

  // The same two passes with bf16 matrix products (float32 accumulation, rl/bf16_gemm.h) on the
  // weights last packed into `bf16` (MlpBf16Workspace::PackWeights); biases, activations and the
  // gradient buffer stay float32 (rl/mlp_bf16.cc).
  void ForwardBf16(const float* params, ConstMatrixMap input, MlpWorkspace& workspace,
                   MlpBf16Workspace& bf16) const;
  void BackwardBf16(const float* params, ConstMatrixMap input, ConstMatrixMap d_output,
                    MlpWorkspace& workspace, MlpBf16Workspace& bf16, float* grads) const;

 private:
  MlpShape shape_;
  size_t offset_ = 0;
  size_t end_offset_ = 0;
  std::vector<size_t> weight_offsets_;
  std::vector<size_t> bias_offsets_;
};

}  // namespace mtac::rl
