#include "rl/episode_stats.h"

#include <algorithm>
#include <numeric>

namespace mtac::rl {

void EpisodeStats::Record(const float* rewards, const uint8_t* dones) {
  for (size_t i = 0; i < returns_.size(); ++i) {
    returns_[i] += rewards[i];
    lengths_[i] += 1;
    if (!dones[i]) continue;
    window_returns_.push_back(returns_[i]);
    window_lengths_.push_back(static_cast<double>(lengths_[i]));
    if (window_returns_.size() > kWindow) {
      window_returns_.pop_front();
      window_lengths_.pop_front();
    }
    returns_[i] = 0.0;
    lengths_[i] = 0;
    ++num_completed_;
  }
}

void EpisodeStats::ResetRunning() {
  std::fill(returns_.begin(), returns_.end(), 0.0);
  std::fill(lengths_.begin(), lengths_.end(), 0);
}

double EpisodeStats::mean_return() const {
  if (window_returns_.empty()) return 0.0;
  return std::accumulate(window_returns_.begin(), window_returns_.end(), 0.0) /
         static_cast<double>(window_returns_.size());
}

double EpisodeStats::mean_length() const {
  if (window_lengths_.empty()) return 0.0;
  return std::accumulate(window_lengths_.begin(), window_lengths_.end(), 0.0) /
         static_cast<double>(window_lengths_.size());
}

}  // namespace mtac::rl
