#include "cli/view_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/hdf5_file.h"
#include "core/output_lock.h"
#include "view/replay.h"
#include "view/replay_page.h"

namespace mtac::cli {

namespace {
struct ViewOptions {
  std::filesystem::path rollout;
  long long trial = -1;
  view::TrialFilter filter;
  std::filesystem::path out;
};
}  // namespace

void AddViewCommand(CLI::App& app) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* command = app.add_subcommand(
      "view", "Write a self-contained HTML page that replays one recorded trial in 3-D");
  command
      ->add_option("--rollout", o->rollout,
                   "Evaluation file (mtac evaluate) or rollout file (mtac play)")
      ->required();
  CLI::Option* trial =
      command
          ->add_option("--trial", o->trial,
                       "Row of the evaluation's /trials table, or the play episode (0 = the first)")
          ->check(CLI::Range(0, 100000000));
  for (CLI::Option* filter :
       {command->add_option(
            "--policy", o->filter.policy,
            "Without --trial: the first trial of this policy (a name of the sweep)"),
        command->add_option(
            "--terrain-type", o->filter.terrain_type,
            "Without --trial: ... on this terrain type (stairs, bumpy, steps, test_map)"),
        command->add_option(
            "--outcome", o->filter.outcome,
            "Without --trial: ... with this outcome (finished, fell, stuck, "
            "left_course, timed_out, sim_failure, or failed for any but finished)")})
    filter->excludes(trial);
  command->add_option("--out", o->out, "The HTML file to write")->required();
  command->callback([o] {
    const std::string schema = h5::Reader(o->rollout).GetStringAttribute("/", "schema");
    view::Replay replay;
    if (schema == "mtac.rollout") {  // mtac play: --trial is the episode
      if (!o->filter.policy.empty() || !o->filter.terrain_type.empty() ||
          !o->filter.outcome.empty())
        throw Error(o->rollout.string() +
                    ": a play rollout has no policies, terrain types or outcomes to choose "
                    "from; choose the episode with --trial");
      replay = view::ReadPlayReplay(o->rollout, std::max(0LL, o->trial));
    } else if (schema == "mtac.evaluation") {
      const int64_t trial = o->trial >= 0 ? o->trial : view::FindTrial(o->rollout, o->filter);
      replay = view::ReadEvaluationReplay(o->rollout, trial);
    } else {
      throw Error(o->rollout.string() + ": schema is '" + schema +
                  "', expected 'mtac.evaluation' (mtac evaluate) or 'mtac.rollout' (mtac play)");
    }
    const std::string page = view::ReplayPage(replay);
    const OutputLock lock(o->out);
    WriteFileAtomic(o->out, page);
    std::printf("view: %s (%d frames, %.1f s, %s): wrote %s (%.1f MB)\n", replay.title.c_str(),
                replay.num_frames, replay.num_frames * replay.dt_s, replay.outcome.c_str(),
                o->out.c_str(), page.size() / 1e6);
  });
}

}  // namespace mtac::cli
