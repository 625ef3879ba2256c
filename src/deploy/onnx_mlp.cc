#include "deploy/onnx_mlp.h"

#include <fstream>
#include <sstream>

#include <onnx/checker.h>

#include "core/error.h"
#include "core/version.h"

namespace mtac::deploy {
namespace {

void SetFloatMatrixType(onnx::ValueInfoProto& value, const std::string& name, int cols) {
  value.set_name(name);
  auto* tensor = value.mutable_type()->mutable_tensor_type();
  tensor->set_elem_type(onnx::TensorProto::FLOAT);
  auto* shape = tensor->mutable_shape();
  shape->add_dim()->set_dim_param("batch");
  shape->add_dim()->set_dim_value(cols);
}

void AddInitializer(onnx::GraphProto& graph, const std::string& name, std::vector<int64_t> dims,
                    const float* values) {
  onnx::TensorProto& t = *graph.add_initializer();
  t.set_name(name);
  t.set_data_type(onnx::TensorProto::FLOAT);
  int64_t count = 1;
  for (int64_t d : dims) t.add_dims(d), count *= d;
  t.mutable_float_data()->Add(values, values + count);
}

onnx::NodeProto& AddNode(onnx::GraphProto& graph, const std::string& op,
                         std::vector<std::string> inputs, const std::string& output) {
  onnx::NodeProto& node = *graph.add_node();
  node.set_op_type(op);
  node.set_name(output);
  for (auto& in : inputs) node.add_input(in);
  node.add_output(output);
  return node;
}

}  // namespace

onnx::ModelProto MakeMlpModel(const rl::Mlp& mlp, const float* params,
                              const std::string& graph_name, const std::string& input_name,
                              const std::string& output_name,
                              const std::vector<std::pair<std::string, std::string>>& metadata) {
  const rl::MlpShape& shape = mlp.shape();
  onnx::ModelProto model;
  model.set_ir_version(kOnnxIrVersion);
  model.set_producer_name("mtac");
  model.set_producer_version(version_info::kMtacVersion);
  auto* opset = model.add_opset_import();
  opset->set_domain("");
  opset->set_version(kOnnxOpset);
  for (const auto& [key, value] : metadata) {
    auto* prop = model.add_metadata_props();
    prop->set_key(key);
    prop->set_value(value);
  }
  onnx::GraphProto& graph = *model.mutable_graph();
  graph.set_name(graph_name);
  SetFloatMatrixType(*graph.add_input(), input_name, shape.input_size);
  SetFloatMatrixType(*graph.add_output(), output_name, shape.output_size);
  std::string x = input_name;
  for (int l = 0; l < shape.num_layers(); ++l) {
    const int in = shape.layer_input_size(l), out = shape.layer_output_size(l);
    const std::string w = "layer_" + std::to_string(l) + ".weight",
                      b = "layer_" + std::to_string(l) + ".bias";
    AddInitializer(graph, w, {in, out}, params + mlp.weight_offset(l));
    AddInitializer(graph, b, {out}, params + mlp.bias_offset(l));
    const bool last = l + 1 == shape.num_layers();
    const bool activated = !last && shape.activation != rl::Activation::kIdentity;
    const std::string z = last ? output_name : "layer_" + std::to_string(l) + ".linear";
    AddNode(graph, "Gemm", {x, w, b}, z);  // alpha = beta = 1, transA = transB = 0: defaults
    x = z;
    if (!activated) continue;
    const std::string a = "layer_" + std::to_string(l) + ".activation";
    switch (shape.activation) {
      case rl::Activation::kElu: {
        onnx::NodeProto& elu = AddNode(graph, "Elu", {x}, a);
        auto* alpha = elu.add_attribute();
        alpha->set_name("alpha");
        alpha->set_type(onnx::AttributeProto::FLOAT);
        alpha->set_f(1.0f);
        break;
      }
      case rl::Activation::kRelu:
        AddNode(graph, "Relu", {x}, a);
        break;
      case rl::Activation::kTanh:
        AddNode(graph, "Tanh", {x}, a);
        break;
      case rl::Activation::kIdentity:
        break;
    }
    x = a;
  }
  try {
    onnx::checker::check_model(model);
  } catch (const std::exception& e) {
    throw Error("export: ONNX's checker rejected the graph " + graph_name + ": " + e.what());
  }
  return model;
}

onnx::ModelProto ReadOnnxModel(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  ThrowUnless(in.good(), path + ": cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  onnx::ModelProto model;
  ThrowUnless(model.ParseFromString(buffer.str()), path + ": not an ONNX model (protobuf parse)");
  return model;
}

}  // namespace mtac::deploy
