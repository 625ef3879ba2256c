#include "hrl/high_level_trainer.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.h"
#include "core/mpi_world.h"
#include "env/evaluation_config.h"
#include "hrl/categorical_policy.h"
#include "hrl/high_level_reward.h"
#include "hrl/semi_mdp_gae.h"
#include "rl/gae.h"
#include "rl/gaussian.h"
#include "sim/robot_data.h"

namespace mtac::hrl {
namespace {

constexpr char kFlatFamily[] = "flat";    // the plane
constexpr char kOtherFamily[] = "other";  // outside every tile (borders)

}  // namespace

HighLevelTrainer::HighLevelTrainer(const TrainHighConfig& config, int num_threads,
                                   rl::DataParallel parallel)
    : config_(config),
      parallel_(parallel),
      actor_ws_(rl::MlpShape{1, {1}, 1}, 1),
      critic_ws_(rl::MlpShape{1, {1}, 1}, 1) {
  // Everything that can fail on bad input is loaded before training starts.
  std::vector<std::filesystem::path> expert_paths(config.experts.begin(), config.experts.end());
  experts_ = std::make_shared<const ExpertSet>(LoadExperts(expert_paths));
  inputs_ = expert_paths;
  const policy::TrainExpertConfig& low = experts_->low_level_config();
  model_ = std::make_shared<const sim::RobotModel>(sim::LoadRobotModel(low.sim));
  dt_s_ = low.sim.dt_s * low.sim.decimation;
  max_episode_steps_ = std::lround(config.episodes.episode_length_s / dt_s_);
  std::map<std::string, int> family_index;
  groups_.resize(config.episodes.terrain_files.size());
  for (size_t k = 0; k < groups_.size(); ++k) {
    Group& g = groups_[k];
    g.file = config.episodes.terrain_files[k];
    g.num_envs = config.episodes.num_envs_per_terrain;
    g.name = g.file == "plane" ? "plane" : std::filesystem::path(g.file).stem().string();
    if (g.file != "plane") {
      g.map = std::make_shared<const terrain::TerrainMap>(terrain::ReadTerrainFile(g.file));
      inputs_.emplace_back(g.file);
      for (const auto& t : g.map->tiles) family_index.emplace(t.family, 0);
      if (g.map->courses.empty())
        g.start_tiles = EpisodeStartTiles(*g.map, config.episodes, g.file);
    } else {
      family_index.emplace(kFlatFamily, 0);
    }
  }
  family_index.emplace(kOtherFamily, 0);
  // This rank's block of the whole batch (rl/ppo.h), cut by the groups.
  for (const Group& g : groups_) num_robots_ += g.num_envs;
  rl::Ppo::LocalEnvs(config.ppo.num_work_shards, num_robots_, parallel, first_robot_,
                     num_local_robots_);
  for (int group_offset = 0; Group & g : groups_) {
    g.total_envs = g.num_envs;
    const int first = std::clamp(first_robot_ - group_offset, 0, g.total_envs);
    const int end = std::clamp(first_robot_ + num_local_robots_ - group_offset, 0, g.total_envs);
    g.first_local = first;
    g.num_envs = end - first;
    g.offset = group_offset + first;
    group_offset += g.total_envs;
  }
  for (auto& [name, index] : family_index) {
    index = static_cast<int>(families_.size());
    families_.push_back(name);
  }
  other_family_ = family_index.at(kOtherFamily);
  if (family_index.count(kFlatFamily)) flat_family_ = family_index.at(kFlatFamily);
  for (size_t k = 0; k < groups_.size(); ++k) {
    Group& g = groups_[k];
    if (g.map)
      for (const auto& t : g.map->tiles) g.tile_family.push_back(family_index.at(t.family));
    if (g.num_envs == 0) continue;  // none of this rank's robots
    const env::EnvConfig env_config =
        env::EvaluationEnvConfig(low.env, g.total_envs, config.episodes.episode_length_s, g.file);
    g.env = std::make_unique<env::LocomotionEnv>(
        env_config, model_, g.map, DeriveSeed(config.seed, "env_group", k), num_threads,
        env::RobotBlock{g.first_local, g.num_envs});
    if (g.env->observation_size() != experts_->policies.front().observation_size)
      throw Error(experts_->paths.front().string() + ": observation size " +
                  std::to_string(experts_->policies.front().observation_size) +
                  " differs from its environment's " + std::to_string(g.env->observation_size()));
    g.controller = std::make_unique<MtacController>(experts_, config.controller, g.num_envs, dt_s_);
    high_observation_size_ = g.controller->high_observation_size();
    high_action_size_ = g.controller->high_action_size();
    g.observations.resize(static_cast<size_t>(g.num_envs) * g.env->observation_size());
    g.actions.resize(static_cast<size_t>(g.num_envs) * g.env->action_size());
    g.rewards.resize(g.num_envs);
    g.dones.resize(g.num_envs);
    g.time_outs.resize(g.num_envs);
  }
  const int obs_size = high_observation_size(), act_size = high_action_size();
  ppo_ = std::make_unique<rl::Ppo>(config.ppo, num_robots_, obs_size, act_size, config.seed,
                                   num_threads, parallel);
  if (config.controller.selector == "categorical")
    categorical_ = std::make_unique<CategoricalPpoUpdate>(*ppo_, experts_->size());
  actor_ws_ = rl::MlpWorkspace(ppo_->model().actor().shape(), num_robots_);
  critic_ws_ = rl::MlpWorkspace(ppo_->model().critic().shape(), num_robots_);
  batch_obs_.resize(static_cast<size_t>(num_robots_) * obs_size);
  batch_action_.resize(act_size);
  cut_decisions_.reserve(num_robots_);
  cut_obs_.resize(static_cast<size_t>(num_robots_) * obs_size);
  durations_.resize(static_cast<size_t>(config.ppo.num_steps_per_env) * num_robots_);
  last_values_.resize(num_robots_);
  robots_.resize(num_robots_);
  for (int i = 0; i < num_robots_; ++i) {
    robots_[i].episode_rng = MakeRng(config.seed, "high_episode", i);
    robots_[i].noise_rng = MakeRng(config.seed, "high_action_noise", i);
  }
  for (Group& g : groups_) {
    if (!g.env) continue;
    for (int j = 0; j < g.num_envs; ++j) {
      RobotState& r = robots_[g.offset + j];
      r.course = SampleEpisodeCourse(g.map.get(), g.start_tiles, config_.episodes, r.episode_rng);
      const double z = StartHeight(g.map.get(), r.course.start_x_m, r.course.start_y_m);
      g.env->SetStartPose(j, Eigen::Vector3d(r.course.start_x_m, r.course.start_y_m, z), 0.0);
      g.env->SetFixedCommand(j, {r.course.speed_mps, 0.0, 0.0, 0.0}, /*track_heading=*/true);
    }
    g.env->Reset();
    for (int j = 0; j < g.num_envs; ++j) {
      RobotState& r = robots_[g.offset + j];
      r.last_x_m = sim::p_GB_G(g.env->batch().data(j)).x();
      g.controller->ResetRobot(j);
    }
    g.env->GetObservations(g.observations);
  }
}

int HighLevelTrainer::FamilyAt(const Group& g, double x_m, double y_m) const {
  if (!g.map) return flat_family_;
  const int tile = terrain::TileAt(*g.map, x_m, y_m);
  return tile < 0 ? other_family_ : g.tile_family[static_cast<size_t>(tile)];
}

void HighLevelTrainer::StartEpisode(Group& g, int local) {
  RobotState& r = robots_[g.offset + local];
  r.course = SampleEpisodeCourse(g.map.get(), g.start_tiles, config_.episodes, r.episode_rng);
  const double z = StartHeight(g.map.get(), r.course.start_x_m, r.course.start_y_m);
  g.env->SetStartPose(local, Eigen::Vector3d(r.course.start_x_m, r.course.start_y_m, z), 0.0);
  g.env->SetFixedCommand(local, {r.course.speed_mps, 0.0, 0.0, 0.0}, /*track_heading=*/true);
  g.env->RestartEpisode(local);
  g.controller->ResetRobot(local);
  r.episode_steps = 0;
  r.episode_return = 0.0;
  r.last_x_m = sim::p_GB_G(g.env->batch().data(local)).x();
}

void HighLevelTrainer::FinishTransition(RobotState& r, int robot, bool done, float next_value) {
  if (r.row < 0) return;
  rl::RolloutStorage& s = ppo_->storage();
  s.rewards[r.row] = static_cast<float>(r.reward_sum);
  s.dones[r.row] = done;
  durations_[r.row] = r.duration_steps;
  ++r.recorded;
  if (r.recorded == s.num_steps()) last_values_[robot] = done ? 0.0f : next_value;
  r.row = -1;
}

void HighLevelTrainer::DecideDue(Group& g, IterationCounts& counts) {
  const std::vector<int>& due = g.controller->FindDueRobots(*g.env, g.observations);
  if (due.empty()) return;
  const int obs_size = high_observation_size(), act_size = high_action_size();
  const int n = static_cast<int>(due.size());
  for (int r = 0; r < n; ++r) {
    const auto row = g.controller->high_observation(due[r]);
    std::copy(row.begin(), row.end(), batch_obs_.begin() + static_cast<size_t>(r) * obs_size);
  }
  const rl::ActorCritic& model = ppo_->model();
  const float* std = model.action_std();
  rl::RolloutStorage& s = ppo_->storage();
  for (int r = 0; r < n; ++r) {
    // One row at a time, as policy/policy_inference.h: a batched product would make a robot's
    // decision depend, in its last bits, on which robots are due with it (and, under mpirun, on
    // which of them this rank holds).
    const rl::ConstMatrixMap input(batch_obs_.data() + static_cast<size_t>(r) * obs_size, 1,
                                   obs_size);
    model.actor().Forward(model.params(), input, actor_ws_);
    model.critic().Forward(model.params(), input, critic_ws_);
    const float* mean = actor_ws_.output().data();
    const int local = due[r];
    const int robot = g.offset + local;
    RobotState& st = robots_[robot];
    const float value = critic_ws_.output()(0, 0);
    FinishTransition(st, robot, /*done=*/false, value);
    if (categorical_) {  // [one-hot(k), u]: k ~ softmax(logits), u ~ N(mu, s^2)
      const int E = experts_->size();
      const int k = SampleCategorical(std::span<const float>(mean, E), st.noise_rng);
      for (int j = 0; j < E; ++j) batch_action_[j] = j == k ? 1.0f : 0.0f;
      for (int j = E; j < act_size; ++j)
        batch_action_[j] = mean[j] + std[j] * static_cast<float>(st.noise_rng.Normal());
    } else {
      for (int k = 0; k < act_size; ++k)
        batch_action_[k] = mean[k] + std[k] * static_cast<float>(st.noise_rng.Normal());
    }
    if (st.recorded < s.num_steps()) {
      st.row = static_cast<int64_t>(st.recorded) * num_robots_ + robot;
      std::copy(batch_obs_.begin() + static_cast<size_t>(r) * obs_size,
                batch_obs_.begin() + static_cast<size_t>(r + 1) * obs_size, s.observation(st.row));
      std::copy(batch_action_.begin(), batch_action_.end(), s.action(st.row));
      for (int k = 0; k < act_size; ++k) s.action_mean(st.row)[k] = mean[k];
      s.values[st.row] = value;
      s.log_probs[st.row] = static_cast<float>(
          categorical_
              ? CategoricalLogProb(batch_action_,
                                   std::span<const float>(s.action_mean(st.row), act_size),
                                   std::span<const float>(std, act_size), experts_->size())
              : rl::GaussianLogProb(batch_action_.data(), s.action_mean(st.row), std, act_size));
      st.reward_sum = 0.0;
      st.discount = 1.0;
      st.duration_steps = 0;
    }
    g.controller->Decide(local, batch_action_);
    ++counts.decisions;
    counts.robots[robot].duration_steps += g.controller->decision(local).duration_steps;
  }
}

void HighLevelTrainer::AfterStep(Group& g, int group_index, IterationCounts& counts) {
  bool restarted = false;
  for (int j = 0; j < g.num_envs; ++j) {
    const int robot = g.offset + j;
    RobotState& r = robots_[robot];
    const sim::RobotData& d = g.env->batch().data(j);
    const Eigen::Vector3d p = sim::p_GB_G(d);
    const Eigen::Vector3d v_GB_B = sim::BaseTwistInBase(d).v_GB_B;
    ++r.episode_steps;
    // The environment never times out before episode_length_s: its dones are falls.
    const eval::TrialOutcome outcome = JudgeEpisodeStep(r.course, p.x(), p.y(), g.dones[j] != 0,
                                                        r.episode_steps, max_episode_steps_);
    const bool fell = outcome == eval::TrialOutcome::kFell;
    const bool reached = outcome == eval::TrialOutcome::kFinished;
    const bool out = outcome == eval::TrialOutcome::kLeftCourse;
    const bool time_out = outcome == eval::TrialOutcome::kTimedOut;
    HighLevelStepInputs in;
    in.progress_m = fell ? 0.0 : p.x() - r.last_x_m;
    const double ex = r.course.speed_mps - v_GB_B.x(), ey = -v_GB_B.y();
    in.lin_vel_error_sq = ex * ex + ey * ey;
    in.fell = fell || out;
    in.reached_goal = reached;
    in.dt_s = dt_s_;
    const double reward = HighLevelStepReward(config_.reward, in);
    r.last_x_m = p.x();
    r.episode_return += reward;
    if (r.row >= 0) {
      r.reward_sum += r.discount * reward;
      r.discount *= config_.ppo.gamma;
    }
    ++r.duration_steps;
    ++counts.control_steps;
    if (!fell) counts.robots[robot].sum_lin_vel_error_mps += std::sqrt(in.lin_vel_error_sq);
    const int expert = g.controller->decision(j).expert;
    ++counts.family_expert_steps[FamilyAt(g, p.x(), p.y())][expert];
    if (fell || reached || out || time_out) {
      if (time_out && r.row >= 0) {  // cut by the time limit: bootstrap with V(s_cut), below
        const int size = high_observation_size();
        g.controller->BuildHighObservation(
            *g.env, g.observations, j,
            std::span<float>(cut_obs_).subspan(cut_decisions_.size() * size, size));
        cut_decisions_.push_back({r.row, r.discount});
      }
      FinishTransition(r, robot, /*done=*/true, 0.0f);
      ++counts.episodes;
      ++counts.group_episodes[group_index];
      counts.robots[robot].sum_return += r.episode_return;
      counts.successes += reached;
      counts.group_successes[group_index] += reached;
      counts.falls += fell || out;
      counts.time_outs += time_out;
      if (reached) counts.robots[robot].sum_time_to_goal_s += r.episode_steps * dt_s_;
      StartEpisode(g, j);
      restarted = true;
    }
  }
  BootstrapTimeOuts();
  if (restarted) g.env->GetObservations(g.observations);
}

// A decision cut by the episode's time limit is stored as done, its return completed with the
// critic's value of the state where it was cut: R_k += gamma^tau V(s_cut) (rsl_rl's time-out
// bootstrap, over a decision).
void HighLevelTrainer::BootstrapTimeOuts() {
  if (cut_decisions_.empty()) return;
  const int n = static_cast<int>(cut_decisions_.size());
  const int size = high_observation_size();
  const rl::ActorCritic& model = ppo_->model();
  rl::RolloutStorage& s = ppo_->storage();
  for (int k = 0; k < n; ++k) {  // row by row, as in DecideDue
    model.critic().Forward(
        model.params(),
        rl::ConstMatrixMap(cut_obs_.data() + static_cast<size_t>(k) * size, 1, size), critic_ws_);
    s.rewards[cut_decisions_[k].row] +=
        static_cast<float>(cut_decisions_[k].discount * critic_ws_.output()(0, 0));
  }
  cut_decisions_.clear();
}

std::vector<double> HighLevelTrainer::RunIteration(
    const std::function<double()>& wall_time_s,
    const std::function<void(const rl::RolloutStorage&)>& on_rollout) {
  const auto t0 = std::chrono::steady_clock::now();
  const int num_experts = experts_->size();
  IterationCounts counts;
  counts.group_episodes.assign(groups_.size(), 0);
  counts.group_successes.assign(groups_.size(), 0);
  counts.family_expert_steps.assign(families_.size(), std::vector<long>(num_experts, 0));
  counts.robots.assign(static_cast<size_t>(num_robots_), RobotSums{});
  // Every robot decides afresh at the start of an iteration (the previous iteration's last,
  // unrecorded decisions are cut), then records its first num_steps_per_env decisions.
  for (Group& g : groups_)
    for (int j = 0; j < g.num_envs; ++j) g.controller->ForceDecision(j);
  for (RobotState& r : robots_) {
    r.row = -1;
    r.recorded = 0;
  }
  const int K = ppo_->storage().num_steps();
  // Every rank steps until the robots of every rank have recorded their decisions.
  auto all_recorded = [&] {
    bool done = true;
    for (int i = first_robot_; i < first_robot_ + num_local_robots_; ++i)
      done &= robots_[i].recorded >= K;
    return !mpi::AnyTrue(!done);
  };
  while (!all_recorded()) {
    for (size_t k = 0; k < groups_.size(); ++k) {
      Group& g = groups_[k];
      if (!g.env) continue;
      DecideDue(g, counts);
      g.controller->ComputeActions(*g.env, g.observations, g.actions);
      g.env->Step(g.actions, {g.observations, g.rewards, g.dones, g.time_outs});
      AfterStep(g, static_cast<int>(k), counts);
    }
  }
  ExchangeIteration(counts);
  const auto t1 = std::chrono::steady_clock::now();
  // Semi-MDP returns and advantages, then rsl_rl's PPO update on the decisions.
  rl::RolloutStorage& s = ppo_->storage();
  if (on_rollout) on_rollout(s);
  std::copy(ppo_->model().action_std(), ppo_->model().action_std() + s.action_size(),
            s.action_std.begin());
  SemiMdpGaeInputs in;
  in.num_decisions = K;
  in.num_envs = num_robots_;
  in.rewards = s.rewards.data();
  in.durations = durations_.data();
  in.dones = s.dones.data();
  in.values = s.values.data();
  in.last_values = last_values_.data();
  in.gamma = config_.ppo.gamma;
  in.lam = config_.ppo.lam;
  ComputeSemiMdpGae(in, s.advantages.data(), s.returns.data());
  rl::NormalizeAdvantages(s.advantages.data(), s.num_transitions());
  const rl::UpdateStats update = categorical_ ? categorical_->Update(*ppo_) : ppo_->Update();
  ++iteration_;
  const auto t2 = std::chrono::steady_clock::now();

  const double collection_s = std::chrono::duration<double>(t1 - t0).count();
  const double learning_s = std::chrono::duration<double>(t2 - t1).count();
  return LogRow(counts, update, collection_s, learning_s, wall_time_s());
}

}  // namespace mtac::hrl
