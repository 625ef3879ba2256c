#pragma once
// What `mtac report` reads from an evaluation file (schema "mtac.evaluation", written by
// `mtac evaluate`; layout in docs/report.md) and the per-cell summaries its tables and figures
// show. A cell is one (policy, terrain type, difficulty scale, commanded velocity).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/hdf5_file.h"
#include "core/provenance.h"
#include "eval/wilson.h"

namespace mtac::report {

// The schema and newest layout version `mtac evaluate` writes and `mtac report` reads.
inline constexpr char kReportInputSchema[] = "mtac.evaluation";
inline constexpr int64_t kReportInputSchemaVersion = 1;

struct EvalPolicy {
  std::string name;          // e.g. "expert", "generalist", "mtac"
  std::string label;         // the paper's label, e.g. "MTAC", "Generalized PPO"
  std::string file_pattern;  // e.g. "artifacts/policies/{terrain}.h5"
};

// /trials/*: one entry per trial.
struct EvalTrials {
  std::vector<int32_t> policy;  // index into Evaluation::policies
  std::vector<std::string> terrain_type;
  std::vector<double> difficulty_scale;  // NaN for the test map
  std::vector<double> velocity_mps;
  std::vector<int32_t> trial;
  std::vector<int32_t> course;
  std::vector<std::string> course_name;
  std::vector<std::string> policy_file;
  std::vector<uint8_t> success;
  std::vector<std::string> outcome;
  std::vector<double> time_to_finish_s;  // NaN unless success
  std::vector<double> duration_s;
  std::vector<double> distance_m;
  std::vector<double> mean_abs_vx_error_mps;
  std::vector<double> mean_abs_vy_mps;
  std::vector<double> mean_abs_yaw_rate_error_rad_per_s;
  std::vector<double> mean_lin_vel_error_mps;
  std::vector<int64_t> rollout_offset;
  std::vector<int64_t> rollout_length;
  size_t size() const { return policy.size(); }
};

// /rollouts/*: the samples the report plots or aggregates (row-major, S rows).
struct EvalRollouts {
  double dt_s = 0.0;
  std::vector<std::string> joint_names;
  std::vector<std::string> terrain_family_names;
  std::vector<std::string> expert_names;
  std::vector<float> t_s;               // S
  std::vector<float> v_GB_B;            // S x 3
  std::vector<float> w_GB_B;            // S x 3
  std::vector<float> command;           // S x 3: v_x, v_y, yaw rate
  std::vector<float> joint_pos_rad;     // S x 12
  std::vector<float> joint_target_rad;  // S x 12
  std::vector<int32_t> active_expert;   // S, -1 for a single policy
  std::vector<int32_t> terrain_family;  // S, -1 outside tiles
  size_t num_samples() const { return t_s.size(); }
  size_t num_joints() const { return joint_names.size(); }
};

struct Evaluation {
  std::filesystem::path path;
  Provenance provenance;
  std::string name;  // the sweep's name
  std::vector<EvalPolicy> policies;
  EvalTrials trials;
  EvalRollouts rollouts;
};

// Reads and checks an evaluation file: schema, every dataset present with consistent lengths,
// policy indices and rollout ranges in bounds. Errors are one line naming the file and dataset.
Evaluation ReadEvaluation(const std::filesystem::path& path);

struct Cell {
  int policy = 0;
  std::string terrain_type;
  double difficulty_scale = 0.0;  // NaN for the test map
  double velocity_mps = 0.0;
  std::vector<size_t> rows;  // trial rows, in file order
  int64_t successes = 0;
  int64_t falls = 0;                   // outcome "fell"
  int64_t stuck = 0;                   // outcome "stuck"
  int64_t left_course = 0;             // outcome "left_course"
  eval::Interval interval;             // 95 % Wilson interval of successes / trials
  double mean_time_to_finish_s = 0.0;  // over successful trials; NaN when none
  double mean_distance_m = 0.0;
  double mean_abs_vx_error_mps = 0.0;  // means of the per-trial means (NaN ones skipped)
  double mean_abs_yaw_rate_error_rad_per_s = 0.0;
  int64_t trials() const { return static_cast<int64_t>(rows.size()); }
  double completion_rate() const {
    return rows.empty() ? 0.0 : static_cast<double>(successes) / static_cast<double>(rows.size());
  }
};

// Groups the trials into cells, in order of first appearance.
std::vector<Cell> GroupCells(const Evaluation& evaluation);

// The trial whose rollout represents (policy, terrain type) in the figures, chosen
// deterministically: scale 1.0 if that was run (else the largest scale), then the lowest commanded
// velocity, then the lowest trial index, then file order; only trials with samples. -1 if none.
int64_t RepresentativeTrial(const Evaluation& evaluation, int policy,
                            const std::string& terrain_type);

}  // namespace mtac::report
