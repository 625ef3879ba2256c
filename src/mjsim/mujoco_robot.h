#pragma once
// One robot in MuJoCo under mtac's drive law (docs/simulation.md, "MuJoCo"; drive_torque.h);
// targets q* = q_default + action_scale * a from an action in DOF order; then one mj_step
// (semi-implicit Euler, dt_s).

#include <memory>
#include <vector>

#include "mjsim/mujoco_model.h"
#include "sim/robot_model.h"

namespace mtac::mjsim {

class MujocoRobot {
 public:
  MujocoRobot(std::shared_ptr<const MujocoModel> model,
              std::shared_ptr<const sim::RobotModel> robot);
  ~MujocoRobot();
  MujocoRobot(const MujocoRobot&) = delete;
  MujocoRobot& operator=(const MujocoRobot&) = delete;

  // Base at p_GB_G with orientation q_GB (w, x, y, z), joints at the default pose (or
  // joint_pos_rad, DOF order), everything at rest; targets the default pose.
  void Reset(const sim::Vec3& p_GB_G, const Eigen::Quaterniond& q_GB,
             const std::vector<double>& joint_pos_rad = {});
  void SetAction(const double* action);  // DOF order
  void StepPhysics(int num_steps);

  sim::Vec3 p_GB_G() const;
  // The subtree centre of mass of the whole robot in the world frame (after a step or Reset).
  sim::Vec3 p_GCm_G() const;
  double joint_pos_rad(int dof) const;
  double total_mass_kg() const;
  const mjData* data() const { return data_; }

 private:
  std::shared_ptr<const MujocoModel> model_;
  std::shared_ptr<const sim::RobotModel> robot_;
  mjData* data_ = nullptr;
  std::vector<double> target_rad_;  // per joint, body order
  // The actuator network's states (sim::RobotData::actuator_state's layout); empty with the PD.
  std::vector<double> actuator_state_;
};

}  // namespace mtac::mjsim
