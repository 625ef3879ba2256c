#include "stages/play_stage.h"

#include <cmath>
#include <memory>
#include <sstream>

#include "core/error.h"
#include "core/provenance.h"
#include "env/evaluation_config.h"
#include "env/locomotion_env.h"
#include "eval/rollout_recorder.h"
#include "hrl/load_policy_driver.h"
#include "mjsim/engine.h"
#include "report/gait_diagram.h"
#include "sim/math_environment.h"
#include "sim/robot_model.h"
#include "terrain/terrain_file.h"

namespace mtac::stages {

ArtifactHeader PlayHeader(const PlayOptions& o) {
  std::ostringstream config;
  config.precision(17);
  config << "terrain: " << o.terrain << "\ncommand: [" << o.command[0] << ", " << o.command[1]
         << ", " << o.command[2] << "]\n";
  if (o.heading_rad) config << "heading_rad: " << *o.heading_rad << "\n";
  config << "duration_s: " << o.duration_s << "\nnum_episodes: " << o.num_episodes
         << "\ncourse: " << o.course << "\nengine: " << o.engine << "\n";
  std::vector<std::filesystem::path> inputs = {o.policy};
  if (o.terrain != "plane") inputs.push_back(o.terrain);
  ArtifactHeader header{"mtac.rollout", 1, "play", 2, config.str(), o.seed, inputs};
  sim::StampMathEnvironment(header);
  const std::string engine = mjsim::EngineIdentity(mjsim::ParseEngine(o.engine, "play: --engine"));
  if (!engine.empty()) header.math_environment.append("\n").append(engine);
  return header;
}

PlaySummary RunPlay(const PlayOptions& o) {
  // A low-level policy or the MTAC controller (a high-level policy file).
  const std::unique_ptr<policy::PolicyDriver> driver =
      hrl::LoadPolicyDriver(o.policy, o.num_episodes);
  const policy::TrainExpertConfig& policy_config = driver->low_level_config();
  auto model = std::make_shared<const sim::RobotModel>(sim::LoadRobotModel(policy_config.sim));
  std::shared_ptr<const terrain::TerrainMap> terrain;
  if (o.terrain != "plane")
    terrain = std::make_shared<const terrain::TerrainMap>(terrain::ReadTerrainFile(o.terrain));
  if (o.course >= 0 && (!terrain || o.course >= static_cast<int>(terrain->courses.size())))
    throw Error("play: --course " + std::to_string(o.course) + ": the terrain has no such course");
  const env::EnvConfig env_config =
      env::EvaluationEnvConfig(policy_config.env, o.num_episodes, o.duration_s, o.terrain);
  env::LocomotionEnv environment(env_config, model, terrain, o.seed, o.num_threads);
  // The engine (mjsim/engine.h): MuJoCo for the sim-to-sim check.
  if (const auto make = mjsim::PhysicsFactory(mjsim::ParseEngine(o.engine, "play: --engine")))
    environment.UseExternalPhysics(
        make(model, environment.batch().surface(), environment.num_envs()));
  const env::Command command{o.command[0], o.command[1], o.command[2], 0.0};
  for (int i = 0; i < o.num_episodes; ++i) {
    environment.SetFixedCommand(
        i,
        env::Command{command.lin_vel_x_mps, command.lin_vel_y_mps, command.ang_vel_yaw_rad_per_s,
                     o.heading_rad.value_or(0.0)},
        o.heading_rad.has_value());
    if (o.course >= 0) {
      const auto& c = terrain->courses[o.course];
      environment.SetStartPose(i, Eigen::Vector3d(c.start_m[0], c.start_m[1], c.start_m[2]), 0.0);
    }
  }
  environment.Reset();

  const int n = o.num_episodes;
  const int steps = static_cast<int>(std::lround(o.duration_s / environment.dt_s()));
  const int num_feet = model->num_feet();
  for (int i = 0; i < n; ++i) driver->ResetEpisode(i);
  const int num_experts = static_cast<int>(driver->expert_names().size());
  std::vector<int32_t> active_expert(static_cast<size_t>(steps) * n, -1);  // (steps x n)
  std::vector<float> expert_weights(static_cast<size_t>(steps) * n * num_experts),
      expert_confidences(expert_weights.size());
  std::vector<float> obs(static_cast<size_t>(n) * environment.observation_size()),
      actions(static_cast<size_t>(n) * environment.action_size()), rewards(n);
  std::vector<uint8_t> dones(n), time_outs(n), alive(n, 1);
  eval::RolloutRecorder recorder(n, model->num_dofs(), num_feet, steps);
  std::vector<Eigen::Vector3d> start(n);
  for (int i = 0; i < n; ++i) start[i] = sim::p_GB_G(environment.batch().data(i));
  std::vector<Eigen::Vector3d> last_alive_position = start;
  double sum_vx = 0, sum_v = 0, sum_w = 0, sum_air_s = 0;
  long count = 0, air_touchdowns = 0;
  std::vector<env::Command> applied(n);
  environment.GetObservations(obs);
  for (int t = 0; t < steps; ++t) {
    // The commands in `obs`: with --heading, Step() turns the heading into the next yaw rate.
    for (int i = 0; i < n; ++i) applied[i] = environment.command(i);
    driver->Act(environment, obs, actions);
    for (int i = 0; i < n && num_experts > 0; ++i) {
      active_expert[static_cast<size_t>(t) * n + i] = driver->active_expert(i);
      const size_t row = (static_cast<size_t>(t) * n + i) * num_experts;
      const auto weights = driver->expert_weights(i);
      std::copy(weights.begin(), weights.end(), expert_weights.begin() + row);
      const auto confidences = driver->expert_confidences(i);
      std::copy(confidences.begin(), confidences.end(), expert_confidences.begin() + row);
    }
    environment.Step(actions, {obs, rewards, dones, time_outs});
    for (int i = 0; i < n; ++i) {
      if (!alive[i]) continue;
      if (dones[i]) {
        alive[i] = 0;
        continue;
      }
      const sim::RobotData& d = environment.batch().data(i);
      const auto [v, w] = sim::BaseTwistInBase(d);
      sum_vx += std::abs(v.x() - command.lin_vel_x_mps);
      sum_v += std::hypot(v.x() - command.lin_vel_x_mps, v.y() - command.lin_vel_y_mps);
      sum_w += std::abs(w.z() - applied[i].ang_vel_yaw_rad_per_s);
      ++count;
      for (double air_s : environment.touchdown_air_times_s(i))
        if (air_s > 0.0) {
          sum_air_s += air_s;
          ++air_touchdowns;
        }
      last_alive_position[i] = sim::p_GB_G(d);
    }
    recorder.Record(environment, applied, alive);
  }

  PlaySummary s;
  s.num_episodes = n;
  for (int i = 0; i < n; ++i) s.num_falls += !alive[i];
  if (count > 0) {
    s.mean_abs_vx_error_mps = sum_vx / count;
    s.mean_lin_vel_error_mps = sum_v / count;
    s.mean_abs_yaw_rate_error_rad_per_s = sum_w / count;
    const double target_s = environment.config().rewards.feet_air_time_target_s;
    s.feet_air_time_term_per_s =
        (sum_air_s - target_s * air_touchdowns) / (count * environment.dt_s());
  }
  if (air_touchdowns > 0) s.mean_touchdown_air_time_s = sum_air_s / air_touchdowns;
  // Swing times: lift-off to touch-down of each foot of the robots that did not fall.
  double swing_sum = 0.0;
  long swings = 0, touchdowns = 0, robot_feet = 0;
  for (int i = 0; i < n; ++i) {
    if (!alive[i]) continue;
    for (int f = 0; f < num_feet; ++f, ++robot_feet) {
      int lift = -1;
      for (int t = 1; t < steps; ++t) {
        const bool before = recorder.contact(t - 1, i, f), now = recorder.contact(t, i, f);
        if (before && !now) lift = t;
        if (!before && now) {
          ++touchdowns;
          if (lift >= 0) {
            swing_sum += (t - lift) * environment.dt_s();
            ++swings;
          }
        }
      }
    }
  }
  s.mean_swing_time_s = swings ? swing_sum / swings : 0.0;
  s.touchdowns_per_foot_per_s =
      robot_feet ? touchdowns / (robot_feet * steps * environment.dt_s()) : 0.0;
  for (int i = 0; i < n; ++i)
    s.mean_distance_m += std::hypot(last_alive_position[i].x() - start[i].x(),
                                    last_alive_position[i].y() - start[i].y()) /
                         n;

  h5::Writer w(o.out);
  WriteProvenance(w, PlayHeader(o));
  w.SetAttribute("/", "engine", o.engine);
  w.SetAttribute("/", "command", std::vector<double>(o.command.begin(), o.command.end()));
  w.SetAttribute("/", "duration_s", o.duration_s);
  w.SetAttribute("/", "joint_names", model->config.joint_names);
  w.SetAttribute("/", "foot_names", model->config.foot_links);
  recorder.Write(w, "/rollout", environment.dt_s());
  if (num_experts > 0) {  // the MTAC controller: which expert drove each robot at each step
    w.SetAttribute("/", "expert_names", driver->expert_names());
    w.WriteArray("/rollout/active_expert", active_expert.data(),
                 {static_cast<hsize_t>(steps), static_cast<hsize_t>(n)});
    const std::vector<hsize_t> dims = {static_cast<hsize_t>(steps), static_cast<hsize_t>(n),
                                       static_cast<hsize_t>(num_experts)};
    w.WriteArray("/rollout/expert_weights", expert_weights.data(), dims);
    w.WriteArray("/rollout/expert_confidences", expert_confidences.data(), dims);
  }
  std::vector<uint8_t> fell(n);
  for (int i = 0; i < n; ++i) fell[i] = !alive[i];
  w.WriteArray("/summary/fell", fell);
  w.WriteScalar("/summary/mean_abs_vx_error_mps", s.mean_abs_vx_error_mps);
  w.WriteScalar("/summary/mean_lin_vel_error_mps", s.mean_lin_vel_error_mps);
  w.WriteScalar("/summary/mean_swing_time_s", s.mean_swing_time_s);
  w.WriteScalar("/summary/touchdowns_per_foot_per_s", s.touchdowns_per_foot_per_s);
  w.WriteScalar("/summary/mean_touchdown_air_time_s", s.mean_touchdown_air_time_s);
  w.WriteScalar("/summary/feet_air_time_term_per_s", s.feet_air_time_term_per_s);
  w.Commit();
  if (o.gait_plot) {
    std::ostringstream title;
    title << "gait of " << policy_config.name << " at v_x = " << o.command[0]
          << " m/s (episode 0), mean swing " << std::round(s.mean_swing_time_s * 1000) / 1000
          << " s";
    report::WriteGaitDiagram(recorder, num_feet, model->config.foot_links, environment.dt_s(), 4.0,
                             title.str(), *o.gait_plot);
  }
  return s;
}

}  // namespace mtac::stages
