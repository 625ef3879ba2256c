#include "policy/train_expert_continuation.h"

#include "core/config.h"
#include "core/error.h"
#include "core/hdf5_file.h"
#include "core/up_to_date.h"
#include "core/yaml_difference.h"
#include "env/rewards.h"
#include "policy/policy_file.h"

namespace mtac::policy {

std::string ContinuationProblem(const TrainExpertConfig& stored, const TrainExpertConfig& config,
                                long iterations_done) {
  TrainExpertConfig same = stored;
  same.train = config.train;
  same.reward_schedule = config.reward_schedule;
  same.only_positive_rewards_until_iteration = config.only_positive_rewards_until_iteration;
  const YamlDifference d = FirstYamlDifference(config::ToYaml(config), config::ToYaml(same));
  if (!d.path.empty())
    return "the policy was trained with another config: " + d.path + " is " + d.a + " here, " +
           d.b +
           " in the file (only train.* and the schedules of later iterations "
           "may change)";
  const std::string trained =
      ", which the policy has already trained (" + std::to_string(iterations_done) + " iterations)";
  for (long iteration = 1; iteration <= iterations_done; ++iteration) {
    const env::RewardConfig a = stored.RewardsAt(iteration), b = config.RewardsAt(iteration);
    if (env::ScalesOf(a.scales) != env::ScalesOf(b.scales))
      return "reward_schedule changes the scales of iteration " + std::to_string(iteration) +
             trained;
    if (a.only_positive_rewards != b.only_positive_rewards)
      return "only_positive_rewards_until_iteration changes the clip of iteration " +
             std::to_string(iteration) + trained;
  }
  return "";
}

std::string ResumeProblem(const h5::Reader& reader, const TrainExpertConfig& config) {
  const std::string stored_yaml = reader.GetStringAttribute("/", "config_yaml");
  const TrainExpertConfig stored = config::LoadStoredConfig<TrainExpertConfig>(
      stored_yaml, reader.path().string() + ": config_yaml");
  // The file must be current for its own config: same stage and schema versions, same inputs.
  const FreshnessCheck own =
      CheckFreshness(reader.path(), TrainExpertHeader(stored, stored_yaml, true, -1));
  if (own.freshness != Freshness::kUpToDate && own.freshness != Freshness::kIncomplete)
    return "it was written by another stage version or from other inputs (" + own.reason + ")";
  return ContinuationProblem(stored, config, reader.ReadScalar<int64_t>("/progress/iteration"));
}

std::string StoredRunProblem(const std::filesystem::path& out, const TrainExpertConfig& config) {
  if (!std::filesystem::exists(out)) return "no such file";
  try {
    const h5::Reader reader(out);
    const long iterations_done = reader.ReadScalar<int64_t>("/progress/iteration");
    if (iterations_done >= config.train.max_iterations)
      return "it has " + std::to_string(iterations_done) + " iterations, train.max_iterations is " +
             std::to_string(config.train.max_iterations);
    return ResumeProblem(reader, config);
  } catch (const Error& e) {
    return std::string("not a readable policy file: ") + e.what();
  }
}

}  // namespace mtac::policy
