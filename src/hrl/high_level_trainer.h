#pragma once
// Algorithm 2's learner (docs/high_level.md): PPO over the MTAC controller's high-level
// decisions with the experts frozen. Robots are grouped by terrain file, each group with its own
// environment and controller; every iteration collects num_steps_per_env decisions per robot
// (semi-MDP transitions: a decision's reward is the discounted sum over its tau control steps),
// computes returns and advantages with gamma^tau (hrl/semi_mdp_gae.h) and runs the PPO update
// (the Gaussian learner's, or the categorical selector's). Episodes are those of
// hrl/high_level_task.h. Save and Load (high_level_trainer_state.cc) make a resumed run
// bit-identical to an uninterrupted one.
//
// Data-parallel (docs/cluster.md, rl/ppo.h): rank r of N holds the robots of its PPO shards, a
// block that may span several groups; a group's environment and controller on a rank hold only
// that rank's robots of the group. A rank decides and steps its own robots until every rank's
// robots have recorded their decisions, the decisions are exchanged, and the update is the one
// process's. Statistics are kept per robot and added in robot order, so N ranks give the bits of
// one process with the same ppo.num_work_shards.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/hdf5_file.h"
#include "core/rng.h"
#include "env/locomotion_env.h"
#include "hrl/categorical_ppo_update.h"
#include "hrl/expert_set.h"
#include "hrl/high_level_task.h"
#include "hrl/mtac_controller.h"
#include "hrl/train_high_config.h"
#include "rl/mlp.h"
#include "rl/ppo.h"
#include "sim/robot_model.h"
#include "terrain/terrain_file.h"

namespace mtac::hrl {

class HighLevelTrainer {
 public:
  // Loads the experts and terrain files (errors name the file) and starts every robot's first
  // episode (this rank's robots, under mpirun).
  HighLevelTrainer(const TrainHighConfig& config, int num_threads, rl::DataParallel parallel = {});

  // One PPO iteration: collection, then the update. Returns the log row of LogColumns(), its
  // wall_time_s from `wall_time_s`. `on_rollout` (tests) sees the recorded decisions before the
  // returns are computed.
  std::vector<double> RunIteration(
      const std::function<double()>& wall_time_s,
      const std::function<void(const rl::RolloutStorage&)>& on_rollout);
  std::vector<std::string> LogColumns() const;
  // The learner, environments, controllers' histories, episodes and random streams, under
  // /learner and /trainer_state. Under mpirun every rank calls GatherState before rank 0 saves.
  void Save(h5::Writer& w) const;
  void Load(const h5::Reader& r);
  void GatherState();

  int64_t iteration() const { return iteration_; }
  const std::vector<std::filesystem::path>& inputs() const { return inputs_; }
  const ExpertSet& experts() const { return *experts_; }
  // The high-level networks being trained.
  const rl::ActorCritic& model() const { return ppo_->model(); }
  int high_observation_size() const { return high_observation_size_; }
  int high_action_size() const { return high_action_size_; }

