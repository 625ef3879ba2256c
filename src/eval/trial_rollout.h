#pragma once
// The rollout of one evaluation trial, sampled every few control steps (the /rollouts datasets of
// an evaluation file, docs/artifacts.md): base pose and twist, the command actually applied,
// joint positions and targets, foot contacts, the contact force on each body from its non-foot
// shapes (a shank on a riser, a knee on a nose), the expert driving the legs, and the terrain
// family under the base. Reserve() once, then Append() allocates nothing.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/hdf5_file.h"

namespace mtac::eval {

struct TrialSample {
  float t_s = 0.0f;
  float p_GB_G[3] = {};
  float rpy_GB_rad[3] = {};
  float v_GB_B[3] = {};
  float w_GB_B[3] = {};
  float command[3] = {};                     // v_x (m/s), v_y (m/s), yaw rate (rad/s)
  const double* joint_pos_rad = nullptr;     // (num_dofs)
  const double* joint_target_rad = nullptr;  // (num_dofs)
  const uint8_t* foot_contact = nullptr;     // (num_feet)
  // (num_bodies) |F| of the contact on each merged body's non-foot shapes, N (RobotData::
  // body_contact_force_G)
  const float* body_contact_force_N = nullptr;
  const float* foot_contact_force_G = nullptr;  // (num_feet x 3) N, world frame
  int8_t active_expert = -1;
  int8_t terrain_family = -1;
};

class TrialRollout {
 public:
  TrialRollout(int num_dofs, int num_feet, int num_bodies)
      : num_dofs_(num_dofs), num_feet_(num_feet), num_bodies_(num_bodies) {}
  void Reserve(int64_t samples);
  void Append(const TrialSample& s);
  int64_t size() const { return static_cast<int64_t>(t_s_.size()); }

  // Concatenates `rollouts` in order into datasets under `group` (t_s, p_GB_G, ...).
  static void WriteAll(h5::Writer& writer, const std::string& group,
                       const std::vector<const TrialRollout*>& rollouts, int num_dofs, int num_feet,
                       int num_bodies);
  // The inverse: the rollouts at (offsets[k], lengths[k]) of the datasets under `group`, as
  // WriteAll wrote them (merge-eval). Errors name the file and dataset.
  static std::vector<std::unique_ptr<TrialRollout>> ReadAll(
      const h5::Reader& reader, const std::string& group, const std::vector<int64_t>& offsets,
      const std::vector<int64_t>& lengths, int num_dofs, int num_feet, int num_bodies);

 private:
  // Every column once, for WriteAll and ReadAll: f(member, values per sample, dataset name).
  template <class F>
  static void ForEachColumn(int num_dofs, int num_feet, int num_bodies, F&& f);

  int num_dofs_, num_feet_, num_bodies_;
  std::vector<float> t_s_, p_GB_G_, rpy_GB_rad_, v_GB_B_, w_GB_B_, command_, joint_pos_rad_,
      joint_target_rad_, body_contact_force_N_, foot_contact_force_G_;
  std::vector<uint8_t> foot_contact_;
  std::vector<int8_t> active_expert_, terrain_family_;
};

}  // namespace mtac::eval
