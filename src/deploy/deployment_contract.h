#pragma once
// What a program outside mtac needs to run an exported low-level policy (docs/deployment.md):
// the observation to build (terms in order, sizes, per-value scales, clip), the action's meaning
// (joint order, default angles, scale, clip), the PD law (Kp, Kd, torque and speed limits), the
// rates (control period, physics step, decimation), and which policy it is (name, fingerprint,
// iteration, mtac version). Written as the ONNX model's metadata_props (strings; lists as
// comma-separated values, numbers round-trippable) and as a YAML sidecar with the same keys.

#include <cstdint>
#include <string>
#include <vector>

#include "policy/train_expert_config.h"

namespace mtac::deploy {

// 2: the actuator keys and height_sampling.
inline constexpr int kContractVersion = 2;

struct ObservationTerm {
  std::string name;  // base_lin_vel, base_ang_vel, projected_gravity, velocity_commands,
                     // joint_pos, joint_vel, actions, height_scan
  int size = 0;
};

struct DeploymentContract {
  std::string policy_name;
  std::string policy_kind = "low_level";
  std::string policy_fingerprint;  // the HDF5 policy's `fingerprint` attribute
  int64_t policy_iteration = 0;
  std::string mtac_version;
  std::string input_name = "obs";
  std::string output_name = "actions";
  int observation_size = 0;
  int action_size = 0;
  std::vector<std::string> joint_names;  // action (and observation) order
  std::vector<double> default_joint_pos_rad;
  std::vector<double> joint_stiffness_Nm_per_rad;
  std::vector<double> joint_damping_Nms_per_rad;
  double torque_limit_Nm = 0.0;
  double joint_speed_limit_rad_per_s = 0.0;
  // The drive the policy was trained with (sim.actuator.model): "pd" (the stiffness, damping and
  // torque limit above) or "network" (legged_gym's actuator network, identified by the SHA-256
  // of its TorchScript source; empty with the PD).
  std::string actuator_model = "pd";
  std::string actuator_network_sha256;
  double action_scale = 0.0;  // q* = default_joint_pos + action_scale * clip(a, +-action_clip)
  double action_clip = 0.0;
  std::vector<ObservationTerm> observation_terms;
  std::vector<double> observation_scale;  // per value (observation_size)
  double observation_clip = 0.0;
  std::vector<std::string> command_names = {"lin_vel_x", "lin_vel_y", "ang_vel_z"};
  std::vector<double> command_scale;
  double control_period_s = 0.0;
  double physics_dt_s = 0.0;
  int decimation = 0;
  // height_scan only: the grid in the base's yaw frame (x outer, y inner) and
  // value = clip(base_z - height_base_offset_m - ground_z, -height_clip_m, height_clip_m) * scale.
  std::vector<double> height_points_x_m, height_points_y_m;
  double height_base_offset_m = 0.5;
  double height_clip_m = 1.0;
  // How ground_z is read at a point: the lowest of the heightfield vertices (i, j), (i + 1, j),
  // (i, j + 1) of the cell that holds it, as legged_gym does (docs/previous_work.md, section 1.8).
  std::string height_sampling = "lowest_of_three_vertices";
};

// The contract of a policy trained with `config`; identity fields from the policy file.
DeploymentContract MakeContract(const policy::TrainExpertConfig& config, int observation_size,
                                int action_size, const std::string& fingerprint, int64_t iteration);

// One metadata_props entry; `list` marks comma-separated lists (sequences in the YAML sidecar).
struct MetadataEntry {
  std::string key;
  std::string value;
  bool list = false;
};
using KeyValues = std::vector<MetadataEntry>;

// The metadata_props, in a fixed order.
KeyValues ToKeyValues(const DeploymentContract& contract);
// The inverse of ToKeyValues; a missing key or an unparsable value is an mtac::Error naming
// `source` and the key.
DeploymentContract FromKeyValues(const KeyValues& values, const std::string& source);

// "1,2.5,-3" (each number the shortest text that reads back as the same double) and back.
std::string JoinNumbers(const std::vector<double>& values);
std::string JoinNames(const std::vector<std::string>& names);

// The key-values as YAML: numbers as numbers, comma lists as sequences, a comment on top.
std::string KeyValuesToYaml(const KeyValues& values, const std::string& comment);

}  // namespace mtac::deploy
