#pragma once
// Scratch of the bf16 passes of an Mlp (Mlp::ForwardBf16, Mlp::BackwardBf16): the weights
// converted to bf16 pairs in the two layouts the products need (W for the forward pass, W^T for
// the input gradient), and the operands converted on the fly. Buffers grow to their largest use
// once and are reused.

#include <vector>

#include "rl/bf16_gemm.h"
#include "rl/mlp.h"

namespace mtac::rl {

class MlpBf16Workspace {
 public:
  // Converts `mlp`'s weights in `params`; call after every change of the parameters.
  void PackWeights(const Mlp& mlp, const float* params);

 private:
  friend class Mlp;
  std::vector<bf16::PairMatrix> forward_weights_;   // per layer, W (in x out) as a right operand
  std::vector<bf16::PairMatrix> backward_weights_;  // per layer, W^T (out x in) as a right operand
  bf16::PairMatrix left_;                           // the current left operand
  bf16::PairMatrix right_;                          // the current right operand (dZ)
};

}  // namespace mtac::rl
