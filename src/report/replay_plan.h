#pragma once
// Which trials the report replays (docs/report.md, "Replays"): for every policy and terrain type,
// the first finished and the first failed trial in file order (when there are any), written as
// replay pages under replays/; and per table one filmstrip, of the most informative trial: the
// first trial (hardest difficulty first) that the table's first two policies ended differently
// on the same keyed trial (same course and start), shown for the one that failed; without such a
// pair, the first policy's representative trial.

#include <cstdint>
#include <string>
#include <vector>

#include "report/report_data.h"

namespace mtac::report {

struct ReplayLink {
  std::string policy_label;
  std::string terrain_type;
  bool finished = false;
  int64_t trial = 0;  // row of /trials
  std::string file;   // relative to the report folder, e.g. "replays/expert_stairs_failed.html"
  std::string label;  // the trial in its cell, e.g. "100 %, 0.75 m/s, trial 3"
};

struct FilmstripPlan {
  std::string terrain_type;
  int64_t trial = 0;
  double from_s = 0.0, to_s = 0.0;  // the frames shown: the whole trial, or a failure's last 8 s
  std::string png;                  // e.g. "filmstrip_stairs.png"
  std::string page;                 // its replay page (one of the links, or its own)
  std::string caption;
};

struct ReplayPlan {
  std::vector<ReplayLink> replays;
  std::vector<FilmstripPlan> filmstrips;
};

ReplayPlan PlanReplays(const Evaluation& e, const std::vector<std::string>& terrain_types);

}  // namespace mtac::report
