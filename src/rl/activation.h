#pragma once
// Hidden-layer activations of the MLP, each applied fused with the bias add and differentiated
// from the stored post-activation value a (so pre-activations are never kept):
//   elu:  a = z > 0 ? z : exp(z) - 1     da/dz = min(a, 0) + 1      (alpha = 1, as torch.nn.ELU)
//   relu: a = max(z, 0)                  da/dz = a > 0 ? 1 : 0
//   tanh: a = tanh(z)                    da/dz = 1 - a^2
//   identity: a = z                      da/dz = 1

#include <string>

#include "rl/matrix.h"

namespace mtac::rl {

enum class Activation { kElu, kRelu, kTanh, kIdentity };

// "elu", "relu", "tanh" or "identity"; anything else is an mtac::Error.
Activation ParseActivation(const std::string& name);
// The YAML spellings ParseActivation accepts.
inline const char* const kActivationNames[] = {"elu", "relu", "tanh", "identity"};

// z <- activation(z + bias) for every row; z is (rows x cols), bias has cols entries.
void AddBiasAndActivate(MatrixMap z, const float* bias, Activation activation);

// delta <- delta * activation'(a), elementwise; both (rows x cols), a the post-activation values.
void MultiplyByActivationSlope(MatrixMap delta, ConstMatrixMap a, Activation activation);

}  // namespace mtac::rl
