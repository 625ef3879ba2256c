#pragma once
// The training loop both trainers share (train-expert and train-high): one iteration at a time,
// a log row each, a checkpoint every save_interval iterations, at the last iteration and when a
// stop is requested (SIGINT / SIGTERM in the CLI), and a progress line with the time elapsed and
// the ETA. The trainer supplies the iteration, its log row, the line's middle part and the
// checkpoint's content; the session owns the log (/log in the file, NAME_log.csv beside it).
//
//   rl::TrainingSession session(columns, {out, max_iterations, save_interval, stop, quiet}, t0);
//   if (resuming) { load learner state; session.Resume(reader, iteration); }
//   session.Run({.iteration = ..., .run_iteration = ..., .progress = ..., .save = ...});

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/hdf5_file.h"
#include "rl/actor_critic.h"
#include "rl/training_log.h"

namespace mtac::rl {

struct TrainingSessionOptions {
  std::filesystem::path out;  // the policy file; its log also goes to NAME_log.csv
  int64_t max_iterations = 0;
  int64_t save_interval = 50;
  const std::atomic<bool>* stop = nullptr;  // set to stop cleanly after the current iteration
  bool quiet = false;                       // no progress lines
  // Data-parallel training (docs/cluster.md): rank 0 writes the files, the other ranks none; a
  // stop requested on any rank stops every rank after the same iteration.
  bool write_files = true;
};

// What the trainer does, as the session calls it.
struct TrainingSteps {
  std::function<int64_t()> iteration;  // iterations done so far
  // Runs one iteration; returns its log row (one value per column, wall_time_s from
  // TrainingSession::wall_time_s()).
  std::function<std::vector<double>()> run_iteration;
  // The progress line's middle part for a row (the session prefixes nothing and appends
  // " | HH:MM:SS elapsed, ETA HH:MM:SS").
  std::function<std::string(const std::vector<double>& row)> progress;
  // Writes the checkpoint's content but the log (provenance with `complete`, attributes, learner
  // and environment state); the session adds /log, commits and writes the CSV.
  std::function<void(h5::Writer& writer, bool complete)> save;
  // Called on every rank before each checkpoint, where `save` runs on rank 0 only: what the
  // checkpoint needs from the other ranks is gathered here. Optional.
  std::function<void()> prepare_save;
  // The networks being trained: checked after every iteration, and a parameter that became NaN
  // or infinite stops the run with an Error before anything is saved (the last checkpoint stays).
  const ActorCritic* model = nullptr;
};

struct TrainingOutcome {
  int64_t iterations_done = 0;
  bool interrupted = false;      // stopped before max_iterations
  double wall_time_s = 0.0;      // this session, from `start`
  std::vector<double> last_row;  // empty when no iteration ran
};

class TrainingSession {
 public:
  TrainingSession(std::vector<std::string> columns, TrainingSessionOptions options,
                  std::chrono::steady_clock::time_point start);

  // Continues a stored run that has done `iteration` iterations: its log up to there, and its
  // wall clock. `added_later` as in TrainingLog::Read.
  void Resume(const h5::Reader& reader, int64_t iteration,
              const std::function<bool(const std::string&)>& added_later = nullptr);
  // Iterates until max_iterations or a stop request.
  TrainingOutcome Run(const TrainingSteps& steps);

  // Wall time of the whole run so far (earlier sessions included), for the log rows.
  double wall_time_s() const;
  const TrainingLog& log() const { return log_; }
  // The index of a log column; throws mtac::Error when absent.
  size_t column(const std::string& name) const;

 private:
  TrainingLog log_;
  TrainingSessionOptions options_;
  std::chrono::steady_clock::time_point start_;
  double wall_offset_s_ = 0.0;
};

// "HH:MM:SS" for a duration in seconds.
std::string ClockText(double seconds);
// NAME_log.csv beside NAME.h5.
std::filesystem::path CsvLogPathFor(const std::filesystem::path& policy);

}  // namespace mtac::rl
