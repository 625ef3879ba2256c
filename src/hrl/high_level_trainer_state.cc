// HighLevelTrainer's checkpoint: the learner (rl/checkpoint.h), then under /trainer_state each
// group's environment and controller history, every robot's episode, return, previous expert and
// its two random streams (core/rng_io.h). Under mpirun each rank saves its block of the robots and
// rank 0 merges the blocks into the file one process writes.

#include <algorithm>

#include "core/error.h"
#include "core/hdf5_bytes.h"
#include "core/hdf5_concatenate.h"
#include "core/mpi_world.h"
#include "core/rng_io.h"
#include "hrl/high_level_trainer.h"
#include "rl/checkpoint.h"

namespace mtac::hrl {
namespace {

template <class R, class S>
std::vector<R*> Streams(S& robots, bool noise, size_t first, size_t count) {
  std::vector<R*> rngs;
  rngs.reserve(count);
  for (size_t i = first; i < first + count; ++i)
    rngs.push_back(noise ? &robots[i].noise_rng : &robots[i].episode_rng);
  return rngs;
}

std::string GroupPath(size_t k) { return "/trainer_state/env_" + std::to_string(k); }
std::string HistoryPath(size_t k) { return "/trainer_state/history_" + std::to_string(k); }

}  // namespace

void HighLevelTrainer::Save(h5::Writer& w) const {
  rl::WriteLearnerState(*ppo_, iteration_, w);
  if (parallel_.size == 1) {
    SaveBlock(w, /*split_history=*/false);
    return;
  }
  // Every rank's block, concatenated in rank order: the robots' order.
  const h5::OpenedBytes opened(gathered_);
  const std::vector<const h5::Reader*>& blocks = opened.readers();
  for (size_t k = 0; k < groups_.size(); ++k) {
    std::vector<const h5::Reader*> parts;  // the ranks with robots of group k
    for (const h5::Reader* b : blocks)
      if (b->Has(GroupPath(k))) parts.push_back(b);
    env::LocomotionEnv::MergeBlockStates(parts, GroupPath(k), w);
    if (!parts.front()->Has(HistoryPath(k) + "_counts")) continue;
    std::vector<float> counts, values;
    for (const h5::Reader* p : parts) {
      const auto c = p->ReadArray<float>(HistoryPath(k) + "_counts").data;
      const auto v = p->ReadArray<float>(HistoryPath(k) + "_values").data;
      counts.insert(counts.end(), c.begin(), c.end());
      values.insert(values.end(), v.begin(), v.end());
    }
    counts.insert(counts.end(), values.begin(), values.end());
    w.WriteArray(HistoryPath(k), counts);
  }
  for (const char* group :
       {"/trainer_state/episode", "/trainer_state/episode_rng", "/trainer_state/noise_rng"})
    h5::ConcatenateDatasets(blocks, group, w);
  for (const char* name : {"/trainer_state/episode_return", "/trainer_state/previous_expert"})
    h5::ConcatenateDataset(blocks, name, w);
}

void HighLevelTrainer::GatherState() {
  if (parallel_.size == 1) return;
  ppo_->ExchangeActionNoiseStreams();
  gathered_ = mpi::GatherToRoot(
      h5::FileBytes([&](h5::Writer& w) { SaveBlock(w, /*split_history=*/true); }));
}

void HighLevelTrainer::SaveBlock(h5::Writer& w, bool split_history) const {
  for (size_t k = 0; k < groups_.size(); ++k) {
    const Group& g = groups_[k];
    if (!g.env) continue;
    g.env->SaveState(w, GroupPath(k));
    const std::vector<float> history = g.controller->SaveHistory();
    if (history.empty()) continue;
    if (split_history) {  // the per-robot counts first, then the robots' values
      w.WriteArray(HistoryPath(k) + "_counts",
                   std::vector<float>(history.begin(), history.begin() + g.num_envs));
      w.WriteArray(HistoryPath(k) + "_values",
                   std::vector<float>(history.begin() + g.num_envs, history.end()));
    } else {
      w.WriteArray(HistoryPath(k), history);
    }
  }
  // This rank's robots.
  const size_t first = static_cast<size_t>(first_robot_);
  const size_t n = static_cast<size_t>(num_local_robots_);
  // One named dataset per quantity (before 2026-12-17: an unnamed (n x 8) /trainer_state/episode).
  const auto put = [&](const char* name, auto get) {
    std::vector<double> values(n);
    for (size_t i = 0; i < n; ++i) values[i] = get(robots_[first + i]);
    w.WriteArray(std::string("/trainer_state/episode/") + name, values);
  };
  put("start_x_m", [](const RobotState& r) { return r.course.start_x_m; });
  put("start_y_m", [](const RobotState& r) { return r.course.start_y_m; });
  put("goal_x_m", [](const RobotState& r) { return r.course.goal_x_m; });
  put("y_min_m", [](const RobotState& r) { return r.course.y_min_m; });
  put("y_max_m", [](const RobotState& r) { return r.course.y_max_m; });
  put("speed_mps", [](const RobotState& r) { return r.course.speed_mps; });
  put("last_x_m", [](const RobotState& r) { return r.last_x_m; });
  std::vector<int64_t> steps(n), previous(n);
  for (size_t i = 0; i < n; ++i) steps[i] = robots_[first + i].episode_steps;
  w.WriteArray("/trainer_state/episode/steps", steps);
  for (const Group& g : groups_)
    for (int j = 0; j < g.num_envs; ++j)
      previous[g.offset + j - first] = g.controller->previous_expert(j);
  std::vector<double> returns(n);
  for (size_t i = 0; i < n; ++i) returns[i] = robots_[first + i].episode_return;
  w.WriteArray("/trainer_state/episode_return", returns);
  w.WriteArray("/trainer_state/previous_expert", previous);
  WriteRngs(w, "/trainer_state/episode_rng", Streams<const Rng>(robots_, false, first, n));
  WriteRngs(w, "/trainer_state/noise_rng", Streams<const Rng>(robots_, true, first, n));
}

void HighLevelTrainer::Load(const h5::Reader& r) {
  int64_t iteration = 0;
  rl::ReadLearnerState(r, *ppo_, iteration);
  iteration_ = iteration;
  for (size_t k = 0; k < groups_.size(); ++k) {
    Group& g = groups_[k];
    if (!g.env) continue;  // none of this rank's robots
    g.env->LoadState(r, GroupPath(k));
    g.env->GetObservations(g.observations);
    if (g.controller->SaveHistory().empty()) continue;
    // The group's counts, then its robots' values (H each): this rank's rows of both.
    const std::vector<float> all = r.ReadArray<float>(HistoryPath(k)).data;
    const size_t total = static_cast<size_t>(g.total_envs);
    const size_t width = all.size() >= total ? (all.size() - total) / total : 0;
    if (all.size() != total * (1 + width))
      throw Error(r.path().string() + ": " + HistoryPath(k) +
                  ": robot count differs from the config");
    const size_t first = static_cast<size_t>(g.first_local), n = static_cast<size_t>(g.num_envs);
    std::vector<float> mine(all.begin() + first, all.begin() + first + n);
    mine.insert(mine.end(), all.begin() + total + first * width,
                all.begin() + total + (first + n) * width);
    g.controller->LoadHistory(mine);
  }
  const auto returns = r.ReadArray<double>("/trainer_state/episode_return").data;
  const auto previous = r.ReadArray<int64_t>("/trainer_state/previous_expert").data;
  if (returns.size() != robots_.size() || previous.size() != robots_.size())
    throw Error(r.path().string() + ": /trainer_state: robot count differs from the config");
  if (r.Has("/trainer_state/episode/start_x_m")) {
    const auto get = [&](const char* name) {
      std::vector<double> values =
          r.ReadArray<double>(std::string("/trainer_state/episode/") + name).data;
      if (values.size() != robots_.size())
        throw Error(r.path().string() + ": /trainer_state/episode/" + name +
                    ": robot count differs from the config");
      return values;
    };
    const auto x0 = get("start_x_m"), y0 = get("start_y_m"), goal = get("goal_x_m"),
               y_min = get("y_min_m"), y_max = get("y_max_m"), speed = get("speed_mps"),
               last_x = get("last_x_m"), steps = get("steps");
    for (size_t i = 0; i < robots_.size(); ++i) {
      robots_[i].course = {x0[i], y0[i], goal[i], y_min[i], y_max[i], speed[i]};
      robots_[i].episode_steps = static_cast<long>(steps[i]);
      robots_[i].last_x_m = last_x[i];
    }
  } else {  // files before 2026-12-17: the (n x 8) matrix of the same values
    const auto episode = r.ReadArray<double>("/trainer_state/episode").data;
    if (episode.size() != robots_.size() * 8)
      throw Error(r.path().string() + ": /trainer_state/episode: robot count differs");
    for (size_t i = 0; i < robots_.size(); ++i) {
      const double* v = episode.data() + i * 8;
      robots_[i].course = {v[0], v[1], v[2], v[3], v[4], v[5]};
      robots_[i].episode_steps = static_cast<long>(v[6]);
      robots_[i].last_x_m = v[7];
    }
  }
  for (Group& g : groups_)
    for (int j = 0; j < g.num_envs; ++j) {
      robots_[g.offset + j].episode_return = returns[g.offset + j];
      g.controller->set_previous_expert(j, static_cast<int>(previous[g.offset + j]));
    }
  ReadRngs(r, "/trainer_state/episode_rng", Streams<Rng>(robots_, false, 0, robots_.size()));
  ReadRngs(r, "/trainer_state/noise_rng", Streams<Rng>(robots_, true, 0, robots_.size()));
}

}  // namespace mtac::hrl
