#include "hrl/train_high_config.h"

namespace mtac::hrl {

std::string TrainHighConfig::Validate() const {
  if (experts.size() < 2) return "experts: at least two expert policy files are needed";
  if (episodes.terrain_files.empty())
    return "episodes.terrain_files: at least one terrain file is needed";
  if (episodes.command_speeds_mps.empty())
    return "episodes.command_speeds_mps: at least one speed is needed";
  if (episodes.tile_difficulty_range[1] < episodes.tile_difficulty_range[0])
    return "episodes.tile_difficulty_range: the upper bound is below the lower bound";
  if (const std::string budget =
          ppo.CheckBudget(static_cast<long>(episodes.num_envs_per_terrain) *
                              static_cast<long>(episodes.terrain_files.size()),
                          "episodes.num_envs_per_terrain * (number of terrain files)");
      !budget.empty())
    return budget;
  if (ppo.numerics.precision != "fp32" && controller.selector == "categorical")
    return "ppo.numerics.precision: " + ppo.numerics.precision +
           " is not implemented for controller.selector categorical (its update has its own "
           "products); use fp32";
  return controller.Validate();
}

}  // namespace mtac::hrl
