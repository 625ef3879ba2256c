#include "eval/trial_plan.h"

#include <cstdio>

#include "core/error.h"
#include "core/rng.h"
#include "eval/cell_key.h"

namespace mtac::eval {
namespace {

// The stream purpose of a cell's trial starts, e.g. "trial_start/stairs/0.5/1.75".
std::string CellStream(const std::string& type, double scale, double velocity_mps) {
  char buffer[96];
  if (std::isnan(scale))
    std::snprintf(buffer, sizeof(buffer), "trial_start/%s/held_out/%.6g", type.c_str(),
                  velocity_mps);
  else
    std::snprintf(buffer, sizeof(buffer), "trial_start/%s/%.6g/%.6g", type.c_str(), scale,
                  velocity_mps);
  return buffer;
}

std::string ScaleText(double scale) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", scale);
  return buffer;
}

}  // namespace

std::vector<int> MatchingCourses(const terrain::TerrainMap& map, const std::string& type,
                                 double scale) {
  const bool band = type == kTestMapType && !std::isnan(scale);
  const std::string course_type = band ? kTestMapBandCourse : type;
  std::vector<int> out;
  for (size_t c = 0; c < map.courses.size(); ++c) {
    const terrain::Course& course = map.courses[c];
    if (course.terrain_type != course_type) continue;
    if (course_type != kTestMapType && !eval::SameDifficultyScale(course.difficulty_scale, scale))
      continue;
    out.push_back(static_cast<int>(c));
  }
  return out;
}

std::vector<TrialSpec> PlanTrials(const eval::SweepConfig& config,
                                  const std::map<std::string, terrain::TerrainMap>& maps) {
  std::vector<TrialSpec> trials;
  // One cell: num_trials trials of `policy` on (type, scale) at speed v.
  auto add_cell = [&](int policy, const std::string& type, double scale, double v, int num_trials,
                      const std::string& terrain_file, const std::vector<int>& courses) {
    const std::string stream = CellStream(type, scale, v);
    for (int k = 0; k < num_trials; ++k) {
      TrialSpec t;
      t.policy = policy;
      t.terrain_type = type;
      t.difficulty_scale = scale;
      t.velocity_mps = v;
      t.trial = k;
      t.course = courses[static_cast<size_t>(k) % courses.size()];
      t.policy_file =
          config.policies[policy].FileFor(type == kTestMapType ? "" : type, config.policy_suffix);
      t.terrain_file = terrain_file;
      Rng rng = MakeRng(config.seed, stream, static_cast<uint64_t>(k));
      t.start_y_offset_m =
          rng.Uniform(-config.trial.start_jitter_y_m, config.trial.start_jitter_y_m);
      t.start_yaw_rad =
          rng.Uniform(-config.trial.start_jitter_yaw_rad, config.trial.start_jitter_yaw_rad);
      trials.push_back(t);
    }
  };
  auto courses_of = [&](const std::string& file, const std::string& type, double scale,
                        const std::string& key) {
    std::vector<int> courses = MatchingCourses(maps.at(file), type, scale);
    if (courses.empty()) {
      const bool band = type == kTestMapType && !std::isnan(scale);
      throw Error(file + ": no " + (type == kTestMapType ? "test-map" : "evaluation") +
                  " course of type '" + (band ? kTestMapBandCourse : type) + "'" +
                  (std::isnan(scale) ? "" : " at difficulty scale " + ScaleText(scale)) + " (" +
                  key + (band ? "; the terrain config's test_map.bands makes them" : "") + ")");
    }
    return courses;
  };
  const eval::RowSweepConfig& rows = config.rows;
  if (!rows.policies.empty() && rows.num_trials > 0)
    for (const std::string& name : rows.policies) {
      const int p = config.FindPolicy(name);
      for (const std::string& type : rows.terrain_types)
        for (double scale : rows.difficulty_scales) {
          const std::vector<int> courses = courses_of(
              rows.terrain_file, type, scale, "rows.terrain_types / rows.difficulty_scales");
          for (double v : rows.velocities_mps)
            add_cell(p, type, scale, v, rows.num_trials, rows.terrain_file, courses);
        }
    }
  const eval::TestMapSweepConfig& tm = config.test_map;
  if (!tm.policies.empty()) {
    std::vector<std::pair<double, int>> bands;  // (scale, trials); NaN: the held-out courses
    if (tm.num_trials > 0) bands.emplace_back(std::nan(""), tm.num_trials);
    if (tm.num_trials_per_band > 0)
      for (double s : tm.difficulty_scales) bands.emplace_back(s, tm.num_trials_per_band);
    for (const std::string& name : tm.policies) {
      const int p = config.FindPolicy(name);
      for (const auto& [scale, num_trials] : bands) {
        const std::vector<int> courses =
            courses_of(tm.terrain_file, kTestMapType, scale,
                       std::isnan(scale) ? "test_map.terrain_file" : "test_map.difficulty_scales");
        for (double v : tm.velocities_mps)
          add_cell(p, kTestMapType, scale, v, num_trials, tm.terrain_file, courses);
      }
    }
  }
  return trials;
}

}  // namespace mtac::eval
