#include "stages/train_high_stage.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>

#include "core/error.h"
#include "core/hdf5_file.h"
#include "core/provenance.h"
#include "core/rng.h"
#include "env/evaluation_config.h"
#include "env/locomotion_env.h"
#include "hrl/categorical_policy.h"
#include "hrl/categorical_ppo_update.h"
#include "hrl/expert_set.h"
#include "hrl/high_level_reward.h"
#include "hrl/high_policy_file.h"
#include "hrl/mtac_controller.h"
#include "hrl/semi_mdp_gae.h"
#include "rl/checkpoint.h"
#include "rl/gae.h"
#include "rl/gaussian.h"
#include "rl/ppo.h"
#include "rl/training_log.h"
#include "sim/math_environment.h"
#include "sim/robot_model.h"
#include "terrain/terrain_file.h"

namespace mtac::stages {
namespace {

constexpr char kFlatFamily[] = "flat";    // the plane
constexpr char kOtherFamily[] = "other";  // outside every tile (borders)

// Where one episode runs: start, goal line and lateral bounds, in G.
struct EpisodeCourse {
  double start_x_m = 0.0, start_y_m = 0.0, goal_x_m = 0.0, y_min_m = 0.0, y_max_m = 0.0;
  double speed_mps = 1.0;
};

// Robots on one terrain file with their environment and controller.
struct Group {
  std::string name;  // the terrain file's stem, or "plane"
  std::string file;
  std::shared_ptr<const terrain::TerrainMap> map;
  std::vector<terrain::Tile> start_tiles;  // curricula: tiles episodes may start from
  std::vector<int> tile_family;            // per map tile, index into the family list
  std::unique_ptr<env::LocomotionEnv> env;
  std::unique_ptr<hrl::MtacController> controller;
  int offset = 0;  // global index of the group's first robot
  int num_envs = 0;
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

// Sums over one iteration.
struct IterationCounts {
  long episodes = 0, successes = 0, falls = 0, time_outs = 0;
  double sum_return = 0.0, sum_time_to_goal_s = 0.0;
  long control_steps = 0;
  double sum_lin_vel_error_mps = 0.0;
  long decisions = 0;
  double sum_duration_s = 0.0;
  std::vector<long> group_episodes, group_successes;
  std::vector<std::vector<long>> family_expert_steps;  // [family][expert]
};

std::filesystem::path CsvPathFor(const std::filesystem::path& policy) {
  std::filesystem::path csv = policy;
  csv.replace_extension();
  csv += "_log.csv";
  return csv;
}

std::string Clock(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%02ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buffer;
}

void CheckResumable(const h5::Reader& reader, const hrl::TrainHighConfig& config) {
  hrl::TrainHighConfig stored = config::LoadFromText<hrl::TrainHighConfig>(
      reader.GetStringAttribute("/", "config_yaml"), reader.path().string() + ": config_yaml");
  stored.train = config.train;
  if (config::ToYaml(stored) != config::ToYaml(config))
    throw Error(reader.path().string() +
                ": cannot resume: the high-level policy was trained with another config (only "
                "train.* may change); run without --resume to start again");
}

// Ground height under a start position: the highest point within 0.5 m (so no foot starts inside
// an obstacle), 0 on the plane.
double StartHeight(const terrain::TerrainMap* map, double x, double y) {
  if (!map) return 0.0;
  double z = -1e9;
  for (int a = -2; a <= 2; ++a)
    for (int b = -2; b <= 2; ++b)
      z = std::max(z, terrain::HeightAt(map->heightfield, x + 0.25 * a, y + 0.25 * b));
  return z;
}

void WriteRngs(h5::Writer& w, const std::string& group, const std::vector<RobotState>& robots,
               bool noise) {
  const size_t n = robots.size();
  std::vector<uint64_t> state(n * 4);
  std::vector<uint8_t> has(n);
  std::vector<double> cached(n);
  for (size_t i = 0; i < n; ++i) {
    const Rng& rng = noise ? robots[i].noise_rng : robots[i].episode_rng;
    std::copy(rng.state().begin(), rng.state().end(), state.begin() + i * 4);
    has[i] = rng.has_cached_normal();
    cached[i] = rng.cached_normal();
  }
  w.WriteArray(group + "/state", state.data(), {n, 4});
  w.WriteArray(group + "/has_cached_normal", has);
  w.WriteArray(group + "/cached_normal", cached);
}

void ReadRngs(const h5::Reader& r, const std::string& group, std::vector<RobotState>& robots,
              bool noise) {
  const auto state = r.ReadArray<uint64_t>(group + "/state").data;
  const auto has = r.ReadArray<uint8_t>(group + "/has_cached_normal").data;
  const auto cached = r.ReadArray<double>(group + "/cached_normal").data;
  if (state.size() != robots.size() * 4 || has.size() != robots.size())
    throw Error(r.path().string() + ": " + group + ": robot count differs from the config");
  for (size_t i = 0; i < robots.size(); ++i) {
    Rng& rng = noise ? robots[i].noise_rng : robots[i].episode_rng;
    rng.set_state({state[i * 4], state[i * 4 + 1], state[i * 4 + 2], state[i * 4 + 3]});
    rng.set_cached_normal(has[i] != 0, cached[i]);
  }
}

class HighLevelTrainer {
 public:
  HighLevelTrainer(const hrl::TrainHighConfig& config, int num_threads);

