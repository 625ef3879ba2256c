#include "rl/activation.h"

#include "core/error.h"

namespace mtac::rl {

namespace {
using ArrayMap = Eigen::Map<Eigen::ArrayXf>;
using ConstArrayMap = Eigen::Map<const Eigen::ArrayXf>;
}  // namespace

Activation ParseActivation(const std::string& name) {
  if (name == "elu") return Activation::kElu;
  if (name == "relu") return Activation::kRelu;
  if (name == "tanh") return Activation::kTanh;
  if (name == "identity") return Activation::kIdentity;
  throw Error("unknown activation '" + name + "': expected one of elu, relu, tanh, identity");
}

void AddBiasAndActivate(MatrixMap z, const float* bias, Activation activation) {
  // Row by row over contiguous 1-D maps: Eigen vectorises these (its 2-D broadcast of a row
  // vector over a row-major matrix ran about 10x slower here).
  const Eigen::Index cols = z.cols();
  const ConstArrayMap b(bias, cols);
  for (Eigen::Index r = 0; r < z.rows(); ++r) {
    ArrayMap row(z.data() + r * cols, cols);
    switch (activation) {
      case Activation::kElu:
        // max(x, 0) + exp(min(x, 0)) - 1 equals ELU for both signs, in one vectorised pass.
        row = (row + b).max(0.0f) + ((row + b).min(0.0f).exp() - 1.0f);
        break;
      case Activation::kRelu:
        row = (row + b).max(0.0f);
        break;
      case Activation::kTanh:
        row = (row + b).tanh();
        break;
      case Activation::kIdentity:
        row += b;
        break;
    }
  }
}

void MultiplyByActivationSlope(MatrixMap delta, ConstMatrixMap a, Activation activation) {
  ArrayMap d(delta.data(), delta.size());
  const ConstArrayMap values(a.data(), a.size());
  switch (activation) {
    case Activation::kElu:
      d *= values.min(0.0f) + 1.0f;
      break;
    case Activation::kRelu:
      d *= (values > 0.0f).cast<float>();
      break;
    case Activation::kTanh:
      d *= 1.0f - values.square();
      break;
    case Activation::kIdentity:
      break;
  }
}

}  // namespace mtac::rl
