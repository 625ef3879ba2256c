#pragma once
// The machine's own Eigen float matrix-product rate on the products of MLP training, for the
// benchmark to compare the PPO update against (mtac bench nn).

#include <vector>

#include "rl/mlp.h"

namespace mtac::rl {

// Floating-point operations of one sample's forward and backward pass through `shape` in
// training: per layer 2 in out for X W and for dW = X^T dZ, plus 2 in out for dX = dZ W^T on
// every layer but the first.
double MlpTrainingFlopsPerSample(const MlpShape& shape);

// Runs exactly those products (forward, dW and dX, as Mlp does them: row-major, samples as rows)
// for every network in `shapes` over `rows` rows, with random matrices, concurrently on
// `num_threads` threads with one set of matrices each, for at least `min_seconds`.
struct GemmRate {
  double gflops = 0.0;          // by wall time, summed over the threads
  double gflops_per_cpu = 0.0;  // by process CPU time (insensitive to other load on the machine)
};
GemmRate MeasureMlpGemmRate(const std::vector<MlpShape>& shapes, int rows, int num_threads,
                            double min_seconds);

}  // namespace mtac::rl
