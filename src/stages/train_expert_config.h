#pragma once
// Configuration of `mtac train-expert` (configs/experts/NAME.yaml): the simulator, the
// environment, PPO and the training schedule. Profiles (configs/profiles/*.yaml, section
// `train_expert`) set the budget; an expert file sets what makes it that expert (terrain,
// rewards, commands).

#include <cstdint>
#include <string>

#include "core/config.h"
#include "env/env_config.h"
#include "rl/ppo_config.h"
#include "sim/sim_config.h"

namespace mtac::stages {

struct TrainSchedule {
  int max_iterations = 1500;  // total PPO iterations (the paper: 1500)
  int save_interval = 50;     // write the policy file every this many iterations (and at the end)
  template <class V>
  void Visit(V& v) {
    v("max_iterations", max_iterations, config::Check::Positive());
    v("save_interval", save_interval, config::Check::Positive());
  }
};

struct TrainExpertConfig {
  std::string name = "expert";  // the policy's name in logs and reports
  uint64_t seed = 1;
  sim::SimConfig sim;
  env::EnvConfig env;
  rl::PpoConfig ppo;
  TrainSchedule train;
  template <class V>
  void Visit(V& v) {
    v("name", name);
    v("seed", seed);
    v("sim", sim);
    v("env", env);
    v("ppo", ppo);
    v("train", train);
  }
  std::string Validate() const;
};

}  // namespace mtac::stages
