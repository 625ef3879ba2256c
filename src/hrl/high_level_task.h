#pragma once
// The task the high-level policy is trained on (Algorithm 2, docs/high_level.md): where an
// episode starts and ends, and how a control step ends it. An episode runs from a start toward a
// goal line at +x under a constant forward command with the heading held: on a file with courses
// (test map, evaluation rows) from a random section boundary of a random course, on a curriculum
// from the origin of a random tile whose difficulty is in tile_difficulty_range, on "plane" from
// the origin. It ends as an evaluation trial does (eval/trial_judge.h, without the stuck rule):
// a fall, the goal line, leaving the course's lateral bounds, or the time limit.

#include <vector>

#include "core/rng.h"
#include "eval/trial_judge.h"
#include "hrl/train_high_config.h"
#include "terrain/terrain_file.h"

namespace mtac::hrl {

// Where one episode runs: start, goal line and lateral bounds, in G.
struct EpisodeCourse {
  double start_x_m = 0.0, start_y_m = 0.0, goal_x_m = 0.0, y_min_m = 0.0, y_max_m = 0.0;
  double speed_mps = 1.0;
};

// The tiles of a curriculum that episodes may start from; an error naming `file` when none.
std::vector<terrain::Tile> EpisodeStartTiles(const terrain::TerrainMap& map,
                                             const HighLevelEpisodes& episodes,
                                             const std::string& file);

// Draws an episode from `rng`: map null for the plane; start_tiles for a curriculum.
EpisodeCourse SampleEpisodeCourse(const terrain::TerrainMap* map,
                                  const std::vector<terrain::Tile>& start_tiles,
                                  const HighLevelEpisodes& episodes, Rng& rng);

// Ground height under a start position: the highest point within 0.5 m (so no foot starts inside
// an obstacle), 0 on the plane.
double StartHeight(const terrain::TerrainMap* map, double x_m, double y_m);

// How the control step that brought the base to (x_m, y_m) ends the episode: kFell when the
// environment ended it (`ended`), kFinished at the goal line, kLeftCourse outside the lateral
// bounds, kTimedOut at `max_steps`, else kRunning. `steps` counts this step.
eval::TrialOutcome JudgeEpisodeStep(const EpisodeCourse& course, double x_m, double y_m, bool ended,
                                    long steps, long max_steps);

}  // namespace mtac::hrl