 private:
  // Robots on one terrain file with their environment and controller.
  struct Group {
    std::string name;  // the terrain file's stem, or "plane"
    std::string file;
    std::shared_ptr<const terrain::TerrainMap> map;
    std::vector<terrain::Tile> start_tiles;  // curricula: tiles episodes may start from
    std::vector<int> tile_family;            // per map tile, index into the family list
    // This rank's robots of the group: [first_local, first_local + num_envs) of its total_envs
    // (all on one process), the first of them robot `offset` of the whole batch. Without any,
    // env and controller are null.
    std::unique_ptr<env::LocomotionEnv> env;
    std::unique_ptr<MtacController> controller;
    int offset = 0;
    int num_envs = 0;
    int first_local = 0;
    int total_envs = 0;
    std::vector<float> observations, actions, rewards;
    std::vector<uint8_t> dones, time_outs;
  };
  // The episode and the pending high-level transition of one robot.
  struct RobotState {
    Rng episode_rng;
    Rng noise_rng;
    EpisodeCourse course;
    long episode_steps = 0;
    double last_x_m = 0.0;
    double episode_return = 0.0;
    // The transition of the current decision, recorded at storage row `row` (-1: not recorded).
    int64_t row = -1;
    double reward_sum = 0.0;
    double discount = 1.0;
    int duration_steps = 0;
    int recorded = 0;  // transitions recorded this iteration
  };
  // Sums over one iteration: counts, and per robot (RobotSums, added in robot order) the sums
  // of non-integers.
  struct RobotSums {
    double sum_return = 0.0, sum_time_to_goal_s = 0.0, sum_lin_vel_error_mps = 0.0;
    long duration_steps = 0;  // of the decisions taken
  };
  struct IterationCounts {
    long episodes = 0, successes = 0, falls = 0, time_outs = 0;
    double sum_return = 0.0, sum_time_to_goal_s = 0.0;
    long control_steps = 0;
    double sum_lin_vel_error_mps = 0.0;
    long decisions = 0;
    double sum_duration_s = 0.0;
    std::vector<long> group_episodes, group_successes;
    std::vector<std::vector<long>> family_expert_steps;  // [family][expert]
    std::vector<RobotSums> robots;                       // (num robots of the batch)
  };
  // A decision cut by the time limit this step: its storage row and the discount gamma^tau from
  // the decision's start to the cut.
  struct CutDecision {
    int64_t row;
    double discount;
  };

  void StartEpisode(Group& g, int local);
  int FamilyAt(const Group& g, double x_m, double y_m) const;
  void DecideDue(Group& g, IterationCounts& counts);
  void AfterStep(Group& g, int group_index, IterationCounts& counts);
  void FinishTransition(RobotState& r, int robot, bool done, float next_value);
  void BootstrapTimeOuts();
  // Data-parallel: every rank's recorded decisions (durations, last values) and counts on every
  // rank; then the robots' sums are added in robot order. One process: only the sums.
  void ExchangeIteration(IterationCounts& counts);
  // This rank's part of the trainer state (all of it on one process); with `split_history`, a
  // controller history as its counts and values (GatherState merges them).
  void SaveBlock(h5::Writer& w, bool split_history) const;
  std::vector<double> LogRow(const IterationCounts& counts, const rl::UpdateStats& update,
                             double collection_s, double learning_s, double wall_time_s) const;

  TrainHighConfig config_;
  rl::DataParallel parallel_;
  int first_robot_ = 0, num_local_robots_ = 0;  // this rank's block of the batch
  int high_observation_size_ = 0, high_action_size_ = 0;
  std::vector<std::string> gathered_;  // rank 0: every rank's SaveBlock file, by GatherState
  std::shared_ptr<const ExpertSet> experts_;
  std::shared_ptr<const sim::RobotModel> model_;
  std::vector<std::filesystem::path> inputs_;
  std::vector<std::string> families_;  // terrain families, sorted, with "flat" and "other"
  int flat_family_ = -1, other_family_ = -1;
  std::vector<Group> groups_;
  int num_robots_ = 0;
  double dt_s_ = 0.02;
  long max_episode_steps_ = 0;
  std::unique_ptr<rl::Ppo> ppo_;
  std::unique_ptr<CategoricalPpoUpdate> categorical_;  // the categorical selector's update
  std::vector<RobotState> robots_;
  std::vector<int32_t> durations_;  // (num_steps x num_robots) tau of each stored transition
  std::vector<float> last_values_;  // (num_robots)
  rl::MlpWorkspace actor_ws_, critic_ws_;
  std::vector<float> batch_obs_;     // (num_robots x high observation size)
  std::vector<float> batch_action_;  // (high action size)
  std::vector<CutDecision> cut_decisions_;
  std::vector<float> cut_obs_;  // (num_robots x high observation size), at the cuts
  int64_t iteration_ = 0;
};

}  // namespace mtac::hrl
