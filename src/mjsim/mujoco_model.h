#pragma once
// A compiled MuJoCo model of mtac's robot (MJCF from mjcf.h) with the maps from mtac's DOF order
// (config.joint_names) to MuJoCo's joint, qpos, qvel and actuator indices. Constant once built;
// any number of MujocoRobot instances share one.

#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "mjsim/mjcf_terrain.h"
#include "sim/robot_model.h"

namespace mtac::mjsim {

class MujocoModel {
 public:
  // Compiles `xml`; an error names `source` and carries MuJoCo's message. Checks that every
  // joint of `robot` is a hinge of the model with a motor of the same name. `height_fields` are
  // written into the compiled model's height fields of the same names and sizes.
  MujocoModel(const std::string& xml, const sim::RobotModel& robot, const std::string& source,
              const std::vector<HeightFieldData>& height_fields = {});
  MujocoModel(const MujocoModel&) = delete;
  MujocoModel& operator=(const MujocoModel&) = delete;

  const mjModel* get() const { return model_.get(); }
  int num_dofs() const { return static_cast<int>(qpos_of_dof_.size()); }
  int qpos_of_dof(int dof) const { return qpos_of_dof_[dof]; }
  int qvel_of_dof(int dof) const { return qvel_of_dof_[dof]; }
  int actuator_of_dof(int dof) const { return actuator_of_dof_[dof]; }
  int base_body() const { return base_body_; }
  // The free joint's qpos (p, then quaternion w x y z) and qvel (v_GB_G, then w_GB_B) addresses.
  int base_qpos() const { return model_->jnt_qposadr[model_->body_jntadr[base_body_]]; }
  int base_qvel() const { return model_->jnt_dofadr[model_->body_jntadr[base_body_]]; }

 private:
  struct Deleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  std::unique_ptr<mjModel, Deleter> model_;  // freed also when the constructor throws
  std::vector<int> qpos_of_dof_, qvel_of_dof_, actuator_of_dof_;
  int base_body_ = 1;
};

// MakeMjcf(robot, options) compiled.
std::shared_ptr<const MujocoModel> BuildMujocoModel(
    const sim::RobotModel& robot, const std::string& xml,
    const std::vector<HeightFieldData>& height_fields = {});

}  // namespace mtac::mjsim
