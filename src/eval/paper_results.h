#pragma once
// The completion rates the paper reports (Tables I-III), read from a data file
// (configs/paper_results.yaml) with the strict config loader, and looked up by the cell of an
// evaluation: policy label, terrain type, difficulty scale and commanded velocity.
//
//   source: "..."            # where the numbers come from
//   results:
//     - {table: 1, policy_label: MTAC, terrain_type: stairs, difficulty_scale: 0.5,
//        velocity_mps: 0.75, completion_rate: 1.0}

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/config.h"

namespace mtac::eval {

// The paper's table of each terrain type: stairs I, bumpy II, steps III (0 for any other).
int PaperTableOf(const std::string& terrain_type);

struct PaperResult {
  int table = 0;                  // 1, 2 or 3 (Table I, II, III)
  std::string policy_label;       // "MTAC" or "Generalized PPO"
  std::string terrain_type;       // stairs, bumpy or steps
  double difficulty_scale = 0.0;  // 0.5 or 1.0
  double velocity_mps = 0.0;      // commanded forward speed
  double completion_rate = 0.0;   // in [0, 1]
  template <class V>
  void Visit(V& v) {
    v("table", table, config::Check::Range(1, 3));
    v("policy_label", policy_label, config::Check::OneOf({"MTAC", "Generalized PPO"}));
    v("terrain_type", terrain_type, config::Check::OneOf({"stairs", "bumpy", "steps"}));
    v("difficulty_scale", difficulty_scale, config::Check::Range(0.5, 1.0));
    v("velocity_mps", velocity_mps, config::Check::Positive());
    v("completion_rate", completion_rate, config::Check::Range(0.0, 1.0));
  }
};

struct PaperResults {
  std::string source;  // citation of the numbers
  std::vector<PaperResult> results;
  template <class V>
  void Visit(V& v) {
    v("source", source);
    v("results", results);
  }
  // Every entry complete, its table matching its terrain type, no cell listed twice.
  std::string Validate() const;
};

// Loads and validates a paper-results file; errors name the file and key.
PaperResults LoadPaperResults(const std::filesystem::path& path);

// The entry for a cell (the same cell as eval/cell_key.h decides it), or nothing when the paper
// reports none.
std::optional<PaperResult> FindPaperResult(const PaperResults& paper, const std::string& label,
                                           const std::string& terrain_type, double scale,
                                           double velocity_mps);

}  // namespace mtac::eval
