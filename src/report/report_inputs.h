#pragma once
// What the report says about its inputs: for every file the evaluation recorded or its trials
// used, the policy's provenance (name, profile, robots, iterations, seed, commit), terrain files,
// and notes on files that give no training curves.

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "report/report_data.h"
#include "report/results_table.h"

namespace mtac::report {

// A policy file: what trained it.
struct PolicyFileInfo {
  std::string path;
  std::string used_by;  // "expert (stairs, bumpy)"
  std::string name;
  std::string profile;
  int64_t num_envs = 0;
  int64_t max_iterations = 0;
  int64_t iteration = 0;
  uint64_t seed = 0;
  std::string git_commit;
  std::string created_utc;
};

struct ReportInputs {
  std::vector<PolicyFileInfo> policies;        // schema mtac.policy: training curves drawn
  std::vector<PolicyFileInfo> others;          // other policy files the trials used (no curves)
  std::vector<std::string> terrains;           // schema mtac.terrain
  std::vector<std::string> notes;              // files skipped, and why
  std::vector<std::string> high_level_curves;  // PNGs of the high-level policies' training logs
  // Per-level curriculum outcomes at the end of training, one per policy that logged them.
  std::vector<std::pair<std::string, Table>> curriculum_tables;
};

// Reads every input of `e` (its recorded inputs, then the trials' policy files); files that cannot
// be read become notes, not errors. `profiles_dir` names the profile of files written before
// recipes were recorded (by their training budget).
ReportInputs ReadReportInputs(const Evaluation& e, const std::filesystem::path& profiles_dir);

}  // namespace mtac::report
