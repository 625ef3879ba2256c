#pragma once
// The locomotion environment: a batch of simulated quadrupeds on one terrain, tracking velocity
// commands (legged_gym's LeggedRobot, docs/previous_work.md, sections 1.6-4), behind the VecEnv
// interface.
//
// Per step (docs/previous_work.md, section 2.8): clip actions, set PD targets, one control step
// of the simulator, then for each robot: command resampling and heading, pushes, terminations
// (base contact; time-out flagged separately), rewards, resets of ended episodes (curriculum, new
// state, new command), and the observation of the (possibly new) state. Every robot draws from
// its own stream MakeRng(seed, "env", robot), so results never depend on the thread count.

#include <array>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/hdf5_file.h"
#include "core/rng.h"
#include "env/env_config.h"
#include "env/env_statistics.h"
#include "env/feet_air_time.h"
#include "env/rewards.h"
#include "env/vec_env.h"
#include "sim/external_physics.h"
#include "sim/robot_batch.h"
#include "terrain/terrain_file.h"

namespace mtac::env {

// Robots [first, first + count) of the config's num_envs: data-parallel training gives each rank
// one block (docs/cluster.md). Every robot keeps its index in the whole batch: its random stream,
// its terrain column and its row in a saved state are those of the unsplit run. count -1: all.
struct RobotBlock {
  int first = 0;
  int count = -1;
};

class LocomotionEnv final : public VecEnv {
 public:
  // `terrain` may be null for config.terrain.file == "plane". Throws mtac::Error for bad sizes.
  LocomotionEnv(const EnvConfig& config, std::shared_ptr<const sim::RobotModel> model,
                std::shared_ptr<const terrain::TerrainMap> terrain, uint64_t seed, int num_threads,
                RobotBlock block = {});

  // The robots of this block; indices i below are within the block.
  int num_envs() const override { return num_robots_; }
  int first_env() const override { return first_robot_; }
  int total_envs() const override { return config_.num_envs; }
  int observation_size() const override { return observation_size_; }
  int action_size() const override { return num_dofs_; }
  void Reset() override;
  void GetObservations(std::span<float> observations) const override;
  void Step(std::span<const float> actions, const StepOutput& output) override;

  // Fixes robot `i`'s command (evaluation, play); a fixed command is never resampled. With
  // `track_heading`, its yaw rate is set every step by the heading controller from
  // command.heading_rad (as legged_gym's heading mode), so the robot keeps facing that way.
  void SetFixedCommand(int i, const Command& command, bool track_heading = false);
  // Starts robot `i` at a given position (G) and yaw instead of a tile origin (evaluation).
  void SetStartPose(int i, const Eigen::Vector3d& p_GB_G, double yaw_rad);
  // Ends robot `i`'s episode now and starts a new one (its start pose and command as set), as an
  // automatic reset would; the next GetObservations() shows its new state (train-high: a robot
  // that reached its goal starts the next course).
  void RestartEpisode(int i);
  // Evaluation: an inactive robot is neither simulated nor observed; Step() leaves its state,
  // observation and statistics as they are and reports it with reward 0 and not done. Training
  // keeps every robot active.
  void SetActive(int i, bool active) { batch_.SetActive(i, active); }
  bool active(int i) const { return batch_.active(i); }
  // Evaluation and play: another engine steps the robots (sim/external_physics.h; the sim-to-sim
  // check), built for this environment's batch.
  void UseExternalPhysics(std::unique_ptr<sim::ExternalPhysics> physics) {
    batch_.set_external_physics(std::move(physics));
  }