  // One PPO iteration: collection of num_steps_per_env decisions per robot, then the update.
  std::vector<double> RunIteration(
      double wall_offset_s, std::chrono::steady_clock::time_point start,
      const std::function<void(const rl::RolloutStorage&)>& on_rollout);
  std::vector<std::string> LogColumns() const;
  void Save(h5::Writer& w) const;
  void Load(const h5::Reader& r);
  int64_t iteration() const { return iteration_; }
  const std::vector<std::filesystem::path>& inputs() const { return inputs_; }
  const hrl::ExpertSet& experts() const { return *experts_; }
  int high_observation_size() const { return groups_[0].controller->high_observation_size(); }
  int high_action_size() const { return groups_[0].controller->high_action_size(); }

 private:
  void StartEpisode(Group& g, int local);
  EpisodeCourse SampleCourse(const Group& g, Rng& rng) const;
  int FamilyAt(const Group& g, double x, double y) const;
  void DecideDue(Group& g, IterationCounts& counts);
  void AfterStep(Group& g, int group_index, IterationCounts& counts);
  void FinishTransition(RobotState& r, int robot, bool done, float next_value);
  void BootstrapTimeOuts();

  hrl::TrainHighConfig config_;
  std::shared_ptr<const hrl::ExpertSet> experts_;
  std::shared_ptr<const sim::RobotModel> model_;
  std::vector<std::filesystem::path> inputs_;
  std::vector<std::string> families_;  // terrain families, sorted, with "flat" and "other"
  int flat_family_ = -1, other_family_ = -1;
  std::vector<Group> groups_;
  int num_robots_ = 0;
  double dt_s_ = 0.02;
  long max_episode_steps_ = 0;
  std::unique_ptr<rl::Ppo> ppo_;
  std::unique_ptr<hrl::CategoricalPpoUpdate> categorical_;  // the categorical selector's update
  std::vector<RobotState> robots_;
  std::vector<int32_t> durations_;  // (num_steps x num_robots) tau of each stored transition
  std::vector<float> last_values_;  // (num_robots)
  rl::MlpWorkspace actor_ws_, critic_ws_;
  std::vector<float> batch_obs_;     // (num_robots x high observation size)
  std::vector<float> batch_action_;  // (high action size)
  // Decisions of one group cut by the time limit this step: their storage rows, the discount
  // gamma^tau from the decision's start to the cut, and the high-level observations at the cut.
  struct CutDecision {
    int64_t row;
    double discount;
  };
  std::vector<CutDecision> cut_decisions_;
  std::vector<float> cut_obs_;  // (num_robots x high observation size)
  int64_t iteration_ = 0;
};

HighLevelTrainer::HighLevelTrainer(const hrl::TrainHighConfig& config, int num_threads)
    : config_(config),
      actor_ws_(rl::MlpShape{1, {1}, 1}, 1),
      critic_ws_(rl::MlpShape{1, {1}, 1}, 1) {
  // Everything that can fail on bad input is loaded before training starts.
  std::vector<std::filesystem::path> expert_paths(config.experts.begin(), config.experts.end());
  experts_ = std::make_shared<const hrl::ExpertSet>(hrl::LoadExperts(expert_paths));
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
      if (g.map->courses.empty()) {
        for (const auto& t : g.map->tiles)
          if (t.difficulty >= config.episodes.tile_difficulty_range[0] &&
              t.difficulty <= config.episodes.tile_difficulty_range[1])
            g.start_tiles.push_back(t);
        if (g.start_tiles.empty())
          throw Error(g.file + ": no tile with difficulty in episodes.tile_difficulty_range");
      }
    } else {
      family_index.emplace(kFlatFamily, 0);
    }
  }
  family_index.emplace(kOtherFamily, 0);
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
    const env::EnvConfig env_config =
        env::EvaluationEnvConfig(low.env, g.num_envs, config.episodes.episode_length_s, g.file);
    g.env = std::make_unique<env::LocomotionEnv>(
        env_config, model_, g.map, DeriveSeed(config.seed, "env_group", k), num_threads);
    if (g.env->observation_size() != experts_->policies.front().observation_size)
      throw Error(experts_->paths.front().string() + ": observation size " +
                  std::to_string(experts_->policies.front().observation_size) +
                  " differs from its environment's " + std::to_string(g.env->observation_size()));
    g.controller =
        std::make_unique<hrl::MtacController>(experts_, config.controller, g.num_envs, dt_s_);
    g.offset = num_robots_;
    num_robots_ += g.num_envs;
    g.observations.resize(static_cast<size_t>(g.num_envs) * g.env->observation_size());
    g.actions.resize(static_cast<size_t>(g.num_envs) * g.env->action_size());
    g.rewards.resize(g.num_envs);
    g.dones.resize(g.num_envs);
    g.time_outs.resize(g.num_envs);
  }
  const int obs_size = high_observation_size(), act_size = high_action_size();
  ppo_ = std::make_unique<rl::Ppo>(config.ppo, num_robots_, obs_size, act_size, config.seed,
                                   num_threads);
  if (config.controller.selector == "categorical")
    categorical_ = std::make_unique<hrl::CategoricalPpoUpdate>(*ppo_, experts_->size());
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
    for (int j = 0; j < g.num_envs; ++j) {
      RobotState& r = robots_[g.offset + j];
      r.course = SampleCourse(g, r.episode_rng);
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

EpisodeCourse HighLevelTrainer::SampleCourse(const Group& g, Rng& rng) const {
  EpisodeCourse c;
  const auto& speeds = config_.episodes.command_speeds_mps;
  c.speed_mps = speeds[rng.UniformInt(0, static_cast<int64_t>(speeds.size()) - 1)];
  const double goal = config_.episodes.goal_distance_m;
  if (!g.map) {
    c.goal_x_m = goal;
    c.y_min_m = -1e3;
    c.y_max_m = 1e3;
  } else if (!g.map->courses.empty()) {
    const auto& course =
        g.map->courses[rng.UniformInt(0, static_cast<int64_t>(g.map->courses.size()) - 1)];
    const double length = g.map->tile_length_m;
    const int64_t last = std::max<int64_t>(
        0,
        static_cast<int64_t>(std::floor((course.finish_x_m - goal - course.start_m[0]) / length)));
    c.start_x_m = course.start_m[0] + length * rng.UniformInt(0, last);
    c.start_y_m = course.start_m[1];
    c.goal_x_m = std::min(c.start_x_m + goal, course.finish_x_m);
    c.y_min_m = course.y_min_m;
    c.y_max_m = course.y_max_m;
  } else {
    const auto& t =
        g.start_tiles[rng.UniformInt(0, static_cast<int64_t>(g.start_tiles.size()) - 1)];
    c.start_x_m = t.origin_m[0];
    c.start_y_m = t.origin_m[1];
    c.goal_x_m = c.start_x_m + goal;
    c.y_min_m = t.bounds_m[2];
    c.y_max_m = t.bounds_m[3];
  }
  return c;
}

int HighLevelTrainer::FamilyAt(const Group& g, double x, double y) const {
  if (!g.map) return flat_family_;
  const auto& first = g.map->tiles.front();
  const int row = static_cast<int>(std::floor((x - first.bounds_m[0]) / g.map->tile_length_m));
  const int col = static_cast<int>(std::floor((y - first.bounds_m[2]) / g.map->tile_width_m));
  if (row < 0 || col < 0 || row >= g.map->num_rows || col >= g.map->num_cols) return other_family_;
  return g.tile_family[static_cast<size_t>(row) * g.map->num_cols + col];
}

void HighLevelTrainer::StartEpisode(Group& g, int local) {
  RobotState& r = robots_[g.offset + local];
  r.course = SampleCourse(g, r.episode_rng);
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
  s.rewards_[r.row] = static_cast<float>(r.reward_sum);
  s.dones_[r.row] = done;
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
  const rl::ConstMatrixMap input(batch_obs_.data(), n, obs_size);
  model.actor().Forward(model.params(), input, actor_ws_);
  model.critic().Forward(model.params(), input, critic_ws_);
  const rl::ConstMatrixMap means = actor_ws_.output();
  const rl::ConstMatrixMap values = critic_ws_.output();
  const float* std = model.action_std();
  rl::RolloutStorage& s = ppo_->storage();
  for (int r = 0; r < n; ++r) {
    const int local = due[r];
    const int robot = g.offset + local;
    RobotState& st = robots_[robot];
    const float value = values(r, 0);
    FinishTransition(st, robot, /*done=*/false, value);
    if (categorical_) {  // [one-hot(k), u]: k ~ softmax(logits), u ~ N(mu, s^2)
      const int E = experts_->size();
      const int k = hrl::SampleCategorical(
          std::span<const float>(means.data() + static_cast<size_t>(r) * act_size, E),
          st.noise_rng);
      for (int j = 0; j < E; ++j) batch_action_[j] = j == k ? 1.0f : 0.0f;
      for (int j = E; j < act_size; ++j)
        batch_action_[j] = means(r, j) + std[j] * static_cast<float>(st.noise_rng.Normal());
    } else {
      for (int k = 0; k < act_size; ++k)
        batch_action_[k] = means(r, k) + std[k] * static_cast<float>(st.noise_rng.Normal());
    }
    if (st.recorded < s.num_steps()) {
      st.row = static_cast<int64_t>(st.recorded) * num_robots_ + robot;
      std::copy(batch_obs_.begin() + static_cast<size_t>(r) * obs_size,
                batch_obs_.begin() + static_cast<size_t>(r + 1) * obs_size, s.observation(st.row));
      std::copy(batch_action_.begin(), batch_action_.end(), s.action(st.row));
      for (int k = 0; k < act_size; ++k) s.action_mean(st.row)[k] = means(r, k);
      s.values_[st.row] = value;
      s.log_probs_[st.row] = static_cast<float>(
          categorical_
              ? hrl::CategoricalLogProb(batch_action_,
                                        std::span<const float>(s.action_mean(st.row), act_size),
                                        std::span<const float>(std, act_size), experts_->size())
              : rl::GaussianLogProb(batch_action_.data(), s.action_mean(st.row), std, act_size));
      st.reward_sum = 0.0;
      st.discount = 1.0;
      st.duration_steps = 0;
    }
    g.controller->Decide(local, batch_action_);
    ++counts.decisions;
    counts.sum_duration_s += g.controller->decision(local).duration_steps * dt_s_;
  }
}

void HighLevelTrainer::AfterStep(Group& g, int group_index, IterationCounts& counts) {
  bool restarted = false;
  for (int j = 0; j < g.num_envs; ++j) {
    const int robot = g.offset + j;
    RobotState& r = robots_[robot];
    const sim::RobotData& d = g.env->batch().data(j);
    const Eigen::Vector3d p = sim::p_GB_G(d);
    const Eigen::Matrix3d R_GB = sim::q_GB(d).normalized().toRotationMatrix();
    const Eigen::Vector3d v_GB_B = R_GB.transpose() * sim::v_GB_G(d);
    ++r.episode_steps;
    const bool fell = g.dones[j] != 0;  // the env never times out before episode_length_s
    const bool reached = !fell && p.x() >= r.course.goal_x_m;
    const bool out = !fell && !reached && (p.y() < r.course.y_min_m || p.y() > r.course.y_max_m);
    const bool time_out = !fell && !reached && !out && r.episode_steps >= max_episode_steps_;
    hrl::HighLevelStepInputs in;
    in.progress_m = fell ? 0.0 : p.x() - r.last_x_m;
    const double ex = r.course.speed_mps - v_GB_B.x(), ey = -v_GB_B.y();
    in.lin_vel_error_sq = ex * ex + ey * ey;
    in.fell = fell || out;
    in.reached_goal = reached;
    in.dt_s = dt_s_;
    const double reward = hrl::HighLevelStepReward(config_.reward, in);
    r.last_x_m = p.x();
    r.episode_return += reward;
    if (r.row >= 0) {
      r.reward_sum += r.discount * reward;
      r.discount *= config_.ppo.gamma;
    }
    ++r.duration_steps;
    ++counts.control_steps;
    if (!fell) counts.sum_lin_vel_error_mps += std::sqrt(in.lin_vel_error_sq);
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
      counts.sum_return += r.episode_return;
      counts.successes += reached;
      counts.group_successes[group_index] += reached;
      counts.falls += fell || out;
      counts.time_outs += time_out;
      if (reached) counts.sum_time_to_goal_s += r.episode_steps * dt_s_;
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
  const rl::ActorCritic& model = ppo_->model();
  model.critic().Forward(
      model.params(), rl::ConstMatrixMap(cut_obs_.data(), n, high_observation_size()), critic_ws_);
  const rl::ConstMatrixMap values = critic_ws_.output();
  rl::RolloutStorage& s = ppo_->storage();
  for (int k = 0; k < n; ++k)
    s.rewards_[cut_decisions_[k].row] +=
        static_cast<float>(cut_decisions_[k].discount * values(k, 0));
  cut_decisions_.clear();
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

std::vector<double> HighLevelTrainer::RunIteration(
    double wall_offset_s, std::chrono::steady_clock::time_point start,
    const std::function<void(const rl::RolloutStorage&)>& on_rollout) {
  const auto t0 = std::chrono::steady_clock::now();
  const int num_experts = experts_->size();
  IterationCounts counts;
  counts.group_episodes.assign(groups_.size(), 0);
  counts.group_successes.assign(groups_.size(), 0);
  counts.family_expert_steps.assign(families_.size(), std::vector<long>(num_experts, 0));
  // Every robot decides afresh at the start of an iteration (the previous iteration's last,
  // unrecorded decisions are cut), then records its first num_steps_per_env decisions.
  for (Group& g : groups_)
    for (int j = 0; j < g.num_envs; ++j) g.controller->ForceDecision(j);
  for (RobotState& r : robots_) {
    r.row = -1;
    r.recorded = 0;
  }
  const int K = ppo_->storage().num_steps();
  auto all_recorded = [&] {
    for (const RobotState& r : robots_)
      if (r.recorded < K) return false;
    return true;
  };
  while (!all_recorded()) {
    for (size_t k = 0; k < groups_.size(); ++k) {
      Group& g = groups_[k];
      DecideDue(g, counts);
      g.controller->ComputeActions(*g.env, g.observations, g.actions);
      g.env->Step(g.actions, {g.observations, g.rewards, g.dones, g.time_outs});
      AfterStep(g, static_cast<int>(k), counts);
    }
  }
  const auto t1 = std::chrono::steady_clock::now();
  // Semi-MDP returns and advantages, then rsl_rl's PPO update on the decisions.
  rl::RolloutStorage& s = ppo_->storage();
  if (on_rollout) on_rollout(s);
  std::copy(ppo_->model().action_std(), ppo_->model().action_std() + s.action_size(),
            s.action_std_.begin());
  hrl::SemiMdpGaeInputs in;
  in.num_decisions = K;
  in.num_envs = num_robots_;
  in.rewards = s.rewards_.data();
  in.durations = durations_.data();
  in.dones = s.dones_.data();
  in.values = s.values_.data();
  in.last_values = last_values_.data();
  in.gamma = config_.ppo.gamma;
  in.lam = config_.ppo.lam;
  hrl::ComputeSemiMdpGae(in, s.advantages_.data(), s.returns_.data());
  rl::NormalizeAdvantages(s.advantages_.data(), s.num_transitions());
  const rl::UpdateStats update = categorical_ ? categorical_->Update(*ppo_) : ppo_->Update();
  ++iteration_;
  const auto t2 = std::chrono::steady_clock::now();

  const double collection_s = std::chrono::duration<double>(t1 - t0).count();
  const double learning_s = std::chrono::duration<double>(t2 - t1).count();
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
  const double wall =
      wall_offset_s +
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (double v :
       {update.mean_surrogate_loss, update.mean_value_loss, update.mean_entropy, update.mean_kl,
        update.learning_rate, ppo_->model().mean_action_std(), collection_s, learning_s,
        counts.control_steps / (collection_s + learning_s), wall})
    row.push_back(v);
  return row;
}

void HighLevelTrainer::Save(h5::Writer& w) const {
  rl::WriteLearnerState(*ppo_, iteration_, w);
  for (size_t k = 0; k < groups_.size(); ++k) {
    groups_[k].env->SaveState(w, "/trainer_state/env_" + std::to_string(k));
    if (const std::vector<float> history = groups_[k].controller->SaveHistory(); !history.empty())
      w.WriteArray("/trainer_state/history_" + std::to_string(k), history);
  }
  const size_t n = robots_.size();
  std::vector<double> episode(n * 8);
  std::vector<int64_t> previous(n);
  for (const Group& g : groups_) {
    for (int j = 0; j < g.num_envs; ++j) {
      const RobotState& r = robots_[g.offset + j];
      const double v[8] = {r.course.start_x_m,
                           r.course.start_y_m,
                           r.course.goal_x_m,
                           r.course.y_min_m,
                           r.course.y_max_m,
                           r.course.speed_mps,
                           static_cast<double>(r.episode_steps),
                           r.last_x_m};
      std::copy(v, v + 8, episode.begin() + (g.offset + j) * 8);
      previous[g.offset + j] = g.controller->previous_expert(j);
    }
  }
  w.WriteArray("/trainer_state/episode", episode.data(), {n, 8});
  std::vector<double> returns(n);
  for (size_t i = 0; i < n; ++i) returns[i] = robots_[i].episode_return;
  w.WriteArray("/trainer_state/episode_return", returns);
  w.WriteArray("/trainer_state/previous_expert", previous);
  WriteRngs(w, "/trainer_state/episode_rng", robots_, false);
  WriteRngs(w, "/trainer_state/noise_rng", robots_, true);
}

void HighLevelTrainer::Load(const h5::Reader& r) {
  int64_t iteration = 0;
  rl::ReadLearnerState(r, *ppo_, iteration);
  iteration_ = iteration;
  for (size_t k = 0; k < groups_.size(); ++k) {
    groups_[k].env->LoadState(r, "/trainer_state/env_" + std::to_string(k));
    groups_[k].env->GetObservations(groups_[k].observations);
    if (!groups_[k].controller->SaveHistory().empty())
      groups_[k].controller->LoadHistory(
          r.ReadArray<float>("/trainer_state/history_" + std::to_string(k)).data);
  }
  const auto episode = r.ReadArray<double>("/trainer_state/episode").data;
  const auto returns = r.ReadArray<double>("/trainer_state/episode_return").data;
  const auto previous = r.ReadArray<int64_t>("/trainer_state/previous_expert").data;
  if (episode.size() != robots_.size() * 8 || previous.size() != robots_.size())
    throw Error(r.path().string() + ": /trainer_state: robot count differs from the config");
  for (Group& g : groups_) {
    for (int j = 0; j < g.num_envs; ++j) {
      RobotState& st = robots_[g.offset + j];
      const double* v = episode.data() + (g.offset + j) * 8;
      st.course = {v[0], v[1], v[2], v[3], v[4], v[5]};
      st.episode_steps = static_cast<long>(v[6]);
      st.last_x_m = v[7];
      st.episode_return = returns[g.offset + j];
      g.controller->set_previous_expert(j, static_cast<int>(previous[g.offset + j]));
    }
  }
  ReadRngs(r, "/trainer_state/episode_rng", robots_, false);
  ReadRngs(r, "/trainer_state/noise_rng", robots_, true);
}

}  // namespace

ArtifactHeader TrainHighHeader(const hrl::TrainHighConfig& config, const std::string& config_yaml,
                               bool complete, int64_t iteration) {
  ArtifactHeader h{hrl::kHighPolicySchema,
                   hrl::kHighPolicySchemaVersion,
                   "train-high",
                   hrl::kTrainHighStageVersion,
                   config_yaml,
                   config.seed,
                   {}};
  for (const std::string& e : config.experts) h.inputs.emplace_back(e);
  for (const std::string& f : config.episodes.terrain_files)
    if (f != "plane") h.inputs.emplace_back(f);
  hrl::TrainHighConfig identity = config;
  identity.train = {};
  h.identity_yaml = config::ToYaml(identity);
  h.complete = complete;
  h.progress = iteration;
  sim::StampMathEnvironment(h);
  return h;
}

TrainHighSummary RunTrainHigh(const hrl::TrainHighConfig& config, const std::string& config_yaml,
                              const TrainHighOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<h5::Reader> resume_from;
  if (options.resume) {
    resume_from = std::make_unique<h5::Reader>(h5::Reader::OpenArtifact(
        options.out, hrl::kHighPolicySchema, hrl::kHighPolicySchemaVersion));
    CheckResumable(*resume_from, config);
  }
  HighLevelTrainer trainer(config, options.num_threads);
  rl::TrainingLog log(trainer.LogColumns());
  double wall_offset_s = 0.0;
  if (resume_from) {
    trainer.Load(*resume_from);
    log.Read(*resume_from, "/log");
    log.Truncate(static_cast<size_t>(trainer.iteration()));
    if (log.num_rows() > 0) wall_offset_s = log.column("wall_time_s").back();
    resume_from.reset();
  }
  const auto save = [&](bool complete) {
    h5::Writer w(options.out);
    WriteProvenance(w, TrainHighHeader(config, config_yaml, complete, trainer.iteration()));
    w.SetAttribute("/", "name", config.name);
    WriteConfigRecipe(w, options.recipe);
    w.SetAttribute("/", "observation_size", static_cast<int64_t>(trainer.high_observation_size()));
    w.SetAttribute("/", "action_size", static_cast<int64_t>(trainer.high_action_size()));
    w.SetAttribute("/", "expert_names", trainer.experts().names);
    trainer.Save(w);
    log.Write(w, "/log");
    w.Commit();
    log.WriteCsv(CsvPathFor(options.out));
  };

  TrainHighSummary summary;
  const auto columns = log.columns();
  const auto index = [&](const std::string& name) {
    return static_cast<size_t>(std::find(columns.begin(), columns.end(), name) - columns.begin());
  };
  const int64_t first = trainer.iteration();
  const auto session_start = std::chrono::steady_clock::now();
  while (trainer.iteration() < config.train.max_iterations) {
    const std::vector<double> row = trainer.RunIteration(wall_offset_s, start, options.on_rollout);
    log.Append(row);
    summary.final_mean_return = row[index("mean_return")];
    summary.final_success_rate = row[index("success_rate")];
    summary.final_expert_shares.clear();
    for (const auto& name : trainer.experts().names)
      summary.final_expert_shares.push_back(row[index("expert_share_" + name)]);
    const bool last = trainer.iteration() >= config.train.max_iterations;
    const bool stop = options.stop && options.stop->load();
    if (!options.quiet) {
      const double session =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - session_start).count();
      const double per_iteration = session / static_cast<double>(trainer.iteration() - first);
      std::string shares;
      for (size_t e = 0; e < trainer.experts().names.size(); ++e) {
        char b[64];
        std::snprintf(b, sizeof(b), " %s %.2f", trainer.experts().names[e].c_str(),
                      summary.final_expert_shares[e]);
        shares += b;
      }
      std::printf(
          "%s it %lld/%d | return %.2f | success %.2f | falls %.2f | goal in %.1f s | v_err %.3f "
          "m/s | d %.2f s | experts%s | kl %.4f std %.3f | %.0f steps/s | %s elapsed, ETA %s\n",
          config.name.c_str(), static_cast<long long>(trainer.iteration()),
          config.train.max_iterations, row[index("mean_return")], row[index("success_rate")],
          row[index("fall_rate")], row[index("time_to_goal_s")], row[index("lin_vel_error_mps")],
          row[index("mean_duration_s")], shares.c_str(), row[index("kl")], row[index("action_std")],
          row[index("steps_per_s")], Clock(row[index("wall_time_s")]).c_str(),
          Clock(per_iteration * (config.train.max_iterations - trainer.iteration())).c_str());
      std::fflush(stdout);
    }
    if (last || stop || trainer.iteration() % config.train.save_interval == 0) save(last);
    if (stop && !last) {
      summary.interrupted = true;
      break;
    }
  }
  summary.iterations_done = trainer.iteration();
  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace mtac::stages
