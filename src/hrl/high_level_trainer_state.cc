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
  std::vector<double> episode(n * 8);
  std::vector<int64_t> previous(n);
  for (const Group& g : groups_) {
    for (int j = 0; j < g.num_envs; ++j) {
      const RobotState& r = robots_[g.offset + j];
      const double v[8] = {r.course.start_x_m,
                           r.course.start_y_m,
                           r.course.goal_x_m,
                           r.course.y_min_m,
                           r.course.y_max_m,
                           r.course.speed_mps,
                           static_cast<double>(r.episode_steps),
                           r.last_x_m};
      std::copy(v, v + 8, episode.begin() + (g.offset + j) * 8);
      previous[g.offset + j] = g.controller->previous_expert(j);
    }
  }
  w.WriteArray("/trainer_state/episode", episode.data(), {n, 8});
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
  const auto episode = r.ReadArray<double>("/trainer_state/episode").data;
  const auto returns = r.ReadArray<double>("/trainer_state/episode_return").data;
  const auto previous = r.ReadArray<int64_t>("/trainer_state/previous_expert").data;
  if (episode.size() != robots_.size() * 8 || previous.size() != robots_.size())
    throw Error(r.path().string() + ": /trainer_state: robot count differs from the config");
  for (Group& g : groups_) {
    for (int j = 0; j < g.num_envs; ++j) {
      RobotState& st = robots_[g.offset + j];
      const double* v = episode.data() + (g.offset + j) * 8;
      st.course = {v[0], v[1], v[2], v[3], v[4], v[5]};
      st.episode_steps = static_cast<long>(v[6]);
      st.last_x_m = v[7];
      st.episode_return = returns[g.offset + j];
      g.controller->set_previous_expert(j, static_cast<int>(previous[g.offset + j]));
    }
  }
  ReadRngs(r, "/trainer_state/episode_rng", Streams<Rng>(robots_, false));
  ReadRngs(r, "/trainer_state/noise_rng", Streams<Rng>(robots_, true));
}

}  // namespace mtac::hrl
