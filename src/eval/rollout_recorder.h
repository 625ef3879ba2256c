#pragma once
// Records what a set of robots did during evaluation or play, step by step, and writes it as
// /rollout datasets of shape (num_steps, num_robots, k): base pose and twist, joint positions,
// targets and torques, foot contacts, commands, whether the robot was still in its trial.

#include <string>
#include <vector>

#include "core/hdf5_file.h"
#include "env/locomotion_env.h"

namespace mtac::eval {

class RolloutRecorder {
 public:
  RolloutRecorder(int num_robots, int num_dofs, int num_feet, int max_steps);
  // Appends the state of every robot after a step and the command each acted on in that step
  // (`applied`, read before the step: a heading command's yaw rate changes inside Step());
  // `alive[i]` = 0 once robot i's trial ended.
  void Record(const env::LocomotionEnv& env, const std::vector<env::Command>& applied,
              const std::vector<uint8_t>& alive);
  int num_steps() const { return num_steps_; }
  // Foot contact of robot `i`, foot `f` at step `t`.
  bool contact(int t, int i, int f) const;
  void Write(h5::Writer& writer, const std::string& group, double dt_s) const;

 private:
  int num_robots_, num_dofs_, num_feet_, max_steps_;
  int num_steps_ = 0;
  std::vector<double> p_GB_G_, q_GB_, v_GB_B_, w_GB_B_, joint_pos_, joint_target_, torque_,
      command_;
  std::vector<uint8_t> contact_, alive_;
};

}  // namespace mtac::eval
