#pragma once
// The trials of an evaluation sweep (docs/evaluation.md, "Trials"): one per (policy, terrain
// type, difficulty scale, speed, trial index k). Trial k of a cell runs the k-th course of its
// type and scale (its own terrain realization while the file has enough) and starts with an
// offset drawn from a stream keyed by the cell and k, never by the policy or the cell's position
// in the sweep: every sweep gives a policy the same trials, and two policies face the same trial
// k, so their results can be compared pair by pair.

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "eval/sweep_config.h"
#include "terrain/terrain_file.h"

namespace mtac::eval {

inline constexpr char kTestMapType[] = "test_map";             // a trial's terrain_type
inline constexpr char kTestMapBandCourse[] = "test_map_band";  // a band course's terrain_type

struct TrialSpec {
  int policy = 0;            // index into config.policies
  std::string terrain_type;  // "stairs", "bumpy", "steps" or "test_map"
  // The row's scale; on the test map the band's scale, NaN for the held-out courses.
  double difficulty_scale = std::nan("");
  double velocity_mps = 0.0;
  int trial = 0;   // k, the index within its cell
  int course = 0;  // index into the terrain file's courses
  std::string policy_file;
  std::string terrain_file;
  double start_y_offset_m = 0.0;
  double start_yaw_rad = 0.0;
};

// Courses for a trial's terrain type and scale, in the file's order (realizations ascending):
// rows of `type` at `scale`; for "test_map", the held-out courses (scale NaN) or the band courses
// of that scale.
std::vector<int> MatchingCourses(const terrain::TerrainMap& map, const std::string& type,
                                 double scale);

// Every trial in the canonical order of the results table (rows by policy, type, scale, speed,
// k; then the test map by policy, band (held-out first), speed, k). `maps` holds every terrain
// file the sweep names; a type and scale without courses is an error naming the key.
std::vector<TrialSpec> PlanTrials(const eval::SweepConfig& config,
                                  const std::map<std::string, terrain::TerrainMap>& maps);

}  // namespace mtac::eval
