#pragma once
// Configuration of `mtac train-expert` (configs/experts/NAME.yaml): the simulator, the
// environment, PPO and the training schedule. Profiles (configs/profiles/*.yaml, section
// `train_expert`) set the budget; an expert file sets what makes it that expert (terrain,
// rewards, commands).

#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "core/config.h"
#include "env/env_config.h"
#include "env/reward_schedule.h"
#include "rl/ppo_config.h"
#include "sim/sim_config.h"

namespace mtac::policy {

struct TrainSchedule {
  int max_iterations = 1500;  // total PPO iterations (the paper: 1500)
  int save_interval = 50;     // write the policy file every this many iterations (and at the end)
  template <class V>
  void Visit(V& v) {
    v("max_iterations", max_iterations, config::Check::Range(1, 10000000));
    v("save_interval", save_interval, config::Check::Range(1, 10000000));
  }
};

struct TrainExpertConfig {
  std::string name = "expert";  // the policy's name in logs and reports
  uint64_t seed = 1;
  sim::SimConfig sim;
  env::EnvConfig env;
  rl::PpoConfig ppo;
  TrainSchedule train;
  // Reward scales that change with the iteration (env/reward_schedule.h); empty: fixed scales.
  std::vector<env::RewardScaleRamp> reward_schedule;
  // The last iteration whose rewards are clipped at zero (env.rewards.only_positive_rewards);
  // later ones use the plain sum, so that penalties the clip hides (a touch-down's air-time
  // penalty outweighs a step's positive terms) reach a policy that already walks. 0: the clip
  // of env.rewards holds for the whole run.
  int only_positive_rewards_until_iteration = 0;
  template <class V>
  void Visit(V& v) {
    v("name", name, config::Check::FileName());
    v("seed", seed);
    v("sim", sim);
    v("env", env);
    v("ppo", ppo);
    v("train", train);
    // Written only when set, so that the YAML (and the fingerprint) of every config without a
    // schedule is what it was before the key existed.
    if constexpr (std::is_same_v<V, config::YamlWriter>) {
      if (!reward_schedule.empty()) v("reward_schedule", reward_schedule);
      if (only_positive_rewards_until_iteration != 0)
        v("only_positive_rewards_until_iteration", only_positive_rewards_until_iteration);
    } else {
      v("reward_schedule", reward_schedule);
      v("only_positive_rewards_until_iteration", only_positive_rewards_until_iteration,
        config::Check::NonNegative());
    }
  }
  std::string Validate() const;
  // The reward settings in force during iteration `iteration` (1-based): env.rewards with the
  // scales of reward_schedule and the clip of only_positive_rewards_until_iteration.
  env::RewardConfig RewardsAt(long iteration) const;
};

}  // namespace mtac::policy
