#include "stages/train_expert_continuation.h"

#include "core/config.h"
#include "core/error.h"
#include "core/hdf5_file.h"
#include "core/up_to_date.h"
#include "env/reward_schedule.h"
#include "stages/train_expert_stage.h"

namespace mtac::stages {

std::string ContinuationProblem(const TrainExpertConfig& stored, const TrainExpertConfig& config,
                                long iterations_done) {
  TrainExpertConfig same = stored;
  same.train = config.train;
  same.reward_schedule = config.reward_schedule;
  same.only_positive_rewards_until_iteration = config.only_positive_rewards_until_iteration;
  if (config::ToYaml(same) != config::ToYaml(config))
    return "the policy was trained with another config (only train.* and the schedules of later "
           "iterations may change)";
  const long differs = env::FirstDifferingIteration(
      config.env.rewards.scales, stored.reward_schedule, config.reward_schedule, iterations_done);
  if (differs != 0)
    return "reward_schedule changes the scales of iteration " + std::to_string(differs) +
           ", which the policy has already trained (" + std::to_string(iterations_done) +
           " iterations)";
  for (long iteration = 1; iteration <= iterations_done; ++iteration)
    if (stored.ClipsRewardsAt(iteration) != config.ClipsRewardsAt(iteration))
      return "only_positive_rewards_until_iteration changes the clip of iteration " +
             std::to_string(iteration) + ", which the policy has already trained (" +
             std::to_string(iterations_done) + " iterations)";
  return "";
}

bool ContinuesStoredRun(const std::filesystem::path& out, const TrainExpertConfig& config) {
  if (!std::filesystem::exists(out)) return false;
  try {
    const h5::Reader reader(out);
    const std::string stored_yaml = reader.GetStringAttribute("/", "config_yaml");
    const long iterations_done = reader.ReadScalar<int64_t>("/progress/iteration");
    const TrainExpertConfig stored =
        config::LoadFromText<TrainExpertConfig>(stored_yaml, out.string() + ": config_yaml");
    // The file must be current for its own config: same code version and inputs.
    const Freshness own =
        CheckFreshness(out, TrainExpertHeader(stored, stored_yaml, true, -1)).freshness;
    if (own != Freshness::kUpToDate && own != Freshness::kIncomplete) return false;
    return iterations_done < config.train.max_iterations &&
           ContinuationProblem(stored, config, iterations_done).empty();
  } catch (const Error&) {
    return false;  // not a readable policy file: trained from scratch
  }
}

}  // namespace mtac::stages
