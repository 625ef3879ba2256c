#include "eval/trial_batch.h"

#include <algorithm>
#include <limits>

#include "core/error.h"
#include "env/evaluation_config.h"
#include "env/locomotion_env.h"
#include "policy/policy_driver.h"
#include "sim/robot_model.h"

namespace mtac::eval {
void RunTrialBatch(const eval::SweepConfig& config, const std::vector<TrialSpec>& specs,
                   const std::vector<int>& indices, policy::PolicyDriver& driver,
                   std::shared_ptr<const terrain::TerrainMap> map,
                   const std::vector<std::string>& family_names, int num_threads,
                   const sim::ExternalPhysicsFactory& make_physics,
                   std::vector<TrialResult>& results, std::vector<std::string>& expert_names,
                   const std::function<void(int decided, int total)>& on_progress) {
  const int n = static_cast<int>(indices.size());
  const TrialSpec& first = specs[indices[0]];
  if (expert_names.empty()) expert_names = driver.expert_names();
  const policy::TrainExpertConfig& low = driver.low_level_config();
  sim::SimConfig sim_config = low.sim;
  if (config.trial.terrain_surface != "policy")
    sim_config.contact.terrain_surface = config.trial.terrain_surface;
  const auto& method = config.trial.contact_method;
  if (method.capsules != "policy") sim_config.contact.method.capsules = method.capsules;
  if (method.implicit_solve != "policy")
    sim_config.contact.method.implicit_solve = method.implicit_solve;
  auto model = std::make_shared<const sim::RobotModel>(sim::LoadRobotModel(sim_config));

  // Time limits.
  const double dt_s = low.sim.dt_s * low.sim.decimation;
  std::vector<long> limit_steps(n);
  double max_limit_s = 0.0;
  for (int j = 0; j < n; ++j) {
    const TrialSpec& t = specs[indices[j]];
    const terrain::Course& c = map->courses[t.course];
    const double limit_s =
        config.trial.time_budget_factor * (c.finish_x_m - c.start_m[0]) / t.velocity_mps;
    limit_steps[j] = static_cast<long>(std::ceil(limit_s / dt_s - 1e-9));
    max_limit_s = std::max(max_limit_s, limit_steps[j] * dt_s);
  }
  env::EnvConfig env_config = env::EvaluationEnvConfig(low.env, n, max_limit_s, first.terrain_file);
  if (config.trial.heading_gain > 0.0) env_config.commands.heading_gain = config.trial.heading_gain;
  env::LocomotionEnv environment(env_config, model, map, config.seed, num_threads);
  if (make_physics)
    environment.UseExternalPhysics(
        make_physics(model, environment.batch().surface(), environment.num_envs()));
  if (std::abs(environment.dt_s() - dt_s) > 1e-12)
    throw Error(first.policy_file + ": unexpected control period");

  const eval::StuckRule stuck{config.trial.stuck_after_s, config.trial.stuck_progress_m};
  std::vector<eval::TrialJudge> judges;
  judges.reserve(n);
  const int stride = config.trial.rollout_stride_steps;
  for (int j = 0; j < n; ++j) {
    const TrialSpec& t = specs[indices[j]];
    const terrain::Course& c = map->courses[t.course];
    environment.SetFixedCommand(j, env::Command{t.velocity_mps, 0.0, 0.0, /*heading_rad=*/0.0},
                                /*track_heading=*/true);
    environment.SetStartPose(
        j, Eigen::Vector3d(c.start_m[0], c.start_m[1] + t.start_y_offset_m, c.start_m[2]),
        t.start_yaw_rad);
    judges.emplace_back(eval::CourseLimits{c.start_m[0], c.finish_x_m, c.y_min_m, c.y_max_m},
                        limit_steps[j], dt_s, stuck);
    TrialResult& r = results[indices[j]];
    r.rollout =
        std::make_unique<TrialRollout>(model->num_dofs(), model->num_feet(), model->num_bodies());
    r.rollout->Reserve(limit_steps[j] / stride + 2);
  }
  environment.Reset();
  for (int j = 0; j < n; ++j) driver.ResetEpisode(j);

  const int nd = model->num_dofs();
  std::vector<float> obs(static_cast<size_t>(n) * environment.observation_size()),
      actions(static_cast<size_t>(n) * environment.action_size()), rewards(n);
  std::vector<uint8_t> dones(n), time_outs(n);
  std::vector<double> joint_pos(nd), joint_target(nd);
  std::vector<float> body_force(model->num_bodies()), foot_force(3 * model->num_feet());
  std::vector<double> sum_vx(n), sum_vy(n), sum_w(n), sum_v(n);
  std::vector<long> live_steps(n);
  std::vector<env::Command> applied(n);
  int undecided = n;
  environment.GetObservations(obs);
  const double lookahead_m = config.trial.lookahead_m;
  for (long step = 1; undecided > 0; ++step) {
    // The command in `obs` (its yaw rate from the last step's heading target), before steering
    // sets the next heading target, which the environment turns into a yaw rate in Step().
    for (int j = 0; j < n; ++j) applied[j] = environment.command(j);
    if (lookahead_m > 0.0)  // steer toward the centre line
      for (int j = 0; j < n; ++j) {
        if (judges[j].decided()) continue;
        const TrialSpec& t = specs[indices[j]];
        const terrain::Course& c = map->courses[t.course];
        const double y_m = sim::p_GB_G(environment.batch().data(j)).y();
        const double heading = std::atan2(0.5 * (c.y_min_m + c.y_max_m) - y_m, lookahead_m);
        environment.SetFixedCommand(j, env::Command{t.velocity_mps, 0.0, 0.0, heading}, true);
      }
    driver.Act(environment, obs, actions);
    environment.Step(actions, {obs, rewards, dones, time_outs});
    for (int j = 0; j < n; ++j) {
      eval::TrialJudge& judge = judges[j];
      if (judge.decided()) continue;
      const sim::RobotData& d = environment.batch().data(j);
      const Eigen::Vector3d p = sim::p_GB_G(d);
      const bool ended = dones[j] != 0;
      if (!ended) {
        const Eigen::Matrix3d R = sim::q_GB(d).normalized().toRotationMatrix();
        const auto [v, w] = sim::BaseTwistInBase(d, R);
        const env::Command& cmd = applied[j];  // the command the policy acted on
        sum_vx[j] += std::abs(v.x() - cmd.lin_vel_x_mps);
        sum_vy[j] += std::abs(v.y());
        sum_w[j] += std::abs(w.z() - cmd.ang_vel_yaw_rad_per_s);
        sum_v[j] += std::hypot(v.x() - cmd.lin_vel_x_mps, v.y() - cmd.lin_vel_y_mps);
        ++live_steps[j];
        if ((step - 1) % stride == 0) {
          TrialSample s;
          s.t_s = static_cast<float>(step * dt_s);
          for (int a = 0; a < 3; ++a) {
            s.p_GB_G[a] = static_cast<float>(p[a]);
            s.v_GB_B[a] = static_cast<float>(v[a]);
            s.w_GB_B[a] = static_cast<float>(w[a]);
          }
          s.rpy_GB_rad[0] = static_cast<float>(std::atan2(R(2, 1), R(2, 2)));
          s.rpy_GB_rad[1] = static_cast<float>(std::asin(std::clamp(-R(2, 0), -1.0, 1.0)));
          s.rpy_GB_rad[2] = static_cast<float>(std::atan2(R(1, 0), R(0, 0)));
          s.command[0] = static_cast<float>(cmd.lin_vel_x_mps);
          s.command[1] = static_cast<float>(cmd.lin_vel_y_mps);
          s.command[2] = static_cast<float>(cmd.ang_vel_yaw_rad_per_s);
          for (int k = 0; k < nd; ++k) {
            joint_pos[k] = sim::JointPos(*model, d, k);
            joint_target[k] = d.joint_target_rad[model->dof_joint[k]];
          }
          s.joint_pos_rad = joint_pos.data();
          s.joint_target_rad = joint_target.data();
          s.foot_contact = environment.foot_contacts(j).data();
          for (int b = 0; b < model->num_bodies(); ++b)
            body_force[b] = static_cast<float>(d.body_contact_force_G[b].norm());
          s.body_contact_force_N = body_force.data();
          for (int f = 0; f < model->num_feet(); ++f)
            for (int a = 0; a < 3; ++a)
              foot_force[3 * f + a] = static_cast<float>(d.foot_contact_force_G[f][a]);
          s.foot_contact_force_G = foot_force.data();
          s.active_expert = static_cast<int8_t>(driver.active_expert(j));
          const int tile = terrain::TileAt(*map, p.x(), p.y());
          if (tile >= 0) {
            const auto it =
                std::find(family_names.begin(), family_names.end(), map->tiles[tile].family);
            s.terrain_family = static_cast<int8_t>(it - family_names.begin());
          }
          results[indices[j]].rollout->Append(s);
        }
      }
      judge.Update(p.x(), p.y(), ended && !time_outs[j], environment.sim_failed(j));
      if (ended && !judge.decided())  // a time-out of the environment cannot happen before ours
        throw Error("evaluate: internal error: episode ended before the trial was judged");
      if (judge.decided()) {  // stop simulating it; the rest of the batch goes on
        --undecided;
        driver.ResetEpisode(j);
        environment.SetActive(j, false);
      }
    }
    if (on_progress) on_progress(n - undecided, n);
  }
  for (int j = 0; j < n; ++j) {
    TrialResult& r = results[indices[j]];
    const eval::TrialJudge& judge = judges[j];
    r.outcome = judge.outcome();
    r.duration_s = judge.duration_s();
    r.distance_m = judge.distance_m();
    if (judge.success()) r.time_to_finish_s = judge.duration_s();
    // A trial that ends in its first step has no live step to average: NaN, not 0.
    const double m = live_steps[j] > 0 ? static_cast<double>(live_steps[j])
                                       : std::numeric_limits<double>::quiet_NaN();
    r.mean_abs_vx_error_mps = sum_vx[j] / m;
    r.mean_abs_vy_mps = sum_vy[j] / m;
    r.mean_abs_yaw_rate_error_rad_per_s = sum_w[j] / m;
    r.mean_lin_vel_error_mps = sum_v[j] / m;
  }
}

}  // namespace mtac::eval
