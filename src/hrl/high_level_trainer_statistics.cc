// HighLevelTrainer's iteration statistics: the counts and per-robot sums of the rollout, combined
// across the ranks of a data-parallel run in robot order, and the log row made of them.

#include <algorithm>

#include "core/mpi_world.h"
#include "hrl/high_level_trainer.h"

namespace mtac::hrl {

void HighLevelTrainer::ExchangeIteration(IterationCounts& counts) {
  if (parallel_.size > 1) {
    ppo_->ExchangeRollout();
    // This rank's robots: their K durations and last value; every rank's, in robot order.
    const int K = ppo_->storage().num_steps();
    std::vector<double> mine;
    std::vector<int64_t> my_counts = {counts.episodes,  counts.successes,     counts.falls,
                                      counts.time_outs, counts.control_steps, counts.decisions};
    for (int i = first_robot_; i < first_robot_ + num_local_robots_; ++i) {
      for (int t = 0; t < K; ++t)
        mine.push_back(durations_[static_cast<size_t>(t) * num_robots_ + i]);
      mine.push_back(last_values_[i]);
      const RobotSums& r = counts.robots[i];
      mine.insert(mine.end(), {r.sum_return, r.sum_time_to_goal_s, r.sum_lin_vel_error_mps,
                               static_cast<double>(r.duration_steps)});
    }
    for (const auto* v : {&counts.group_episodes, &counts.group_successes})
      my_counts.insert(my_counts.end(), v->begin(), v->end());
    for (const auto& f : counts.family_expert_steps)
      my_counts.insert(my_counts.end(), f.begin(), f.end());
    const std::vector<double> all = mpi::AllGather(mine);
    const size_t width = static_cast<size_t>(K) + 5;
    for (int i = 0; i < num_robots_; ++i) {  // the blocks are in robot order
      const double* v = all.data() + static_cast<size_t>(i) * width;
      for (int t = 0; t < K; ++t)
        durations_[static_cast<size_t>(t) * num_robots_ + i] = static_cast<int32_t>(v[t]);
      last_values_[i] = static_cast<float>(v[K]);
      counts.robots[i] = {v[K + 1], v[K + 2], v[K + 3], static_cast<long>(v[K + 4])};
    }
    const std::vector<int64_t> all_counts = mpi::AllGather(my_counts);
    IterationCounts total;
    total.group_episodes.assign(groups_.size(), 0);
    total.group_successes.assign(groups_.size(), 0);
    total.family_expert_steps = counts.family_expert_steps;
    for (auto& f : total.family_expert_steps) std::fill(f.begin(), f.end(), 0);
    const size_t n = my_counts.size();
    for (size_t at = 0; at < all_counts.size(); at += n) {
      const int64_t* c = all_counts.data() + at;
      total.episodes += c[0];
      total.successes += c[1];
      total.falls += c[2];
      total.time_outs += c[3];
      total.control_steps += c[4];
      total.decisions += c[5];
      size_t k = 6;
      for (auto* v : {&total.group_episodes, &total.group_successes})
        for (long& x : *v) x += c[k++];
      for (auto& f : total.family_expert_steps)
        for (long& x : f) x += c[k++];
    }
    total.robots = std::move(counts.robots);
    counts = std::move(total);
  }
  for (const RobotSums& r : counts.robots) {
    counts.sum_return += r.sum_return;
    counts.sum_time_to_goal_s += r.sum_time_to_goal_s;
    counts.sum_lin_vel_error_mps += r.sum_lin_vel_error_mps;
    counts.sum_duration_s += r.duration_steps * dt_s_;
  }
}

std::vector<std::string> HighLevelTrainer::LogColumns() const {
  std::vector<std::string> c = {"iteration",         "mean_return",     "success_rate",
                                "fall_rate",         "time_out_rate",   "time_to_goal_s",
                                "lin_vel_error_mps", "mean_duration_s", "episodes"};
  for (const Group& g : groups_) c.push_back("success_rate_" + g.name);
  for (const auto& name : experts_->names) c.push_back("expert_share_" + name);
  for (const auto& family : families_)
    for (const auto& name : experts_->names) c.push_back("share_" + family + "_" + name);
  for (const char* s :
       {"surrogate_loss", "value_loss", "entropy", "kl", "learning_rate", "action_std",
        "collection_time_s", "learning_time_s", "steps_per_s", "wall_time_s"})
    c.push_back(s);
  return c;
}

std::vector<double> HighLevelTrainer::LogRow(const IterationCounts& counts,
                                             const rl::UpdateStats& update, double collection_s,
                                             double learning_s, double wall_time_s) const {
  const int num_experts = experts_->size();
  const double episodes = std::max<long>(counts.episodes, 1);
  const double steps = std::max<long>(counts.control_steps, 1);
  std::vector<double> row = {static_cast<double>(iteration_),
                             counts.sum_return / episodes,
                             counts.successes / episodes,
                             counts.falls / episodes,
                             counts.time_outs / episodes,
                             counts.successes ? counts.sum_time_to_goal_s / counts.successes : 0.0,
                             counts.sum_lin_vel_error_mps / steps,
                             counts.decisions ? counts.sum_duration_s / counts.decisions : 0.0,
                             static_cast<double>(counts.episodes)};
  for (size_t k = 0; k < groups_.size(); ++k)
    row.push_back(counts.group_episodes[k]
                      ? static_cast<double>(counts.group_successes[k]) / counts.group_episodes[k]
                      : 0.0);
  for (int e = 0; e < num_experts; ++e) {
    long n = 0;
    for (const auto& f : counts.family_expert_steps) n += f[e];
    row.push_back(n / steps);
  }
  for (const auto& f : counts.family_expert_steps) {
    long total = 0;
    for (long n : f) total += n;
    for (long n : f) row.push_back(total ? static_cast<double>(n) / total : 0.0);
  }
  for (double v :
       {update.mean_surrogate_loss, update.mean_value_loss, update.mean_entropy, update.mean_kl,
        update.learning_rate, ppo_->model().mean_action_std(), collection_s, learning_s,
        counts.control_steps / (collection_s + learning_s), wall_time_s})
    row.push_back(v);
  return row;
}

}  // namespace mtac::hrl
