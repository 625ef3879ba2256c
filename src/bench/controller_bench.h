#pragma once
// `mtac bench controller [--experts A.h5,B.h5,C.h5] [--robots N] [--steps K] [--json]`: the cost
// of the MTAC controller's expert inference per control step, for N robots (512: the paper
// profile's train-high batch) and three experts.
//   - argmax: every robot's decision selects one expert (robot i: expert i mod 3), so each expert
//     runs on its own robots only (hrl/mtac_controller.h);
//   - blend: every robot mixes all experts, so every expert runs on every robot, which is what
//     the controller did for argmax too before 2026-12-17 (the baseline, in the same run).
// Both on one thread, robots on flat ground standing still (inference does not depend on the
// state). Prints ms per control step and the ratio.

#include <string>
#include <vector>

namespace mtac::bench {

struct ControllerBenchOptions {
  std::vector<std::string> experts = {"artifacts/policies/bumpy.h5", "artifacts/policies/stairs.h5",
                                      "artifacts/policies/steps.h5"};
  int num_robots = 512;
  int num_steps = 200;
  bool json = false;
};

int RunControllerBench(const ControllerBenchOptions& options);

}  // namespace mtac::bench
