#pragma once
// `mtac bench nn [--threads N] [--json]`: speed of the learning core on this machine.
//
// For the paper's network (obs 48, actor and critic [512, 256, 128], 12 actions) and the small
// one ([128, 64, 32]), on 1 thread and on N threads (default 2):
//   - rollout inference for 1024 robots: one Ppo::Act step (actor and critic forward, action
//     sampling, log-probabilities) and the deterministic policy mean alone, in ms per step;
//   - one PPO update of the paper's size: 4096 envs x 24 steps = 98,304 samples, 5 epochs x
//     4 minibatches of 24,576, in s, samples/s and GFLOP/s;
//   - the machine's own Eigen float matrix-product rate on the same products, measured in the same
//     run with the same thread count, and the update's fraction of it;
//   - whether the N-thread update gave bit-identical parameters to the 1-thread one.
// Both runs use num_work_shards = max(2, N) (the default 2 up to two threads), so that N threads
// have work.
// Prints a table, or one JSON object with --json. Takes about half a minute.

namespace mtac::bench {

struct NnBenchOptions {
  int threads = 2;    // the multi-threaded measurement uses this many threads (1 = only one)
  bool json = false;  // print JSON instead of a table
};

// Runs the benchmark and prints the result on stdout; returns the process exit status (0).
int RunNnBench(const NnBenchOptions& options);

}  // namespace mtac::bench
