#pragma once
// The config of `mtac evaluate` (configs/sweeps/NAME.yaml, docs/evaluation.md): which policies run
// on which evaluation rows at which difficulty scales and commanded speeds, how many trials each,
// and the integrated test-map comparison.

#include <cstdint>
#include <string>
#include <vector>

#include "core/config.h"

namespace mtac::eval {

using config::Check;

// A policy under test. `file` may contain "{terrain}", replaced by the terrain type of the row
// (so "artifacts/policies/{terrain}.h5" is the expert of each terrain), and "{suffix}", replaced
// by the sweep's policy_suffix (so one sweep file serves every training profile).
struct SweepPolicyConfig {
  std::string name;   // used in the results and in rows.policies / test_map.policies
  std::string label;  // the paper's name for it in the tables, e.g. "MTAC", "Generalized PPO"
  std::string file;
  template <class V>
  void Visit(V& v) {
    v("name", name);
    v("label", label);
    v("file", file);
  }
  // The file for a terrain type and policy suffix.
  std::string FileFor(const std::string& terrain_type, const std::string& suffix) const;
  bool per_terrain() const { return file.find("{terrain}") != std::string::npos; }
};

// Trials on the 1 x 5 evaluation rows (paper Sec. IV.A, Tables I-III).
struct RowSweepConfig {
  std::string terrain_file = "artifacts/terrain/eval_rows.h5";
  std::vector<std::string> policies = {"expert", "generalist"};
  std::vector<std::string> terrain_types = {"stairs", "bumpy", "steps"};
  std::vector<double> difficulty_scales = {0.5, 1.0};
  std::vector<double> velocities_mps = {0.75, 1.75};
  int num_trials = 15;  // per (policy, type, scale, speed); cycles through the realizations
  template <class V>
  void Visit(V& v) {
    v("terrain_file", terrain_file);
    v("policies", policies);
    v("terrain_types", terrain_types, Check::OneOf({"stairs", "bumpy", "steps"}));
    v("difficulty_scales", difficulty_scales, Check::Positive());
    v("velocities_mps", velocities_mps, Check::Positive());
    v("num_trials", num_trials, Check::Range(0, 100000));
  }
};

// Trials on the integrated test map (paper Sec. IV.B): every policy on the same courses.
struct TestMapSweepConfig {
  std::string terrain_file = "artifacts/terrain/test_map.h5";
  std::vector<std::string> policies;  // none: no test-map trials
  std::vector<double> velocities_mps = {1.0};
  int num_trials = 12;  // per (policy, speed) on the held-out courses; trial k runs course k mod n
  // Difficulty bands: courses of the test_map layout's `bands` (terrain_type "test_map_band")
  // whose sections all have difficulty s; num_trials_per_band per (policy, band, speed), trial k
  // on the band's k-th course (cycling when there are fewer).
  std::vector<double> difficulty_scales;
  int num_trials_per_band = 24;
  template <class V>
  void Visit(V& v) {
    v("terrain_file", terrain_file);
    v("policies", policies);
    v("velocities_mps", velocities_mps, Check::Positive());
    v("num_trials", num_trials, Check::Range(0, 100000));
    v("difficulty_scales", difficulty_scales, Check::Positive());
    v("num_trials_per_band", num_trials_per_band, Check::Range(0, 100000));
  }
};

// How one trial runs.
struct TrialConfig {
  // Time limit = time_budget_factor x (finish x - start x) / commanded speed.
  double time_budget_factor = 2.0;
  double start_jitter_y_m = 0.25;     // uniform lateral offset of the start
  double start_jitter_yaw_rad = 0.0;  // uniform initial yaw; the heading command stays 0 (+x)
  // Gain of the heading controller that keeps the robot facing +x: yaw-rate command
  // clip(gain * wrap(0 - yaw), +-1 rad/s), as legged_gym's heading mode; 0 = the policy's own.
  double heading_gain = 0.0;
  // Steering toward the course's centre line: the heading command points at the centre line this
  // far ahead of the base (pure pursuit); 0 holds the heading +x.
  double lookahead_m = 0.0;
  int rollout_stride_steps = 2;  // one rollout sample every this many control steps
  // A trial is "stuck" (an outcome of its own) when the base has not moved stuck_progress_m
  // further along the course than its best for stuck_after_s; 0 disables the rule.
  double stuck_after_s = 10.0;
  double stuck_progress_m = 0.5;
  // The terrain surface the trials run on (sim/terrain_surface.h): "policy", the one each policy
  // was trained on (its own contact.terrain_surface), or "trimesh" / "bilinear" for all of them
  // (the cross-evaluation of docs/simulation.md, "Terrain surface").
  std::string terrain_surface = "policy";
  // The physics engine of the trials: "simbody", mtac's own (the one the policies were trained
  // in), or "mujoco", MuJoCo 2.2.2 with the same robot, PD law, control period and collision
  // surface (mjsim/mujoco_physics.h): the sim-to-sim check (docs/simulation.md, "MuJoCo").
  std::string engine = "simbody";
  // MuJoCo's terrain: the sample spacing of the height field window around each robot, sampled
  // from the collision surface (a riser becomes a ramp this wide; mjsim/mujoco_physics.h).
  double mujoco_hfield_spacing_m = 0.01;
  // The contact method of the trials (sim/sim_params.h, ContactMethodConfig): "policy", each
  // policy's own, or one value for all of them (the stall attribution of docs/findings.md). In
  // MuJoCo, capsules are MuJoCo's own unless `capsules` is "sampled_spheres".
  struct ContactMethodOverride {
    std::string capsules = "policy";        // or "segment", "sampled_spheres"
    std::string implicit_solve = "policy";  // or "cholesky", "lu"
    bool operator==(const ContactMethodOverride&) const = default;
    template <class V>
    void Visit(V& v) {
      v("capsules", capsules, Check::OneOf({"policy", "segment", "sampled_spheres"}));
      v("implicit_solve", implicit_solve, Check::OneOf({"policy", "cholesky", "lu"}));
    }
  };
  ContactMethodOverride contact_method;
  template <class V>
  void Visit(V& v) {
    v("time_budget_factor", time_budget_factor, Check::Positive());
    v("start_jitter_y_m", start_jitter_y_m, Check::NonNegative());
    v("start_jitter_yaw_rad", start_jitter_yaw_rad, Check::NonNegative());
    v("heading_gain", heading_gain, Check::NonNegative());
    v("lookahead_m", lookahead_m, Check::NonNegative());
    v("rollout_stride_steps", rollout_stride_steps, Check::Range(1, 100000));
    v("stuck_after_s", stuck_after_s, Check::NonNegative());
    v("stuck_progress_m", stuck_progress_m, Check::NonNegative());
    v("terrain_surface", terrain_surface, Check::OneOf({"policy", "trimesh", "bilinear"}));
    v("engine", engine, Check::OneOf({"simbody", "mujoco"}));
    v("mujoco_hfield_spacing_m", mujoco_hfield_spacing_m, Check::Range(0.001, 0.1));
    v("contact_method", contact_method, Check::OmittedAtDefault());
  }
};

struct SweepConfig {
  std::string name = "sweep";
  uint64_t seed = 1;
  std::string policy_suffix;  // replaces {suffix} in policy files, e.g. _paper
  std::vector<SweepPolicyConfig> policies;
  RowSweepConfig rows;
  TestMapSweepConfig test_map;
  TrialConfig trial;
  template <class V>
  void Visit(V& v) {
    v("name", name, Check::FileName());
    v("seed", seed);
    v("policy_suffix", policy_suffix);
    v("policies", policies);
    v("rows", rows);
    v("test_map", test_map);
    v("trial", trial);
  }
  // Names in rows.policies / test_map.policies exist and are unique; no "{terrain}" policy on the
  // test map; the terrain types are those of the evaluation rows.
  std::string Validate() const;
  // Index into `policies` of a name, or -1.
  int FindPolicy(const std::string& name) const;
};

}  // namespace mtac::eval
