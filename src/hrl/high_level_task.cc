#include "hrl/high_level_task.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "terrain/heightfield.h"

namespace mtac::hrl {

std::vector<terrain::Tile> EpisodeStartTiles(const terrain::TerrainMap& map,
                                             const HighLevelEpisodes& episodes,
                                             const std::string& file) {
  std::vector<terrain::Tile> tiles;
  for (const auto& t : map.tiles)
    if (t.difficulty >= episodes.tile_difficulty_range[0] &&
        t.difficulty <= episodes.tile_difficulty_range[1])
      tiles.push_back(t);
  if (tiles.empty())
    throw Error(file + ": no tile with difficulty in episodes.tile_difficulty_range");
  return tiles;
}

EpisodeCourse SampleEpisodeCourse(const terrain::TerrainMap* map,
                                  const std::vector<terrain::Tile>& start_tiles,
                                  const HighLevelEpisodes& episodes, Rng& rng) {
  EpisodeCourse c;
  const auto& speeds = episodes.command_speeds_mps;
  c.speed_mps = speeds[rng.UniformInt(0, static_cast<int64_t>(speeds.size()) - 1)];
  const double goal = episodes.goal_distance_m;
  if (!map) {
    c.goal_x_m = goal;
    c.y_min_m = -1e3;
    c.y_max_m = 1e3;
  } else if (!map->courses.empty()) {
    const auto& course =
        map->courses[rng.UniformInt(0, static_cast<int64_t>(map->courses.size()) - 1)];
    const double length = map->tile_length_m;
    const int64_t last = std::max<int64_t>(
        0,
        static_cast<int64_t>(std::floor((course.finish_x_m - goal - course.start_m[0]) / length)));
    c.start_x_m = course.start_m[0] + length * rng.UniformInt(0, last);
    c.start_y_m = course.start_m[1];
    c.goal_x_m = std::min(c.start_x_m + goal, course.finish_x_m);
    c.y_min_m = course.y_min_m;
    c.y_max_m = course.y_max_m;
  } else {
    const auto& t = start_tiles[rng.UniformInt(0, static_cast<int64_t>(start_tiles.size()) - 1)];
    c.start_x_m = t.origin_m[0];
    c.start_y_m = t.origin_m[1];
    c.goal_x_m = c.start_x_m + goal;
    c.y_min_m = t.bounds_m[2];
    c.y_max_m = t.bounds_m[3];
  }
  return c;
}

double StartHeight(const terrain::TerrainMap* map, double x_m, double y_m) {
  if (!map) return 0.0;
  double z = -1e9;
  for (int a = -2; a <= 2; ++a)
    for (int b = -2; b <= 2; ++b)
      z = std::max(z, terrain::HeightAt(map->heightfield, x_m + 0.25 * a, y_m + 0.25 * b));
  return z;
}

eval::TrialOutcome JudgeEpisodeStep(const EpisodeCourse& course, double x_m, double y_m, bool ended,
                                    long steps, long max_steps) {
  const eval::CourseLimits limits{course.start_x_m, course.goal_x_m, course.y_min_m,
                                  course.y_max_m};
  const eval::TrialOutcome outcome = eval::JudgeCourseStep(limits, x_m, y_m, ended, false);
  if (outcome != eval::TrialOutcome::kRunning) return outcome;
  return steps >= max_steps ? eval::TrialOutcome::kTimedOut : eval::TrialOutcome::kRunning;
}

}  // namespace mtac::hrl
