#include "eval/rollout_recorder.h"

#include <Eigen/Geometry>

#include "core/error.h"

namespace mtac::eval {

RolloutRecorder::RolloutRecorder(int num_robots, int num_dofs, int num_feet, int max_steps)
    : num_robots_(num_robots), num_dofs_(num_dofs), num_feet_(num_feet), max_steps_(max_steps) {
  const size_t n = static_cast<size_t>(num_robots) * max_steps;
  p_GB_G_.reserve(n * 3);
  q_GB_.reserve(n * 4);
  v_GB_B_.reserve(n * 3);
  w_GB_B_.reserve(n * 3);
  joint_pos_.reserve(n * num_dofs);
  joint_target_.reserve(n * num_dofs);
  torque_.reserve(n * num_dofs);
  command_.reserve(n * 3);
  contact_.reserve(n * num_feet);
  alive_.reserve(n);
}

void RolloutRecorder::Record(const env::LocomotionEnv& env,
                             const std::vector<env::Command>& applied,
                             const std::vector<uint8_t>& alive) {
  if (num_steps_ >= max_steps_) throw Error("rollout recorder: more steps than reserved");
  const auto& model = env.batch().model();
  for (int i = 0; i < num_robots_; ++i) {
    const sim::RobotData& d = env.batch().data(i);
    const Eigen::Quaterniond q = sim::q_GB(d).normalized();
    const Eigen::Vector3d p = sim::p_GB_G(d);
    const auto [v, w] = sim::BaseTwistInBase(d);
    p_GB_G_.insert(p_GB_G_.end(), {p.x(), p.y(), p.z()});
    q_GB_.insert(q_GB_.end(), {q.w(), q.x(), q.y(), q.z()});
    v_GB_B_.insert(v_GB_B_.end(), {v.x(), v.y(), v.z()});
    w_GB_B_.insert(w_GB_B_.end(), {w.x(), w.y(), w.z()});
    for (int k = 0; k < num_dofs_; ++k) {
      joint_pos_.push_back(sim::JointPos(model, d, k));
      joint_target_.push_back(d.joint_target_rad[model.dof_joint[k]]);
      torque_.push_back(env.torques(i)[k]);
    }
    const env::Command& c = applied[i];
    command_.insert(command_.end(), {c.lin_vel_x_mps, c.lin_vel_y_mps, c.ang_vel_yaw_rad_per_s});
    for (int f = 0; f < num_feet_; ++f) contact_.push_back(env.foot_contacts(i)[f]);
    alive_.push_back(alive[i]);
  }
  ++num_steps_;
}

bool RolloutRecorder::contact(int t, int i, int f) const {
  return contact_[(static_cast<size_t>(t) * num_robots_ + i) * num_feet_ + f] != 0;
}

void RolloutRecorder::Write(h5::Writer& w, const std::string& g, double dt_s) const {
  const hsize_t t = num_steps_, n = num_robots_;
  std::vector<double> time(num_steps_);
  for (int s = 0; s < num_steps_; ++s) time[s] = (s + 1) * dt_s;
  w.WriteArray(g + "/time_s", time);
  w.WriteArray(g + "/p_GB_G", p_GB_G_.data(), {t, n, 3});
  w.WriteArray(g + "/q_GB_wxyz", q_GB_.data(), {t, n, 4});
  w.WriteArray(g + "/v_GB_B", v_GB_B_.data(), {t, n, 3});
  w.WriteArray(g + "/w_GB_B", w_GB_B_.data(), {t, n, 3});
  w.WriteArray(g + "/joint_pos_rad", joint_pos_.data(), {t, n, static_cast<hsize_t>(num_dofs_)});
  w.WriteArray(g + "/joint_target_rad", joint_target_.data(),
               {t, n, static_cast<hsize_t>(num_dofs_)});
  w.WriteArray(g + "/joint_torque_Nm", torque_.data(), {t, n, static_cast<hsize_t>(num_dofs_)});
  w.WriteArray(g + "/command", command_.data(), {t, n, 3});
  w.WriteArray(g + "/foot_contact", contact_.data(), {t, n, static_cast<hsize_t>(num_feet_)});
  w.WriteArray(g + "/alive", alive_.data(), {t, n});
  w.SetAttribute(g + "/command", "columns", "lin_vel_x_mps, lin_vel_y_mps, ang_vel_yaw_rad_per_s");
}

}  // namespace mtac::eval
