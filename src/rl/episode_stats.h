#pragma once
// Returns and lengths of completed episodes, tracked per environment from the raw rewards (before
// time-out bootstrapping) and kept for the last kWindow episodes, as rsl_rl's OnPolicyRunner.

#include <cstdint>
#include <string>
#include <vector>

#include "core/hdf5_file.h"

namespace mtac::rl {

class EpisodeStats {
 public:
  static constexpr int kWindow = 100;

  explicit EpisodeStats(int num_envs)
      : returns_(num_envs, 0.0),
        lengths_(num_envs, 0),
        window_returns_(kWindow),
        window_lengths_(kWindow) {}

  // Adds one step's rewards (num_envs) and closes the episodes flagged in dones (num_envs).
  void Record(const float* rewards, const uint8_t* dones);
  // Forgets running episodes (after a reset or a checkpoint load); keeps the window.
  void ResetRunning();

  // Means over the window; 0 when no episode has ended yet.
  double mean_return() const;
  double mean_length() const;
  int window_size() const { return window_size_; }
  // Episodes completed since construction.
  int64_t num_completed() const { return num_completed_; }

  // The running episodes and the window under `group` (GROUP/running_return, running_length,
  // window_return, window_length in window order, oldest first; completed), so that a resumed
  // run logs what the uninterrupted one logs. Load checks the sizes and changes nothing on a
  // failure.
  void Save(h5::Writer& writer, const std::string& group) const;
  void Load(const h5::Reader& reader, const std::string& group);

 private:
  std::vector<double> returns_;
  std::vector<int64_t> lengths_;
  // Ring buffers of the last kWindow episodes (no allocation after construction).
  std::vector<double> window_returns_;
  std::vector<double> window_lengths_;
  int window_size_ = 0;
  int window_next_ = 0;
  int64_t num_completed_ = 0;
};

}  // namespace mtac::rl
