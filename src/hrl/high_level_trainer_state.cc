// HighLevelTrainer's checkpoint: the learner (rl/checkpoint.h), then under /trainer_state each
// group's environment and controller history, every robot's episode, return, previous expert and
// its two random streams (core/rng_io.h).

#include <algorithm>

#include "core/error.h"
#include "core/rng_io.h"
#include "hrl/high_level_trainer.h"
#include "rl/checkpoint.h"

namespace mtac::hrl {
namespace {

template <class R, class S>
std::vector<R*> Streams(S& robots, bool noise) {
  std::vector<R*> rngs;
  rngs.reserve(robots.size());
  for (auto& r : robots) rngs.push_back(noise ? &r.noise_rng : &r.episode_rng);
  return rngs;
}

}  // namespace

void HighLevelTrainer::Save(h5::Writer& w) const {
  rl::WriteLearnerState(*ppo_, iteration_, w);
  for (size_t k = 0; k < groups_.size(); ++k) {
    groups_[k].env->SaveState(w, "/trainer_state/env_" + std::to_string(k));
    if (const std::vector<float> history = groups_[k].controller->SaveHistory(); !history.empty())
      w.WriteArray("/trainer_state/history_" + std::to_string(k), history);
  }
  const size_t n = robots_.size();
  // One named dataset per quantity (before 2026-12-17: an unnamed (n x 8) /trainer_state/episode).
  const auto put = [&](const char* name, auto get) {
    std::vector<double> values(n);
    for (size_t i = 0; i < n; ++i) values[i] = get(robots_[i]);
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
  for (size_t i = 0; i < n; ++i) steps[i] = robots_[i].episode_steps;
  w.WriteArray("/trainer_state/episode/steps", steps);
  for (const Group& g : groups_)
    for (int j = 0; j < g.num_envs; ++j) previous[g.offset + j] = g.controller->previous_expert(j);
  std::vector<double> returns(n);
  for (size_t i = 0; i < n; ++i) returns[i] = robots_[i].episode_return;
  w.WriteArray("/trainer_state/episode_return", returns);
  w.WriteArray("/trainer_state/previous_expert", previous);
  WriteRngs(w, "/trainer_state/episode_rng", Streams<const Rng>(robots_, false));
  WriteRngs(w, "/trainer_state/noise_rng", Streams<const Rng>(robots_, true));
}

void HighLevelTrainer::Load(const h5::Reader& r) {
  int64_t iteration = 0;
  rl::ReadLearnerState(r, *ppo_, iteration);
  iteration_ = iteration;
  for (size_t k = 0; k < groups_.size(); ++k) {
    groups_[k].env->LoadState(r, "/trainer_state/env_" + std::to_string(k));
    groups_[k].env->GetObservations(groups_[k].observations);
    if (!groups_[k].controller->SaveHistory().empty())
      groups_[k].controller->LoadHistory(
          r.ReadArray<float>("/trainer_state/history_" + std::to_string(k)).data);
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
  ReadRngs(r, "/trainer_state/episode_rng", Streams<Rng>(robots_, false));
  ReadRngs(r, "/trainer_state/noise_rng", Streams<Rng>(robots_, true));
}

}  // namespace mtac::hrl