  EnvStatistics TakeStatistics();
  // The same as numbers (env_statistics.h), for statistics gathered from several blocks; a
  // CombineStatistics of every block's parts in robot order equals TakeStatistics() of one
  // environment of all the robots.
  StatisticsParts TakeStatisticsParts();
  // The complete state of every robot and of the simulator (env_state_io.cc), so that training
  // resumed from a checkpoint continues exactly as the uninterrupted run. LoadState expects an
  // environment built with the same config, model and terrain; a block saves its own robots'
  // rows and loads its rows from the state of the whole batch (MergeBlockStates). Layout
  // kEnvStateLayoutVersion (docs/checkpoint_schema.md): one named dataset per quantity; LoadState
  // also reads layout 1, which packed the per-robot scalars into unnamed matrix columns.
  void SaveState(h5::Writer& writer, const std::string& group) const;
  void LoadState(const h5::Reader& reader, const std::string& group);
  // The state of the whole batch from the states its blocks saved under `group` (one reader per
  // block, in robot order), as one environment of all the robots saves it.
  static void MergeBlockStates(const std::vector<const h5::Reader*>& blocks,
                               const std::string& group, h5::Writer& out);
  const EnvConfig& config() const { return config_; }
  // Replaces the reward settings from the next step on (a reward curriculum: scales that change
  // with the iteration, the clip at zero ending; policy/train_expert_config.h RewardsAt).
  void SetRewards(const RewardConfig& rewards) { config_.rewards = rewards; }
  int num_terrain_levels() const;
  const sim::RobotBatch& batch() const { return batch_; }
  // The terrain the robots walk on; null on the plane.
  const terrain::TerrainMap* terrain() const { return terrain_.get(); }
  double dt_s() const { return dt_s_; }
  int terrain_level(int i) const { return robots_[i].level; }
  const Command& command(int i) const { return robots_[i].command; }
  // Feet in contact (vertical force above the threshold) after the last step, (num_feet).
  const std::vector<uint8_t>& foot_contacts(int i) const { return robots_[i].foot_contact; }
  // Air time of each foot that touched down in the last step (the feet-air-time reward's t_air),
  // 0 for the others, (num_feet).
  const std::vector<double>& touchdown_air_times_s(int i) const {
    return robots_[i].air_time.last_swing_times_s();
  }
  // Whether robot `i`'s last step ended its episode because the simulated state ran away
  // (non-finite or implausible speeds) rather than by a termination condition.
  bool sim_failed(int i) const { return robots_[i].sim_failed; }
  // Torques (N m, DOF order) the PD law applies at the end of the last step.
  std::span<const double> torques(int i) const { return robots_[i].torque_Nm; }

  // Times Step()'s phases into `profile` (core/phase_profile.h) from now on; null stops timing.
  void set_phase_profile(PhaseProfile* profile) {
    profile_ = profile;
    batch_.set_phase_profile(profile);
  }
  // Restarts the batch's contact-work counters (sim/contact_work.h), for the benchmarks.
  void ResetContactWork() { batch_.ResetContactWork(); }

  static constexpr int kEnvStateLayoutVersion = 2;

 private:
  void LoadNamedRobotState(const h5::Reader& reader, const std::string& group);
  void LoadPackedRobotState(const h5::Reader& reader, const std::string& group);
  struct Robot {
    Rng rng;
    int level = 0;   // terrain row
    int column = 0;  // terrain column
    Eigen::Vector3d origin_G = Eigen::Vector3d::Zero();
    Command command;
    bool fixed_command = false;
    bool track_heading = false;
    bool sim_failed = false;  // the last step was a simulation failure
    bool fixed_start = false;
    Eigen::Vector3d start_p_GB_G = Eigen::Vector3d::Zero();
    double start_yaw_rad = 0.0;
    long episode_step = 0;
    std::vector<float> action, last_action;                                   // (num_dofs)
    std::vector<double> joint_pos_rel, joint_vel, last_joint_vel, torque_Nm;  // (num_dofs)
    std::vector<uint8_t> foot_contact;                                        // (num_feet)
    FeetAirTime air_time;
    std::array<double, kNumRewardTerms> episode_terms{};
    RobotSums sums;  // statistics since the last TakeStatistics()
  };

  // `fell`: the episode that ends here ended by a termination (counted per level).
  void ResetRobot(int i, bool first, bool fell);
  void ClearLevelStatistics();
  void ResampleCommand(int i);
  void ReadJointState(int i);
  void WriteObservation(int i, std::span<float> row);
  Eigen::Vector3d TileOrigin(int level, int column) const;

  EnvConfig config_;
  std::shared_ptr<const sim::RobotModel> model_;
  std::shared_ptr<const terrain::TerrainMap> terrain_;
  terrain::Heightfield plane_;  // used when there is no terrain file
  sim::RobotBatch batch_;
  uint64_t seed_;
  int first_robot_;
  int num_robots_;
  int num_dofs_;
  int observation_size_;
  double dt_s_;
  long max_episode_steps_;
  long resample_interval_steps_;
  long push_interval_steps_;
  long global_step_ = 0;
  std::vector<int> termination_bodies_, penalized_bodies_;
  std::vector<Robot> robots_;
  std::vector<float> observations_;     // (num_robots_ x observation_size)
  std::vector<double> height_scratch_;  // (num height points)
  EnvStatistics stats_;                 // the counts; the sums are the robots'
  PhaseProfile* profile_ = nullptr;
};

}  // namespace mtac::env
