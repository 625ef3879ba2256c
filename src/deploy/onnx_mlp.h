#pragma once
// An rl::Mlp as an ONNX graph (docs/deployment.md): one Gemm per layer (the weight W_l stored as
// in_l x out_l, so transB = 0, as the Mlp computes Y = X W_l + b_l) and the hidden activation
// after each but the last (Elu with alpha 1, Relu or Tanh; identity adds no node). Float32
// throughout, a dynamic batch dimension, opset kOnnxOpset. The model is checked with ONNX's
// checker before it is returned.

#include <string>
#include <utility>
#include <vector>

#include <onnx/onnx_pb.h>

#include "rl/mlp.h"

namespace mtac::deploy {

inline constexpr int kOnnxOpset = 17;     // ONNX 1.12 (Debian bookworm) supports up to 17
inline constexpr int kOnnxIrVersion = 8;  // the IR version of opset 17

// Graph `graph_name` with input `input_name` [batch, input_size] and output `output_name`
// [batch, output_size] computing `mlp` with the parameters of `params` (the flat buffer it
// indexes), and `metadata` as the model's metadata_props, in order.
onnx::ModelProto MakeMlpModel(const rl::Mlp& mlp, const float* params,
                              const std::string& graph_name, const std::string& input_name,
                              const std::string& output_name,
                              const std::vector<std::pair<std::string, std::string>>& metadata);

// Parses an ONNX file; errors name the file.
onnx::ModelProto ReadOnnxModel(const std::string& path);

}  // namespace mtac::deploy
