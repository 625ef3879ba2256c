#include "env/locomotion_env.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <Eigen/Geometry>

#include "core/error.h"
#include "core/phase_profile.h"
#include "env/terrain_curriculum.h"

namespace mtac::env {
namespace {

constexpr double kMaxPlausibleSpeed = 1000.0;

// The robots of `block` (all for count -1); throws for a block outside the batch.
int BlockCount(const EnvConfig& config, const RobotBlock& block) {
  const int count = block.count < 0 ? config.num_envs - block.first : block.count;
  ThrowUnless(block.first >= 0 && count > 0 && block.first + count <= config.num_envs,
              "environment: robot block [" + std::to_string(block.first) + ", " +
                  std::to_string(block.first + count) + ") is not inside the " +
                  std::to_string(config.num_envs) + " robots of env.num_envs");
  return count;
}

bool NameMatches(const std::string& name, const std::vector<std::string>& patterns) {
  for (const auto& p : patterns)
    if (name.find(p) != std::string::npos) return true;
  return false;
}

}  // namespace

LocomotionEnv::LocomotionEnv(const EnvConfig& config, std::shared_ptr<const sim::RobotModel> model,
                             std::shared_ptr<const terrain::TerrainMap> terrain, uint64_t seed,
                             int num_threads, RobotBlock block)
    : config_(config),
      model_(std::move(model)),
      terrain_(std::move(terrain)),
      plane_{2, 2, 1.0e4, -5.0e3, -5.0e3, std::vector<float>(4, 0.0f)},
      batch_(model_, terrain_ ? &terrain_->heightfield : &plane_, BlockCount(config, block),
             num_threads),
      seed_(seed),
      first_robot_(block.first),
      num_robots_(BlockCount(config, block)),
      num_dofs_(model_->num_dofs()),
      observation_size_(ProprioceptiveSize(model_->num_dofs()) +
                        config.observations.num_height_points()),
      dt_s_(model_->config.dt_s * model_->config.decimation) {
  if (terrain_ && terrain_->tiles.empty())
    throw Error(config_.terrain.file + ": terrain has no tiles to place robots on");
  max_episode_steps_ = static_cast<long>(std::ceil(config_.episode_length_s / dt_s_ - 1e-9));
  resample_interval_steps_ =
      std::max<long>(1, std::lround(config_.commands.resampling_time_s / dt_s_));
  push_interval_steps_ =
      static_cast<long>(std::ceil(config_.domain_rand.push_interval_s / dt_s_ - 1e-9));
  for (int b = 0; b < model_->num_bodies(); ++b) {
    const std::string& name = model_->description.bodies[b].name;
    if (NameMatches(name, config_.termination.terminate_after_contacts_on))
      termination_bodies_.push_back(b);
    if (NameMatches(name, config_.termination.penalize_contacts_on)) penalized_bodies_.push_back(b);
  }
  // Friction buckets shared by all robots (legged_gym: 64 values, each robot picks one).
  Rng bucket_rng = MakeRng(seed_, "friction_buckets");
  std::vector<double> buckets(static_cast<size_t>(config_.domain_rand.num_friction_buckets));
  for (double& b : buckets)
    b = bucket_rng.Uniform(config_.domain_rand.friction_range[0],
                           config_.domain_rand.friction_range[1]);
  robots_.resize(num_robots_);
  for (int i = 0; i < num_robots_; ++i) {
    Robot& r = robots_[i];
    r.rng = MakeRng(seed_, "env", static_cast<uint64_t>(first_robot_ + i));
    r.action.assign(num_dofs_, 0.0f);
    r.last_action.assign(num_dofs_, 0.0f);
    for (auto* joint_values : {&r.joint_pos_rel, &r.joint_vel, &r.last_joint_vel, &r.torque_Nm})
      joint_values->assign(num_dofs_, 0.0);
    r.foot_contact.assign(model_->num_feet(), 0);
    r.air_time = FeetAirTime(model_->num_feet());
    if (config_.domain_rand.randomize_friction)
      batch_.SetFriction(i, buckets[static_cast<size_t>(
                                r.rng.UniformInt(0, static_cast<int64_t>(buckets.size()) - 1))]);
    if (config_.domain_rand.randomize_base_mass)
      batch_.SetAddedBaseMass(i, r.rng.Uniform(config_.domain_rand.added_mass_range_kg[0],
                                               config_.domain_rand.added_mass_range_kg[1]));
  }
  observations_.assign(static_cast<size_t>(num_robots_) * observation_size_, 0.0f);
  height_scratch_.assign(config_.observations.num_height_points(), 0.0);
  ClearLevelStatistics();
  Reset();
}

Eigen::Vector3d LocomotionEnv::TileOrigin(int level, int column) const {
  const auto& t = terrain_->tiles[static_cast<size_t>(level) * terrain_->num_cols + column];
  return Eigen::Vector3d(t.origin_m[0], t.origin_m[1], t.origin_m[2]);
}

void LocomotionEnv::Reset() {
  const int num_envs = config_.num_envs;
  for (int i = 0; i < num_robots_; ++i) {
    Robot& r = robots_[i];
    if (terrain_) {
      const int num_rows = terrain_->num_rows;
      const int num_cols = terrain_->num_cols;
      // legged_gym: column = floor(i / (num_envs / num_cols)); level uniform in {0..max_init}.
      const int robot = first_robot_ + i;  // in the whole batch
      r.column = std::min(num_cols - 1,
                          static_cast<int>(robot / (static_cast<double>(num_envs) / num_cols)));
      const int top = config_.terrain.curriculum
                          ? std::min(config_.terrain.max_init_terrain_level, num_rows - 1)
                          : num_rows - 1;
      r.level = static_cast<int>(r.rng.UniformInt(0, top));
    }
    ResetRobot(i, /*first=*/true, /*fell=*/false);
    if (config_.init_state.init_at_random_ep_len)
      r.episode_step = static_cast<long>(r.rng.UniformInt(0, max_episode_steps_ - 1));
    WriteObservation(i,
                     std::span<float>(observations_)
                         .subspan(static_cast<size_t>(i) * observation_size_, observation_size_));
  }
}

void LocomotionEnv::ResetRobot(int i, bool first, bool fell) {
  Robot& r = robots_[i];
  const sim::RobotData& d = batch_.data(i);
  if (terrain_ && !first && config_.terrain.curriculum && !r.fixed_start) {
    const Eigen::Vector3d p = sim::p_GB_G(d);
    const double distance = std::hypot(p.x() - r.origin_G.x(), p.y() - r.origin_G.y());
    const double command_xy = std::hypot(r.command.lin_vel_x_mps, r.command.lin_vel_y_mps);
    const CurriculumOutcome outcome =
        UpdateTerrainLevel(r.level, distance, command_xy, config_.episode_length_s,
                           terrain_->tile_length_m, terrain_->num_rows, r.rng);
    ++stats_.level_episodes[r.level];
    stats_.level_falls[r.level] += fell;
    stats_.level_promotions[r.level] += outcome.promoted;
    stats_.level_demotions[r.level] += outcome.demoted;
    r.level = outcome.level;
  }
  sim::InitialState s;
  const InitStateConfig& init = config_.init_state;
  if (r.fixed_start) {
    r.origin_G = r.start_p_GB_G;
    s.p_GB_G = r.start_p_GB_G + Eigen::Vector3d(0, 0, init.base_height_m);
    s.q_GB = Eigen::Quaterniond(Eigen::AngleAxisd(r.start_yaw_rad, Eigen::Vector3d::UnitZ()));
  } else if (terrain_) {
    r.origin_G = TileOrigin(r.level, r.column);
    const double j = config_.terrain.spawn_jitter_m;
    s.p_GB_G = r.origin_G +
               Eigen::Vector3d(r.rng.Uniform(-j, j), r.rng.Uniform(-j, j), init.base_height_m);
  } else {
    r.origin_G.setZero();
    s.p_GB_G = Eigen::Vector3d(0, 0, init.base_height_m);
  }
  const double v = init.base_velocity_range;
  s.v_GB_G = Eigen::Vector3d(r.rng.Uniform(-v, v), r.rng.Uniform(-v, v), r.rng.Uniform(-v, v));
  s.w_GB_G = Eigen::Vector3d(r.rng.Uniform(-v, v), r.rng.Uniform(-v, v), r.rng.Uniform(-v, v));
  s.joint_pos_rad.resize(num_dofs_);
  for (int k = 0; k < num_dofs_; ++k)
    s.joint_pos_rad[k] = model_->config.default_joint_pos_rad[k] *
                         r.rng.Uniform(init.joint_pos_scale[0], init.joint_pos_scale[1]);
  s.joint_vel_rad_per_s.assign(num_dofs_, 0.0);
  batch_.SetInitialState(i, s);
  if (!r.fixed_command) ResampleCommand(i);
  r.air_time.Reset();
  r.episode_step = 0;
  r.episode_terms.fill(0.0);
  std::fill(r.action.begin(), r.action.end(), 0.0f);
  std::fill(r.last_action.begin(), r.last_action.end(), 0.0f);
  std::fill(r.foot_contact.begin(), r.foot_contact.end(), 0);
  ReadJointState(i);
  r.last_joint_vel = r.joint_vel;
}

void LocomotionEnv::ResampleCommand(int i) {
  Robot& r = robots_[i];
  r.command = SampleCommand(config_.commands, r.rng);
}

void LocomotionEnv::SetFixedCommand(int i, const Command& command, bool track_heading) {
  robots_[i].fixed_command = true;
  robots_[i].track_heading = track_heading;
  robots_[i].command = command;
}

void LocomotionEnv::SetStartPose(int i, const Eigen::Vector3d& p_GB_G, double yaw_rad) {
  Robot& r = robots_[i];
  r.fixed_start = true;
  r.start_p_GB_G = p_GB_G;
  r.start_yaw_rad = yaw_rad;
}

void LocomotionEnv::RestartEpisode(int i) {
  ResetRobot(i, /*first=*/false, /*fell=*/false);
  WriteObservation(i, std::span<float>(observations_)
                          .subspan(static_cast<size_t>(i) * observation_size_, observation_size_));
}

void LocomotionEnv::Step(std::span<const float> actions, const StepOutput& out) {
  const int num_envs = num_robots_;
  PhaseLaps laps(profile_);
  double action_d[64];
  for (int i = 0; i < num_envs; ++i) {
    if (!batch_.active(i)) continue;
    Robot& r = robots_[i];
    std::copy(r.action.begin(), r.action.end(), r.last_action.begin());
    for (int k = 0; k < num_dofs_; ++k) {
      const float a = std::clamp(actions[static_cast<size_t>(i) * num_dofs_ + k],
                                 static_cast<float>(-config_.clip_actions),
                                 static_cast<float>(config_.clip_actions));
      r.action[k] = a;
      action_d[k] = a;
    }
    batch_.SetAction(i, action_d);
  }
  laps.Lap(Phase::kCollectionOther);
  batch_.Step();
  laps.Lap(Phase::kPhysics);
  ++global_step_;
  const bool push = config_.domain_rand.push_robots && global_step_ % push_interval_steps_ == 0;
  const TerminationConfig& tc = config_.termination;
  std::array<double, kNumRewardTerms> terms{}, weighted{};
  for (int i = 0; i < num_envs; ++i) {
    if (!batch_.active(i)) {
      out.rewards[i] = 0.0f;
      out.dones[i] = 0;
      out.time_outs[i] = 0;
      continue;
    }
    Robot& r = robots_[i];
    const sim::RobotData& d = batch_.data(i);
    ++r.episode_step;
    r.last_joint_vel = r.joint_vel;
    ReadJointState(i);
    const Eigen::Matrix3d R_GB = sim::q_GB(d).normalized().toRotationMatrix();
    const auto [v_GB_B, w_GB_B] = sim::BaseTwistInBase(d, R_GB);
    if (!r.fixed_command && r.episode_step % resample_interval_steps_ == 0) ResampleCommand(i);
    if ((config_.commands.heading_command && !r.fixed_command) || r.track_heading) {
      const Eigen::Vector3d forward = R_GB.col(0);
      r.command.ang_vel_yaw_rad_per_s =
          HeadingYawRate(r.command.heading_rad, std::atan2(forward.y(), forward.x()),
                         config_.commands.heading_gain);
    }
    // A non-finite state (a simulation failure) ends the episode at once; the reset restores a
    // valid state. Counted separately so that it cannot hide among falls.
    // Any speed above kMaxPlausibleSpeed (m/s or rad/s; the joint limit is 20 rad/s) is a
    // simulation failure too, caught before it overflows.
    bool finite = true;
    for (double x : d.q) finite &= std::isfinite(x);
    for (double x : d.u) finite &= std::isfinite(x) && std::abs(x) < kMaxPlausibleSpeed;
    r.sim_failed = !finite;
    if (!finite) {
      ++stats_.num_sim_failures;
      out.rewards[i] = 0.0f;
      out.dones[i] = 1;
      out.time_outs[i] = 0;
      ++stats_.num_episodes;
      ++stats_.num_terminations;
      laps.Lap(Phase::kRewards);
      ResetRobot(i, /*first=*/false, /*fell=*/true);
      laps.Lap(Phase::kResets);
      WriteObservation(i,
                       std::span<float>(observations_)
                           .subspan(static_cast<size_t>(i) * observation_size_, observation_size_));
      laps.Lap(Phase::kObservations);
      continue;
    }
    // Contacts.
    bool terminated = false;
    for (int b : termination_bodies_)
      terminated |= d.body_contact_force_G[b].norm() > tc.termination_contact_force_N;
    RewardInputs in;
    for (int b : penalized_bodies_)
      in.num_collisions += d.body_contact_force_G[b].norm() > tc.collision_contact_force_N;
    bool contact[16];
    for (int f = 0; f < model_->num_feet(); ++f) {
      const Eigen::Vector3d& F = d.foot_contact_force_G[f];
      contact[f] = F.z() > tc.foot_contact_force_N;
      r.foot_contact[f] = contact[f];
      in.any_foot_stumbles |= F.head<2>().norm() > 5.0 * std::abs(F.z());
      in.feet_contact_force_excess_N +=
          std::max(F.norm() - config_.rewards.max_contact_force_N, 0.0);
    }
    in.feet_air_time_term =
        r.air_time.Update(contact, dt_s_, config_.rewards.feet_air_time_target_s);
    for (double swing : r.air_time.last_swing_times_s()) {
      if (swing > 0.0) {
        ++stats_.num_first_contacts;
        r.sums.sum_swing_time_s += swing;
      }
    }
    const bool time_out = r.episode_step > max_episode_steps_;
    // Rewards.
    const Eigen::Vector3d p = sim::p_GB_G(d);
    in.v_GB_B = v_GB_B;
    in.w_GB_B = w_GB_B;
    in.g_B = R_GB.transpose() * Eigen::Vector3d(0, 0, -1);
    in.command = r.command;
    in.base_height_above_ground_m =
        p.z() - terrain::HeightAt(terrain_ ? terrain_->heightfield : plane_, p.x(), p.y());
    in.torques_Nm = r.torque_Nm;
    in.joint_vel_rad_per_s = r.joint_vel;
    in.last_joint_vel_rad_per_s = r.last_joint_vel;
    in.joint_pos_minus_default_rad = r.joint_pos_rel;
    in.action = r.action;
    in.last_action = r.last_action;
    in.terminated = terminated;
    ComputeRewardTerms(config_.rewards, in, dt_s_, terms);
    const double reward = CombineRewards(config_.rewards, terms, dt_s_, weighted);
    out.rewards[i] = std::isfinite(reward) ? static_cast<float>(reward) : 0.0f;
    for (int t = 0; t < kNumRewardTerms; ++t) r.episode_terms[t] += weighted[t];
    r.sums.sum_reward += out.rewards[i];
    // Statistics.
    ++stats_.num_steps;
    r.sums.sum_lin_vel_error_mps +=
        std::hypot(r.command.lin_vel_x_mps - v_GB_B.x(), r.command.lin_vel_y_mps - v_GB_B.y());
    r.sums.sum_yaw_rate_error_rad_per_s += std::abs(r.command.ang_vel_yaw_rad_per_s - w_GB_B.z());
    double target_error = 0.0;
    for (int k = 0; k < num_dofs_; ++k)
      target_error +=
          std::abs(d.joint_target_rad[model_->dof_joint[k]] - sim::JointPos(*model_, d, k));
    r.sums.sum_joint_target_error_rad += target_error / num_dofs_;
    r.sums.sum_terrain_level += r.level;
    ++stats_.level_counts[r.level];
    // Episode end and reset.
    const bool done = terminated || time_out;
    out.dones[i] = done;
    out.time_outs[i] = time_out && !terminated;
    laps.Lap(Phase::kRewards);
    if (done) {
      ++stats_.num_episodes;
      stats_.num_terminations += terminated;
      double total = 0.0;
      for (int t = 0; t < kNumRewardTerms; ++t) {
        r.sums.episode_reward_terms[t] += r.episode_terms[t] / config_.episode_length_s;
        total += r.episode_terms[t];
      }
      r.sums.episode_reward_total += total;
      ResetRobot(i, /*first=*/false, terminated);
    }
    if (push)
      batch_.SetBaseHorizontalVelocity(i,
                                       r.rng.Uniform(-config_.domain_rand.max_push_vel_xy_mps,
                                                     config_.domain_rand.max_push_vel_xy_mps),
                                       r.rng.Uniform(-config_.domain_rand.max_push_vel_xy_mps,
                                                     config_.domain_rand.max_push_vel_xy_mps));
    laps.Lap(Phase::kResets);
    WriteObservation(i,
                     std::span<float>(observations_)
                         .subspan(static_cast<size_t>(i) * observation_size_, observation_size_));
    laps.Lap(Phase::kObservations);
  }
  std::copy(observations_.begin(), observations_.end(), out.observations.begin());
  laps.Lap(Phase::kCollectionOther);
}

EnvStatistics LocomotionEnv::TakeStatistics() {
  const StatisticsParts parts = TakeStatisticsParts();
  return CombineStatistics(parts.counts, parts.robot_sums, num_terrain_levels());
}

StatisticsParts LocomotionEnv::TakeStatisticsParts() {
  StatisticsParts parts;
  const EnvStatistics& s = stats_;
  parts.counts = {s.num_steps, s.num_episodes, s.num_terminations, s.num_sim_failures,
                  s.num_first_contacts};
  for (const auto* v : {&s.level_counts, &s.level_episodes, &s.level_falls, &s.level_promotions,
                        &s.level_demotions})
    parts.counts.insert(parts.counts.end(), v->begin(), v->end());
  parts.robot_sums.resize(static_cast<size_t>(num_robots_) * RobotSums::kWidth);
  for (int i = 0; i < num_robots_; ++i) {
    robots_[i].sums.Pack(parts.robot_sums.data() + static_cast<size_t>(i) * RobotSums::kWidth);
    robots_[i].sums = RobotSums{};
  }
  stats_ = EnvStatistics{};
  ClearLevelStatistics();
  return parts;
}

void LocomotionEnv::ClearLevelStatistics() {
  const size_t n = static_cast<size_t>(num_terrain_levels());
  for (auto* v : {&stats_.level_counts, &stats_.level_episodes, &stats_.level_falls,
                  &stats_.level_promotions, &stats_.level_demotions})
    v->assign(n, 0);
}

int LocomotionEnv::num_terrain_levels() const { return terrain_ ? terrain_->num_rows : 1; }

}  // namespace mtac::env
