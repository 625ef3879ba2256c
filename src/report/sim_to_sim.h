#pragma once
// The sim-to-sim check in the report (docs/report.md, "Sim-to-sim"): the same trials of the same
// sweep run in Simbody (the engine the policies were trained in: the report's own evaluation) and
// in MuJoCo (a second evaluation file, `mtac evaluate --engine mujoco`), cell by cell with both
// Wilson intervals and the exact sign test on the paired trials; and the flat walker's velocity
// tracking in both engines from `mtac play` rollout files.

#include <filesystem>
#include <string>
#include <vector>

#include "report/report_data.h"
#include "report/results_table.h"

namespace mtac::report {

// The engine an evaluation file's trials ran in: its sweep config's trial.engine ("simbody" for
// files from before the key).
std::string EvaluationEngine(const Evaluation& e);

// A `mtac play` rollout file: which policy, engine and command, and what it measured.
struct TrackingRun {
  std::filesystem::path path;
  std::string policy_file;  // the policy it ran (its first recorded input)
  std::string engine;
  double command_vx_mps = 0.0;
  double duration_s = 0.0;
  int64_t num_episodes = 0;
  int64_t num_falls = 0;
  double mean_abs_vx_error_mps = 0.0;
  double mean_lin_vel_error_mps = 0.0;
  // Each episode's mean |v_x error| over its live steps (from /rollout), and the half width of
  // the 95 % t interval of their mean (NaN for fewer than 2 episodes).
  std::vector<double> episode_vx_error_mps;
  double vx_error_half_width_mps = 0.0;
};
// Reads and checks one play file (schema mtac.rollout); errors name the file and what is missing.
TrackingRun ReadTrackingRun(const std::filesystem::path& path);

struct SimToSim {
  Table completion;  // one row per cell the two files share, in the report's cell order
  Table tracking;    // one row per (policy, command) with runs in both engines
  // The cells whose two intervals are apart, e.g. "stairs 50 % 0.75 m/s MTAC: 3/15 vs 11/15".
  std::vector<std::string> apart;
  int64_t cells = 0;
};

// `simbody` must be an evaluation in Simbody and `mujoco` one of the same sweep (name and seed)
// in MuJoCo, whose paired trials ran the same courses; otherwise mtac::Error names the file.
// `tracking` may be empty.
SimToSim CompareEngines(const Evaluation& simbody, const std::vector<Cell>& simbody_cells,
                        const Evaluation& mujoco, const std::vector<TrackingRun>& tracking);

// The README's "Sim-to-sim" section (tables, the cells that differ, how it was made).
std::string SimToSimSection(const SimToSim& s, const std::filesystem::path& mujoco_file);

}  // namespace mtac::report
