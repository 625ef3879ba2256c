#include "rl/activation.h"

#include "core/error.h"

namespace mtac::rl {

Activation ParseActivation(const std::string& name) {
  if (name == "elu") return Activation::kElu;
  if (name == "relu") return Activation::kRelu;
  if (name == "tanh") return Activation::kTanh;
  if (name == "identity") return Activation::kIdentity;
  throw Error("unknown activation '" + name + "': expected one of elu, relu, tanh, identity");
}

void AddBiasAndActivate(MatrixMap z, const float* bias, Activation activation) {
  const ConstRowVectorMap b(bias, z.cols());
  switch (activation) {
    case Activation::kElu:
      // max(x, 0) + exp(min(x, 0)) - 1 equals ELU for both signs and vectorises as one pass.
      z = (z.rowwise() + b).cwiseMax(0.0f) +
          ((z.rowwise() + b).array().min(0.0f).exp() - 1.0f).matrix();
      break;
    case Activation::kRelu:
      z = (z.rowwise() + b).cwiseMax(0.0f);
      break;
    case Activation::kTanh:
      z = (z.rowwise() + b).array().tanh().matrix();
      break;
    case Activation::kIdentity:
      z.rowwise() += b;
      break;
  }
}

void MultiplyByActivationSlope(MatrixMap delta, ConstMatrixMap a, Activation activation) {
  switch (activation) {
    case Activation::kElu:
      delta.array() *= a.array().min(0.0f) + 1.0f;
      break;
    case Activation::kRelu:
      delta.array() *= (a.array() > 0.0f).cast<float>();
      break;
    case Activation::kTanh:
      delta.array() *= 1.0f - a.array().square();
      break;
    case Activation::kIdentity:
      break;
  }
}

}  // namespace mtac::rl
